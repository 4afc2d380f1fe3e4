// The exact ogive surface of the rigid-projectile contact (contact/ogive_distance.hpp) against
// independent constructions: the mesher's profile formula (mesh/ogive.hpp) for the surface and
// the inside test, a densely sampled profile polyline for the distance, finite differences for
// the normal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "contact/ogive_distance.hpp"
#include "mesh/ogive.hpp"

using namespace cdem;

namespace {

Ogive paper_ogive() {
  Ogive o;
  o.crh = 3.0;
  o.diameter = 0.010;
  o.length = 0.030;
  return o;
}

// The profile as a polyline of n points per piece (nose, shank, back face).
std::vector<std::array<double, 2>> dense_profile(const Ogive& o, int n) {
  std::vector<std::array<double, 2>> p;
  const double ln = o.nose_length(), a = 0.5 * o.diameter;
  for (int k = 0; k <= n; ++k) {
    // Equal steps in the arc's angle keep the chords short near the tip.
    const double s = o.ogive_radius(), th0 = std::asin(ln / s);
    const double th = th0 * (1.0 - static_cast<double>(k) / n), u = s * std::sin(th);
    p.push_back({o.radius_at(ln - u), ln - u});
  }
  for (int k = 1; k <= n; ++k) p.push_back({a, ln + (o.length - ln) * k / n});
  for (int k = 1; k <= n; ++k) p.push_back({a * (1.0 - static_cast<double>(k) / n), o.length});
  return p;
}

double polyline_distance(const std::vector<std::array<double, 2>>& p, double r, double z) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double ar = p[i][0], az = p[i][1], br = p[i + 1][0], bz = p[i + 1][1];
    const double er = br - ar, ez = bz - az, l2 = er * er + ez * ez;
    double t = l2 > 0 ? ((r - ar) * er + (z - az) * ez) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double dr = ar + t * er - r, dz = az + t * ez - z;
    best = std::min(best, dr * dr + dz * dz);
  }
  return std::sqrt(best);
}

bool inside(const Ogive& o, double r, double z) { return z >= 0 && z <= o.length && r <= o.radius_at(z); }

}  // namespace

TEST(OgiveDistance, ZeroOnTheMeshersProfile) {
  const Ogive o = paper_ogive();
  OgiveDistance d(o.diameter, o.crh, o.length);
  EXPECT_NEAR(d.ln, o.nose_length(), 1e-15);
  for (int k = 0; k <= 200; ++k) {
    const double z = o.length * k / 200.0;
    double nr, nz;
    // 1e-12 m: the rounding of sqrt(s^2 - u^2) - (s - a) at s = 30 mm.
    EXPECT_NEAR(d(o.radius_at(z), z, nr, nz), 0.0, 1e-12) << "zeta " << z;
  }
}

TEST(OgiveDistance, MatchesADenseProfileAndTheInsideTest) {
  const Ogive o = paper_ogive();
  OgiveDistance d(o.diameter, o.crh, o.length);
  // 3000 points per piece: chord sag s (1 - cos(dtheta / 2)) ~ 4e-10 m on the nose.
  const auto poly = dense_profile(o, 3000);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ur(0.0, 0.008), uz(-0.003, 0.033);
  for (int i = 0; i < 4000; ++i) {
    const double r = ur(gen), z = uz(gen);
    double nr, nz;
    const double g = d(r, z, nr, nz);
    EXPECT_EQ(g < 0, inside(o, r, z)) << "r " << r << " zeta " << z;
    EXPECT_NEAR(std::abs(g), polyline_distance(poly, r, z), 2e-9) << "r " << r << " zeta " << z;
    EXPECT_NEAR(nr * nr + nz * nz, 1.0, 1e-12);
  }
}

TEST(OgiveDistance, NormalIsTheGradient) {
  const Ogive o = paper_ogive();
  OgiveDistance d(o.diameter, o.crh, o.length);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> ur(0.0, 0.008), uz(-0.003, 0.033);
  const double h = 1e-8;
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    const double r = ur(gen), z = uz(gen);
    double nr, nz, t1, t2;
    d(r, z, nr, nz);
    const double gr = (d(r + h, z, t1, t2) - d(r - h, z, t1, t2)) / (2 * h);
    const double gz = (d(r, z + h, t1, t2) - d(r, z - h, t1, t2)) / (2 * h);
    // Away from the medial axis (where the gradient jumps) the distance's gradient is a unit vector.
    if (std::abs(std::hypot(gr, gz) - 1.0) > 1e-4) continue;
    ++checked;
    EXPECT_NEAR(gr, nr, 1e-5) << "r " << r << " zeta " << z;
    EXPECT_NEAR(gz, nz, 1e-5) << "r " << r << " zeta " << z;
  }
  EXPECT_GT(checked, 3500);
}

TEST(OgiveDistance, PushesOutwardAlongTheNoseNormal) {
  // A point a small depth delta inside the nose, along the inward normal of the profile, is at
  // distance -delta with the outward normal (1, -dr/dzeta) / |.| of the profile.
  const Ogive o = paper_ogive();
  OgiveDistance d(o.diameter, o.crh, o.length);
  const double delta = 2e-4;
  for (double z : {0.003, 0.006, 0.010, 0.014}) {
    const double h = 1e-7, r = o.radius_at(z);
    const double drdz = (o.radius_at(z + h) - o.radius_at(z - h)) / (2 * h);
    const double nn = std::hypot(1.0, drdz), er = 1.0 / nn, ez = -drdz / nn;
    double nr, nz;
    EXPECT_NEAR(d(r - delta * er, z - delta * ez, nr, nz), -delta, 1e-9);
    EXPECT_NEAR(nr, er, 1e-6);
    EXPECT_NEAR(nz, ez, 1e-6);
    EXPECT_NEAR(d(r + delta * er, z + delta * ez, nr, nz), delta, 1e-9);
  }
}
