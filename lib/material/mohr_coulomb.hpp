#pragma once
// Mohr-Coulomb with tension cut-off and strain softening: the concrete blocks' law of Sec. 2.3
// (Eq. 7-14), formulated as FLAC3D formulates it (the paper's Eq. 8-13 are FLAC3D's; the paper's
// wording of the order and signs is garbled, FLAC3D's is used):
//
//   compression negative; principal stresses sigma1 <= sigma2 <= sigma3 (sigma1 most compressive)
//   f_s = sigma1 - sigma3 N_phi + 2 C sqrt(N_phi)      shear yield when f_s < 0
//   f_t = sigma3 - T                                   tensile yield when f_t > 0
//   h   = f_t + alpha_P (sigma1 - sigma_P),  alpha_P = sqrt(1 + N_phi^2) + N_phi,
//         sigma_P = T N_phi - 2 C sqrt(N_phi)          (Eq. 8, 10)
//   shear if f_s < 0 and h <= 0; tension if f_t > 0 and h > 0; else elastic.
//   T is capped at the apex value C / tan(phi) (FLAC3D), with the current (softened) C.
//
// Shear return (Eq. 11-12; non-associated flow g_s = sigma1 - sigma3 N_psi):
//   lambda = f_s / ((alpha1 - alpha2 N_psi) - (-alpha1 N_psi + alpha2) N_phi)
//   sigma1 -= lambda (alpha1 - alpha2 N_psi), sigma2 -= lambda alpha2 (1 - N_psi),
//   sigma3 -= lambda (-alpha1 N_psi + alpha2);
//   plastic principal strains (lambda, 0, -lambda N_psi).
// Tension return (Eq. 13; associated, g_t = sigma3): lambda3 = f_t / alpha1,
//   sigma1,2 -= lambda3 alpha2, sigma3 = T; plastic strains (0, 0, lambda3). Where this leaves
//   sigma2 above T (biaxial tension) the return goes on to the edge sigma2 = sigma3 = T, and
//   where it leaves sigma1 above T too, to sigma = T, as FLAC3D's tension correction does; with
//   a single direction above T it is exactly Eq. 13.
// Softening (Eq. 14), after the correction, for the next step:
//   C = C0 max(0, 1 - gamma_p / gamma_f),  T = T0 max(0, 1 - eps_p / eps_f), with FLAC3D's
//   strain-softening measures: d gamma_p = sqrt(1/2 [(de1 - dem)^2 + dem^2 + (de3 - dem)^2]),
//   dem = (de1 + de3) / 3, from the shear plastic principal strains (de2 = 0); d eps_p = the
//   plastic volumetric strain of the tension return (lambda3, or the sum over the directions).
//
// Conventions as lib/material/elastic.hpp: stress Voigt (xx, yy, zz, xy, yz, zx) tension
// positive; strain increments with TENSOR shear components. docs/material.md has the details.
#include <cmath>
#include <limits>

#include "core/blend.hpp"
#include "material/elastic.hpp"
#include "material/principal.hpp"

