// The spring loop's gather (solver/spring_gather.hpp): the scalar loop against the closed form of
// one face, and the AVX2 copy against the scalar loop bit for bit on random nodes, normals of any
// orientation, every broken flag and a block whose length is not a multiple of 4; and the gather
// of the pairs' forces per node (its signs, its order, both copies alike).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "solver/spring_gather.hpp"

namespace cdem {
namespace {

constexpr int kB = 96;  // the planes' stride (pairs per block of 32 surfaces)

struct Planes {
  std::vector<double> nrm = std::vector<double>(3 * kB, -7.0), dub = std::vector<double>(3 * kB, -7.0),
                      brk = std::vector<double>(kB, -7.0);
  SpringGatherOut out() { return SpringGatherOut{kB, nrm.data(), dub.data(), brk.data()}; }
};

TEST(SpringGather, OneFaceClosedForm) {
  // a0 = (0,0,0), a1 = (2,0,0), a2 = (0,3,0) after u: the normal is +z; b nodes move by v.
  std::vector<double> x0 = {0, 0, 0, 1, 0, 0, 0, 1, 0, 9, 9, 9, 9, 9, 9, 9, 9, 9, 0, 0, 0};
  std::vector<double> u(x0.size(), 0.0), v(x0.size(), 0.0);
  u[3] = 1;  // a1 at (2, 0, 0)
  u[7] = 2;  // a2 at (0, 3, 0)
  for (int d = 0; d < 3; ++d) {
    v[9 + d] = 1.0 + d;    // b0
    v[12 + d] = -2.0;      // b1
    v[15 + d] = 0.5 * d;   // b2
    v[d] = 0.25;           // a0
  }
  const std::vector<std::uint32_t> g = {0, 9, 3, 12, 6, 15, 3, 6};
  const std::vector<std::uint8_t> sbr = {0, 1, 2};
  Planes p;
  spring_gather(SpringGatherIn{0, 1, 1, g.data(), x0.data(), u.data(), v.data(), sbr.data(), 0.1}, p.out(), false);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p.nrm[k], 0.0);
    EXPECT_EQ(p.nrm[k + kB], 0.0);
    EXPECT_EQ(p.nrm[k + 2 * kB], 1.0);
    EXPECT_EQ(p.brk[k], static_cast<double>(k));
  }
  for (int d = 0; d < 3; ++d) {
    EXPECT_DOUBLE_EQ(p.dub[0 + d * kB], (1.0 + d - 0.25) * 0.1);  // b0 - a0
    EXPECT_DOUBLE_EQ(p.dub[1 + d * kB], (-2.0 - v[3 + d]) * 0.1);  // b1 - a1
    EXPECT_DOUBLE_EQ(p.dub[2 + d * kB], (0.5 * d - v[6 + d]) * 0.1);
  }
}

TEST(SpringGather, VectorCopyIsTheScalarLoopBitForBit) {
  if (!spring_gather_vectorised()) GTEST_SKIP() << "no AVX2 copy on this build or CPU";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int nn = 200, nvs = 70;  // 17 groups of 4 surfaces and a tail of 2
  std::vector<double> x0(3 * nn), u(3 * nn), v(3 * nn);
  for (int i = 0; i < 3 * nn; ++i) {
    x0[i] = 0.01 * i + U(rng);
    u[i] = 1e-4 * U(rng);
    v[i] = 50.0 * U(rng);
  }
  std::uniform_int_distribution<int> node(0, nn - 2);  // offset + 3 < 3 nn: the AVX2 loads stay inside
  std::vector<std::uint32_t> g(8 * nvs);
  std::vector<std::uint8_t> sbr(3 * nvs);
  for (int s = 0; s < nvs; ++s) {
    for (int q = 0; q < 6; ++q) {  // six different nodes
      bool fresh = false;
      while (!fresh) {
        g[8 * s + q] = 3 * node(rng);
        fresh = true;
        for (int r = 0; r < q; ++r) fresh = fresh && g[8 * s + r] != g[8 * s + q];
      }
    }
    const bool along = rng() & 1;  // either orientation of the a-side face
    g[8 * s + 6] = along ? g[8 * s + 2] : g[8 * s + 4];
    g[8 * s + 7] = along ? g[8 * s + 4] : g[8 * s + 2];
    for (int k = 0; k < 3; ++k) sbr[3 * s + k] = static_cast<std::uint8_t>(rng() % 3);
  }
  // One face degenerate (its three a-side nodes at one point): both copies give the zero normal.
  g[8 * 5 + 6] = g[8 * 5 + 7] = g[8 * 5];
  for (std::int64_t s0 = 0; s0 < nvs; s0 += 32) {
    const std::int64_t s1 = std::min<std::int64_t>(nvs, s0 + 32);
    const SpringGatherIn in{s0, s1, nvs, g.data(), x0.data(), u.data(), v.data(), sbr.data(), 3.7e-9};
    Planes a, b;
    spring_gather(in, a.out(), false);
    spring_gather(in, b.out(), true);
    EXPECT_EQ(std::memcmp(a.nrm.data(), b.nrm.data(), a.nrm.size() * sizeof(double)), 0) << "block " << s0;
    EXPECT_EQ(std::memcmp(a.dub.data(), b.dub.data(), a.dub.size() * sizeof(double)), 0) << "block " << s0;
    EXPECT_EQ(std::memcmp(a.brk.data(), b.brk.data(), a.brk.size() * sizeof(double)), 0) << "block " << s0;
    const int np = static_cast<int>(3 * (s1 - s0));
    for (int q = 0; q < np; ++q) {  // unit normals (or zero), where the planes were written
      const double l = std::hypot(a.nrm[q], a.nrm[q + kB], a.nrm[q + 2 * kB]);
      if (s0 + q / 3 == 5) EXPECT_EQ(l, 0.0);
      else EXPECT_NEAR(l, 1.0, 1e-14);
    }
  }
}

