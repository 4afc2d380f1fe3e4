#pragma once
// Coulomb friction of a contact spring (the projectile contact and the block contact): the
// tangential force fs carried between steps follows the face (its normal part dropped), grows by
// k_t times the tangential slip of this step, and is capped at cap = mu F_n.
#include <cmath>

namespace cdem {

/// fs: the tangential force on the spring node (updated); n: the unit face normal; vr: the
/// node's velocity relative to the face, vn = vr . n; k: tangential stiffness, N/m. Returns the
/// work dissipated by slip this step, J.
inline double coulomb_friction(double fs[3], const double n[3], const double vr[3], double vn, double k,
                               double dt, double cap) {
  const double fsn = fs[0] * n[0] + fs[1] * n[1] + fs[2] * n[2];
  for (int i = 0; i < 3; ++i) fs[i] += -fsn * n[i] - k * (vr[i] - vn * n[i]) * dt;
  const double mag = std::sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
  if (mag <= cap) return 0.0;
  for (int i = 0; i < 3; ++i) fs[i] *= cap / mag;
  return cap * (mag - cap) / k;
}

}  // namespace cdem
