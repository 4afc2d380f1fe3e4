// The vector pass's erosion pre-check (solver/erosion_bound.hpp) against the exact test
// (green_strain_norm2 of element_kernel.hpp): wherever the pre-check says "surely not eroded",
// the Green strain's norm is at most half the erosion strain, including at the worst case the
// bound allows (every edge strain at the threshold, with every pattern of signs); a rigid
// rotation and small strains pass it; a stretch past the erosion strain does not.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solver/element_kernel.hpp"
#include "solver/erosion_bound.hpp"

namespace cdem {
namespace {

using Mat3 = Eigen::Matrix3d;

struct Tet {
  double X[4][3];
};

Tet regular() {
  return Tet{{{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0)}}};
}

// X -> R F X (F symmetric stretch, R a rotation), the same deformation for every node.
Tet deform(const Tet& t, const Mat3& M) {
  Tet d;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d x = M * Eigen::Vector3d(t.X[k][0], t.X[k][1], t.X[k][2]);
    for (int i = 0; i < 3; ++i) d.X[k][i] = x[i];
  }
  return d;
}

// The pre-check on tetrahedron x, with the constants of x0.
bool pre(const Tet& x0, const Tet& x, double erode) {
  float inv0f[6], thr;
  erosion_bound_consts(x0.X, erode, inv0f, thr);
  double inv0[6];
  for (int k = 0; k < 6; ++k) inv0[k] = inv0f[k];
  double a[3], b[3], c[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = x.X[1][i] - x.X[0][i];
    b[i] = x.X[2][i] - x.X[0][i];
    c[i] = x.X[3][i] - x.X[0][i];
  }
  return surely_not_eroded(a, b, c, inv0, thr);
}

double strain_norm(const Tet& x0, const Tet& x) {
  double grad[4][3];
  tet_gradients(x0.X, grad);
  double dm[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) dm[3 * r + c] = grad[r + 1][c];
  return std::sqrt(green_strain_norm2(x.X, dm));
}

Mat3 rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> N;
  Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
  return q.normalized().toRotationMatrix();
}

TEST(ErosionBound, RotationAndSmallStrainPassAStretchPastTheLimitDoesNot) {
  const double erode = 0.1;
  const Tet t = regular();
  std::mt19937_64 rng(3);
  const Mat3 R = rotation(rng);
  EXPECT_TRUE(pre(t, deform(t, R), erode));
  Mat3 S = Mat3::Identity();
  S(0, 0) = 1.001;  // E_xx = 1e-3
  EXPECT_TRUE(pre(t, deform(t, R * S), erode));
  S(0, 0) = std::sqrt(1.3);  // E_xx = 0.15 > erode: eroded, and the pre-check must not pass it
  EXPECT_GT(strain_norm(t, deform(t, R * S)), erode);
  EXPECT_FALSE(pre(t, deform(t, R * S), erode));
}

TEST(ErosionBound, NeverPassesAStrainAboveHalfTheLimit) {
  // The bound's worst case: every edge strain at the threshold, each sign. E = A^-1 eps (A: the
  // edge directions' quadratic forms), F = sqrt(I + 2 E), the tetrahedron stretched by F and
  // turned: where the pre-check passes it, the exact norm must be at most erode / 2.
  const double erode = 0.1;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int passed = 0, tets = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Tet t = regular();
    // Shapes from regular to flat and needle-like (a random affine map of the regular one).
    Mat3 G = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) G(i, j) += 0.6 * U(rng);
    if (G.determinant() < 0.05) continue;
    t = deform(t, G);
    ++tets;
    static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d d;
      for (int i = 0; i < 3; ++i) d[i] = t.X[kEdge[k][1]][i] - t.X[kEdge[k][0]][i];
      d.normalize();
      A.row(k) << d[0] * d[0], d[1] * d[1], d[2] * d[2], 2 * d[0] * d[1], 2 * d[1] * d[2], 2 * d[2] * d[0];
    }
    float inv0[6], thr;
    erosion_bound_consts(t.X, erode, inv0, thr);
    if (thr <= 0) continue;
    const Mat3 R = rotation(rng);
    for (int signs = 0; signs < 64; ++signs) {
      // Edge strains (|e|^2 / |e0|^2 - 1) / 2 just inside thr / 2, by more than the floats round.
      Eigen::Matrix<double, 6, 1> eps;
      for (int k = 0; k < 6; ++k) eps[k] = ((signs >> k) & 1 ? 0.5 : -0.5) * (thr - 1e-6);
      const Eigen::Matrix<double, 6, 1> e = A.fullPivLu().solve(eps);
      Mat3 E;
      E << e[0], e[3], e[5], e[3], e[1], e[4], e[5], e[4], e[2];
      const Eigen::SelfAdjointEigenSolver<Mat3> es(Mat3::Identity() + 2 * E);
      if (es.eigenvalues().minCoeff() <= 0) continue;
      const Mat3 F = es.operatorSqrt();
      const Tet x = deform(t, R * F);
      if (!pre(t, x, erode)) continue;
      ++passed;
      EXPECT_LE(strain_norm(t, x), 0.5 * erode * (1 + 1e-6)) << "trial " << trial << " signs " << signs;
    }
  }
  EXPECT_GT(tets, 40);
  EXPECT_GT(passed, 1000) << "of " << tets << " tetrahedra";  // the worst cases were tested, not skipped
}

TEST(ErosionBound, TooDistortedOrNoErosionIsNeverSure) {
  Tet flat = regular();
  flat.X[3][2] = 1e-9;  // nearly flat: the bound's constant is huge
  float inv0[6], thr;
  erosion_bound_consts(flat.X, 0.1, inv0, thr);
  EXPECT_LT(thr, 0.0f);
  EXPECT_FALSE(pre(flat, flat, 0.1));
  erosion_bound_consts(regular().X, 0.0, inv0, thr);  // erosion off: the pre-check is not used
  EXPECT_LT(thr, 0.0f);
}

}  // namespace
}  // namespace cdem
