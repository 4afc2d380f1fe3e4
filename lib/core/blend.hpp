#pragma once
// c ? a : b as a bitwise blend of the two doubles: the same bits as the conditional operator.
//
// Why: in a kernel meant to vectorise, GCC 12 turns `x[i] = c ? x[i] : y` (a store of the
// loaded value in one arm) and `s += c ? 0.0 : y` into branches around a store, and then leaves
// the loop scalar ("control flow in loop", -fopt-info-vec-missed). The blend is straight-line
// integer arithmetic that the vectoriser keeps as masks.
#include <cstdint>
#include <cstring>

namespace cdem {

#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
double blend(bool c, double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t m = -static_cast<std::uint64_t>(c);  // all ones where c
  const std::uint64_t r = (ua & m) | (ub & ~m);
  double d;
  std::memcpy(&d, &r, sizeof d);
  return d;
}

/// keep ? x : -x by flipping the sign bit: the same bits, with no branch. Why: in the spring
/// forces' gather per node, side a or b of each pair is as good as random, and GCC 12 compiles
/// the conditional operator there to a branch the CPU mispredicts about half the time.
#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
double negate_unless(bool keep, double x) {
  std::uint64_t ux;
  std::memcpy(&ux, &x, sizeof ux);
  ux ^= static_cast<std::uint64_t>(!keep) << 63;
  double d;
  std::memcpy(&d, &ux, sizeof d);
  return d;
}

}  // namespace cdem
