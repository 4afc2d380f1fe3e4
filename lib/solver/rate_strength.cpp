#include "solver/rate_strength.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace cdem {

namespace {

/// Mean of block e's four node values of component i (block nodes are 4 e + k).
inline double block_mean(const double* a, std::int64_t e, int i) {
  const double* p = a + 12 * e + i;
  return 0.25 * (p[0] + p[3] + p[6] + p[9]);
}

}  // namespace

void RateStrength::setup(const Model& m, const RateStrengthParams& p, double dt, double* pair_ta, double* sym_ta,
                         int sym_stride) {
  active_ = true;
  p_ = p;
  m_ = &m;
  nvs_ = m.num_vs();
  nsym_ = m.num_sym();
  window_ = p.every * dt;
  weight_ = p.time > 0 ? std::min(1.0, window_ / p.time) : 1.0;
  pair_ta_ = pair_ta;
  sym_ta_ = sym_ta;
  sym_stride_ = sym_stride;
  inv_dist_.resize(nvs_ + nsym_);
  ta0_.resize(nvs_ + nsym_);
  for (std::size_t s = 0; s < nvs_; ++s) {
    const std::int64_t a = m.vs_elems[2 * s], b = m.vs_elems[2 * s + 1];
    double d = 0;
    for (int i = 0; i < 3; ++i) d += (block_mean(m.x0.data(), b, i) - block_mean(m.x0.data(), a, i)) * m.vs_normal[3 * s + i];
    if (!(d > 0)) throw InputError("model: the blocks of virtual surface " + std::to_string(s) + " do not lie on its two sides");
    inv_dist_[s] = 1.0 / d;
    ta0_[s] = pair_ta[3 * s];
  }
  for (std::size_t f = 0; f < nsym_; ++f) {
    const std::int64_t e = m.sym_nodes[3 * f] / 4;
    const double c = block_mean(m.x0.data(), e, m.sym_axis[f]);
    if (!(c > 0)) throw InputError("model: the block of symmetry face " + std::to_string(f) + " is not inside the quarter");
    inv_dist_[nvs_ + f] = 1.0 / c;
    ta0_[nvs_ + f] = sym_ta[sym_stride * 3 * f];
  }
}

void RateStrength::advance(const double* u, double* eps, double* rate, int threads) const {
  const std::int64_t nvs = static_cast<std::int64_t>(nvs_), nf = static_cast<std::int64_t>(nvs_ + nsym_);
  const Model& m = *m_;
  const double w = weight_, iw = 1.0 / window_;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t f = 0; f < nf; ++f) {
    double e_new;
    if (f < nvs) {
      const std::int64_t a = m.vs_elems[2 * f], b = m.vs_elems[2 * f + 1];
      double d = 0;
      for (int i = 0; i < 3; ++i) d += (block_mean(u, b, i) - block_mean(u, a, i)) * m.vs_normal[3 * f + i];
      e_new = d * inv_dist_[f];
    } else {
      const std::int64_t sf = f - nvs;
      e_new = block_mean(u, m.sym_nodes[3 * sf] / 4, m.sym_axis[sf]) * inv_dist_[f];
    }
    const double r = (e_new - eps[f]) * iw;
    eps[f] = e_new;
    rate[f] += (r - rate[f]) * w;
  }
  apply(rate, threads);
}

void RateStrength::apply(const double* rate, int threads) const {
  const std::int64_t nvs = static_cast<std::int64_t>(nvs_), nf = static_cast<std::int64_t>(nvs_ + nsym_);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t f = 0; f < nf; ++f) {
    const double ta = ta0_[f] * p_.dif(std::max(0.0, rate[f]));
    if (f < nvs)
      for (int k = 0; k < 3; ++k) pair_ta_[3 * f + k] = ta;
    else
      for (int k = 0; k < 3; ++k) sym_ta_[sym_stride_ * (3 * (f - nvs) + k)] = ta;
  }
}

double RateStrength::max_factor(const double* rate, const std::uint8_t* broken) const {
  double mx = 1.0;
  for (std::size_t f = 0; f < nvs_; ++f)
    if (!broken[3 * f] || !broken[3 * f + 1] || !broken[3 * f + 2]) mx = std::max(mx, p_.dif(std::max(0.0, rate[f])));
  return mx;
}

}  // namespace cdem