namespace cdem {

/// Default fracture strains of Eq. 14 (the paper gives none; docs/material.md has the reasons).
/// gamma_f: van Mier's compressive softening displacement w_d = 0.5 mm (used by crack-band
/// concrete models) spread over the 6 mm elements at the impact axis, in FLAC3D's shear measure:
/// 1.216 x 0.5 / 6 = 0.10, also the failure strain of the CDEM software's penetration example.
constexpr double kDefaultGammaF = 0.1;
/// eps_f: tensile fracture energy G_f = 73 f_cm^0.18 = 149 N/m (fib Model Code 2010, 51.9 MPa)
/// dissipated by linear softening from T0 = 1 MPa over a 6 mm band: 2 G_f / (T0 h) = 0.050.
constexpr double kDefaultEpsF = 0.05;

/// Material constants of the Mohr-Coulomb law, precomputed once (MohrCoulomb::from).
struct MohrCoulomb {
  double K = 0, G = 0, alpha1 = 0, alpha2 = 0;  ///< Eq. 7, 11
  double C0 = 0, T0 = 0;                        ///< initial cohesion and tensile strength, Pa
  double tan_phi = 0;                           ///< tan(phi); 0: no apex cap on T
  double N_phi = 1, sqrt_N_phi = 1, N_psi = 1;  ///< Eq. 8, 11
  double alpha_P = 0;                           ///< Eq. 8
  double gamma_f = 0, eps_f = 0;                ///< Eq. 14 fracture strains (inf: no softening)
  double inv_gamma_f = 0, inv_eps_f = 0;        ///< 1/gamma_f, 1/eps_f (0: no softening)
  // Shear-return constants (Eq. 11-12).
  double sc1 = 0;      ///< alpha1 - alpha2 N_psi
  double sc2 = 0;      ///< alpha2 (1 - N_psi)
  double sc3 = 0;      ///< -alpha1 N_psi + alpha2
  double inv_den = 0;  ///< 1 / (sc1 - sc3 N_phi)
  double k_shear = 0;  ///< d gamma_p per unit |lambda_s| (FLAC3D's shear measure)
  double pc_inv_kappa = 0;  ///< 1 / sqrt(N_phi^2 + N_phi + 1), the elastic pre-check's bound
  /// Tangents of h(c) = cos(acos(c) / 3) on [-1, 1], h(c) <= lode_a[k] + lode_b[k] c for every
  /// k (h is concave): the Lode-angle bound of mc_elastic_by_lode_bound. Not material constants,
  /// but kept with them: every caller of the bound has the law at hand.
  static constexpr int kLodeTangents = 8;
  double lode_a[kLodeTangents] = {}, lode_b[kLodeTangents] = {};
  /// Off (default): FLAC3D's single-plane shear return, as the paper. On: where that return
  /// would reverse the order of sigma2 and one of its neighbours (the stress then still lies
  /// outside the surface: at a corner of the hexagonal cone), return to the edge where two
  /// planes meet (two plastic multipliers, Koiter's rule), which lands exactly on the surface.
  bool edge_return = false;

  /// E (Pa), nu, cohesion C and tensile strength T (Pa), friction and dilation angles (deg),
  /// fracture strains gamma_f, eps_f (> 0; +infinity switches that softening off).
  /// Throws cdem::InputError naming `what` and the value if one is not physical.
  static MohrCoulomb from(double E, double nu, double C, double T, double phi_deg,
                          double psi_deg, double gamma_f = kDefaultGammaF,
                          double eps_f = kDefaultEpsF, const char* what = "concrete");

