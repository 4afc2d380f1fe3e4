// The solver's vectorised passes (elements_elastic, springs_intact in solver.cpp) against the
// scalar law they stand in for (element_kernel, semi_spring_step): a steel block driven into a
// concrete block hard enough to yield, crack, open and close cracks and erode elements, run
// once with the vector passes and once with every element and node pair through the scalar
// kernels (RunParams::scalar_kernels). The states must agree bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/model.hpp"
#include "solver/solver.hpp"
#include "table1.hpp"
#include "structured_mesh.hpp"

using namespace cdem;
using test::kConcrete;
using test::kSteel;

namespace {

template <class T>
std::int64_t count_if_eq(const std::vector<T>& a, T v) {
  return std::count(a.begin(), a.end(), v);
}

// A 30 mm concrete block (6 x 6 x 6 cells) and a 10 mm steel cube on it at velocity (m/s) into
// it, the full model (no symmetry planes).
Model steel_on_concrete(double velocity) {
  TetMesh mesh = test::box_mesh(6, 6, 6, {0, 0, -0.03}, {0.03, 0.03, 0}, Part::Target);
  test::append(mesh, test::box_mesh(2, 2, 2, {0.0, 0.0, 0}, {0.01, 0.01, 0.01}, Part::Projectile));
  ModelParams mp;
  mp.velocity = velocity;
  mp.quarter = false;
  return build_model(mesh, kConcrete, kSteel, mp);
}
// Bit for bit (EXPECT_EQ on the vectors: exact equality of every double): the nodes' motion and
// every node pair's state.
void expect_same_motion_and_springs(const SolverState& a, const SolverState& b) {
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.sp_fn, b.sp_fn);
  EXPECT_EQ(a.sp_fs, b.sp_fs);
  EXPECT_EQ(a.sp_dn, b.sp_dn);
  EXPECT_EQ(a.sp_ds, b.sp_ds);
  EXPECT_EQ(a.sp_broken, b.sp_broken);
}
}  // namespace

TEST(VectorKernels, BitIdenticalToTheScalarLaw) {
  Model m = steel_on_concrete(800);
  RunParams pv;
  pv.stop_at_rest = false;
  pv.rigid_projectile = true;  // a deformable steel cube this fast inverts its elements
  RunParams ps = pv;
  ps.scalar_kernels = true;
  Solver sv(m, pv), ss(m, ps);
  std::int64_t max_closed = 0, max_slipping = 0;
  const double tan_phi = std::tan(m.concrete.friction_deg * M_PI / 180.0);
  for (int k = 0; k < 3000; ++k) {
    sv.step();
    ss.step();
    const SolverState& a = sv.state();
    std::int64_t closed = 0, slipping = 0;
    const std::size_t npr = a.sp_broken.size();
    for (std::size_t p = 0; p < npr; ++p) {
      if (!(a.sp_broken[p] == 1 && a.sp_dn[p] < 0)) continue;
      ++closed;
      // Slipping: the shear force held at the friction limit tan phi F_n.
      const double fs = std::hypot(a.sp_fs[p], a.sp_fs[npr + p], a.sp_fs[2 * npr + p]);
      slipping += a.sp_fn[p] > 0 && fs >= a.sp_fn[p] * tan_phi * (1 - 1e-12);
    }
    max_closed = std::max(max_closed, closed);
    max_slipping = std::max(max_slipping, slipping);
  }
  const SolverState& a = sv.state();
  const SolverState& b = ss.state();
  // The run went through every path: yielding and eroded elements, broken pairs open, closed
  // and separated for good (else the comparison would prove little).
  std::int64_t yielded = 0;
  for (std::size_t e = 0; e < a.mc.size() / 4; ++e) yielded += a.mc[4 * e + 2] > 0;
  EXPECT_GT(yielded, 0);
  EXPECT_GT(count_if_eq<std::uint8_t>(a.alive, 0), 0) << "no element eroded";
  EXPECT_GT(count_if_eq<std::uint8_t>(a.sp_broken, 1), 0) << "no broken pair";
  EXPECT_GT(count_if_eq<std::uint8_t>(a.sp_broken, 2), 0) << "no pair separated for good";
  EXPECT_GT(max_closed, 0) << "no closed crack";
  EXPECT_GT(max_slipping, 0) << "no closed crack slipping";
  // The counts of the scalar paths (Solver::scalar_counts): the vector run took them (this run
  // yields everywhere), and less often than the scalar run, which sends every alive element and
  // every node pair through them: each pair once a step, each element at most once.
  const std::int64_t nce = static_cast<std::int64_t>(m.num_concrete_elems);
  EXPECT_GT(sv.scalar_counts()[0], 0);
  EXPECT_GT(sv.scalar_counts()[1], 0);
  EXPECT_LT(sv.scalar_counts()[0], ss.scalar_counts()[0]);
  EXPECT_LT(sv.scalar_counts()[1], ss.scalar_counts()[1]);
  EXPECT_LE(ss.scalar_counts()[0], 3000 * nce);
  EXPECT_GT(ss.scalar_counts()[0], 3000 * (nce - count_if_eq<std::uint8_t>(a.alive, 0)));
  EXPECT_EQ(ss.scalar_counts()[1], 3000 * static_cast<std::int64_t>(a.sp_broken.size()));
  // Bit for bit, and the elements' state too.
  expect_same_motion_and_springs(a, b);
  EXPECT_EQ(a.sig, b.sig);
  EXPECT_EQ(a.mc, b.mc);
  EXPECT_EQ(a.alive, b.alive);
}

