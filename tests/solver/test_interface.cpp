// Two bonded blocks (tetrahedra sharing a face) under prescribed rigid motions: pulled apart the
// virtual surface breaks at T A (Eq. 16, 1); pressed together and sheared it slips at
// C A + F_n tan(phi) (Eq. 16, 2), within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "model/model.hpp"
#include "solver/solver.hpp"
#include "table1.hpp"

using namespace cdem;
using test::kConcrete;
using test::kSteel;

namespace {

Model two_blocks() {
  TetMesh mesh;
  const double a = 0.01;
  mesh.nodes = {0, 0, 0, a, 0, 0, 0, a, 0, 0, 0, a, 0, 0, -a};
  mesh.tets = {0, 1, 2, 3, 0, 2, 1, 4};
  mesh.tet_part = {0, 0};
  ModelParams mp;
  mp.quarter = false;
  return build_model(mesh, kConcrete, kSteel, mp);
}

// Prescribes rigid velocities: the block of mesh tet 0 (z > 0) moves with va, the other with -va
// (found through elem_tet: the builder numbers blocks in Morton order, not mesh order).
void prescribe(Solver& s, const Model& m, const double va[3]) {
  for (std::size_t e = 0; e < 2; ++e) {
    const double sign = m.elem_tet[e] == 0 ? 1.0 : -1.0;
    for (int k = 0; k < 4; ++k) {
      const std::int32_t i = m.elem_nodes[4 * e + k];
      for (int d = 0; d < 3; ++d) s.state().v[3 * i + d] = sign * va[d];
    }
  }
}

}  // namespace

TEST(VirtualSurface, PulledApartBreaksAtTA) {
  Model m = two_blocks();
  ASSERT_EQ(m.num_vs(), 1u);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  Solver s(m, p);
  const double A = m.vs_area[0], TA = kConcrete.tension * A;
  // 2000 steps to failure: the force rises by TA/2000 a step.
  const double w = TA / 3 / (m.vs_kn[0] * 2 * s.dt() * 2000);
  const double va[3] = {0, 0, w};
  double peak = 0;
  for (int k = 0; k < 4000 && !s.state().sp_broken[0]; ++k) {
    prescribe(s, m, va);
    s.step();
    double tension = 0;
    for (int q = 0; q < 3; ++q) tension -= s.state().sp_fn[q];
    peak = std::max(peak, tension);
  }
  ASSERT_TRUE(s.state().sp_broken[0] && s.state().sp_broken[1] && s.state().sp_broken[2]);
  // The step that breaks the pair zeroes its force; the peak is the step before.
  EXPECT_NEAR(peak / TA, 1.0, 0.01) << "peak " << peak << " N, T A " << TA << " N";
  EXPECT_EQ(s.crack_faces(), 1);
  // Broken: no force, but the deformation keeps growing (crack width, Eq. 21).
  const double dn0 = s.state().sp_dn[0];
  for (int k = 0; k < 10; ++k) {
    prescribe(s, m, va);
    s.step();
  }
  EXPECT_EQ(s.state().sp_fn[0], 0.0);
  EXPECT_GT(s.state().sp_dn[0], dn0);
}

TEST(VirtualSurface, ShearedSlipsAtCAPlusFnTanPhi) {
  Model m = two_blocks();
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  Solver s(m, p);
  const double A = m.vs_area[0];
  // Press: block 0 down, block 1 up, for n steps: F_n = 3 kn (2 w dt n).
  const int n = 500;
  const double Fn_target = 500.0;
  const double w = Fn_target / (3 * m.vs_kn[0] * 2 * s.dt() * n);
  const double press[3] = {0, 0, -w};
  for (int k = 0; k < n; ++k) {
    prescribe(s, m, press);
    s.step();
  }
  double Fn = 0;
  for (int q = 0; q < 3; ++q) Fn += s.state().sp_fn[q];
  ASSERT_NEAR(Fn / Fn_target, 1.0, 1e-9);
  const double cap = kConcrete.cohesion * A + Fn_target * std::tan(kConcrete.friction_deg * M_PI / 180);
  const double ws = cap / 3 / (m.vs_ks[0] * 2 * s.dt() * 2000);
  const double slide[3] = {ws, 0, 0};
  double peak = 0;
  for (int k = 0; k < 4000 && !s.state().sp_broken[0]; ++k) {
    prescribe(s, m, slide);
    s.step();
    double fs = 0;
    for (int q = 0; q < 3; ++q) fs += s.state().sp_fs[q];  // x plane (SolverState::sp_fs)
    peak = std::max(peak, std::abs(fs));
  }
  ASSERT_TRUE(s.state().sp_broken[0]);
  EXPECT_NEAR(peak / cap, 1.0, 0.01) << "peak " << peak << " N, C A + Fn tan(phi) " << cap << " N";
  // After slipping: friction only, |F_s| = F_n tan(phi).
  for (int k = 0; k < 50; ++k) {
    prescribe(s, m, slide);
    s.step();
  }
  double fs = 0, fn = 0;
  for (int q = 0; q < 3; ++q) {
    fs += s.state().sp_fs[q];  // x plane (SolverState::sp_fs)
    fn += s.state().sp_fn[q];
  }
  EXPECT_NEAR(std::abs(fs) / (fn * std::tan(kConcrete.friction_deg * M_PI / 180)), 1.0, 1e-6);
}
