#pragma once
// The semi-spring of one virtual-surface node pair (Sec. 2.1, 2.4, Eq. 15-16): a normal and a
// tangential spring in parallel between node a (block a) and node b (block b); their failure by
// tension and by Mohr-Coulomb shear (Eq. 16); once broken, the pair as a compression-only
// frictional contact of the crack surface (Sec. 2.1: "the virtual surface transforms into a real
// surface"). The one kernel of the solver's spring loop (Solver::spring_forces) and of the tests;
// docs/material.md has the conventions.
//
// Sign conventions:
//   n         unit normal of the face, from block a to block b (current configuration);
//   du        increment of the relative displacement u_b - u_a this step;
//   dd_n      = du . n, normal deformation increment, OPENING POSITIVE;
//   dd_s      = du - dd_n n, tangential deformation increment (in the face plane);
//   fn        normal force, COMPRESSION POSITIVE: Eq. 15, fn -= k_n dd_n;
//   fs        tangential force on b (in the face plane): Eq. 15, fs -= k_s dd_s;
//   force on b = fn n + fs (+ damping), force on a = -(force on b).
//
// Computation only: the caller gathers the forces into the nodes.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cdem {

/// The constants of one node pair's springs.
struct SpringConsts {
  double kn, ks;       ///< stiffness of the pair's normal and tangential springs, N/m
  double tension;      ///< T A of the pair (A: a third of the face), N
  double cohesion;     ///< C A of the pair, N
  double tan_phi;      ///< friction of the interface
  double beta;         ///< stiffness damping (Eq. 18): viscous force beta k (relative velocity)
  bool breakable;
  /// A broken pair that is open and has moved apart by more than this is separated from its
  /// partner (broken = 2), m; the block contact then takes it over.
  double lost_far = 1e300;
};

struct SpringWork {
  double work;          ///< work done on the springs this step (stored + dissipated), J
  double damping_work;  ///< work of the viscous damping force, J
};

