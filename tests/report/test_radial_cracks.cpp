// Radial cracks on the impacted face from synthetic crack traces with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "report/radial_cracks.hpp"

using namespace cdem::report;

namespace {

struct Traces {
  std::vector<double> xy;
  std::vector<std::int32_t> nodes;
  std::int32_t next = 0;
  // A ray from radius r0 to r1 at angle a (deg) in n segments, sharing `first` as its first node
  // if given.
  void ray(double a, double r0, double r1, int n, std::int32_t first = -1) {
    const double c = std::cos(a * M_PI / 180), s = std::sin(a * M_PI / 180);
    std::int32_t prev = first >= 0 ? first : next++;
    for (int i = 0; i < n; ++i) {
      const double ra = r0 + (r1 - r0) * i / n, rb = r0 + (r1 - r0) * (i + 1) / n;
      const std::int32_t cur = next++;
      xy.insert(xy.end(), {ra * c, ra * s, rb * c, rb * s});
      nodes.insert(nodes.end(), {prev, cur});
      prev = cur;
    }
  }
  // A quarter ring of radius r in n segments (the crushed zone round the crater).
  void ring(double r, int n) {
    std::int32_t prev = next++;
    for (int i = 0; i < n; ++i) {
      const double a = M_PI / 2 * i / n, b = M_PI / 2 * (i + 1) / n;
      const std::int32_t cur = next++;
      xy.insert(xy.end(), {r * std::cos(a), r * std::sin(a), r * std::cos(b), r * std::sin(b)});
      nodes.insert(nodes.end(), {prev, cur});
      prev = cur;
    }
  }
};

RadialCrackRule cube_rule() {
  RadialCrackRule r;
  r.r_inner = 0.02;
  r.min_span = 0.02;
  r.half_width = 0.15;
  r.boundary_tol = 1.5e-7;
  return r;
}

}  // namespace

TEST(RadialCracks, ThreeRaysFromTheCraterAreThreeCracks) {
  // Fig. 10's pattern: rays at 0, 45 and 90 deg, all from one centre node, and a ring of crushed
  // concrete at r = 10 mm that joins them near the axis. Beyond r_inner they are three cracks.
  Traces t;
  const std::int32_t centre = t.next++;
  t.ray(0, 0, 0.15, 15, centre);
  t.ray(45, 0, 0.1, 10, centre);
  t.ray(90, 0, 0.15, 15, centre);
  t.ring(0.01, 6);
  const RadialCracks r = count_radial_cracks(t.xy, t.nodes, cube_rule());
  ASSERT_EQ(r.cracks.size(), 3u);
  EXPECT_NEAR(r.cracks[0].angle_deg, 0, 1e-9);
  EXPECT_NEAR(r.cracks[1].angle_deg, 45, 1e-9);
  EXPECT_NEAR(r.cracks[2].angle_deg, 90, 1e-9);
  EXPECT_TRUE(r.cracks[0].reaches_boundary);   // x = 0.15: the lateral face
  EXPECT_FALSE(r.cracks[1].reaches_boundary);  // ends at r = 0.1
  EXPECT_TRUE(r.any_reaches_boundary);
  EXPECT_NEAR(r.max_reach, 0.15, 1e-12);
  // Kept: traces with midpoint at r >= 0.02, i.e. from the third segment on (0.02-0.03).
  EXPECT_NEAR(r.cracks[1].r_min, 0.02, 1e-12);
  EXPECT_EQ(r.cracks[1].segments, 8);
  EXPECT_NEAR(r.cracks[1].length, 0.08, 1e-12);
}

TEST(RadialCracks, ShortAndBranchedCracks) {
  Traces t;
  t.ray(30, 0.05, 0.06, 2);  // spans 10 mm < min_span: not a radial crack
  t.ray(60, 0.03, 0.12, 9);  // a crack ...
  // ... with a 20 mm branch at 70 deg from its node at r = 0.09 (the fourth from its end).
  const std::int32_t branch = t.next - 4;
  const double px = 0.09 * std::cos(M_PI / 3), py = 0.09 * std::sin(M_PI / 3);
  const double a = 70 * M_PI / 180;
  t.xy.insert(t.xy.end(), {px, py, px + 0.02 * std::cos(a), py + 0.02 * std::sin(a)});
  t.nodes.insert(t.nodes.end(), {branch, t.next++});
  const RadialCracks r = count_radial_cracks(t.xy, t.nodes, cube_rule());
  EXPECT_EQ(r.components, 2);
  ASSERT_EQ(r.cracks.size(), 1u);
  EXPECT_EQ(r.cracks[0].segments, 10);
  EXPECT_GT(r.cracks[0].angle_deg, 60);  // the branch pulls the mean direction towards 70
  EXPECT_LT(r.cracks[0].angle_deg, 61);
  EXPECT_FALSE(r.any_reaches_boundary);
}

TEST(RadialCracks, CylinderBoundaryAndNoTraces) {
  Traces t;
  t.ray(20, 0.05, 0.2, 5);
  RadialCrackRule rule = cube_rule();
  rule.half_width = 0;
  rule.radius = 0.2;
  rule.boundary_tol = 2e-7;
  const RadialCracks r = count_radial_cracks(t.xy, t.nodes, rule);
  ASSERT_EQ(r.cracks.size(), 1u);
  EXPECT_TRUE(r.cracks[0].reaches_boundary);
  const RadialCracks none = count_radial_cracks({}, {}, rule);
  EXPECT_TRUE(none.cracks.empty());
  EXPECT_EQ(none.components, 0);
}
