// Fibre-reinforced blocks through the solver: an unloaded block with many random fibres stays
// exactly at rest (the coupling adds no spurious force), and the total energy of an undamped
// impact on a fibre-reinforced block balances the initial kinetic energy (the fibres' kinetic
// energy plus the work done on their springs and rods, pull-out included); and an impact gives
// the same state on any number of threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <vector>

#include "../common/tool_runner.hpp"
#include "frc_fixtures.hpp"
#include "solver/solver.hpp"

using namespace cdem;

namespace {

double max_speed(const std::vector<double>& v) {
  double m = 0;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3)
    m = std::max(m, std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]));
  return m;
}

// A block with 800 random fibres hit by a small steel projectile at velocity (m/s). Table 2's
// bond stiffness with a weak cohesion, so that about half the fibre nodes near the impact pull out.
Model reinforced_impact(const test::ScratchDir& dir, double velocity) {
  TetMesh mesh = test::box_mesh(4, 4, 4, {0, 0, -0.02}, {0.02, 0.02, 0}, Part::Target);
  TetMesh target = mesh;
  test::append(mesh, test::box_mesh(1, 1, 2, {0, 0, 0}, {0.005, 0.005, 0.01}, Part::Projectile));
  ModelParams mp;
  mp.velocity = velocity;
  Model m = build_model(mesh, test::concrete(), test::steel(), mp);
  fiber::FiberMaterial mat;
  mat.bond_cohesion = 1e5;
  const std::string path = dir / "fibers.h5";
  test::write_fiber_file(path, test::random_fibres(target, 800, 0.3e-3, 0.008, 5), mat, test::mesh_target(target));
  m.fibers = build_fiber_model(m, path);
  return m;
}

}  // namespace

TEST(FiberSolver, UnloadedReinforcedBlockStaysAtRest) {
  test::ScratchDir dir("fibsolve-rest");
  TetMesh mesh = test::box_mesh(4, 4, 4, {0, 0, -0.02}, {0.02, 0.02, 0}, Part::Target);
  Model m = build_model(mesh, test::concrete(), test::steel(), ModelParams{});
  const std::string path = dir / "fibers.h5";
  test::write_fiber_file(path, test::random_fibres(mesh, 400, 0.3e-3, 0.008, 3), fiber::FiberMaterial{},
                         test::mesh_target(mesh));
  m.fibers = build_fiber_model(m, path);
  ASSERT_EQ(m.fibers.num_nodes(), 1200u);
  RunParams p;
  p.stop_at_rest = false;
  Solver s(m, p);
  ASSERT_TRUE(s.fibers().active());
  s.fibers().record_bond_forces(true);  // every node's, for the check below
  for (int k = 0; k < 1000; ++k) s.step();
  const FiberCoupling& fc = s.fibers();
  EXPECT_LT(max_speed(s.state().v), 1e-9) << "block nodes";
  EXPECT_LT(max_speed(fc.velocity()), 1e-9) << "fibre nodes";
  double fmax = 0;
  for (std::size_t k = 0; k < fc.num_nodes(); ++k)
    for (int d = 0; d < 3; ++d) fmax = std::max(fmax, std::abs(fc.bond_force(k)[d]));
  for (std::size_t q = 0; q < fc.num_segments(); ++q) fmax = std::max(fmax, std::abs(fc.segment_force(q)));
  EXPECT_EQ(fmax, 0.0) << "spring or rod force in an unloaded block";
  EXPECT_EQ(fc.pulled_out(), 0);
  EXPECT_EQ(fc.broken_segments(), 0);
  EXPECT_EQ(s.energy().fiber, 0.0);
}

TEST(FiberSolver, UndampedReinforcedImpactBalancesEnergy) {
  test::ScratchDir dir("fibsolve-energy");
  // The work on the springs (stored + dissipated, 2.5 % of the initial energy here, more than the
  // tolerance) must enter the balance, not only the fibres' kinetic energy.
  const Model m = reinforced_impact(dir, 20);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  Solver s(m, p);
  const double e0 = s.initial_kinetic();
  double worst = 0, work_max = 0;
  bool touched = false;
  while (s.state().time < 2e-5) {
    s.step();
    const Energy e = s.energy();
    const double total = e.kinetic + e.elastic + e.spring + e.contact + e.fiber;
    worst = std::max(worst, std::abs(total - e0) / e0);
    work_max = std::max(work_max, (e.fiber - s.fibers().kinetic_energy()) / e0);
    touched = touched || s.contact().active() > 0;
  }
  EXPECT_TRUE(touched) << "the projectile never reached the target";
  EXPECT_GT(s.fibers().pulled_out(), 0) << "no fibre pulled out: the dissipation is not tested";
  EXPECT_GT(work_max, 0.02) << "the fibre springs take too little energy for the balance to test them";
  // The work done on the springs and rods is what they store plus what pull-out dissipated.
  const double work = s.energy().fiber - s.fibers().kinetic_energy();
  EXPECT_GT(work - s.fibers().stored_energy(), 0.0);
  EXPECT_LT(worst, 0.01) << "energy drift " << worst;
  RecordProperty("energy_drift", std::to_string(worst));
  RecordProperty("fiber_work_share", std::to_string(work_max));
}

TEST(FiberSolver, ReinforcedImpactIsTheSameForAnyThreadCount) {
  // The reactions of the fibre springs on the blocks are summed per element in the element's
  // fibre nodes' order: in the fibres' block loop where one thread holds all of an element's
  // fibre nodes, else gathered after it (FiberCoupling::forces). Both give the same sums, so the
  // state after an impact is the same, bit for bit, on 1, 2 and 3 threads, and the 2- and
  // 3-thread runs take both ways. The energy budget's work terms are each block's sums (of
  // elements, spring blocks, fibre blocks) added in the blocks' order: the same bits too.
  test::ScratchDir dir("fibsolve-threads");
  const Model m = reinforced_impact(dir, 50);
  RunParams p;
  p.stop_at_rest = false;
  const int threads0 = omp_get_max_threads();
  std::vector<std::vector<double>> u, v, uf, work;
  for (int nt = 1; nt <= 3; ++nt) {
    omp_set_num_threads(nt);
    Solver s(m, p);
    while (s.state().time < 2e-5) s.step();
    if (nt == 1) EXPECT_EQ(s.fibers().gathered_elements(), 0u);
    else EXPECT_GT(s.fibers().gathered_elements(), 0u) << nt << " threads: every element summed in the loop";
    EXPECT_GT(s.fibers().pulled_out(), 0) << "the fibre springs must carry force";
    u.push_back(s.state().u);
    v.push_back(s.state().v);
    uf.push_back(s.fibers().displacement());
    work.push_back(s.state().work);
    EXPECT_NE(s.state().work[Solver::kWorkFiber], 0.0) << "the fibres must do work";
  }
  omp_set_num_threads(threads0);
  for (int k = 1; k < 3; ++k) {
    EXPECT_TRUE(u[k] == u[0]) << k + 1 << " threads: block displacements differ from 1 thread";
    EXPECT_TRUE(v[k] == v[0]) << k + 1 << " threads: block velocities differ from 1 thread";
    EXPECT_TRUE(uf[k] == uf[0]) << k + 1 << " threads: fibre displacements differ from 1 thread";
    EXPECT_TRUE(work[k] == work[0]) << k + 1 << " threads: work terms differ from 1 thread";
  }
}
