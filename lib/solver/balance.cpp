#include "solver/balance.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace cdem {

std::vector<std::int64_t> rebalance(const std::vector<std::int64_t>& bound, const BusyClock* busy, double gain) {
  require(bound.size() >= 2 && bound.front() == 0 && gain >= 0 && gain <= 1, "rebalance: bad bounds or gain");
  const int nt = static_cast<int>(bound.size()) - 1;
  const std::int64_t n = bound[nt];
  std::vector<double> speed(nt, 0.0);
  double sum = 0;
  int measured = 0;
  for (int t = 0; t < nt; ++t) {
    const std::int64_t cnt = bound[t + 1] - bound[t];
    require(cnt >= 0, "rebalance: bounds not in order");
    if (cnt > 0 && busy[t].s > 0 && std::isfinite(busy[t].s)) {
      speed[t] = static_cast<double>(cnt) / busy[t].s;
      sum += speed[t];
      ++measured;
    }
  }
  if (measured == 0) return bound;
  const double mean = sum / measured;
  for (int t = 0; t < nt; ++t)
    if (speed[t] == 0.0) {
      speed[t] = mean;
      sum += mean;
    }
  // The new shares, as real numbers, then the bounds as their running sums rounded (every unit
  // to exactly one thread); each thread keeps at least one unit so that its speed stays measured.
  const std::int64_t floor_units = n >= nt ? 1 : 0;
  std::vector<std::int64_t> out(nt + 1, 0);
  double acc = 0;
  for (int t = 0; t < nt; ++t) {
    const double cnt = static_cast<double>(bound[t + 1] - bound[t]);
    acc += cnt + gain * (static_cast<double>(n) * speed[t] / sum - cnt);
    out[t + 1] = static_cast<std::int64_t>(std::llround(acc));
  }
  out[nt] = n;
  for (int t = 1; t < nt; ++t)
    out[t] = std::clamp(out[t], out[t - 1] + floor_units, n - floor_units * (nt - t));
  return out;
}

}  // namespace cdem
