// The candidate list (Verlet list) of the rigid ogive contact (ProjectileContact::apply_ogive
// with a drift bound): the forces, friction state and diagnostics are bit-for-bit those of a
// test of every node on every step, while the list is rebuilt only every ~100 steps. With a
// drift that understates how far the nodes moved (0, or half the bound), nodes reach the body
// off the list and the results differ: the bound, not a slack margin, keeps the list exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "contact/ogive_distance.hpp"
#include "contact/projectile_contact.hpp"

using namespace cdem;

namespace {

constexpr int kSlaves = 4000;
constexpr int kSteps = 3000;
constexpr double kDt = 5e-9;          // s
constexpr double kBodySpeed = 1000;   // m/s, downward: 15 mm in all, ~7 margins of 2 mm
constexpr double kVmax = 1500;        // m/s, cap on every velocity component

struct March {
  int differing_steps = 0, first_step = -1;
  std::string first_what;
  int active_steps = 0;
  std::int64_t max_active = 0, builds_listed = 0, builds_full = 0;
};

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// The body (d 10 mm, CRH 3, L 30 mm) falls through a box of slave nodes around and below its
// tip; the nodes move with random velocities, a quarter fast towards the axis, and of those a
// tenth of all nodes at the cap on every axis (the worst case the sqrt(3) of the bound covers).
// A gets drift_scale times the drift bound, B no bound; both see the same u and v.
March march(double drift_scale) {
  const OgiveDistance body(0.010, 3.0, 0.030);
  const int n = kSlaves + 1;  // node 0: the rigid body's reference node
  std::vector<double> x0(3 * n, 0.0), u(3 * n, 0.0), v(3 * n, 0.0), base(3 * n, 0.0);
  std::vector<std::int32_t> slaves(kSlaves);
  std::vector<char> rusher(n, 0);
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> ux(-0.010, 0.010), uz(-0.025, 0.010), u01(0.0, 1.0),
      jitter(-300.0, 300.0), slow(-100.0, 100.0);
  for (int s = 0; s < kSlaves; ++s) {
    const int nd = s + 1;
    slaves[s] = nd;
    x0[3 * nd] = ux(rng);
    x0[3 * nd + 1] = ux(rng);
    x0[3 * nd + 2] = uz(rng);
    const double roll = u01(rng);
    rusher[nd] = roll < 0.1;
    if (roll < 0.25) {
      // Fast: towards the axis and up, against the body, so nodes cross the list's margin.
      const double r = std::hypot(x0[3 * nd], x0[3 * nd + 1]) + 1e-12, sp = 1200.0 * u01(rng);
      base[3 * nd] = -sp * x0[3 * nd] / r;
      base[3 * nd + 1] = -sp * x0[3 * nd + 1] / r;
      base[3 * nd + 2] = 400.0 * u01(rng);
    } else {
      for (int i = 0; i < 3; ++i) base[3 * nd + i] = slow(rng);
    }
  }
  v[2] = -kBodySpeed;
  const std::vector<double> k(kSlaves, 1e7);
  ContactParams p;
  p.tolerance = 1e-4;
  p.friction = 0.2;
  p.beta = 1e-9;
  ProjectileContact A, B;
  A.setup_ogive(body, 0.0, 0, 0.0, slaves, k, p);
  B.setup_ogive(body, 0.0, 0, 0.0, slaves, k, p);
  std::vector<double> fA(3 * n), fB(3 * n), fsA(3 * kSlaves, 0.0), fsB(3 * kSlaves, 0.0);
  double drift = 0;
  March m;
  for (int step = 0; step < kSteps; ++step) {
    double vmax = kBodySpeed;
    for (int nd = 1; nd < n; ++nd)
      for (int i = 0; i < 3; ++i) {
        double b = base[3 * nd + i];
        if (rusher[nd])  // past the cap: at kVmax towards the axis and up, whatever the jitter
          b = i == 2 || x0[3 * nd + i] + u[3 * nd + i] < 0 ? 2 * kVmax : -2 * kVmax;
        const double vi = std::clamp(b + jitter(rng), -kVmax, kVmax);
        v[3 * nd + i] = vi;
        vmax = std::max(vmax, std::fabs(vi));
      }
    for (int j = 0; j < 3 * n; ++j) u[j] += v[j] * kDt;
    drift += kDt * vmax;  // as the solver: no node moved further along any axis
    std::fill(fA.begin(), fA.end(), 0.0);
    std::fill(fB.begin(), fB.end(), 0.0);
    const double wA = A.apply_ogive(x0.data(), u.data(), v.data(), kDt, fA.data(), fsA.data(),
                                    drift * drift_scale);
    const double wB = B.apply_ogive(x0.data(), u.data(), v.data(), kDt, fB.data(), fsB.data(), -1.0);
    std::string what;
    if (std::memcmp(fA.data(), fB.data(), fA.size() * sizeof(double)) != 0) what += " f";
    if (std::memcmp(fsA.data(), fsB.data(), fsA.size() * sizeof(double)) != 0) what += " fs";
    if (!same_bits(wA, wB)) what += " friction_work";
    if (!same_bits(A.energy(), B.energy())) what += " energy";
    if (A.active() != B.active()) what += " active";
    if (!same_bits(A.max_penetration(), B.max_penetration())) what += " max_penetration";
    if (!same_bits(A.damping_work(), B.damping_work())) what += " damping_work";
    if (!what.empty()) {
      if (m.differing_steps++ == 0) {
        m.first_step = step;
        m.first_what = what;
      }
    }
    if (B.active() > 0) ++m.active_steps;
    m.max_active = std::max(m.max_active, B.active());
  }
  m.builds_listed = A.list_builds();
  m.builds_full = B.list_builds();
  return m;
}

}  // namespace

TEST(CandidateList, BitIdenticalToTestingEveryNode) {
  const March m = march(1.0);
  EXPECT_EQ(m.differing_steps, 0) << "first at step " << m.first_step << ":" << m.first_what;
  EXPECT_GT(m.active_steps, kSteps / 2) << "too few steps with contacts";
  EXPECT_GT(m.max_active, 10);
  EXPECT_GT(m.builds_listed, 1) << "the body moved several margins: the list must be rebuilt";
  EXPECT_LT(m.builds_listed, kSteps / 5) << "the list is rebuilt nearly every step";
  EXPECT_EQ(m.builds_full, kSteps);
  RecordProperty("list_builds", std::to_string(m.builds_listed));
  RecordProperty("max_active", std::to_string(m.max_active));
  std::printf("list builds %lld of %d steps, contacts on %d steps (at most %lld)\n",
              static_cast<long long>(m.builds_listed), kSteps, m.active_steps,
              static_cast<long long>(m.max_active));
}

// The same march with the drift understated: left at 0 (the list is rebuilt only for the
// body's travel) or halved; nodes that ran onto the body since the build go unseen.
TEST(CandidateList, TooSmallDriftIsNotExact) {
  for (const double scale : {0.0, 0.5}) {
    const March m = march(scale);
    EXPECT_GT(m.differing_steps, 0) << "drift x " << scale << " went unnoticed: the test cannot fail";
    EXPECT_LT(m.builds_listed, kSteps / 100);
    std::printf("drift x %.1f: %d of %d steps differ (first at step %d:%s), %lld list builds\n", scale,
                m.differing_steps, kSteps, m.first_step, m.first_what.c_str(),
                static_cast<long long>(m.builds_listed));
  }
}
