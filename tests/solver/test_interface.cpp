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
  p.rate_tension = false;  // the static strength (the rate-dependent one: below)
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

namespace {

/// The stress at which a pair loaded from zero at the stress rate E r breaks with the rate-
/// dependent strength (solver/rate_strength.hpp): sigma = E r t reaches T DIF(sigma / (E (t +
/// t_min))), t_min = h / c_p of the smaller block at the face. By bisection on t.
double dynamic_strength(double r, double h) {
  const double fc = 2.0 * kConcrete.cohesion * std::cos(kConcrete.friction_deg * M_PI / 180.0) /
                    (1.0 - std::sin(kConcrete.friction_deg * M_PI / 180.0));
  const TensileDif dif = TensileDif::for_strength(fc);
  const double E = kConcrete.E, cp = std::sqrt(kConcrete.p_modulus() / kConcrete.density), t_min = h / cp;
  double lo = 0, hi = 1;
  for (int it = 0; it < 200; ++it) {
    const double t = 0.5 * (lo + hi);
    (E * r * t < kConcrete.tension * dif(r * t / (t + t_min)) ? lo : hi) = t;
  }
  return E * r * hi;
}

}  // namespace

TEST(VirtualSurface, PulledApartFastBreaksAtTATimesTheRateFactor) {
  // The blocks moving apart at +-w load each pair's tension at kn 2 w from zero: a stress rate
  // over E of r = kn 2 w / (A / 3 E). At r = 1 / s and 10 / s the face breaks at A times the
  // dynamic strength above (the blocks: a = 1 cm corner tets, h = 3 V / A = a). The step
  // (t_f / 4000) is scaled to the time to failure, so that the force rises by 1/4000 of the
  // strength a step, and the strength is updated every step.
  for (double rate : {1.0, 10.0}) {
    Model m = two_blocks();
    const double a3 = m.vs_area[0] / 3, w = rate * a3 * kConcrete.E / (2 * m.vs_kn[0]);
    const double F = m.vs_area[0] * dynamic_strength(rate, 0.01), t_f = F / 3 / m.vs_kn[0] / (2 * w);
    RunParams p;
    p.beta = 0;
    p.plastic = false;
    p.rate_tension = true;
    p.rate_every = 1;
    {
      Solver probe(m, p);
      p.dt = std::min(probe.dt(), t_f / 4000);
    }
    Solver s(m, p);
    const double va[3] = {0, 0, w};
    double peak = 0;
    for (int k = 0; k < 8000 && !s.state().sp_broken[0]; ++k) {
      prescribe(s, m, va);
      s.step();
      double tension = 0;
      for (int q = 0; q < 3; ++q) tension -= s.state().sp_fn[q];
      peak = std::max(peak, tension);
    }
    ASSERT_TRUE(s.state().sp_broken[0]) << "rate " << rate;
    EXPECT_NEAR(peak / F, 1.0, 0.01) << "rate " << rate << " /s: peak " << peak << " N, dynamic strength " << F << " N";
    EXPECT_GT(F, 1.2 * kConcrete.tension * m.vs_area[0]) << "faster than static";
    EXPECT_EQ(s.state().rate_t0[0], 0.0) << "the tension began at the start";
  }
}

TEST(VirtualSurface, SymmetryFacePulledFastBreaksAtTATimesTheRateFactor) {
  // One block on the quarter's planes x = 0 and y = 0, moving away from x = 0 at w: its face
  // there opens against its mirror image by 2 w t, loading each pair at kn 2 w. Step and
  // updates as above.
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
  // The block's height over its face on x = 0 (the triangle (0,0,0), (0,a,0), (0,0,a)): 3 V / A = a.
  const double rate = 10.0, w = rate * m.sym_area[fx] / 3 * kConcrete.E / (2 * m.sym_kn[fx]);
  const double F = m.sym_area[fx] * dynamic_strength(rate, a);
  const double t_f = F / 3 / m.sym_kn[fx] / (2 * w);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.rate_tension = true;
  p.rate_every = 1;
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
  EXPECT_NEAR(peak / F, 1.0, 0.01) << "peak " << peak << " N, dynamic strength " << F << " N";
  EXPECT_EQ(s.state().rate_t0[3 * (m.num_vs() + fx)], 0.0) << "the tension began at the start";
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
