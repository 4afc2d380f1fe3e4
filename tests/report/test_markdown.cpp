// The gap and the numbers of the table. The paper states its own relative differences (Sec. 4.2,
// 4.3, 4.4): the gap computed from its numbers must give them back.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "report/markdown.hpp"

using namespace cdem;
using namespace cdem::report;

TEST(Markdown, GapGivesThePapersOwnPercentages) {
  EXPECT_EQ(gap(169.24, 169.03), "+0.12 %");   // Sec. 4.2: +0.12 %
  EXPECT_EQ(gap(175, 184), "-4.89 %");         // Sec. 4.2: -4.89 %
  EXPECT_EQ(gap(0.2897, 0.3173), "-8.70 %");   // Sec. 4.3: 8.7 % lower
  EXPECT_EQ(gap(0.2643, 0.3173), "-16.7 %");   // Sec. 4.3: 16.7 % lower
  EXPECT_EQ(gap(0.1020, 0.1658), "-38.5 %");   // Sec. 4.4: 38.5 % smaller
  EXPECT_EQ(gap(0.0750, 0.1020), "-26.5 %");   // Sec. 4.4: 26.5 % smaller
}

TEST(Markdown, UndefinedGapsAreMarked) {
  EXPECT_EQ(gap(1.0, 0.0), kNone);
  EXPECT_EQ(gap(NAN, 1.0), kNone);
  EXPECT_EQ(gap(1.0, std::optional<double>{}), kNone);
  EXPECT_TRUE(std::isnan(relative_pct(1, 0)));
  EXPECT_DOUBLE_EQ(relative_pct(3, 2), 50);
}

TEST(Markdown, Numbers) {
  EXPECT_EQ(fmt(169.03, 5), "169.03");
  EXPECT_EQ(fmt(3.8e-6, 3), "3.80e-06");
  EXPECT_EQ(fmt(0.038, 3), "0.038");
  EXPECT_EQ(fmt(NAN), kNone);
  EXPECT_EQ(fmt(std::optional<double>{}), kNone);
  EXPECT_EQ(fixed(94.94, 1), "94.9");
  EXPECT_EQ(pct(-4.8913), "-4.89 %");
  EXPECT_EQ(pct(-0.001), "+0.00 %");  // rounds to zero: no sign
  EXPECT_EQ(fixed(-0.0004, 2), "0.00");
}

TEST(Markdown, MeanAndSampleStandardDeviation) {
  const MeanSd m = mean_sd({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.sd, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(mean_sd({7}).sd, 0);
  EXPECT_TRUE(std::isnan(mean_sd({}).mean));
}

TEST(Markdown, TableRowsMustFitTheHeader) {
  Table t({"a", "b"});
  t.row({"1", "2"});
  EXPECT_EQ(t.str(), "| a | b |\n|---|---:|\n| 1 | 2 |\n");
  EXPECT_THROW(t.row({"1"}), InputError);
}
