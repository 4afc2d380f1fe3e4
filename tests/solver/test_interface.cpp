// Two bonded blocks (tetrahedra sharing a face) under prescribed rigid motions: pulled apart the
// virtual surface breaks at T A (Eq. 16, 1); pressed together and sheared it slips at
// C A + F_n tan(phi) (Eq. 16, 2), within 1 %; pulled apart at a strain rate with the
// rate-dependent strength on, it breaks at T A DIF(rate) (material/dynamic_increase.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "material/dynamic_increase.hpp"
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

TEST(VirtualSurface, PulledApartFastBreaksAtTATimesTheRateFactor) {
  // The blocks' centroids lie a / 4 on either side of the face, a / 2 apart: moving apart at
  // +-w they strain the face at 4 w / a. At 1 / s and 10 / s the face breaks at T A DIF.
  // Rigid blocks put all the opening into the stiff springs, which reach the strength in
  // t_f = (T A DIF / 3 kn) / 2 w; the step (t_f / 4000) and the running mean's time (t_f / 50)
  // are scaled to it, so that the force rises by 1/4000 of the strength a step and the mean
  // rate has settled long before.
  const double fc = 2.0 * kConcrete.cohesion * std::cos(kConcrete.friction_deg * M_PI / 180.0) /
                    (1.0 - std::sin(kConcrete.friction_deg * M_PI / 180.0));
  const TensileDif dif = TensileDif::for_strength(fc);
  for (double rate : {1.0, 10.0}) {
    Model m = two_blocks();
    const double a = 0.01, w = rate * a / 4;
    const double F = kConcrete.tension * m.vs_area[0] * dif(rate), t_f = F / 3 / m.vs_kn[0] / (2 * w);
    RunParams p;
    p.beta = 0;
    p.plastic = false;
    p.rate_tension = true;
    p.rate_every = 1;
    p.rate_time = t_f / 50;
    {
      Solver probe(m, p);
      p.dt = std::min(probe.dt(), t_f / 4000);
    }
    Solver s(m, p);
    const double va[3] = {0, 0, w};
    double peak = 0, eps_before = 0;
    for (int k = 0; k < 8000 && !s.state().sp_broken[0]; ++k) {
      prescribe(s, m, va);
      eps_before = s.state().face_eps[0];
      s.step();
      double tension = 0;
      for (int q = 0; q < 3; ++q) tension -= s.state().sp_fn[q];
      peak = std::max(peak, tension);
    }
    ASSERT_TRUE(s.state().sp_broken[0]) << "rate " << rate;
    EXPECT_NEAR(peak / F, 1.0, 0.01) << "rate " << rate << " /s: peak " << peak << " N, T A DIF " << F << " N";
    // The mean rate is the rate of the face's strain, which the springs' pull between the
    // prescriptions keeps a little below the nominal 4 w / a (by 1.2 % at 1 / s).
    const double actual = (s.state().face_eps[0] - eps_before) / s.dt();
    EXPECT_NEAR(s.state().face_rate[0], actual, 1e-3 * actual) << "the face's mean strain rate";
    EXPECT_NEAR(actual, rate, 0.02 * rate);
  }
}

TEST(VirtualSurface, SymmetryFacePulledFastBreaksAtTATimesTheRateFactor) {
  // One block on the quarter's planes x = 0 and y = 0, moving away from x = 0 at w: its face
  // there opens against its mirror image (by 2 w t) at a strain rate w / c_x (c_x = a / 4, its
  // centroid's distance to the plane). Step and mean time scaled as above.
  TetMesh mesh;
  const double a = 0.01;
  mesh.nodes = {0, 0, 0, a, 0, 0, 0, a, 0, 0, 0, a};
  mesh.tets = {0, 1, 2, 3};
  mesh.tet_part = {0};
  ModelParams mp;
  mp.quarter = true;
  const Model m = build_model(mesh, kConcrete, kSteel, mp);
  std::size_t fx = m.num_sym();
  for (std::size_t f = 0; f < m.num_sym(); ++f)
    if (m.sym_axis[f] == 0) fx = f;
  ASSERT_LT(fx, m.num_sym());
  const double fc = 2.0 * kConcrete.cohesion * std::cos(kConcrete.friction_deg * M_PI / 180.0) /
                    (1.0 - std::sin(kConcrete.friction_deg * M_PI / 180.0));
  const double rate = 10.0, w = rate * a / 4;
  const double F = kConcrete.tension * m.sym_area[fx] * TensileDif::for_strength(fc)(rate);
  const double t_f = F / 3 / m.sym_kn[fx] / (2 * w);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.rate_tension = true;
  p.rate_every = 1;
  p.rate_time = t_f / 50;
  {
    Solver probe(m, p);
    p.dt = std::min(probe.dt(), t_f / 4000);
  }
  Solver s(m, p);
  double peak = 0;
  for (int k = 0; k < 8000 && !s.state().sym_broken[3 * fx]; ++k) {
    for (int q = 0; q < 4; ++q) {
      s.state().v[3 * q] = w;
      s.state().v[3 * q + 1] = s.state().v[3 * q + 2] = 0;
    }
    s.step();
    double tension = 0;
    for (int q = 0; q < 3; ++q) tension -= s.state().sym_fn[3 * fx + q];
    peak = std::max(peak, tension);
  }
  ASSERT_TRUE(s.state().sym_broken[3 * fx]);
  EXPECT_NEAR(peak / F, 1.0, 0.01) << "peak " << peak << " N, T A DIF " << F << " N";
  EXPECT_NEAR(s.state().face_rate[m.num_vs() + fx], rate, 0.01 * rate);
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
