// The crushed material of an eroded block (solver/crushed.hpp): compressed uniformly it pushes
// its nodes out with the pressure K (V_c - V) / V_c (f_i = p V grad N_i, which sum to zero);
// expanded it carries nothing; flattened it is removed; undamped, a crushed block struck inward
// gives back its kinetic energy when it springs apart (energy kept within 1 %).
#include <gtest/gtest.h>

#include <cmath>

#include "model/model.hpp"
#include "solver/crushed.hpp"
#include "solver/solver.hpp"
#include "table1.hpp"

using namespace cdem;

namespace {

const double kX0[12] = {0, 0, 0, 0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.01};
const double kK = test::kConcrete.E / (3 * (1 - 2 * test::kConcrete.nu));

double volume(const double* x) {
  double X[4][3], g[4][3];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) X[k][i] = x[3 * k + i];
  return tet_gradients(X, g);
}

}  // namespace

TEST(Crushed, PushesOutWithThePressureOfItsCompression) {
  const double V0 = volume(kX0);
  // Shrunk by 1 % linearly about the origin: V = 0.99^3 V0.
  double u[12], v[12] = {0}, fe[12];
  for (int q = 0; q < 12; ++q) u[q] = -0.01 * kX0[q];
  const CrushedResult r = crushed_step(kX0, u, v, V0, 1e9, kK, 0.0, 1e-8, fe);
  ASSERT_FALSE(r.removed);
  double X[12];
  for (int q = 0; q < 12; ++q) X[q] = kX0[q] + u[q];
  const double V = volume(X), p = kK * (V0 - V) / V0;
  EXPECT_NEAR(V / V0, std::pow(0.99, 3), 1e-12);
  // f_i = p V grad N_i: for this tet grad N_1 = (1, 0, 0) / (0.99 a) etc., grad N_0 = -(1, 1, 1) / (0.99 a).
  const double a = 0.0099;
  EXPECT_NEAR(fe[3], p * V / a, 1e-9 * p * V / a);
  EXPECT_NEAR(fe[0], -p * V / a, 1e-9 * p * V / a);
  double sum[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) sum[i] += fe[3 * k + i];
  for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-9 * p * V / a) << "internal forces balance";
  EXPECT_NEAR(crushed_energy(V, V0, kK), 0.5 * kK * V0 * std::pow((V0 - V) / V0, 2), 1e-15);
}

TEST(Crushed, CarriesNoTensionAndIsRemovedWhenFlattened) {
  const double V0 = volume(kX0);
  double u[12], v[12] = {0}, fe[12];
  for (int q = 0; q < 12; ++q) u[q] = 0.01 * kX0[q];  // expanded by 1 %
  CrushedResult r = crushed_step(kX0, u, v, V0, 1e9, kK, 2e-7, 1e-8, fe);
  EXPECT_FALSE(r.removed);
  for (double f : fe) EXPECT_EQ(f, 0.0);
  // The apex pressed to 0.3 of its height: the largest gradient (grad N_0, sqrt(3) / a at the
  // start) grows to sqrt(2 + 1 / 0.09) / a, beyond 1.5 times its value at the start.
  double X[4][3];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) X[k][i] = kX0[3 * k + i];
  const double limit = 1.5 * max_gradient(X);
  for (int q = 0; q < 12; ++q) u[q] = 0;
  u[11] = -0.7 * 0.01;
  r = crushed_step(kX0, u, v, V0, limit, kK, 0.0, 1e-8, fe);
  EXPECT_TRUE(r.removed);
  for (double f : fe) EXPECT_EQ(f, 0.0);
}

TEST(Crushed, UndampedBlockStruckInwardGivesBackItsEnergy) {
  TetMesh mesh;
  mesh.nodes.assign(kX0, kX0 + 12);
  mesh.tets = {0, 1, 2, 3};
  mesh.tet_part = {0};
  ModelParams mp;
  mp.quarter = false;
  const Model m = build_model(mesh, test::kConcrete, test::kSteel, mp);
  RunParams p;
  p.beta = 0;
  p.crushed = true;
  // A short step: the leapfrog's half-step kinetic energy is out of phase with the stored energy
  // by about (w dt / 2)^2, 2.5e-3 at a tenth of the default step.
  p.dt_safety = 0.05;
  p.stop_at_rest = false;
  Solver s(m, p);
  // Eroded, crushed from the start at zero pressure; its nodes move toward the centroid at 1 m/s.
  s.state().alive[0] = 0;
  double X[4][3], c[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) {
      X[k][i] = m.x0[3 * k + i];
      c[i] += 0.25 * X[k][i];
    }
  double V0;
  const double g0 = max_gradient(X, &V0);
  s.state().crush[0] = V0;
  s.state().crush[1] = 1.5 * g0;
  for (int k = 0; k < 4; ++k) {
    double d[3], n = 0;
    for (int i = 0; i < 3; ++i) {
      d[i] = c[i] - X[k][i];
      n += d[i] * d[i];
    }
    for (int i = 0; i < 3; ++i) s.state().v[3 * k + i] = d[i] / std::sqrt(n);
  }
  const double e0 = s.energy().kinetic;
  double worst = 0, most = 0;
  for (int k = 0; k < 6000; ++k) {
    s.step();
    const Energy e = s.energy();
    worst = std::max(worst, std::fabs(e.kinetic + e.elastic - e0) / e0);
    most = std::max(most, e.elastic);
  }
  EXPECT_GT(most, 0.5 * e0) << "the block was compressed";
  EXPECT_NEAR(s.energy().kinetic, e0, 0.01 * e0) << "its energy back once it springs apart";
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(s.energy().elastic, 0.0) << "apart, it stores nothing";
}
