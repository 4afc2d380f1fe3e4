#pragma once
// The interpolation node of a node-to-face contact (Fig. 2b): the barycentric weights of a
// point's projection onto a triangle's plane. The projectile contact and the block contact.

namespace cdem {

/// e0 = b - a, e1 = c - a: the triangle's edges from a; r = (projection of the point) - a.
/// Writes the weights of a, b, c and returns false for a degenerate triangle.
inline bool projection_weights(const double e0[3], const double e1[3], const double r[3], double w[3]) {
  const double d00 = e0[0] * e0[0] + e0[1] * e0[1] + e0[2] * e0[2];
  const double d01 = e0[0] * e1[0] + e0[1] * e1[1] + e0[2] * e1[2];
  const double d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double d20 = r[0] * e0[0] + r[1] * e0[1] + r[2] * e0[2];
  const double d21 = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0)) return false;
  w[1] = (d11 * d20 - d01 * d21) / den;
  w[2] = (d00 * d21 - d01 * d20) / den;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}

}  // namespace cdem
