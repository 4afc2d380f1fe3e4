#pragma once
// The resisting stress on the projectile along a run, beside Forrestal's cavity-expansion
// resistance (Forrestal et al., Int. J. Impact Eng. 15, 1994; report/forrestal.hpp):
//   model:     sigma = m a / (pi d^2 / 4), a = -dv/dt of the projectile's centre of mass
//   Forrestal: sigma = S f_c + N* rho V^2  (the tunnel region, depth > 2 d)
// A quarter model's mass and shank area are both a quarter: sigma is the same.
#include <vector>

#include "report/forrestal.hpp"

namespace cdem::report {

struct ResistanceRow {
  double t = 0, depth = 0, velocity = 0;  ///< s, m, m/s (velocity: the speed into the target)
  double sigma = 0;                       ///< Pa, the model's resisting stress
  double sigma_forrestal = 0;             ///< Pa, S f_c + N* rho V^2 at that speed
};

/// The rows of a history (time, tip depth, velocity along z: negative into the target), the
/// deceleration by a least-squares slope over the rows within half_window seconds of each one
/// (the history's steps are the explicit step's multiple: its velocity rings with the contact).
std::vector<ResistanceRow> resistance_history(const std::vector<double>& t, const std::vector<double>& depth,
                                              const std::vector<double>& vz, const ForrestalInput& in,
                                              double half_window);

}  // namespace cdem::report
