#include "material/mohr_coulomb.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace cdem {

namespace {
std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

MohrCoulomb MohrCoulomb::from(double E, double nu, double C, double T, double phi_deg,
                              double psi_deg, double gamma_f, double eps_f, const char* what) {
  const std::string w = what ? what : "concrete";
  require(std::isfinite(E) && E > 0, w + ": Young's modulus E must be > 0 (got " + num(E) + " Pa)");
  require(std::isfinite(nu) && nu > -1.0 && nu < 0.5,
          w + ": Poisson's ratio nu must lie in (-1, 0.5) (got " + num(nu) + ")");
  require(std::isfinite(C) && C >= 0, w + ": cohesion must be >= 0 (got " + num(C) + " Pa)");
  require(std::isfinite(T) && T >= 0,
          w + ": tensile strength must be >= 0 (got " + num(T) + " Pa)");
  require(std::isfinite(phi_deg) && phi_deg >= 0 && phi_deg < 90,
          w + ": friction angle must lie in [0, 90) deg (got " + num(phi_deg) + ")");
  require(std::isfinite(psi_deg) && psi_deg >= 0 && psi_deg <= phi_deg,
          w + ": dilation angle must lie in [0, friction angle] deg (got " + num(psi_deg) + ")");
  require(!std::isnan(gamma_f) && gamma_f > 0,
          w + ": shear fracture strain gamma_f must be > 0 (got " + num(gamma_f) + ")");
  require(!std::isnan(eps_f) && eps_f > 0,
          w + ": tensile fracture strain eps_f must be > 0 (got " + num(eps_f) + ")");

  MohrCoulomb m;
  m.K = E / (3.0 * (1.0 - 2.0 * nu));
  m.G = E / (2.0 * (1.0 + nu));
  m.alpha1 = m.K + 4.0 * m.G / 3.0;
  m.alpha2 = m.K - 2.0 * m.G / 3.0;
  m.C0 = C;
  m.T0 = T;
  const double deg = 3.14159265358979323846 / 180.0;
  const double sphi = std::sin(phi_deg * deg), spsi = std::sin(psi_deg * deg);
  m.tan_phi = std::tan(phi_deg * deg);
  m.N_phi = (1.0 + sphi) / (1.0 - sphi);
  m.sqrt_N_phi = std::sqrt(m.N_phi);
  m.N_psi = (1.0 + spsi) / (1.0 - spsi);
  m.alpha_P = std::sqrt(1.0 + m.N_phi * m.N_phi) + m.N_phi;
  m.gamma_f = gamma_f;
  m.eps_f = eps_f;
  m.inv_gamma_f = 1.0 / gamma_f;  // 0 for +inf: no softening
  m.inv_eps_f = 1.0 / eps_f;
  m.sc1 = m.alpha1 - m.alpha2 * m.N_psi;
  m.sc2 = m.alpha2 * (1.0 - m.N_psi);
  m.sc3 = -m.alpha1 * m.N_psi + m.alpha2;
  m.inv_den = 1.0 / (m.sc1 - m.sc3 * m.N_phi);
  // FLAC3D's shear measure of the plastic principal strains (1, 0, -N_psi) per unit lambda.
  const double dem = (1.0 - m.N_psi) / 3.0;
  const double a = 1.0 - dem, b = -m.N_psi - dem;
  m.k_shear = std::sqrt(0.5 * (a * a + dem * dem + b * b));
  m.pc_inv_kappa = 1.0 / std::sqrt(m.N_phi * m.N_phi + m.N_phi + 1.0);
  // Tangents of h(c) = cos(acos(c) / 3): h' = sin(acos(c) / 3) / (3 sin(acos(c))), 1/9 at
  // c = 1. The points crowd towards c = -1, where h's slope grows without bound; with these the
  // smallest tangent lies at most 0.0065 above h (mc_elastic_by_lode_bound).
  const double pts[MohrCoulomb::kLodeTangents] = {-0.999, -0.99, -0.95, -0.85, -0.6, -0.1, 0.5, 1.0};
  for (int k = 0; k < MohrCoulomb::kLodeTangents; ++k) {
    const double c = pts[k], th = std::acos(c);
    const double h = std::cos(th / 3.0);
    const double dh = c < 1.0 ? std::sin(th / 3.0) / (3.0 * std::sin(th)) : 1.0 / 9.0;
    m.lode_b[k] = dh;
    m.lode_a[k] = h - dh * c;
  }
  return m;
}

}  // namespace cdem
