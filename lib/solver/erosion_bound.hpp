#pragma once
// A pre-check of the erosion test (element_kernel: erode once the Frobenius norm of the Green
// strain E = (F^T F - I) / 2 of the total deformation passes --erosion-strain) that needs neither
// F nor Dm^-1: the strain along the tetrahedron's six edges.
//
// Along an edge of initial vector e0 and current vector e, the Green strain is
// eps = e0^T E e0 / |e0|^2 = (|e|^2 / |e0|^2 - 1) / 2. The six edge directions of a tetrahedron
// fix a symmetric tensor: eps = A E (E as xx yy zz xy yz zx), A invertible for a tetrahedron of
// positive volume. So ||E||_F^2 <= 2 |E|_2^2 <= 2 ||A^-1||_F^2 6 max_k eps_k^2, that is
// ||E||_F <= C max_k |eps_k| with C = sqrt(12) ||A^-1||_F, a constant of the element.
// The solver's vector pass calls the element "surely not eroded" where
// max_k | |e_k|^2 / |e0_k|^2 - 1 | <= thr, thr = erode / C (half the margin: ||E||_F <= erode / 2
// there, far from the test's threshold even with the inverse lengths stored as floats). Where it
// cannot tell, element_kernel runs the exact test. The results are those of the exact test on
// every element, bit for bit; the pre-check only saves Dm^-1 (72 B an element) and the products
// of F and E (about 110 operations) where it suffices (docs/material.md).
#include <cmath>

namespace cdem {

/// The pre-check's constants of an element of initial nodes X0: inv0[k] = 1 / |e0_k|^2 of the
/// edges X1 - X0, X2 - X0, X3 - X0, X2 - X1, X3 - X1, X3 - X2 (as floats, rounded), and thr
/// (-1 where the element is too distorted for the bound to help, or erosion is off: never sure,
/// element_kernel's test decides).
void erosion_bound_consts(const double X0[4][3], double erode, float inv0[6], float& thr);

/// The test of the vector pass: true if the element of current edge vectors a = X1 - X0,
/// b = X2 - X0, c = X3 - X0 is surely not eroded (its Green strain's norm is below erode / 2).
/// Branch-free, in doubles: it vectorises across elements.
#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
bool surely_not_eroded(const double a[3], const double b[3], const double c[3], const double inv0[6],
                       double thr) {
  const double d[3][3] = {{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                          {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                          {c[0] - b[0], c[1] - b[1], c[2] - b[2]}};
  const double l2[6] = {a[0] * a[0] + a[1] * a[1] + a[2] * a[2],
                        b[0] * b[0] + b[1] * b[1] + b[2] * b[2],
                        c[0] * c[0] + c[1] * c[1] + c[2] * c[2],
                        d[0][0] * d[0][0] + d[0][1] * d[0][1] + d[0][2] * d[0][2],
                        d[1][0] * d[1][0] + d[1][1] * d[1][1] + d[1][2] * d[1][2],
                        d[2][0] * d[2][0] + d[2][1] * d[2][1] + d[2][2] * d[2][2]};
  bool ok = true;
  for (int k = 0; k < 6; ++k) {
    const double r = l2[k] * inv0[k] - 1.0;
    ok &= (r <= thr) & (-r <= thr);
  }
  return ok;
}

}  // namespace cdem
