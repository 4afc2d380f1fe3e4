#pragma once
// One constant-strain tetrahedron per call: the strain increment from the node velocities in the
// current configuration, the Jaumann rotation of the stored stress, the incremental stress update
// (Eq. 7; Mohr-Coulomb with tension cut-off and softening, Eq. 8-14, for the concrete), the
// stiffness-proportional damping stress (Eq. 18, as a viscous stress beta D : d(eps)/dt), and the
// nodal forces f_k = -V sigma grad N_k. Allocation-free and branch-light: the hot loop.
#include <cmath>

#include "material/mohr_coulomb.hpp"

namespace cdem {

struct ElasticConsts {
  double K, G;
};

struct ElementResult {
  enum Status { kOk = 0, kEroded = 1, kInverted = 2 };
  int status;
  double work;          ///< V sigma : d(eps) of this step (stress power x dt)
  double damping_work;  ///< V sigma_d : d(eps)
};

/// Cross product (b - a) x (c - a) into n; returns its length (twice the triangle's area).
inline double cross_norm(const double* a, const double* b, const double* c, double n[3]) {
  const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = e1[1] * e2[2] - e1[2] * e2[1];
  n[1] = e1[2] * e2[0] - e1[0] * e2[2];
  n[2] = e1[0] * e2[1] - e1[1] * e2[0];
  return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

/// Unit normal of the triangle a, b, c (right-hand rule).
inline void face_normal(const double* a, const double* b, const double* c, double n[3]) {
  const double l = cross_norm(a, b, c, n);
  const double il = l > 0 ? 1.0 / l : 0.0;
  n[0] *= il;
  n[1] *= il;
  n[2] *= il;
}

/// Shape-function gradients of the linear tetrahedron X[0..3]; returns its signed volume.
inline double tet_gradients(const double X[4][3], double grad[4][3]) {
  // Dm = [X1 - X0, X2 - X0, X3 - X0] (columns); rows of Dm^-1 are grad N1, grad N2, grad N3.
  const double a[3] = {X[1][0] - X[0][0], X[1][1] - X[0][1], X[1][2] - X[0][2]};
  const double b[3] = {X[2][0] - X[0][0], X[2][1] - X[0][1], X[2][2] - X[0][2]};
  const double c[3] = {X[3][0] - X[0][0], X[3][1] - X[0][1], X[3][2] - X[0][2]};
  // Rows of the inverse are (b x c, c x a, a x b) / det.
  const double bxc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
  const double cxa[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
  const double axb[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double det = a[0] * bxc[0] + a[1] * bxc[1] + a[2] * bxc[2];
  const double id = det != 0 ? 1.0 / det : 0.0;
  for (int i = 0; i < 3; ++i) {
    grad[1][i] = bxc[i] * id;
    grad[2][i] = cxa[i] * id;
    grad[3][i] = axb[i] * id;
    grad[0][i] = -(grad[1][i] + grad[2][i] + grad[3][i]);
  }
  return det / 6.0;
}

/// Elastic strain energy per unit volume of a stress state: p^2 / (2K) + s:s / (4G).
inline double elastic_energy(const double* s, double K, double G) {
  const double p = (s[0] + s[1] + s[2]) / 3.0;
  const double d0 = s[0] - p, d1 = s[1] - p, d2 = s[2] - p;
  const double ss = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return 0.5 * p * p / K + ss / (4.0 * G);
}

/// The end of an element's step, shared by element_kernel and the solver's vectorised pass
/// (which must stay bit-identical to it): the damping stress sd = beta (lam tr(D) I + 2 G D)
/// (Eq. 18, C = beta K: beta times the elastic stress rate), the stress and damping work of the
/// step V sig : deps and V sd : deps, and the nodal forces f_k = -V (sig + sd) grad N_k.
/// D: the strain rate (6, Voigt: xx yy zz xy yz zx), deps = D dt, sig: the updated stress.
__attribute__((always_inline)) inline void damped_nodal_forces(
    const ElasticConsts& ec, double beta, const double D[6], const double deps[6], const double sig[6],
    double vol, const double grad[4][3], double* fe, double& work, double& damping_work) {
  const double lam = ec.K - 2.0 * ec.G / 3.0;
  const double trD = D[0] + D[1] + D[2];
  double sd[6];
  for (int q = 0; q < 3; ++q) sd[q] = beta * (lam * trD + 2.0 * ec.G * D[q]);
  for (int q = 3; q < 6; ++q) sd[q] = beta * 2.0 * ec.G * D[q];
  double pw = 0, dw = 0;
  for (int q = 0; q < 3; ++q) {
    pw += sig[q] * deps[q];
    dw += sd[q] * deps[q];
  }
  for (int q = 3; q < 6; ++q) {
    pw += 2.0 * sig[q] * deps[q];
    dw += 2.0 * sd[q] * deps[q];
  }
  work = vol * pw;
  damping_work = vol * dw;
  const double t[6] = {sig[0] + sd[0], sig[1] + sd[1], sig[2] + sd[2],
                       sig[3] + sd[3], sig[4] + sd[4], sig[5] + sd[5]};
  for (int k = 0; k < 4; ++k) {
    const double* g = grad[k];
    fe[3 * k + 0] = -vol * (t[0] * g[0] + t[3] * g[1] + t[5] * g[2]);
    fe[3 * k + 1] = -vol * (t[3] * g[0] + t[1] * g[1] + t[4] * g[2]);
    fe[3 * k + 2] = -vol * (t[5] * g[0] + t[4] * g[1] + t[2] * g[2]);
  }
}

/// The squared Frobenius norm of the Green strain E = (F^T F - I) / 2 of the total deformation
/// F = Dm Dm0^-1 of the tetrahedron X (Dm: its edges from X[0], as columns), the measure of the
/// erosion test (element_kernel; the vector pass's exact test where its pre-check cannot tell).
inline double green_strain_norm2(const double X[4][3], const double* dm0inv) {
  double F[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int c = 0; c < 3; ++c) s += (X[c + 1][i] - X[0][i]) * dm0inv[3 * c + j];
      F[i][j] = s;
    }
  double e2 = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double c = F[0][i] * F[0][j] + F[1][i] * F[1][j] + F[2][i] * F[2][j];
      double E = 0.5 * (c - (i == j ? 1.0 : 0.0));
      e2 += E * E;
    }
  return e2;
}

/// x0, u, v: 12 values (4 nodes x 3) of the element's nodes; dm0inv: the inverse of the initial
/// edge matrix (9, row-major); erode: the total-strain norm beyond which the element is eroded
/// (0: never, an inverted element is then an error); sig: 6 stress components (in/out);
/// mc, mcs: the Mohr-Coulomb model and its state (nullptr: linear elastic with ec);
/// fe: the 12 nodal force components (out).
inline ElementResult element_kernel(const double* x0, const double* u, const double* v, const void*,
                                    double dt, double beta, const double* dm0inv, double v0,
                                    double erode, double* sig, const MohrCoulomb* mc, double* mcs,
                                    const ElasticConsts& ec, double* fe) {
  ElementResult r{ElementResult::kOk, 0.0, 0.0};
  double X[4][3], grad[4][3];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) X[k][i] = x0[3 * k + i] + u[3 * k + i];
  const double vol = tet_gradients(X, grad);
  if (!(vol > 1e-6 * v0)) {
    r.status = erode > 0 ? ElementResult::kEroded : ElementResult::kInverted;
    return r;
  }
  if (erode > 0) {
    // Total deformation gradient F = Dm Dm0^-1 and the Green strain E = (F^T F - I) / 2: an
    // element strained beyond `erode` (Frobenius norm of E) is eroded, as the CDEM software's
    // own penetration example does (practice.md); its nodes keep their mass.
    if (green_strain_norm2(X, dm0inv) > erode * erode) {
      r.status = ElementResult::kEroded;
      return r;
    }
  }
  // Velocity gradient L_ij = sum_k v_k,i dN_k/dx_j.
  double L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) L[i][j] += v[3 * k + i] * grad[k][j];
  // Strain-rate D = sym L; spin W = skew L.
  const double D[6] = {L[0][0], L[1][1], L[2][2], 0.5 * (L[0][1] + L[1][0]), 0.5 * (L[1][2] + L[2][1]),
                       0.5 * (L[2][0] + L[0][2])};
  const double w01 = 0.5 * (L[0][1] - L[1][0]), w12 = 0.5 * (L[1][2] - L[2][1]),
               w20 = 0.5 * (L[2][0] - L[0][2]);
  // Jaumann rotation of the stored stress: sigma += (W sigma - sigma W) dt, so that a fragment
  // that spins keeps its stress in its own frame.
  {
    const double s00 = sig[0], s11 = sig[1], s22 = sig[2], s01 = sig[3], s12 = sig[4], s20 = sig[5];
    // W = [[0, w01, -w20], [-w01, 0, w12], [w20, -w12, 0]].
    const double r00 = 2.0 * (w01 * s01 - w20 * s20);
    const double r11 = 2.0 * (-w01 * s01 + w12 * s12);
    const double r22 = 2.0 * (w20 * s20 - w12 * s12);
    const double r01 = w01 * (s11 - s00) - w20 * s12 + w12 * s20;
    const double r12 = w12 * (s22 - s11) - w01 * s20 + w20 * s01;
    const double r20 = w20 * (s00 - s22) - w12 * s01 + w01 * s12;
    sig[0] += r00 * dt;
    sig[1] += r11 * dt;
    sig[2] += r22 * dt;
    sig[3] += r01 * dt;
    sig[4] += r12 * dt;
    sig[5] += r20 * dt;
  }
  double deps[6];
  for (int q = 0; q < 6; ++q) deps[q] = D[q] * dt;
  if (mc) {
    MCState st{mcs[0], mcs[1], mcs[2], mcs[3]};
    mc_update(*mc, st, sig, deps);
    mcs[0] = st.C;
    mcs[1] = st.T;
    mcs[2] = st.gamma_p;
    mcs[3] = st.eps_p;
  } else {
    elastic_update(ec.K, ec.G, sig, deps);
  }
  damped_nodal_forces(ec, beta, D, deps, sig, vol, grad, fe, r.work, r.damping_work);
  return r;
}

}  // namespace cdem
