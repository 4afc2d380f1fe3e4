#pragma once
// The rate of the virtual surfaces' tensile strength (Eq. 16's T(t), docs/model.md "Rate of the
// tensile strength"): each node pair's tensile strength T A / 3 rises by the dynamic increase
// factor (material/dynamic_increase.hpp) of the rate at which the pair is being loaded.
//
// The rate of a pair is the mean strain rate of its tension since the tension began,
// sigma / (E (t - t0)), sigma = -F_n / (A / 3) and t0 the time the pair last went from compression
// into tension: the rate of a uniaxial tension test that reaches the same stress in the same
// time (the tests the factor is fitted to). The pair's own force is taken, not a strain across
// the face: half the pairs that fail in tension on plain-1080 do so while their face's normal
// strain (the two blocks' centroids) does not grow, opened at a corner by the blocks' rotation
// and shear; and the mean since the onset of tension, not a running mean of the force's rate,
// which a compression pulse just before drags below zero (measured: 81 % of the tensile failures
// at a running mean below 0.1 / s). The clock counts from t0 plus the time a P-wave takes to cross
// the smaller block at the face, h / c_p (h = 3 V / A): a mesh of blocks of height h resolves no
// faster loading, and what rises faster is the ringing of the stiff springs (their period is some
// 40 ns on plain-1080, the blocks' transit 1.4 us). Every `every` steps each pair's t0 and
// strength are updated.
// t0 is state (checkpointed) and the strengths follow from it and the forces alone, so that a
// resumed run is the same bits.
#include <cstdint>
#include <vector>

#include "material/dynamic_increase.hpp"
#include "model/model.hpp"

namespace cdem {

struct RateStrengthParams {
  int every = 20;       ///< steps between updates
  TensileDif dif;
};

class RateStrength {
 public:
  /// pair_ta: the pairs' T A / 3 (3 per virtual surface, stride 1); sym_ta: the symmetry pairs'
  /// (3 per face, stride sym_stride). Their current values are taken as the static ones.
  void setup(const Model& m, const RateStrengthParams& p, double* pair_ta, double* sym_ta, int sym_stride);
  bool active() const { return active_; }
  int every() const { return p_.every; }
  std::size_t num_pairs() const { return ta0_.size(); }

  /// At time t: the pairs in compression start their tension's clock (t0 = t), the others get
  /// the strength of their rate (sp_fn, sym_fn: compression positive; t0: 3 (nvs + nsym),
  /// SolverState::rate_t0). advance = false: the strengths only, t0 kept (after a resume).
  void update(const double* sp_fn, const double* sym_fn, double t, double* t0, bool advance, int threads) const;
  /// The rate of pair q (virtual-surface pairs, then symmetry pairs) with force fn at time t.
  double rate(std::size_t q, double fn, double t, double t0) const {
    return fn < 0 ? -fn * inv_ae_[q] / (t - t0 + t_min_[q]) : 0.0;
  }

 private:
  bool active_ = false;
  RateStrengthParams p_;
  std::size_t nvp_ = 0;          ///< virtual-surface pairs (3 nvs); the symmetry pairs follow
  std::vector<double> inv_ae_;   ///< per pair: 1 / (A / 3 E), stress rate over E per force rate
  std::vector<double> ta0_;      ///< per pair: the static T A / 3
  std::vector<double> t_min_;    ///< per pair: h / c_p of the smaller block at its face, s
  double* pair_ta_ = nullptr;
  double* sym_ta_ = nullptr;
  int sym_stride_ = 2;
};

}  // namespace cdem
