// A single fibre in a concrete block, driven out through the solver (cdem-build's model, the
// time-step loop, the fibre nodes' own integration): the pull-out force peaks at the bond
// capacity C pi D L (Eq. 25, 26) and then carries the friction term mu p A only (Eq. 27); a
// fibre held by a strong bond breaks its segment at sigma_t pi D^2 / 4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../common/tool_runner.hpp"
#include "frc_fixtures.hpp"
#include "solver/solver.hpp"

using namespace cdem;

namespace {

const double kD = 0.5e-3, kL = 0.02;  // Table 2 fibre
const double kDrive = 1.0;  // m/s: 0.5 mm of slip in 500 us, slow against the fibre's and block's periods

// The 30 mm quarter block (2 x 2 x 2 cubes of 15 mm), the fibre along x through it: nodes at
// x = 4, 14, 24 mm.
struct PullOutCase {
  Model model;
  explicit PullOutCase(const fiber::FiberMaterial& mat, const std::string& dir) {
    TetMesh mesh = test::box_mesh(2, 2, 2, {0, 0, -0.03}, {0.03, 0.03, 0}, Part::Target);
    model = build_model(mesh, test::concrete(), test::steel(), ModelParams{});
    const double a[3] = {0.004, 0.013, -0.017}, b[3] = {0.024, 0.013, -0.017};
    const std::string path = dir + "/fibers.h5";
    test::write_fiber_file(path, test::single_fibre(a, b, 2, kD), mat, test::mesh_target(mesh));
    model.fibers = build_fiber_model(model, path);
  }
};

RunParams elastic_run() {
  RunParams p;
  p.plastic = false;    // the law under test is the fibre's, not the concrete's
  p.breakable = false;
  p.stop_at_rest = false;
  return p;
}

// Total axial force F_n of the bond springs (on the fibre, along its axis +x), N; without the
// viscous damping force, which is not part of Eq. 24-27.
double bond_total(const FiberCoupling& fc) {
  double t = 0;
  for (std::size_t k = 0; k < fc.num_nodes(); ++k) t += fc.bond(k).fn;
  return t;
}

}  // namespace

TEST(FiberSolver, PullOutPeaksAtBondCapacityThenCarriesFriction) {
  test::ScratchDir dir("fibsolve-pullout");
  fiber::FiberMaterial mat;  // Table 2
  mat.E = 1e13;  // a near-rigid fibre: all its nodes slip together, so their peaks coincide
  mat.tensile_strength = 1e12;  // and one that does not break (Table 2's breaks at 158.7 N)
  PullOutCase c(mat, dir.path.string());
  ASSERT_EQ(c.model.fibers.num_nodes(), 3u);
  Solver s(c.model, elastic_run());
  // Drive the end node at x = 4 mm towards the symmetry plane x = 0, which holds the block.
  const double vel[3] = {-kDrive, 0, 0};
  s.fibers().drive(0, vel);
  const double cap = mat.bond_cohesion * M_PI * kD * kL;  // C pi D L = 314.16 N
  ASSERT_NEAR(cap, 314.159, 1e-3);
  const FiberCoupling& fc = s.fibers();
  double peak = 0, slip_at_peak = 0, worst_excess = 0, after_max = 0;
  int after_steps = 0;
  while (s.state().time * kDrive < 0.8e-3) {  // 0.8 mm of slip
    s.step();
    const double t = bond_total(fc);
    if (t > peak) {
      peak = t;
      slip_at_peak = -fc.displacement()[0];
    }
    // Every node carries at most its capacity (C_bar + mu max(0, -sigma_m)) A_bar (Eq. 25), with
    // C_bar = 0 once pulled out: the friction term only (Eq. 27).
    const Model& m = c.model;
    double fric = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double* sg = &s.state().sig[6 * m.fibers.elem[k]];
      const double p = std::max(0.0, -(sg[0] + sg[1] + sg[2]) / 3.0);
      const double fk = mat.bond_friction * p * m.fibers.area[k];
      fric += fk;
      const double capk = fc.bond(k).cohesion * m.fibers.area[k] + fk;
      worst_excess = std::max(worst_excess, std::abs(fc.bond(k).fn) - capk);
      EXPECT_EQ(fc.bond(k).cohesion, fc.bond(k).pulled_out ? 0.0 : mat.bond_cohesion);
    }
    if (fc.pulled_out() == 3) {
      after_max = std::max(after_max, std::abs(t) - fric);
      ++after_steps;
    }
  }
  EXPECT_NEAR(peak, cap, 0.02 * cap) << "peak pull-out force";
  EXPECT_NEAR(slip_at_peak, mat.bond_cohesion / mat.bond_stiffness, 0.05e-3) << "slip at the peak (C / k_n)";
  EXPECT_EQ(fc.pulled_out(), 3);
  ASSERT_GT(after_steps, 100) << "the fibre did not pull out";
  EXPECT_LE(worst_excess, 1e-9) << "a node carried more than its capacity";
  EXPECT_LE(after_max, 1e-6 * cap);
  EXPECT_EQ(fc.broken_segments(), 0);
  RecordProperty("peak_N", std::to_string(peak));
  RecordProperty("slip_at_peak_m", std::to_string(slip_at_peak));
}

