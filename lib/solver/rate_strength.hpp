#pragma once
// The rate of the virtual surfaces' tensile strength (Eq. 16's T(t), docs/model.md "Rate of the
// tensile strength"): each face's normal strain rate, from the two blocks it joins, sets the
// tensile strength of its node pairs by the dynamic increase factor of material/dynamic_increase.hpp.
//
// The strain across a face is the relative normal displacement of its two blocks' centroids over
// their distance along the normal, eps = (u_b - u_a) . n / ((c_b - c_a) . n) (a symmetry face:
// its block against its mirror image, u_n / c_n). Every `every` steps its rate over those steps
// (a box filter: the stiff springs ring with a period of a few steps) enters a running mean of
// time constant `time`; the pairs' T A / 3 becomes T A / 3 DIF(max(0, rate)). The strain and the
// mean are state (checkpointed), and the strength follows from them alone, so that a resumed run
// is the same bits.
#include <cstdint>
#include <vector>

#include "material/dynamic_increase.hpp"
#include "model/model.hpp"

namespace cdem {

struct RateStrengthParams {
  int every = 20;       ///< steps between updates
  double time = 1e-6;   ///< s, time constant of the running mean of the rate
  TensileDif dif;
};

class RateStrength {
 public:
  /// pair_ta: the pairs' T A / 3 (3 per face, in the faces' order, stride 1); sym_ta: the
  /// symmetry pairs' (3 per face, stride 2). Their current values are taken as the static ones.
  void setup(const Model& m, const RateStrengthParams& p, double dt, double* pair_ta, double* sym_ta, int sym_stride);
  bool active() const { return active_; }
  int every() const { return p_.every; }

  /// Advances every face's strain and mean rate by the displacements u, then sets the strengths.
  /// eps and rate: nvs + nsym each (SolverState::face_eps, face_rate).
  void advance(const double* u, double* eps, double* rate, int threads) const;
  /// Sets the strengths from the mean rates alone (after a resume).
  void apply(const double* rate, int threads) const;
  /// The largest factor over the faces whose pairs are not all broken.
  double max_factor(const double* rate, const std::uint8_t* broken) const;

 private:
  bool active_ = false;
  RateStrengthParams p_;
  double weight_ = 1;  ///< of a new rate in the running mean: min(1, every dt / time)
  double window_ = 0;  ///< s, every dt
  std::size_t nvs_ = 0, nsym_ = 0;
  const Model* m_ = nullptr;
  std::vector<double> inv_dist_;  ///< per face (virtual, then symmetry): 1 / distance of the centroids along n
  std::vector<double> ta0_;       ///< per face: the static T A / 3 of its pairs
  double* pair_ta_ = nullptr;
  double* sym_ta_ = nullptr;
  int sym_stride_ = 2;
};

}  // namespace cdem
