// The threads' shares of a phase of the step, following their measured speed.
//
// Why: the two vCPUs of a shared host do not run at the same speed. One of them often runs
// 1.3-1.5 times slower than the other for minutes at a time (another tenant on its core; at
// plain-1080's step 150 000 the thread on CPU 0 took 1.5 times the other's time for the same
// share, whichever thread it was, perf). With equal shares the fast thread then waits at every
// barrier: 14-16 % of both threads' samples were OpenMP's barrier wait, 42 % of the fast
// thread's at the worst minute. And the phases are uneven in opposite directions (the impact
// zone's yielding elements on one side, more spring work on the other; bench/changes.md,
// session 15), so each phase gets its own shares.
//
// Each thread's busy time in each phase is measured, and every few hundred steps the shares
// move towards the ones that would have ended the phase at the same time on every thread.
// Only the place of each item's computation changes with the shares, never its operations
// (solver/ownership.hpp): the results are the same bits for any shares.
#pragma once

#include <cstdint>
#include <vector>

namespace cdem {

/// Seconds a thread was busy in a phase, one cache line per thread (the threads add to their own).
struct alignas(64) BusyClock {
  double s = 0;
};

/// New bounds (bound.size() = nt + 1, bound[0] = 0, bound[nt] = the number of units) of a phase
/// whose thread t took busy[t] seconds for its bound[t + 1] - bound[t] units: each thread's share
/// moved `gain` of the way (0 to 1) towards its share of the units in proportion to its speed
/// (units per busy second), every thread at least one unit where there are as many units as
/// threads. A thread with no units or no time measured counts at the mean speed.
std::vector<std::int64_t> rebalance(const std::vector<std::int64_t>& bound, const BusyClock* busy, double gain);

}  // namespace cdem