// A block of the spring loop (128 surfaces, 384 node pairs) whose only broken pairs are separated
// for good (flag 2: an eroded neighbour's, or an open crack gone too far) and none broken but
// paired (flag 1): springs_intact takes such a block in its copy for blocks with broken pairs,
// not in the one for blocks without (where the flags read as 0 and a separated pair would pull
// again). The nodes move at random, so every pair's increment is non-zero.
TEST(VectorKernels, BlockWithOnlySeparatedPairsIsTheScalarLaw) {
  Model m = steel_on_concrete(0);
  RunParams pv;
  pv.stop_at_rest = false;
  RunParams ps = pv;
  ps.scalar_kernels = true;
  Solver sv(m, pv), ss(m, ps);
  ASSERT_GT(m.num_vs(), 2u * 128u) << "the test needs a second block of surfaces";
  unsigned seed = 12345;
  auto rnd = [&seed] {  // a fixed LCG: the same velocities in both solvers
    seed = seed * 1103515245u + 12345u;
    return (static_cast<double>((seed >> 8) & 0xFFFF) / 65535.0 - 0.5) * 2.0;  // m/s
  };
  std::vector<double> v0(sv.state().v.size());
  for (double& x : v0) x = rnd();
  const std::size_t npr = sv.state().sp_broken.size();
  for (Solver* s : {&sv, &ss}) {
    SolverState& st = s->state();
    st.v = v0;
    for (std::size_t p : {1u, 7u, 200u, 383u, 390u}) {  // four in block 0, one in block 1
      st.sp_broken[p] = 2;
      st.sp_fn[p] = 0.0;
      for (int i = 0; i < 3; ++i) st.sp_fs[i * npr + p] = 0.0;
    }
  }
  for (std::size_t p = 0; p < 2 * 384; ++p) ASSERT_NE(sv.state().sp_broken[p], 1) << "no pair of blocks 0-1 paired-broken";
  for (int k = 0; k < 5; ++k) {
    sv.step();
    ss.step();
  }
  const SolverState& a = sv.state();
  const SolverState& b = ss.state();
  EXPECT_EQ(a.sp_broken[1], 2);
  EXPECT_EQ(a.sp_fn[1], 0.0) << "a separated pair carries nothing";
  expect_same_motion_and_springs(a, b);
}
