// The threads' shares of a phase follow their measured speed (solver/balance.hpp): equal speeds
// keep the shares, a thread k times slower per unit ends with 1/k of the faster one's share,
// every unit belongs to one thread, and no thread is left without units to be timed on.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/balance.hpp"

using namespace cdem;

namespace {

// The busy time of each thread for its share at its cost per unit.
std::vector<BusyClock> busy_for(const std::vector<std::int64_t>& b, const std::vector<double>& cost) {
  std::vector<BusyClock> busy(cost.size());
  for (std::size_t t = 0; t < cost.size(); ++t) busy[t].s = static_cast<double>(b[t + 1] - b[t]) * cost[t];
  return busy;
}

void expect_partition(const std::vector<std::int64_t>& b, std::int64_t n, std::int64_t min_share) {
  EXPECT_EQ(b.front(), 0);
  EXPECT_EQ(b.back(), n);
  for (std::size_t t = 0; t + 1 < b.size(); ++t) EXPECT_GE(b[t + 1] - b[t], min_share) << "thread " << t;
}

// The bounds after `moves` moves of the given gain, each timed at the threads' costs per unit;
// every move's bounds a partition of their units with at least min_share each.
std::vector<std::int64_t> after_moves(std::vector<std::int64_t> b, const std::vector<double>& cost, int moves,
                                      double gain, std::int64_t min_share) {
  const std::int64_t n = b.back();
  for (int it = 0; it < moves; ++it) {
    const auto busy = busy_for(b, cost);
    b = rebalance(b, busy.data(), gain);
    expect_partition(b, n, min_share);
  }
  return b;
}

}  // namespace

TEST(Balance, EqualSpeedsKeepTheShares) {
  const std::vector<std::int64_t> b{0, 105, 209};
  const auto busy = busy_for(b, {2e-6, 2e-6});
  EXPECT_EQ(rebalance(b, busy.data(), 0.5), b);
}

TEST(Balance, AThreadTwiceAsSlowEndsWithHalfTheShare) {
  // 300 units, thread 1 twice the cost per unit: the phase ends together at 200 / 100.
  const auto b = after_moves({0, 150, 300}, {1e-6, 2e-6}, 30, 0.5, 1);
  EXPECT_NEAR(static_cast<double>(b[1]), 200.0, 1.0);
  // Gain 1 goes there in one move.
  std::vector<std::int64_t> c{0, 150, 300};
  const auto busy = busy_for(c, {1e-6, 2e-6});
  c = rebalance(c, busy.data(), 1.0);
  EXPECT_EQ(c[1], 200);
  // Gain 0 never moves.
  EXPECT_EQ(rebalance(std::vector<std::int64_t>{0, 150, 300}, busy.data(), 0.0), (std::vector<std::int64_t>{0, 150, 300}));
}

TEST(Balance, ThreeThreadsMeetInProportionToTheirSpeeds) {
  // Speeds 1 : 2 : 1 (costs 2, 1, 2): shares 100 : 200 : 100 of 400.
  const auto b = after_moves({0, 133, 266, 400}, {2e-6, 1e-6, 2e-6}, 40, 0.5, 1);
  EXPECT_NEAR(static_cast<double>(b[1]), 100.0, 1.0);
  EXPECT_NEAR(static_cast<double>(b[2]), 300.0, 1.0);
}

TEST(Balance, EveryThreadKeepsAUnitAndUnmeasuredThreadsCountAtTheMean) {
  // A thread a million times slower still keeps one unit (its speed stays measured).
  const auto b = after_moves({0, 5, 10}, {1e-9, 1e-3}, 20, 1.0, 1);
  EXPECT_EQ(b[1], 9);
  // Nothing measured (no time, or not finite): the shares stay.
  std::vector<BusyClock> none(2);
  EXPECT_EQ(rebalance(std::vector<std::int64_t>{0, 3, 10}, none.data(), 0.5), (std::vector<std::int64_t>{0, 3, 10}));
  none[0].s = NAN;
  none[1].s = INFINITY;
  EXPECT_EQ(rebalance(std::vector<std::int64_t>{0, 3, 10}, none.data(), 0.5), (std::vector<std::int64_t>{0, 3, 10}));
  // A thread with no units is counted at the measured threads' speed: it gets units back.
  std::vector<BusyClock> one(2);
  one[1].s = 1.0;
  const auto r = rebalance(std::vector<std::int64_t>{0, 0, 10}, one.data(), 1.0);
  EXPECT_EQ(r, (std::vector<std::int64_t>{0, 5, 10}));
  // Fewer units than threads: empty shares are allowed, every unit still once.
  std::vector<BusyClock> three(3);
  three[0].s = three[1].s = three[2].s = 1.0;
  const auto f = rebalance(std::vector<std::int64_t>{0, 1, 2, 2}, three.data(), 1.0);
  expect_partition(f, 2, 0);
}

TEST(Balance, BadBoundsAreRefused) {
  std::vector<BusyClock> busy(2);
  EXPECT_THROW(rebalance(std::vector<std::int64_t>{0, 6, 5}, busy.data(), 0.5), std::exception);
  EXPECT_THROW(rebalance(std::vector<std::int64_t>{1, 3, 5}, busy.data(), 0.5), std::exception);
  EXPECT_THROW(rebalance(std::vector<std::int64_t>{0, 3, 5}, busy.data(), 1.5), std::exception);
}