/// Advances one node pair by the relative displacement increment du = (u_b - u_a) increment,
/// with n the current unit normal from a to b. State: fn (compression positive), fs (shear force
/// on b, a vector in the face plane), dn (normal deformation, opening positive), ds (tangential
/// deformation vector), broken (0 intact, 1 broken, 2 broken and separated from its partner).
/// Writes the total force on node b into force (a gets -force).
///
/// Sign of Eq. 15: F(t + dt) = F(t) - K dd, so an opening increment lowers the compression.
/// Eq. 16 (1): the pair breaks in tension when -F_n >= T A (fn = fs = 0 on that step); (2): it
/// slips when |F_s| >= F_n tan phi + C A, with |F_s| held at that limit on this step and C = T = 0
/// from the next. A force of exactly zero never breaks a pair, even with T = 0 or C = 0.
/// A broken pair carries no force while open but keeps accumulating its deformation (the crack
/// width, Eq. 21); closed again (dn < 0) it is a real surface in contact: normal penalty
/// kn (-dn) and Coulomb friction tan phi F_n, no cohesion, no tension (docs/model.md).
// Always inlined: in the solver's spring loop the state then stays in registers (a call costs
// more than the kernel's arithmetic).
#if defined(__GNUC__)
#define CDEM_SPRING_INLINE inline __attribute__((always_inline))
#else
#define CDEM_SPRING_INLINE inline
#endif
CDEM_SPRING_INLINE SpringWork semi_spring_step(const SpringConsts& c, const double n[3],
                                               const double du[3], double dt, double& fn,
                                               double fs[3], double& dn, double ds[3],
                                               std::uint8_t& broken, double force[3]) {
  const double ddn = du[0] * n[0] + du[1] * n[1] + du[2] * n[2];
  const double dds[3] = {du[0] - ddn * n[0], du[1] - ddn * n[1], du[2] - ddn * n[2]};
  dn += ddn;
  for (int i = 0; i < 3; ++i) ds[i] += dds[i];
  // The shear force follows the face as it rotates: keep only its in-plane part.
  const double fsn = fs[0] * n[0] + fs[1] * n[1] + fs[2] * n[2];
  for (int i = 0; i < 3; ++i) fs[i] -= fsn * n[i];
  bool in_contact = true;
  if (!broken) {
    fn -= c.kn * ddn;
    for (int i = 0; i < 3; ++i) fs[i] -= c.ks * dds[i];
    if (c.breakable) {
      const double mag2 = fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2];
      const double cap = fn * c.tan_phi + c.cohesion;
      // |F_s| well inside the cap (the usual case) needs no square root: the margin 1e-10 is far
      // above the rounding of sqrt and of cap^2, so the decision is the one the root would give.
      const double mag = cap > 0 && mag2 < cap * cap * (1.0 - 1e-10) ? 0.0 : std::sqrt(mag2);
      if (-fn > 0 && -fn >= c.tension) {  // Eq. 16 (1): tensile failure (none while unloaded)
        fn = 0.0;
        fs[0] = fs[1] = fs[2] = 0.0;
        broken = 1;
        in_contact = false;
      } else if (mag > 0 && mag >= cap) {  // Eq. 16 (2): shear failure
        const double scale = cap > 0 && mag > 0 ? cap / mag : 0.0;
        for (int i = 0; i < 3; ++i) fs[i] *= scale;
        if (cap <= 0) fn = std::max(fn, 0.0);
        broken = 1;
      }
    }
  } else {
    // A crack surface: compression only, Coulomb friction, no cohesion or tension. The pairing
    // of its nodes holds while the partners face each other. Once the pair is open and has moved
    // apart by more than lost_far (a fraction of the face size), it is separated (broken = 2)
    // and the block contact (contact/block_contact.hpp) takes its node over: from zero force,
    // since an open pair carries none. A closed pair stays paired however deep it is pressed.
    if (broken == 1 && dn >= 0 && dn * dn + ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2] > c.lost_far * c.lost_far)
      broken = 2;
    if (broken == 1 && dn < 0) {
      fn = -c.kn * dn;
      for (int i = 0; i < 3; ++i) fs[i] -= c.ks * dds[i];
      const double mag = std::sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
      const double cap = fn * c.tan_phi;
      if (mag > cap) {
        const double scale = mag > 0 ? cap / mag : 0.0;
        for (int i = 0; i < 3; ++i) fs[i] *= scale;
      }
    } else {
      fn = 0.0;
      fs[0] = fs[1] = fs[2] = 0.0;
      in_contact = false;
    }
  }
  // Stiffness-proportional damping as a viscous force on the relative velocity (Eq. 18).
  double fd[3] = {0, 0, 0};
  if (in_contact && c.beta > 0 && dt > 0) {
    const double a = c.beta / dt;
    for (int i = 0; i < 3; ++i) fd[i] = -a * (c.kn * ddn * n[i] + c.ks * dds[i]);
  }
  SpringWork w{0, 0};
  for (int i = 0; i < 3; ++i) {
    const double fe = fn * n[i] + fs[i];
    force[i] = fe + fd[i];
    w.work -= fe * du[i];
    w.damping_work -= fd[i] * du[i];
  }
  return w;
}

/// Elastic energy stored in a pair's springs, J: fn^2 / 2kn + |fs|^2 / 2ks. Holds for an intact
/// pair and for a closed crack (fn = kn (-dn) there; fs is the elastic part left after slip); an
/// open crack stores nothing (fn = fs = 0).
inline double spring_energy(const SpringConsts& c, double fn, const double fs[3]) {
  const double f2 = fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2];
  return 0.5 * fn * fn / c.kn + 0.5 * f2 / c.ks;
}

/// Stiffness of a node pair's springs "inherited from the concrete elements" (Sec. 3.1 gives no
/// formula; Itasca's rule for joints between deformable blocks, docs/model.md):
///   k_n = f (K + 4G/3) / h * A_face / 3,   k_s = f G / h * A_face / 3,
/// h = min(h_a, h_b), the smaller height of the two blocks across the face (tet_height); each of
/// the face's three node pairs carries a third of it.
struct SpringStiffness {
  double kn, ks;
};
inline SpringStiffness spring_stiffness(double K, double G, double face_area, double h_a,
                                        double h_b, double factor) {
  const double h = std::min(h_a, h_b);
  return {factor * (K + 4.0 * G / 3.0) / h * face_area / 3.0, factor * G / h * face_area / 3.0};
}

/// Height of a tetrahedron over one face: 3 V / A_face.
inline double tet_height(double volume, double face_area) { return 3.0 * volume / face_area; }

}  // namespace cdem
