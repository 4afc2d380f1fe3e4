#include "report/forrestal.hpp"

#include <cmath>

#include "core/error.hpp"
#include "mesh/ogive.hpp"
#include "report/ini.hpp"

namespace cdem::report {

ForrestalDepth forrestal_depth(const ForrestalInput& in) {
  require(in.mass > 0 && in.diameter > 0 && in.crh > 0 && in.velocity > 0 && in.density > 0 &&
              in.strength > 0,
          "Forrestal depth: mass, diameter, CRH, velocity, density and strength must be positive");
  const double pi = M_PI, d = in.diameter, m = in.mass, rho = in.density, fc = in.strength;
  ForrestalDepth r;
  r.nose_factor = (8 * in.crh - 1) / (24 * in.crh * in.crh);
  r.S = 82.6 * std::pow(fc / 1e6, -0.544);
  const double d3 = d * d * d;
  r.v1_squared = (m * in.velocity * in.velocity - pi * d3 * r.S * fc / 2) /
                 (m + pi * d3 * r.nose_factor * rho / 2);
  if (r.v1_squared <= 0) {  // the crater region alone stops it: the tunnel equation does not apply
    r.depth = 2 * d;
    r.valid = false;
    return r;
  }
  r.depth = 2 * m / (pi * d * d * rho * r.nose_factor) *
                std::log(1 + r.nose_factor * rho * r.v1_squared / (r.S * fc)) +
            2 * d;
  r.valid = r.depth > 2 * d;
  return r;
}

ForrestalInput forrestal_input(const Ini& c) {
  Ogive o;
  o.crh = c.number("proj-crh");
  o.diameter = c.number("proj-diameter");
  o.length = c.number("proj-length");
  ForrestalInput in;
  in.mass = c.number("proj-density") * o.volume();
  in.diameter = o.diameter;
  in.crh = o.crh;
  in.velocity = std::abs(c.number("velocity"));
  in.density = c.number("concrete-density");
  const double phi = c.number("concrete-friction") * M_PI / 180;
  in.strength = 2 * c.number("concrete-cohesion") * std::tan(M_PI / 4 + phi / 2);  // Eq. 20
  return in;
}

}  // namespace cdem::report
