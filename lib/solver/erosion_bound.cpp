// The erosion pre-check's constants of an element (erosion_bound.hpp).
#include "solver/erosion_bound.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace cdem {

void erosion_bound_consts(const double X0[4][3], double erode, float inv0[6], float& thr) {
  // The six edges, in the order of surely_not_eroded.
  static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  Eigen::Matrix<double, 6, 6> A;
  bool ok = true;
  for (int k = 0; k < 6; ++k) {
    double e[3], l2 = 0;
    for (int i = 0; i < 3; ++i) {
      e[i] = X0[kEdge[k][1]][i] - X0[kEdge[k][0]][i];
      l2 += e[i] * e[i];
    }
    ok = ok && l2 > 0;
    const double l = std::sqrt(l2);
    const double d[3] = {e[0] / l, e[1] / l, e[2] / l};
    // eps_k = d^T E d with E as xx yy zz xy yz zx.
    A.row(k) << d[0] * d[0], d[1] * d[1], d[2] * d[2], 2 * d[0] * d[1], 2 * d[1] * d[2], 2 * d[2] * d[0];
    inv0[k] = static_cast<float>(ok ? 1.0 / l2 : 0.0);
  }
  thr = -1.0f;  // never sure: element_kernel tests every step
  if (!ok || !(erode > 0)) return;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(A);
  if (!lu.isInvertible()) return;
  const double C = std::sqrt(12.0) * lu.inverse().norm();  // Frobenius norm of A^-1
  // The inverse lengths as floats (rounded to nearest, 2^-24 relative) move each
  // r = |e|^2 / |e0|^2 - 1 by up to 2^-24 (1 + r): where the rounded r pass, the bound is at most
  // (C / 2)(thr + 2^-24 (1 + thr)), about erode / 2 + 2^-25 C, which must stay well below erode.
  if (!(C > 0) || !(C * std::ldexp(1.0, -24) <= 0.25 * erode)) return;
  // thr rounded down (a float no larger than erode / C).
  const double t = erode / C;
  float tf = static_cast<float>(t);
  if (static_cast<double>(tf) > t) tf = std::nextafter(tf, 0.0f);
  thr = tf;
}

}  // namespace cdem
