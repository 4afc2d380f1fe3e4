#pragma once
// Semi-empirical penetration depth of a rigid ogive-nose projectile into concrete: Forrestal et
// al. (Int. J. Impact Eng. 15, 1994) with the strength parameter S of Frew et al. (Int. J. Impact
// Eng. 21, 1998), as in shared/reference/paper.md. A second reference beside the experiment, not a
// target to fit: it ignores fibres, target size and projectile deformation.
//
//   N*   = (8 psi - 1) / (24 psi^2)                                   nose factor
//   S    = 82.6 (f_c / 1 MPa)^(-0.544)
//   V1^2 = (m V_s^2 - pi d^3 S f_c / 2) / (m + pi d^3 N* rho / 2)    speed after the 2d crater
//   P    = 2 m / (pi d^2 rho N*) ln(1 + N* rho V1^2 / (S f_c)) + 2 d  (valid for P > 2 d)

namespace cdem::report {

class Ini;

struct ForrestalInput {
  double mass = 0;      ///< projectile mass m, kg
  double diameter = 0;  ///< shank diameter d, m
  double crh = 0;       ///< nose calibre-radius-head psi
  double velocity = 0;  ///< striking speed V_s, m/s
  double density = 0;   ///< concrete density rho, kg/m3
  double strength = 0;  ///< unconfined compressive strength f_c, Pa
};

struct ForrestalDepth {
  double depth = 0;        ///< P, m (2 d when the projectile does not get past the crater)
  double nose_factor = 0;  ///< N*
  double S = 0;            ///< Frew's strength parameter
  double v1_squared = 0;   ///< V1^2, m2/s2 (negative: stopped in the crater region)
  bool valid = false;      ///< P > 2 d, where the tunnel equation applies
};

/// The depth for the given projectile and target; InputError unless every input is positive.
ForrestalDepth forrestal_depth(const ForrestalInput& in);

/// The inputs from a case file: m = proj-density x the tangent-ogive projectile's volume
/// (proj-crh, proj-diameter, proj-length: mesh/ogive.hpp), V_s = velocity, rho =
/// concrete-density, f_c = 2 C tan(45 deg + phi / 2) (Eq. 20, the Mohr-Coulomb uniaxial strength
/// from concrete-cohesion and concrete-friction, the values the model uses). InputError naming
/// a missing key.
ForrestalInput forrestal_input(const Ini& case_ini);

}  // namespace cdem::report