TEST(FiberSolver, SegmentBreaksAtTensileStrengthTimesArea) {
  test::ScratchDir dir("fibsolve-break");
  fiber::FiberMaterial mat;  // Table 2: sigma_t 808 MPa, E 100 GPa
  mat.bond_cohesion = 1e9;   // no pull-out: the rod must break first
  PullOutCase c(mat, dir.path.string());
  Solver s(c.model, elastic_run());
  const double vel[3] = {-kDrive, 0, 0};
  s.fibers().drive(0, vel);
  const FiberCoupling& fc = s.fibers();
  const double af = M_PI * kD * kD / 4, nbreak = mat.tensile_strength * af;  // 158.65 N
  ASSERT_NEAR(nbreak, 158.65, 0.01);
  double nmax = 0, drive_at_break = -1;
  for (int k = 0; k < 200000 && !fc.segment_broken(0); ++k) {
    s.step();
    if (!fc.segment_broken(0)) nmax = std::max(nmax, fc.segment_force(0));
    else drive_at_break = -fc.displacement()[0];
  }
  ASSERT_TRUE(fc.segment_broken(0)) << "the driven segment never broke";
  EXPECT_LE(nmax, nbreak);
  EXPECT_GE(nmax, 0.98 * nbreak) << "largest force carried before breaking";
  // Quasi-static: the springs of the two held nodes (K_1 of L_bar = l, K_2 of l/2) carry the
  // breaking force, node 2 lagging node 1 by the far segment's stretch K_2 s_2 / k, and the
  // driven node leading node 1 by the driven segment's stretch N / k (k = E A_f / l).
  const double k = mat.E * af / (kL / 2);
  const double k1 = mat.bond_stiffness * M_PI * kD * kL / 2, k2 = k1 / 2;
  const double s1 = nbreak / (k1 + k2 / (1 + k2 / k));
  const double expect = s1 + nbreak / k;  // 0.426 mm
  EXPECT_NEAR(drive_at_break, expect, 0.01 * expect);
  RecordProperty("max_segment_force_N", std::to_string(nmax));
  RecordProperty("drive_at_break_m", std::to_string(drive_at_break));
  for (int k = 0; k < 2000; ++k) s.step();
  EXPECT_TRUE(fc.segment_broken(0));
  EXPECT_FALSE(fc.segment_broken(1)) << "the far segment carries a third of the force";
  EXPECT_EQ(fc.segment_force(0), 0.0) << "a broken segment carries nothing";
  EXPECT_EQ(fc.broken_segments(), 1);
  EXPECT_EQ(fc.pulled_out(), 0);
}

// Erosion removes the concrete around a fibre node: the node is released, its insertion springs
// drop to zero and hand nothing to the eroded element's nodes; the other nodes keep their bond.
TEST(FiberSolver, ErodedInsertionElementReleasesItsFibreNode) {
  test::ScratchDir dir("fibsolve-release");
  fiber::FiberMaterial mat;  // Table 2
  PullOutCase c(mat, dir.path.string());
  const Model& m = c.model;
  FiberCoupling fc;
  fc.setup(m, 0.0);
  fc.record_bond_forces(true);  // node 0's, for the check below
  const std::size_t nn = m.num_nodes(), ne = m.num_elems();
  std::vector<double> u(3 * nn, 0.0), v(3 * nn, 0.0), sig(6 * ne, 0.0), f(3 * nn, 0.0);
  std::vector<std::uint8_t> alive(ne, 1);
  const double dt = 1e-8, vel[3] = {-kDrive, 0, 0};
  fc.drive(0, vel);
  fc.drive(2, vel);
  for (int k = 0; k < 20; ++k) {  // 0.2 um of slip: elastic, far below C / k_n = 0.5 mm
    std::fill(f.begin(), f.end(), 0.0);
    fc.forces(u.data(), v.data(), sig.data(), alive.data(), dt, f.data());  // and advances the fibre nodes
  }
  ASSERT_GT(std::abs(fc.bond(0).fn), 0.0);
  ASSERT_EQ(fc.released(), 0);
  const std::int32_t e0 = m.fibers.elem[0], e2 = m.fibers.elem[2];
  ASSERT_NE(e0, e2) << "the test needs the fibre's ends in different elements";
  const double fn2 = fc.bond(2).fn;
  const std::int64_t in_e0 = std::count(m.fibers.elem.begin(), m.fibers.elem.end(), e0);
  alive[e0] = 0;
  std::fill(f.begin(), f.end(), 0.0);
  fc.forces(u.data(), v.data(), sig.data(), alive.data(), dt, f.data());
  EXPECT_EQ(fc.released(), in_e0);
  EXPECT_EQ(fc.bond(0).fn, 0.0);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(fc.bond_force(0)[d], 0.0);
  for (int r = 0; r < 12; ++r) EXPECT_EQ(f[12 * e0 + r], 0.0) << "a reaction on the eroded element";
  EXPECT_NE(fc.bond(2).fn, 0.0);
  EXPECT_LT(std::abs(fc.bond(2).fn), std::abs(fn2) * 1.2) << "the other end keeps its own bond";
  EXPECT_EQ(fc.pulled_out(), 0) << "a release is not a pull-out";
  // For good: the element's nodes moving again does not reload the released node.
  alive[e0] = 1;
  fc.forces(u.data(), v.data(), sig.data(), alive.data(), dt, f.data());
  EXPECT_EQ(fc.bond(0).fn, 0.0);
  EXPECT_EQ(fc.released(), in_e0);
}
