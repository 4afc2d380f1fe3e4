// The semi-empirical depth against shared/reference/checks.md (170 mm and 187 mm, rounded to the
// millimetre there) and the closed forms of its parts.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "report/forrestal.hpp"
#include "report/ini.hpp"

using namespace cdem;
using namespace cdem::report;

namespace {

// The keys of cases/plain-1080/case.ini that the depth reads (Table 1, default projectile).
const char* kPlain =
    "proj-diameter = 0.010 ; m\nproj-length = 0.030\nproj-crh = 3.0\nproj-density = 7850\n"
    "velocity = 1080 ; m/s along -z\nconcrete-density = 2500\nconcrete-cohesion = 12.1e6\n"
    "concrete-friction = 40\n";
// cases/frc2-970/case.ini's (Table 3, d 14.5 mm, L 50 mm).
const char* kFrc2 =
    "proj-diameter = 0.0145\nproj-length = 0.050\nproj-crh = 3.0\nproj-density = 7850\n"
    "velocity = 970\nconcrete-density = 2500\nconcrete-cohesion = 26.95e6\nconcrete-friction = 40\n";

}  // namespace

TEST(Forrestal, PlainCaseInputsFromTheCaseFile) {
  const ForrestalInput in = forrestal_input(Ini::parse(kPlain, "plain"));
  EXPECT_NEAR(in.mass, 13.86e-3, 0.005e-3);           // reference/paper.md: 13.9 g; mesh.md 13.86 g
  EXPECT_NEAR(in.strength, 51.90e6, 0.005e6);         // checks.md: 2 C sqrt(N_phi) = 51.90 MPa
  EXPECT_DOUBLE_EQ(in.velocity, 1080);
  EXPECT_DOUBLE_EQ(in.diameter, 0.01);
}

TEST(Forrestal, PlainDepthIs170mm) {
  const ForrestalDepth p = forrestal_depth(forrestal_input(Ini::parse(kPlain, "plain")));
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.depth, 0.170, 0.0005);  // checks.md: 170 mm (to the mm)
}

TEST(Forrestal, Frc2DepthIs187mm) {
  const ForrestalInput in = forrestal_input(Ini::parse(kFrc2, "frc2"));
  EXPECT_NEAR(in.mass, 50.69e-3, 0.005e-3);     // checks.md: 50.69 g
  EXPECT_NEAR(in.strength, 115.59e6, 0.01e6);   // checks.md: Eq. 20 gives 115.59 MPa
  const ForrestalDepth p = forrestal_depth(in);
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.depth, 0.187, 0.0005);          // checks.md: 187 mm
}

TEST(Forrestal, PartsAreTheClosedForms) {
  ForrestalInput in{0.01386, 0.01, 3.0, 1080, 2500, 51.9e6};
  const ForrestalDepth p = forrestal_depth(in);
  EXPECT_NEAR(p.nose_factor, 23.0 / 216.0, 1e-15);               // (8 psi - 1) / (24 psi^2)
  EXPECT_NEAR(p.S, 82.6 * std::pow(51.9, -0.544), 1e-12);
  const double d3 = 1e-6;
  EXPECT_NEAR(p.v1_squared,
              (in.mass * 1080.0 * 1080 - M_PI * d3 * p.S * 51.9e6 / 2) /
                  (in.mass + M_PI * d3 * (23.0 / 216) * 2500 / 2),
              1e-6);
}

TEST(Forrestal, DeeperWhenFasterAndShallowerInStrongerConcrete) {
  ForrestalInput in{0.01386, 0.01, 3.0, 1080, 2500, 51.9e6};
  const double p = forrestal_depth(in).depth;
  in.velocity = 1200;
  EXPECT_GT(forrestal_depth(in).depth, p);
  in.velocity = 1080;
  in.strength = 100e6;
  EXPECT_LT(forrestal_depth(in).depth, p);
}

TEST(Forrestal, StoppedInTheCraterRegionIsNotValid) {
  // m V^2 < pi d^3 S f_c / 2: the 2d crater alone absorbs the energy.
  ForrestalInput in{0.01386, 0.01, 3.0, 50, 2500, 51.9e6};
  const ForrestalDepth p = forrestal_depth(in);
  EXPECT_LT(p.v1_squared, 0);
  EXPECT_FALSE(p.valid);
  EXPECT_DOUBLE_EQ(p.depth, 0.02);
}

TEST(Forrestal, BadInputsAreInputErrors) {
  ForrestalInput in{0.01386, 0.01, 3.0, 1080, 2500, 0};
  EXPECT_THROW(forrestal_depth(in), InputError);
  EXPECT_THROW(forrestal_input(Ini::parse("proj-diameter = 0.01\n", "x")), InputError);
}
