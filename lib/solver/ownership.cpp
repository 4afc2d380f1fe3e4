#include "solver/ownership.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace cdem {

Ownership own_by_elements(int nt, std::int64_t nce, int elem_block_size, const std::int32_t* vs_first,
                          std::int64_t vs_stride, std::int64_t nvs, int spring_block_size,
                          std::int64_t num_nodes) {
  require(nt >= 1 && elem_block_size >= 1 && spring_block_size >= 1 && nce >= 0 && num_nodes >= 4 * nce,
          "ownership: bad sizes");
  Ownership o;
  o.nt = nt;
  const std::int64_t neb = (nce + elem_block_size - 1) / elem_block_size;
  o.elem_block.assign(nt + 1, 0);
  o.node.assign(nt + 1, 0);
  o.dof.assign(nt + 1, 0);
  for (int t = 0; t < nt; ++t) o.elem_block[t + 1] = static_share(neb, nt, t).second;
  for (int t = 1; t < nt; ++t) {
    const std::int64_t e = std::min(nce, o.elem_block[t] * elem_block_size);  // thread t's first element
    o.node[t] = 4 * e;
    o.dof[t] = 12 * e;
  }
  // The surfaces are in the order of side a: the blocks of them whose first surface's side a is
  // one of thread t's elements (blocks are never split).
  o.spring_block = items_by_element(o, nce, elem_block_size, vs_first, vs_stride, nvs, spring_block_size);
  o.node[nt] = 4 * nce;
  o.dof[nt] = 12 * nce;
  o.rest_dof_begin = 12 * nce;
  o.rest_dof_end = 3 * num_nodes;
  return o;
}

std::vector<std::int64_t> items_by_element(const Ownership& o, std::int64_t nce, int elem_block_size,
                                           const std::int32_t* elem, std::int64_t stride, std::int64_t n, int group) {
  const std::int64_t ng = (n + group - 1) / group;
  std::vector<std::int64_t> b(o.nt + 1, ng);
  b[0] = 0;
  for (std::int64_t g = 1; g < ng; ++g)
    if (elem[stride * g * group] < elem[stride * (g - 1) * group]) {  // not in element order
      for (int t = 0; t < o.nt; ++t) b[t + 1] = static_share(ng, o.nt, t).second;
      return b;
    }
  for (int t = 1; t < o.nt; ++t) {
    const std::int64_t e = std::min(nce, o.elem_block[t] * elem_block_size);  // thread t's first element
    std::int64_t lo = b[t - 1], hi = ng;
    while (lo < hi) {
      const std::int64_t mid = lo + (hi - lo) / 2;
      if (elem[stride * mid * group] < e) lo = mid + 1;
      else hi = mid;
    }
    b[t] = lo;
  }
  return b;
}

OwnedItems items_of_elements(const Ownership& o, std::int64_t nce, int elem_block_size, const std::int32_t* elem,
                             std::int64_t n) {
  OwnedItems r;
  r.start.assign(o.nt + 1, 0);
  r.list.reserve(n);
  for (int t = 0; t < o.nt; ++t) {
    const std::int64_t e0 = std::min(nce, o.elem_block[t] * elem_block_size);
    const std::int64_t e1 = t + 1 == o.nt ? nce : std::min(nce, o.elem_block[t + 1] * elem_block_size);
    for (std::int64_t i = 0; i < n; ++i)
      if (elem[i] >= e0 && elem[i] < e1) r.list.push_back(static_cast<std::int32_t>(i));
    r.start[t + 1] = static_cast<std::int64_t>(r.list.size());
  }
  require(r.start[o.nt] == n, "ownership: an item's element is not a concrete element");
  return r;
}

}  // namespace cdem