// From node entries 2 p + side (side 1: b) to the gather's pair indices 3 p and side-a bits.
void split_entries(const std::vector<std::int32_t>& c, std::vector<std::int32_t>& pair_x, std::vector<std::uint8_t>& side_a) {
  pair_x.resize(c.size());
  side_a.assign(c.size() / 3, 0);
  for (std::size_t j = 0; j < c.size(); ++j) {
    pair_x[j] = 3 * (c[j] >> 1);
    if ((c[j] & 1) == 0) side_a[j / 3] |= static_cast<std::uint8_t>(1u << (j % 3));
  }
}

TEST(SpringNodeGather, SignsAndOrderOfTheSum) {
  // Pairs 0, 1, 2 and the zero pair 3. Node 0: side b of pair 0, side a of pair 1, unused slot;
  // node 1: side a of pairs 0 and 2, side b of pair 1.
  const std::vector<double> pf = {1.0, -2.0, 0.5, 4.0, 8.0, -16.0, 1e-20, 3.0, -0.0, 0, 0, 0, 0};
  std::vector<std::int32_t> px;
  std::vector<std::uint8_t> sa;
  split_entries({2 * 0 + 1, 2 * 1 + 0, 2 * 3 + 1, 2 * 0 + 0, 2 * 1 + 1, 2 * 2 + 0}, px, sa);
  ASSERT_EQ(sa[0], 0b010);
  ASSERT_EQ(sa[1], 0b101);
  for (const bool vec : {false, true}) {
    std::vector<double> f = {10.0, 20.0, 30.0, 0.0, 0.0, 0.0};
    spring_node_gather(0, 2, px.data(), sa.data(), pf.data(), f.data(), vec);
    EXPECT_EQ(f[0], 10.0 + (1.0 - 4.0));
    EXPECT_EQ(f[1], 20.0 + (-2.0 - 8.0));
    EXPECT_EQ(f[2], 30.0 + (0.5 + 16.0));
    EXPECT_EQ(f[3], (-1.0 + 4.0) - 1e-20);
    EXPECT_EQ(f[4], (2.0 + 8.0) - 3.0);
    EXPECT_EQ(f[5], -0.5 - 16.0 + 0.0);
  }
}

TEST(SpringNodeGather, VectorCopyIsTheScalarLoopBitForBit) {
  if (!spring_gather_vectorised()) GTEST_SKIP() << "no AVX2 copy on this build or CPU";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int npairs = 300, nn = 500;
  std::vector<double> pf(3 * (npairs + 1) + 1, 0.0);  // the layout of Solver::sp_force_
  for (int p = 0; p < npairs; ++p)
    for (int d = 0; d < 3; ++d) pf[3 * p + d] = std::ldexp(U(rng), static_cast<int>(rng() % 40) - 20);
  pf[3 * 7] = -0.0;  // a signed zero
  std::vector<std::int32_t> c(3 * nn);
  for (auto& x : c) x = static_cast<std::int32_t>(rng() % (2 * (npairs + 1)));
  std::vector<std::int32_t> px;
  std::vector<std::uint8_t> sa;
  split_entries(c, px, sa);
  std::vector<double> fa(3 * nn), fb;
  for (auto& x : fa) x = U(rng);
  fb = fa;
  spring_node_gather(0, nn, px.data(), sa.data(), pf.data(), fa.data(), false);
  spring_node_gather(0, nn, px.data(), sa.data(), pf.data(), fb.data(), true);
  EXPECT_EQ(std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace cdem
