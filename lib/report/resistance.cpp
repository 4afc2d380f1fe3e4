#include "report/resistance.hpp"

#include <cmath>

#include "core/error.hpp"

namespace cdem::report {

std::vector<ResistanceRow> resistance_history(const std::vector<double>& t, const std::vector<double>& depth,
                                              const std::vector<double>& vz, const ForrestalInput& in,
                                              double half_window) {
  require(t.size() == depth.size() && t.size() == vz.size(), "resistance: the history's columns differ in length");
  require(in.mass > 0 && in.diameter > 0 && in.density > 0 && in.strength > 0 && in.crh > 0,
          "resistance: mass, diameter, CRH, density and strength must be positive");
  require(half_window > 0, "resistance: the window must be positive");
  const double area = M_PI * in.diameter * in.diameter / 4.0;
  const double nstar = (8 * in.crh - 1) / (24 * in.crh * in.crh);
  const double S = 82.6 * std::pow(in.strength / 1e6, -0.544);
  const std::size_t n = t.size();
  std::vector<ResistanceRow> rows(n);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (lo < i && t[lo] < t[i] - half_window) ++lo;
    if (hi < i) hi = i;
    while (hi + 1 < n && t[hi + 1] <= t[i] + half_window) ++hi;
    // The slope of the speed into the target (-vz) by least squares over [lo, hi].
    double st = 0, sv = 0, stt = 0, stv = 0;
    const double k = static_cast<double>(hi - lo + 1);
    for (std::size_t j = lo; j <= hi; ++j) {
      const double tj = t[j] - t[i], vj = -vz[j];
      st += tj;
      sv += vj;
      stt += tj * tj;
      stv += tj * vj;
    }
    const double den = k * stt - st * st;
    const double slope = den > 0 ? (k * stv - st * sv) / den : 0.0;
    ResistanceRow& r = rows[i];
    r.t = t[i];
    r.depth = depth[i];
    r.velocity = -vz[i];
    r.sigma = -in.mass * slope / area;
    const double V = std::max(r.velocity, 0.0);
    r.sigma_forrestal = S * in.strength + nstar * in.density * V * V;
  }
  return rows;
}

}  // namespace cdem::report
