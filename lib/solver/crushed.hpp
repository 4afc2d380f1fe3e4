#pragma once
// The crushed material of an eroded block (docs/model.md, "Erosion"): the comminuted concrete
// that erosion leaves between the projectile and the intact target keeps its mass and its
// volume's say. It carries no tension and no shear, only a pressure when compressed below the
// volume at which its pressure vanishes, V_c:
//   p = K (V_c - V) / V_c + beta K (-tr D)      while V < V_c (and p >= 0),   p = 0 otherwise,
// with K the concrete's bulk modulus and the stiffness damping of Eq. 18 on the bulk part
// (beta K tr D). V_c is set when the block erodes so that the pressure does not jump: V_c =
// V / (1 - p_e / K), p_e the block's pressure then. The nodal forces are those of the stress
// -p I: f_i = p V grad N_i. A crushed block whose shape has degenerated (its largest shape
// function gradient beyond a limit set at erosion: 1.5 times the gradient then, so that its
// stable step stays within the one the run was set up with) or that has inverted is removed.
#include <algorithm>
#include <cmath>

#include "solver/element_kernel.hpp"

namespace cdem {

struct CrushedResult {
  bool removed = false;     ///< degenerate or inverted: no force, to be removed
  double work = 0;          ///< work of the elastic pressure this step, J
  double damping_work = 0;  ///< work of the viscous pressure this step, J
};

/// Strain energy of a crushed block of volume V: 1/2 K V_c eps^2, eps = (V_c - V) / V_c > 0.
inline double crushed_energy(double V, double vc, double K) {
  const double eps = (vc - V) / vc;
  return eps > 0 ? 0.5 * K * vc * eps * eps : 0.0;
}

/// The largest |grad N_i| of the tetrahedron X (1/m): the inverse of its smallest height.
inline double max_gradient(const double X[4][3], double* vol = nullptr) {
  double g[4][3];
  const double V = tet_gradients(X, g);
  if (vol) *vol = V;
  double m = 0;
  for (int k = 0; k < 4; ++k) m = std::max(m, std::sqrt(g[k][0] * g[k][0] + g[k][1] * g[k][1] + g[k][2] * g[k][2]));
  return m;
}

/// One step of a crushed block: x0 + u, v of its 4 nodes (12 each), its zero-pressure volume vc
/// and gradient limit, K, beta, dt; writes the 12 nodal force components to fe.
inline CrushedResult crushed_step(const double* x0, const double* u, const double* v, double vc, double grad_limit,
                                  double K, double beta, double dt, double* fe) {
  CrushedResult r;
  for (int q = 0; q < 12; ++q) fe[q] = 0.0;
  double X[4][3], g[4][3];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) X[k][i] = x0[3 * k + i] + u[3 * k + i];
  const double V = tet_gradients(X, g);
  double gmax = 0;
  for (int k = 0; k < 4; ++k) gmax = std::max(gmax, g[k][0] * g[k][0] + g[k][1] * g[k][1] + g[k][2] * g[k][2]);
  if (!(V > 0) || gmax > grad_limit * grad_limit) {
    r.removed = true;
    return r;
  }
  const double eps = (vc - V) / vc;
  if (eps <= 0) return r;  // no tension: a crushed block apart from its neighbours carries nothing
  double trD = 0;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) trD += v[3 * k + i] * g[k][i];
  const double pe = K * eps, pd = std::max(-pe, -beta * K * trD);  // the total never pulls
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) fe[3 * k + i] = (pe + pd) * V * g[k][i];
  // Work done on the block: -sum f . v dt = -(p) V tr D dt.
  r.work = -pe * V * trD * dt;
  r.damping_work = -pd * V * trD * dt;
  return r;
}

}  // namespace cdem