  /// The tensile strength in force: T capped at the apex C / tan(phi) (FLAC3D).
  double tension_cap(double C, double T) const {
    if (tan_phi > 0.0) {
      const double apex = C / tan_phi;
      return T < apex ? T : apex;
    }
    return T;
  }
};

/// Per-element state (4 doubles, in this order in the solver's arrays): current cohesion and
/// tensile strength (softened, Eq. 14, before the apex cap), accumulated gamma_p and eps_p.
struct MCState {
  double C = 0, T = 0, gamma_p = 0, eps_p = 0;
};
inline MCState mc_initial_state(const MohrCoulomb& m) { return MCState{m.C0, m.T0, 0.0, 0.0}; }
static_assert(sizeof(MCState) == 4 * sizeof(double), "MCState is the solver's 4 doubles");

enum MCMode : int { kMCElastic = 0, kMCShear = 1, kMCTension = 2 };

/// The result of the return in principal space.
struct MCReturn {
  int mode = kMCElastic;
  double ds[3] = {0, 0, 0};   ///< principal stress correction (added to sigma1, 2, 3)
  double dep[3] = {0, 0, 0};  ///< principal plastic strain increment
  double dgamma = 0;          ///< increment of gamma_p
  double deps = 0;            ///< increment of eps_p
};

/// FLAC3D's shear measure of plastic principal strains: sqrt(1/2 sum (de_i - de_m)^2).
inline double mc_shear_measure(const double dep[3]) {
  const double dm = (dep[0] + dep[1] + dep[2]) * (1.0 / 3.0);
  const double a = dep[0] - dm, b = dep[1] - dm, c = dep[2] - dm;
  return std::sqrt(0.5 * (a * a + b * b + c * c));
}

/// The edge return of MohrCoulomb::edge_return (not FLAC3D's): r holds the single-plane
/// return of the trial s; if it reversed sigma2 and sigma3, the stress returns to the edge
/// sigma2 = sigma3 of the planes f_a = s1 - N_phi s3 + csn and f_b = s1 - N_phi s2 + csn; if it
/// reversed sigma1 and sigma2, to the edge sigma1 = sigma2 of f_a and f_c = s2 - N_phi s3 + csn.
/// Each plane's flow is Eq. 12's with its own indices; the two multipliers solve the 2x2 system
/// f_a = f_b = 0 (or f_a = f_c = 0), whose matrix has den on the diagonal.
inline void mc_edge_return(const MohrCoulomb& m, double csn, const double s[3], MCReturn& r) {
  const double c0 = s[0] + r.ds[0], c1 = s[1] + r.ds[1], c2 = s[2] + r.ds[2];
  const double den = 1.0 / m.inv_den;
  const double fa = s[0] - s[2] * m.N_phi + csn;
  if (c1 > c2) {
    const double fb = s[0] - s[1] * m.N_phi + csn;
    const double x = m.sc1 - m.N_phi * m.sc2;
    const double det = den * den - x * x;
    const double la = (den * fa - x * fb) / det, lb = (den * fb - x * fa) / det;
    if (!(la <= 0.0 && lb <= 0.0)) return;
    r.ds[0] = -(la + lb) * m.sc1;
    r.ds[1] = -la * m.sc2 - lb * m.sc3;
    r.ds[2] = -la * m.sc3 - lb * m.sc2;
    r.dep[0] = la + lb;
    r.dep[1] = -lb * m.N_psi;
    r.dep[2] = -la * m.N_psi;
  } else if (c0 > c1) {
    const double fc = s[1] - s[2] * m.N_phi + csn;
    const double x = m.sc2 - m.N_phi * m.sc3;
    const double det = den * den - x * x;
    const double la = (den * fa - x * fc) / det, lc = (den * fc - x * fa) / det;
    if (!(la <= 0.0 && lc <= 0.0)) return;
    r.ds[0] = -la * m.sc1 - lc * m.sc2;
    r.ds[1] = -la * m.sc2 - lc * m.sc1;
    r.ds[2] = -(la + lc) * m.sc3;
    r.dep[0] = la;
    r.dep[1] = lc;
    r.dep[2] = -(la + lc) * m.N_psi;
  } else {
    return;
  }
  r.dgamma = mc_shear_measure(r.dep);
}

/// Eq. 8, 10-13 in principal space. s: trial principal stresses, ascending; C and T the
/// element's current strengths (T is capped at the apex here).
inline MCReturn mc_return(const MohrCoulomb& m, double C, double T, const double s[3]) {
  MCReturn r;
  const double Tc = m.tension_cap(C, T);
  const double csn = 2.0 * C * m.sqrt_N_phi;
  const double fs = s[0] - s[2] * m.N_phi + csn;
  const double ft = s[2] - Tc;
  const double sigP = Tc * m.N_phi - csn;
  const double h = ft + m.alpha_P * (s[0] - sigP);
  if (fs < 0.0 && h <= 0.0) {
    // Shear (Eq. 11-12). lambda < 0: compressive plastic strain along sigma1.
    const double lam = fs * m.inv_den;
    r.mode = kMCShear;
    r.ds[0] = -lam * m.sc1;
    r.ds[1] = -lam * m.sc2;
    r.ds[2] = -lam * m.sc3;
    r.dep[0] = lam;
    r.dep[2] = -lam * m.N_psi;
    r.dgamma = std::fabs(lam) * m.k_shear;
    if (m.edge_return) mc_edge_return(m, csn, s, r);
  } else if (ft > 0.0 && h > 0.0) {
    // Tension (Eq. 13): plastic strain along sigma3 (and sigma2, sigma1 if they too stay
    // above T).
    r.mode = kMCTension;
    const double a1 = m.alpha1, a2 = m.alpha2;
    const double l3 = ft / a1;
    const double ft2 = s[1] - Tc;
    if (s[1] - a2 * l3 <= Tc) {
      r.ds[0] = -a2 * l3;
      r.ds[1] = -a2 * l3;
      r.ds[2] = -ft;
      r.dep[2] = l3;
      r.deps = l3;
    } else {
      // sigma2 still above T: return to the edge sigma2 = sigma3 = T (lambda2, lambda3 >= 0).
      const double det = (a1 - a2) * (a1 + a2);
      const double m3 = (a1 * ft - a2 * ft2) / det;
      const double m2 = (a1 * ft2 - a2 * ft) / det;
      const double ft1 = s[0] - Tc;
      if (s[0] - a2 * (m2 + m3) <= Tc) {
        r.ds[0] = -a2 * (m2 + m3);
        r.ds[1] = -ft2;
        r.ds[2] = -ft;
        r.dep[1] = m2;
        r.dep[2] = m3;
        r.deps = m2 + m3;
      } else {
        // All three above T: return to the point sigma = T.
        const double lsum = (ft1 + ft2 + ft) / (a1 + 2.0 * a2);
        const double i12 = 1.0 / (a1 - a2);
        r.ds[0] = -ft1;
        r.ds[1] = -ft2;
        r.ds[2] = -ft;
        r.dep[0] = (ft1 - a2 * lsum) * i12;
        r.dep[1] = (ft2 - a2 * lsum) * i12;
        r.dep[2] = (ft - a2 * lsum) * i12;
        r.deps = lsum;
      }
    }
  }
  return r;
}

/// A cheap sufficient test that the trial stress is elastic (f_s >= 0 and f_t <= 0), from the
/// invariants: with p the mean stress and R = sqrt(2/3) |dev sig| (>= every |deviatoric
/// principal|), sigma3 <= p + R and sigma1 - N_phi sigma3 >= p (1 - N_phi) - R sqrt(N_phi^2 +
/// N_phi + 1) (the amplitude of the Lode-angle sinusoid). Never true for a yielding state;
/// tests/material/test_mohr_coulomb.cpp compares it with the full path on random states.
inline bool mc_surely_elastic(const MohrCoulomb& m, double C, double Tc, const double sig[6]) {
  const double p = (sig[0] + sig[1] + sig[2]) * (1.0 / 3.0);
  const double dx = sig[0] - p, dy = sig[1] - p, dz = sig[2] - p;
  const double ss = dx * dx + dy * dy + dz * dz +
                    2.0 * (sig[3] * sig[3] + sig[4] * sig[4] + sig[5] * sig[5]);
  const double room_t = Tc - p;
  const double room_s = (p * (1.0 - m.N_phi) + 2.0 * C * m.sqrt_N_phi) * m.pc_inv_kappa;
  const double room = room_t < room_s ? room_t : room_s;
  // R^2 = 2/3 ss < room^2, with a relative margin far above round-off.
  return room > 0.0 && (2.0 / 3.0) * ss < room * room * (1.0 - 1e-10);
}

/// A sufficient test that the trial stress is elastic, between mc_surely_elastic and
/// mc_elastic_by_invariants: no trigonometry and no branch, cheap enough for every element the
/// first one cannot tell (the solver's element pass runs it in its write-back, one element at a
/// time; in the vector lanes for every element it cost more than it saved). The extreme
/// principal values are p + 2 r h(c) and p - 2 r h(-c), r = sqrt(J2 / 3), c = J3 / (2 r^3) =
/// cos(3 theta), h(c) = cos(acos(c) / 3) (principal.hpp);
/// h is concave on [-1, 1], so the smallest of its tangents (MohrCoulomb::lode_a, lode_b) is an
/// upper bound, above it by at most 0.0065 (at c = -1, where h's slope is unbounded).
/// mc_surely_elastic bounds the deviator by its norm at every Lode angle: in the uniaxial
/// compression of a penetration (c = -1) that overstates sigma1 - N_phi sigma3 's deviatoric
/// part 1.57 times (Table 1, phi = 40 deg) and sigma3 's twice; this bound, by at most 1.3 %.
/// The margin is mc_elastic_by_invariants': 1e-6 (|p| + 2r + 2 C sqrt(N_phi) + |T|)
/// (1 + N_phi), far above the round-off of c (the tangents' slopes, at most 6.5, do not
/// amplify it much), so that it never calls a yielding state elastic.
#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
bool mc_elastic_by_lode_bound(const MohrCoulomb& m, double C, double Tc, const double sig[6]) {
  const double p = (sig[0] + sig[1] + sig[2]) * (1.0 / 3.0);
  const double dx = sig[0] - p, dy = sig[1] - p, dz = sig[2] - p;
  const double xy = sig[3], yz = sig[4], zx = sig[5];
  const double J2 = 0.5 * (dx * dx + dy * dy + dz * dz) + (xy * xy + yz * yz + zx * zx);
  const double J3 = dx * (dy * dz - yz * yz) - xy * (xy * dz - yz * zx) + zx * (xy * yz - dy * zx);
  const double r = std::sqrt(J2 * (1.0 / 3.0));
  const double r3 = 2.0 * r * r * r;
  // Any c in [-1, 1] bounds an isotropic state (r = 0); the blends keep NaN and inf out.
  double c = blend(r3 > 0.0, J3 / blend(r3 > 0.0, r3, 1.0), 0.0);
  c = blend(c > 1.0, 1.0, c);
  c = blend(c < -1.0, -1.0, c);
  double hp = m.lode_a[0] + m.lode_b[0] * c, hm = m.lode_a[0] - m.lode_b[0] * c;
  for (int k = 1; k < MohrCoulomb::kLodeTangents; ++k) {
    const double tp = m.lode_a[k] + m.lode_b[k] * c, tm = m.lode_a[k] - m.lode_b[k] * c;
    hp = blend(tp < hp, tp, hp);
    hm = blend(tm < hm, tm, hm);
  }
  const double s3 = p + 2.0 * r * hp, s1 = p - 2.0 * r * hm;
  const double csn = 2.0 * C * m.sqrt_N_phi;
  const double margin = 1e-6 * (std::fabs(p) + 2.0 * r + csn + std::fabs(Tc)) * (1.0 + m.N_phi);
  return (s1 - s3 * m.N_phi + csn > margin) & (s3 - Tc < -margin);
}

/// The second, exact-to-1e-8 pre-check: f_s and f_t from the trigonometric extreme principal
/// values of the invariants (no eigenvectors), elastic only with a margin of 1e-6 (|p| + 2r +
/// 2 C sqrt(N_phi) + T) (1 + N_phi), a hundred times the roots' worst error, so that it never
/// calls a yielding state elastic either.
inline bool mc_elastic_by_invariants(const MohrCoulomb& m, double C, double Tc,
                                     const double sig[6], const StressInvariants& I) {
  double s1, s3;
  extreme_principal(sig, I, s1, s3);
  const double csn = 2.0 * C * m.sqrt_N_phi;
  const double margin =
      1e-6 * (std::fabs(I.p) + 2.0 * I.r + csn + std::fabs(Tc)) * (1.0 + m.N_phi);
  return s1 - s3 * m.N_phi + csn > margin && s3 - Tc < -margin;
}

namespace detail {
template <bool kPrecheck>
inline int mc_update_impl(const MohrCoulomb& m, MCState& st, double sig[6], const double deps[6],
                          double deps_p[6]) {
  elastic_update(m.K, m.G, sig, deps);  // Eq. 7 and 9: the trial stress
  if (deps_p)
    for (int i = 0; i < 6; ++i) deps_p[i] = 0.0;
  const double C = st.C;
  const double Tc = m.tension_cap(C, st.T);
  if (kPrecheck && mc_surely_elastic(m, C, Tc, sig)) return kMCElastic;
  const StressInvariants I = stress_invariants(sig);
  if (kPrecheck && mc_elastic_by_invariants(m, C, Tc, sig, I)) return kMCElastic;
  double s[3], v[3][3];
  principal(sig, I, s, v);
  const MCReturn r = mc_return(m, C, st.T, s);
  if (r.mode == kMCElastic) return kMCElastic;
  add_principal(sig, r.ds, v);  // back to the global frame
  if (deps_p) add_principal(deps_p, r.dep, v);
  // Eq. 14: the strengths of the next step.
  if (r.dgamma > 0.0) {
    st.gamma_p += r.dgamma;
    const double f = 1.0 - st.gamma_p * m.inv_gamma_f;
    st.C = f > 0.0 ? m.C0 * f : 0.0;
  }
  if (r.deps > 0.0) {
    st.eps_p += r.deps;
    const double f = 1.0 - st.eps_p * m.inv_eps_f;
    st.T = f > 0.0 ? m.T0 * f : 0.0;
  }
  return r.mode;
}
}  // namespace detail

/// One step of the element's law: Eq. 7 elastic trial increment, Eq. 9 trial stress, Eq. 10
/// indices, Eq. 11-13 correction rotated back to the global frame, Eq. 14 softening of C and T
/// for the next step. sig in/out; deps the strain increment (tensor shear components).
/// deps_p, if given, receives the plastic strain increment (tensor components, global frame).
/// Returns kMCElastic (0), kMCShear (1) or kMCTension (2).
inline int mc_update(const MohrCoulomb& m, MCState& s, double sig[6], const double deps[6],
                     double deps_p[6] = nullptr) {
  return detail::mc_update_impl<true>(m, s, sig, deps, deps_p);
}

/// The same on the solver's flat state array: state[4] = {C, T, gamma_p, eps_p}.
inline int mc_update(const MohrCoulomb& m, double state[4], double sig[6], const double deps[6],
                     double deps_p[6] = nullptr) {
  MCState s{state[0], state[1], state[2], state[3]};
  const int mode = detail::mc_update_impl<true>(m, s, sig, deps, deps_p);
  if (mode) {
    state[0] = s.C;
    state[1] = s.T;
    state[2] = s.gamma_p;
    state[3] = s.eps_p;
  }
  return mode;
}

/// mc_update without the elastic pre-checks (always the principal decomposition): for tests
/// and timing; the results are bit-identical to mc_update's.
inline int mc_update_full(const MohrCoulomb& m, MCState& s, double sig[6],
                          const double deps[6], double deps_p[6] = nullptr) {
  return detail::mc_update_impl<false>(m, s, sig, deps, deps_p);
}

/// Yield indices of Eq. 10 for principal stresses s (ascending), with T capped at the apex.
struct MCIndices {
  double fs, ft, h;
};
inline MCIndices mc_indices(const MohrCoulomb& m, double C, double T, const double s[3]) {
  const double Tc = m.tension_cap(C, T);
  const double csn = 2.0 * C * m.sqrt_N_phi;
  const double ft = s[2] - Tc;
  return {s[0] - s[2] * m.N_phi + csn, ft, ft + m.alpha_P * (s[0] - (Tc * m.N_phi - csn))};
}

/// Fracture strains from fracture energies (crack band, linear softening; docs/material.md):
/// eps_f = 2 G_f / (T0 h) for tension; gamma_f = k_shear w_d / h for shear, w_d the plastic
/// axial displacement at which the uniaxial compressive strength is lost.
inline double tensile_fracture_strain(double G_f, double T0, double h) {
  return 2.0 * G_f / (T0 * h);
}
inline double shear_fracture_strain(const MohrCoulomb& m, double w_d, double h) {
  return m.k_shear * w_d / h;
}

}  // namespace cdem
