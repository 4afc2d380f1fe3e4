// The threads' parts of the step (solver/ownership.hpp): every element block, spring block, node
// and degree of freedom belongs to exactly one thread, the parts follow the elements, and where an
// item is computed never changes what it computes: a plastic, breaking impact ends in the same
// state, bit for bit, on 1 to 4 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "model/model.hpp"
#include "solver/ownership.hpp"
#include "solver/solver.hpp"
#include "structured_mesh.hpp"
#include "table1.hpp"

using namespace cdem;

namespace {

// Bounds start at 0, end at n and never decrease.
void expect_partition(const std::vector<std::int64_t>& b, int nt, std::int64_t n, const char* what) {
  ASSERT_EQ(b.size(), static_cast<std::size_t>(nt + 1)) << what;
  EXPECT_EQ(b.front(), 0) << what;
  EXPECT_EQ(b.back(), n) << what;
  for (int t = 0; t < nt; ++t) EXPECT_LE(b[t], b[t + 1]) << what << " thread " << t;
}

}  // namespace

TEST(Ownership, EveryItemHasOneThreadAndThePartsFollowTheElements) {
  // 1000 elements in blocks of 64, 2300 surfaces (blocks of 128) whose side a climbs through them
  // unevenly, 4000 concrete block nodes and 37 projectile nodes.
  const std::int64_t nce = 1000, nvs = 2300, nn = 4 * nce + 37;
  std::vector<std::int32_t> vs(2 * nvs);
  for (std::int64_t s = 0; s < nvs; ++s) {
    vs[2 * s] = static_cast<std::int32_t>((s * s / nvs) * nce / nvs);  // side a, non-decreasing
    vs[2 * s + 1] = static_cast<std::int32_t>(nce - 1);
  }
  const std::int64_t neb = (nce + 63) / 64, nsb = (nvs + 127) / 128;
  for (int nt = 1; nt <= 20; ++nt) {  // up to more threads than element blocks
    const Ownership o = own_by_elements(nt, nce, 64, vs.data(), 2, nvs, 128, nn);
    EXPECT_EQ(o.nt, nt);
    expect_partition(o.elem_block, nt, neb, "element blocks");
    expect_partition(o.spring_block, nt, nsb, "spring blocks");
    expect_partition(o.node, nt, 4 * nce, "nodes");
    expect_partition(o.dof, nt, 12 * nce, "degrees of freedom");
    EXPECT_EQ(o.rest_dof_begin, 12 * nce);  // the projectile's nodes: thread 0's
    EXPECT_EQ(o.rest_dof_end, 3 * nn);
    for (int t = 0; t < nt; ++t) {
      // As schedule(static) deals the element blocks.
      EXPECT_EQ(o.elem_block[t + 1] - o.elem_block[t], neb / nt + (t < neb % nt ? 1 : 0)) << nt << " threads";
      if (t == 0) continue;
      const std::int64_t e = std::min(nce, o.elem_block[t] * 64);  // thread t's first element
      EXPECT_EQ(o.node[t], 4 * e);
      EXPECT_EQ(o.dof[t], 12 * e);
      // Its first spring block is the first whose first surface's side a is one of its elements.
      const std::int64_t b = o.spring_block[t];
      if (b < nsb) EXPECT_GE(vs[2 * 128 * b], e) << nt << " threads, thread " << t;
      if (b > 0) EXPECT_LT(vs[2 * 128 * (b - 1)], e) << nt << " threads, thread " << t;
    }
  }
}

