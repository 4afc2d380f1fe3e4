// The resisting stress of a history (report/resistance.hpp) against closed forms: a constant
// deceleration a gives m a / (pi d^2 / 4) at every row, however the window is set; Forrestal's
// column is S f_c + N* rho V^2 at the row's speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "report/resistance.hpp"

using namespace cdem;
using namespace cdem::report;

namespace {

ForrestalInput plain() {  // the plain-1080 projectile and Table 1's concrete
  ForrestalInput in;
  in.mass = 13.86e-3;
  in.diameter = 0.010;
  in.crh = 3.0;
  in.velocity = 1080;
  in.density = 2500;
  in.strength = 51.9e6;
  return in;
}

}  // namespace

TEST(Resistance, ConstantDecelerationIsMassTimesDecelerationOverTheShank) {
  const ForrestalInput in = plain();
  const double a = 2.0e6, v0 = 1080;  // m/s2, m/s
  std::vector<double> t, depth, vz;
  for (int i = 0; i <= 500; ++i) {
    const double ti = 1e-6 * i;
    t.push_back(ti);
    vz.push_back(-(v0 - a * ti));
    depth.push_back(v0 * ti - 0.5 * a * ti * ti);
  }
  const double expect = in.mass * a / (M_PI * in.diameter * in.diameter / 4);
  for (const double w : {2e-6, 5e-6, 2e-5}) {
    const auto rows = resistance_history(t, depth, vz, in, w);
    ASSERT_EQ(rows.size(), t.size());
    for (const auto& r : rows) EXPECT_NEAR(r.sigma, expect, 1e-9 * expect) << "t " << r.t << " window " << w;
  }
  // Forrestal's S f_c + N* rho V^2 (S = 82.6 f_c^-0.544 in MPa, N* = (8 psi - 1) / (24 psi^2)).
  const auto rows = resistance_history(t, depth, vz, in, 5e-6);
  const double S = 82.6 * std::pow(51.9, -0.544), nstar = 23.0 / 216.0;
  for (const auto& r : rows)
    EXPECT_NEAR(r.sigma_forrestal, S * 51.9e6 + nstar * 2500 * r.velocity * r.velocity, 1e-9 * r.sigma_forrestal);
}

TEST(Resistance, BadInputIsRefused) {
  const std::vector<double> t{0, 1}, d{0, 1}, v{-1};
  EXPECT_THROW(resistance_history(t, d, v, plain(), 1e-6), InputError);
  ForrestalInput in = plain();
  in.mass = 0;
  EXPECT_THROW(resistance_history(t, d, d, in, 1e-6), InputError);
  EXPECT_THROW(resistance_history(t, d, d, plain(), 0.0), InputError);
}
