#pragma once
// Reordering of structure-of-arrays rows: the model's locality sorts (virtual surfaces by their
// first block, fibres by their first insertion element) permute every array the same way.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace cdem {

/// Row `to` of v (width values per row) becomes row order[to] of the old v.
template <class V>
void permute_rows(V& v, const std::vector<std::size_t>& order, std::size_t width) {
  const V old = v;
  for (std::size_t to = 0; to < order.size(); ++to)
    std::copy_n(old.begin() + order[to] * width, width, v.begin() + to * width);
}

}  // namespace cdem
