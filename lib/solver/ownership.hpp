// Which thread owns which part of a step's data: the same part in every phase of the step.
//
// A thread's elements, their block nodes (element e owns 4e .. 4e + 3), the virtual surfaces
// whose first block (side a) is one of its elements, and those nodes' degrees of freedom. The
// element loop writes the forces of its nodes, the spring loop adds its pairs' forces to them,
// the integration reads them and writes the nodes' u and v, which the next step's element loop
// reads: each thread reads back, from its own caches, what it wrote. With blocks dealt round-robin
// to the threads instead, half of these lines were written by the other core: on a host whose two
// cores share no cache (a round trip between them 560 ns), plain-1080 ran no faster on 2 threads
// than on 1 (bench/changes.md, session 15).
//
// These are the shares a run starts from. Each phase's shares then follow the threads' measured
// speed (solver/balance.hpp, Solver::balance_threads), the symmetry faces' excepted.
//
// Only the place of each item's computation changes with the ownership, never its operations: a
// force, a node's sum, an update is the same for any thread count. So are the energy budget's
// work terms: summed per block (the unit of the ranges), then over the blocks in their order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace cdem {

/// Thread t's share [first, second) of n items over nt threads, as OpenMP's schedule(static)
/// deals them: n / nt each, one more for the first n % nt threads.
inline std::pair<std::int64_t, std::int64_t> static_share(std::int64_t n, std::int64_t nt, std::int64_t t) {
  const std::int64_t cnt = n / nt + (t < n % nt ? 1 : 0);
  const std::int64_t lo = t * (n / nt) + std::min(t, n % nt);
  return {lo, lo + cnt};
}

/// Per thread t of nt, its half-open ranges [x[t], x[t + 1]) (nt + 1 bounds each).
struct Ownership {
  int nt = 0;
  std::vector<std::int64_t> elem_block;    ///< element blocks (of elem_block_size concrete elements)
  std::vector<std::int64_t> spring_block;  ///< spring blocks (of spring_block_size virtual surfaces)
  std::vector<std::int64_t> node;          ///< concrete block nodes
  std::vector<std::int64_t> dof;           ///< degrees of freedom of the concrete block nodes
  /// The other nodes' degrees of freedom (the projectile's), [rest_dof_begin, rest_dof_end):
  /// thread 0's, the thread that runs the step's serial work on them (the rigid body's motion,
  /// the contact), so that they stay in its cache.
  std::int64_t rest_dof_begin = 0, rest_dof_end = 0;
};

/// Items listed by owning thread: thread t's are list[start[t] .. start[t + 1]), in their order.
struct OwnedItems {
  std::vector<std::int64_t> start;
  std::vector<std::int32_t> list;
};

/// The ranges for nt threads: the element blocks split as static_share deals them, the rest
/// following the elements. vs_first: the
/// first block (side a) of each virtual surface, non-decreasing (Model::vs_elems' a, as cdem-build
/// orders them). nce concrete elements own the first 4 nce nodes; num_nodes counts all nodes.
Ownership own_by_elements(int nt, std::int64_t nce, int elem_block_size, const std::int32_t* vs_first,
                          std::int64_t vs_stride, std::int64_t nvs, int spring_block_size,
                          std::int64_t num_nodes);

/// Bounds (o.nt + 1) of n items in groups of `group` whose element elem[stride i] is
/// non-decreasing: thread t's are the groups whose first item's element is one of its elements.
/// Where elem decreases somewhere, the groups are split by static_share (correct, with less
/// locality).
std::vector<std::int64_t> items_by_element(const Ownership& o, std::int64_t nce, int elem_block_size,
                                           const std::int32_t* elem, std::int64_t stride, std::int64_t n, int group);

/// The n items whose element is elem[i], each to the thread that owns its element, in any order.
OwnedItems items_of_elements(const Ownership& o, std::int64_t nce, int elem_block_size, const std::int32_t* elem,
                             std::int64_t n);

}  // namespace cdem
