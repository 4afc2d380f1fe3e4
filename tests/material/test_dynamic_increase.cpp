// The tensile dynamic increase factor (material/dynamic_increase.hpp) against Malvar & Ross
// (1998): for the paper's concrete (f_c = 2 C sqrt(N_phi) = 51.9 MPa) delta = 1 / (1 + 8 x 5.19)
// = 0.02352, so DIF = 1e6^delta = 1.384 at 1 / s, and above it the 1/3 power: 2.98 at 10 / s,
// 6.42 at 100 / s; 1 for a static or compressive rate; continuous at 1 / s; held beyond a cap.
#include <gtest/gtest.h>

#include <cmath>

#include "material/dynamic_increase.hpp"

using namespace cdem;

namespace {
const double kFc = 51.9e6;
}

TEST(TensileDif, MalvarRossValuesForTheTable1Concrete) {
  const TensileDif d = TensileDif::for_strength(kFc);
  EXPECT_NEAR(d.delta, 1.0 / 42.52, 1e-6);
  EXPECT_NEAR(d(1.0), 1.384, 0.001);
  EXPECT_NEAR(d(10.0), 2.981, 0.002);
  EXPECT_NEAR(d(100.0), 6.42, 0.01);
  EXPECT_EQ(d(0.0), 1.0);
  EXPECT_EQ(d(-5.0), 1.0) << "compression: no increase";
  EXPECT_EQ(d(1e-7), 1.0) << "below the static rate 1e-6 / s";
  EXPECT_NEAR(d(1e-6 * 1.0000001), 1.0, 1e-6) << "continuous at the static rate";
}

TEST(TensileDif, ContinuousAtOnePerSecondWithTheTwoSlopes) {
  const TensileDif d = TensileDif::for_strength(kFc);
  EXPECT_NEAR(d(1.0 - 1e-9), d(1.0 + 1e-9), 1e-6);
  // Slope of log DIF against log rate: delta below 1 / s, 1/3 above.
  EXPECT_NEAR(std::log(d(0.1) / d(0.01)) / std::log(10.0), d.delta, 1e-9);
  EXPECT_NEAR(std::log(d(1000.0) / d(100.0)) / std::log(10.0), 1.0 / 3.0, 1e-9);
  // A weaker concrete is more rate sensitive (delta grows as f_c falls).
  EXPECT_GT(TensileDif::for_strength(20e6)(10.0), d(10.0));
}

TEST(TensileDif, HeldBeyondTheCap) {
  const TensileDif d = TensileDif::for_strength(kFc, 100.0);
  EXPECT_EQ(d(1e4), d(100.0));
  EXPECT_NEAR(d(10.0), TensileDif::for_strength(kFc)(10.0), 1e-12);
}