TEST(Ownership, ItemsInAnyOrderGoToTheirElementsThreadInTheirOrder) {
  // 500 items (symmetry faces) whose elements jump about among 1000.
  const std::int64_t nce = 1000, n = 500;
  std::vector<std::int32_t> elem(n);
  for (std::int64_t i = 0; i < n; ++i) elem[i] = static_cast<std::int32_t>((i * 7919) % nce);
  std::vector<std::int32_t> vs(2, 0);
  for (int nt = 1; nt <= 20; ++nt) {
    const Ownership o = own_by_elements(nt, nce, 64, vs.data(), 2, 1, 128, 4 * nce);
    const OwnedItems r = items_of_elements(o, nce, 64, elem.data(), n);
    expect_partition(r.start, nt, n, "items");
    std::vector<int> seen(n, 0);
    for (int t = 0; t < nt; ++t)
      for (std::int64_t j = r.start[t]; j < r.start[t + 1]; ++j) {
        const std::int32_t i = r.list[j];
        ++seen[i];
        EXPECT_GE(4 * elem[i], o.node[t]) << "item " << i << " not on its element's thread";
        EXPECT_LT(4 * elem[i], o.node[t + 1]) << "item " << i << " not on its element's thread";
        if (j > r.start[t]) EXPECT_LT(r.list[j - 1], i) << "thread " << t << "'s items out of their order";
      }
    for (std::int64_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "item " << i;
  }
}

namespace {

// The end state of a plastic, breaking impact: enough elements for several blocks per thread, a
// projectile fast enough to yield and break.
struct ImpactState {
  std::vector<double> u, v, sig, sym, work;
  std::vector<std::uint8_t> broken;
  std::int64_t broken_springs = 0;
};

ImpactState run_impact(int nt, const RunParams& p) {
  TetMesh mesh = test::box_mesh(8, 8, 6, {0, 0, -0.03}, {0.04, 0.04, 0}, Part::Target);
  test::append(mesh, test::box_mesh(2, 2, 3, {0.0, 0.0, 0}, {0.006, 0.006, 0.012}, Part::Projectile));
  ModelParams mp;
  mp.velocity = 600;  // a quarter model: symmetry faces on x = 0 and y = 0
  Model m = build_model(mesh, test::kConcrete, test::kSteel, mp);
  EXPECT_GT(m.num_concrete_elems, 4u * 64u) << "too few element blocks for 4 threads";
  EXPECT_GT(m.num_sym(), 0u);
  const int threads0 = omp_get_max_threads();
  omp_set_num_threads(nt);
  Solver s(m, p);
  while (s.state().time < 1.5e-5) s.step();
  omp_set_num_threads(threads0);
  return {s.state().u, s.state().v, s.state().sig, s.state().sym_fn, s.state().work, s.state().sp_broken,
          s.broken_springs()};
}

void expect_same(const ImpactState& a, const ImpactState& b, const std::string& what) {
  EXPECT_TRUE(a.u == b.u) << what << ": displacements differ";
  EXPECT_TRUE(a.v == b.v) << what << ": velocities differ";
  EXPECT_TRUE(a.sig == b.sig) << what << ": stresses differ";
  EXPECT_TRUE(a.broken == b.broken) << what << ": broken springs differ";
  EXPECT_TRUE(a.sym == b.sym) << what << ": symmetry forces differ";
  // The energy budget's terms too: each block's work summed in the blocks' order, not per thread.
  EXPECT_TRUE(a.work == b.work) << what << ": work terms differ";
}

}  // namespace

TEST(Ownership, PlasticBreakingImpactIsTheSameForAnyThreadCount) {
  RunParams p;
  p.stop_at_rest = false;
  const ImpactState one = run_impact(1, p);
  EXPECT_GT(one.broken_springs, 0) << "the impact must break springs";
  for (int nt = 2; nt <= 4; ++nt) expect_same(run_impact(nt, p), one, std::to_string(nt) + " threads against 1");
}

// The shares of each phase follow the threads' speed (solver/balance.hpp), so they differ from run
// to run: no share may change a result. New random shares every step, some of them empty, on 2 and
// 3 threads: the same state as 1 thread and as the equal shares.
TEST(Ownership, PlasticBreakingImpactIsTheSameForAnyShares) {
  RunParams p;
  p.stop_at_rest = false;
  p.balance = false;
  const ImpactState one = run_impact(1, p);
  EXPECT_GT(one.broken_springs, 0) << "the impact must break springs";
  for (int nt = 2; nt <= 3; ++nt) {
    RunParams pr = p;
    pr.test_share_seed = 12345 + nt;
    expect_same(run_impact(nt, pr), one, std::to_string(nt) + " threads, random shares, against 1 thread");
  }
}
