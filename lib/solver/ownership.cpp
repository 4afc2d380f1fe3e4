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
  const std::int64_t nsb = (nvs + spring_block_size - 1) / spring_block_size;
  o.elem_block.assign(nt + 1, 0);
  o.spring_block.assign(nt + 1, 0);
  o.node.assign(nt + 1, 0);
  o.dof.assign(nt + 1, 0);
  for (int t = 0; t < nt; ++t)  // schedule(static): nb / nt each, one more for the first nb % nt
    o.elem_block[t + 1] = o.elem_block[t] + neb / nt + (t < neb % nt ? 1 : 0);
  for (int t = 1; t < nt; ++t) {
    const std::int64_t e = std::min(nce, o.elem_block[t] * elem_block_size);  // thread t's first element
    o.node[t] = 4 * e;
    o.dof[t] = 12 * e;
    // Its first spring block: the first whose first surface's side a is one of its elements (the
    // surfaces are in the order of side a). Blocks are never split.
    std::int64_t lo = o.spring_block[t - 1], hi = nsb;
    while (lo < hi) {
      const std::int64_t mid = lo + (hi - lo) / 2;
      if (vs_first[vs_stride * mid * spring_block_size] < e) lo = mid + 1;
      else hi = mid;
    }
    o.spring_block[t] = lo;
  }
  o.spring_block[nt] = nsb;
  o.node[nt] = 4 * nce;
  o.dof[nt] = 3 * num_nodes;
  return o;
}

}  // namespace cdem
