#include "solver/rate_strength.hpp"

#include <algorithm>
#include <cmath>

namespace cdem {

void RateStrength::setup(const Model& m, const RateStrengthParams& p, double* pair_ta, double* sym_ta,
                         int sym_stride) {
  active_ = true;
  p_ = p;
  pair_ta_ = pair_ta;
  sym_ta_ = sym_ta;
  sym_stride_ = sym_stride;
  nvp_ = 3 * m.num_vs();
  const std::size_t n = nvp_ + 3 * m.num_sym();
  inv_ae_.resize(n);
  ta0_.resize(n);
  t_min_.resize(n);
  const double E = m.concrete.E, cp = std::sqrt(m.concrete.p_modulus() / m.concrete.density);
  auto volume = [&](std::int64_t e) {  // block e's nodes are 4 e + k
    const double* a = &m.x0[12 * e];
    double d[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) d[k][i] = a[3 * (k + 1) + i] - a[i];
    return std::fabs(d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                     d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0])) / 6.0;
  };
  for (std::size_t q = 0; q < n; ++q) {
    const bool vs = q < nvp_;
    const std::size_t f = vs ? q / 3 : (q - nvp_) / 3;
    const double area = vs ? m.vs_area[f] : m.sym_area[f];
    const double V = vs ? std::min(volume(m.vs_elems[2 * f]), volume(m.vs_elems[2 * f + 1])) : volume(m.sym_nodes[3 * f] / 4);
    inv_ae_[q] = 3.0 / (area * E);
    ta0_[q] = vs ? pair_ta[q] : sym_ta[sym_stride * (q - nvp_)];
    t_min_[q] = 3.0 * V / area / cp;
  }
}

void RateStrength::update(const double* sp_fn, const double* sym_fn, double t, double* t0, bool advance,
                          int threads) const {
  const std::int64_t nvp = static_cast<std::int64_t>(nvp_), n = static_cast<std::int64_t>(ta0_.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t q = 0; q < n; ++q) {
    const double fn = q < nvp ? sp_fn[q] : sym_fn[q - nvp];
    if (advance && fn >= 0) t0[q] = t;
    const double ta = ta0_[q] * p_.dif(rate(static_cast<std::size_t>(q), fn, t, t0[q]));
    if (q < nvp)
      pair_ta_[q] = ta;
    else
      sym_ta_[sym_stride_ * (q - nvp)] = ta;
  }
}

}  // namespace cdem
