#pragma once
// Where the node pairs' per-pair arrays keep each pair. The spring loop (Solver::spring_forces)
// takes the virtual surfaces kSpringBlock at a time; pair 3 s + k is node k of surface s. Each
// per-pair quantity is a plane over all pairs (one long stream the hardware prefetchers follow),
// and within a block the pairs lie node by node: first node 0 of the block's kSpringBlock
// surfaces, then node 1, then node 2. So the slot of pair p = 3 s + k is
//   (s / kSpringBlock) kPairBlock + k kSpringBlock + s % kSpringBlock.
// Why: a lane of the vectorised kernel is then a surface, and what a surface's three pairs
// share (its normal, its spring constants) is read once per surface with unit stride, not
// copied three times. The last block is padded (a padded slot is never read as a pair).
// Measured and dropped: every plane of a block side by side (one block contiguous, an array of
// structures of arrays): its streams are a block long (48 cache lines) and the springs ran
// 9-15 % slower than with planes over all pairs.
#include <cstddef>
#include <vector>

namespace cdem {

constexpr int kSpringBlock = 128;             ///< virtual surfaces per block of the spring loop
constexpr int kPairBlock = 3 * kSpringBlock;  ///< node pairs per block

/// The planes of SolverState::sp, the node pairs' state.
enum PairPlane { kPairFn, kPairFsX, kPairFsY, kPairFsZ, kPairDn, kPairDsX, kPairDsY, kPairDsZ, kPairStatePlanes };
/// The planes of Solver's per-surface spring constants: kn, ks, T A/3, C A/3 (one pair's share)
/// and the separation distance (SpringConsts).
enum SurfaceConst { kConstKn, kConstKs, kConstTA, kConstCA, kConstLostFar, kSurfaceConstPlanes };

/// The length of a plane of n pairs: whole blocks.
constexpr std::size_t pair_stride(std::size_t n) { return (n + kPairBlock - 1) / kPairBlock * kPairBlock; }
/// The length of a plane of n surfaces: whole blocks.
constexpr std::size_t surface_stride(std::size_t n) { return (n + kSpringBlock - 1) / kSpringBlock * kSpringBlock; }

/// The slot of pair p in its plane.
constexpr std::size_t pair_slot(std::size_t p) {
  return p / kPairBlock * kPairBlock + (p % 3) * kSpringBlock + (p % kPairBlock) / 3;
}

/// Plane j of an array of planes `stride` long, as a plain per-pair vector of n.
inline std::vector<double> pair_plane(const std::vector<double>& a, std::size_t n, std::size_t stride, int j) {
  std::vector<double> r(n);
  for (std::size_t p = 0; p < n; ++p) r[p] = a[j * stride + pair_slot(p)];
  return r;
}

/// Planes j, j+1, j+2 as a (pairs, 3) table, row p = pair p (the files' layout).
inline std::vector<double> pair_rows3(const std::vector<double>& a, std::size_t n, std::size_t stride, int j) {
  std::vector<double> r(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (int i = 0; i < 3; ++i) r[3 * p + i] = a[(j + i) * stride + pair_slot(p)];
  return r;
}

/// Writes a per-pair vector (width 1) or a (pairs, 3) table (width 3) into planes j .. j+width-1.
inline void set_pair_planes(std::vector<double>& a, const std::vector<double>& v, int width, std::size_t stride, int j) {
  const std::size_t n = v.size() / width;
  for (std::size_t p = 0; p < n; ++p)
    for (int i = 0; i < width; ++i) a[(j + i) * stride + pair_slot(p)] = v[width * p + i];
}

}  // namespace cdem
