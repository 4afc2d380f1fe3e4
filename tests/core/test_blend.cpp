// core/blend.hpp: blend(c, a, b) and negate_unless(keep, x) give exactly the bits of c ? a : b
// and keep ? x : -x, for every class of double (signed zeros, subnormals, infinities, NaN).
// The spring loop relies on it: its per-node gather adds negate_unless(side b, F) where it added
// the conditional operator, and must give the same sums bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/blend.hpp"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

std::vector<double> specials() {
  using L = std::numeric_limits<double>;
  return {0.0, -0.0, 1.5, -2.25, L::denorm_min(), -L::denorm_min(), L::min(), L::max(), -L::max(),
          L::infinity(), -L::infinity(), L::quiet_NaN(), -L::quiet_NaN()};
}

TEST(Blend, SelectsTheBitsOfTheConditionalOperator) {
  for (double a : specials())
    for (double b : specials()) {
      EXPECT_EQ(bits(cdem::blend(true, a, b)), bits(a));
      EXPECT_EQ(bits(cdem::blend(false, a, b)), bits(b));
    }
}

TEST(Blend, NegateUnlessIsTheNegationWhereNotKept) {
  for (double x : specials()) {
    EXPECT_EQ(bits(cdem::negate_unless(true, x)), bits(x));
    EXPECT_EQ(bits(cdem::negate_unless(false, x)), bits(-x));
  }
}

TEST(Blend, GatherSumsAreTheConditionalOperatorsBitForBit) {
  // The per-node gather: a += b ? q : -q over three pairs, as negate_unless.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(-1e3, 1e3);
  std::bernoulli_distribution side(0.5);
  for (int t = 0; t < 10000; ++t) {
    double a = 0, c = 0;
    for (int k = 0; k < 3; ++k) {
      const double q = k == 2 && t % 5 == 0 ? 0.0 : mag(rng);
      const bool b = side(rng);
      a += b ? q : -q;
      c += cdem::negate_unless(b, q);
    }
    ASSERT_EQ(bits(a), bits(c)) << "trial " << t;
  }
}

}  // namespace
