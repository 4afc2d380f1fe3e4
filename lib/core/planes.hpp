#pragma once
// Two layouts of 3 values per item: rows (x y z of item k at 3 k + d: the files') and 3 planes of
// the n items (component d of item k at d n + k: the solver's fibre arrays, whose vector kernels
// load one component of 4 items at once).
#include <cstddef>
#include <vector>

namespace cdem {

inline std::vector<double> rows_to_planes(const std::vector<double>& rows) {
  const std::size_t n = rows.size() / 3;
  std::vector<double> p(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t d = 0; d < 3; ++d) p[d * n + k] = rows[3 * k + d];
  return p;
}

inline std::vector<double> planes_to_rows(const std::vector<double>& planes) {
  const std::size_t n = planes.size() / 3;
  std::vector<double> r(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t d = 0; d < 3; ++d) r[3 * k + d] = planes[d * n + k];
  return r;
}

}  // namespace cdem
