#pragma once
// The exact signed distance to the surface of the ogive-nose projectile (a body of revolution),
// used as the contact target surface of a rigid projectile (docs/model.md, "Contact").
//
// Why not the faceted surface: the tetrahedral mesher approximates the ogive by triangles whose
// surface is not convex (a third of its edges fold inwards, up to 0.27 mm for plain-1080), and a
// node-to-face inside test that relies on convexity misses nodes in the folds until they are deep
// inside, then ejects them (energy jumps of ~100 J). For a rigid projectile the target surface is
// known exactly, so the spring node's interpolation point (Fig. 2b) is the closest point of the
// true surface, and the normal is the surface normal there.
//
// Meridian plane (r, zeta): r the distance from the axis, zeta the distance above the tip along
// the axis (the body occupies 0 <= zeta <= L). With shank radius a = d/2, ogive radius
// s = psi d and nose length l_n, the nose arc is centred at C = (a - s, l_n) with radius s; it
// runs from the tip T = (0, 0) to the junction J = (a, l_n), where it meets the shank r = a
// tangentially; the back face is zeta = L.
#include <algorithm>
#include <cmath>

namespace cdem {

struct OgiveDistance {
  double a = 0, s = 0, ln = 0, L = 0;  ///< shank radius, ogive radius, nose length, length
  double theta_tip = 0;                ///< angle of C->T from the r axis (negative)

  OgiveDistance() = default;
  OgiveDistance(double diameter, double crh, double length)
      : a(0.5 * diameter), s(crh * diameter), L(length) {
    ln = std::sqrt(s * s - (s - a) * (s - a));
    theta_tip = std::atan2(-ln, s - a);
  }

  /// Signed distance of (r, zeta) to the surface (negative inside) and the unit outward normal
  /// (nr, nz) of the surface at the closest point (for a point inside, the direction in which it
  /// leaves the body fastest).
  double operator()(double r, double z, double& nr, double& nz) const {
    double best = 1e300, qr = 0, qz = 0, pnr = 0, pnz = 0;
    bool corner = false;
    auto take = [&](double d2, double cr, double cz, double snr, double snz, bool end) {
      if (d2 < best) {
        best = d2, qr = cr, qz = cz, pnr = snr, pnz = snz, corner = end;
      }
    };
    // Nose arc: the closest point on the full circle, if it lies on the arc, else the ends.
    const double cr = a - s, cz = ln;
    const double dr = r - cr, dz = z - cz, dc = std::sqrt(dr * dr + dz * dz);
    const double th = std::atan2(dz, dr);
    if (dc > 0 && th >= theta_tip && th <= 0) {
      const double ur = dr / dc, uz = dz / dc;
      const double g = dc - s;
      take(g * g, cr + s * ur, cz + s * uz, ur, uz, false);
    } else {
      take(r * r + z * z, 0, 0, std::cos(theta_tip), std::sin(theta_tip), true);  // the tip
    }
    // Shank r = a, ln <= zeta <= L.
    {
      const double zz = std::clamp(z, ln, L);
      const double d2 = (r - a) * (r - a) + (z - zz) * (z - zz);
      take(d2, a, zz, 1, 0, z > L);
    }
    // Back face zeta = L, 0 <= r <= a.
    {
      const double rr = std::clamp(r, 0.0, a);
      const double d2 = (r - rr) * (r - rr) + (z - L) * (z - L);
      take(d2, rr, L, 0, 1, r > a);
    }
    const bool inside = z >= 0 && z <= L && r <= (z >= ln ? a : radius_at(z));
    const double d = std::sqrt(best);
    if (corner && d > 1e-14 * (a + L)) {
      // Closest to an end of a piece (the tip, the back corner) from outside: the direction
      // from that point is the normal of the rounded-off corner.
      const double sgn = inside ? 1.0 : -1.0;
      nr = sgn * (qr - r) / d;
      nz = sgn * (qz - z) / d;
    } else {
      nr = pnr, nz = pnz;  // the smooth piece's own normal (exactly unit)
    }
    return inside ? -d : d;
  }

  /// Radius of the nose at height zeta above the tip (0 <= zeta <= ln).
  double radius_at(double z) const {
    const double u = ln - z;
    return std::max(0.0, std::sqrt(std::max(0.0, s * s - u * u)) - (s - a));
  }
};

}  // namespace cdem
