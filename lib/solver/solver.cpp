#include "solver/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/blend.hpp"
#include "core/error.hpp"
#include "solver/element_kernel.hpp"
#include "solver/crushed.hpp"
#include "solver/erosion_bound.hpp"
#include "interface/semi_spring.hpp"
#include "solver/spring_gather.hpp"

namespace cdem {

namespace {

std::string at(const SolverState& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " at t = %.6e s (step %lld)", s.time, static_cast<long long>(s.step));
  return buf;
}

/// Some byte of b[0 .. n) is not zero (8 at a time).
bool any_nonzero(const std::uint8_t* b, std::size_t n) {
  std::uint64_t acc = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, b + i, sizeof w);
    acc |= w;
  }
  for (; i < n; ++i) acc |= b[i];
  return acc != 0;
}

// Four doubles as one value (GCC's vector extension: AVX2 in the avx2 clones, SSE2 pairs in the
// default ones), for the element pass's copies into its planes and the spring
// kernel's work sums.
typedef double v4d __attribute__((vector_size(32)));
typedef long long v4i __attribute__((vector_size(32)));
// (Returned by value: these are inlined into the clones, no call crosses the ABI that GCC's
// -Wpsabi warns about, and the file is built with -Wno-psabi. By reference, the avx2 clone came
// out 74 instructions per element-step longer.)
inline v4d load4(const double* p) {
  v4d r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store4(double* p, v4d x) { std::memcpy(p, &x, sizeof x); }
// Surfaces per block of the spring loop: the block's buffers (24 kB here and 6 kB in springs_intact)
// stay in L1/L2; 64 and 256 measured no faster (bench/changes.md, session 8).
constexpr int kSpringBlock = 128;
constexpr int kB = 3 * kSpringBlock;  // node pairs per block: the stride of the buffers' planes

/// springs_intact's loop; kClosed: the block has broken pairs still paired, which may be closed cracks (the
/// closed-crack branch has a square root and a division per lane, which a block of intact pairs,
/// most of them at the start and away from the impact, would pay for nothing: 1.10 of the time
/// on the intact plain-1080, paired).
template <bool kClosed, bool kBroken>
#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
std::int64_t springs_lanes(
    int np, const double* __restrict nrm, const double* __restrict du, const double* __restrict kc,
    std::int64_t kcs, const double* __restrict brk, double tan_phi, double a_damp, bool breakable,
    double* __restrict fn_, double* __restrict fsx,
    double* __restrict fsy, double* __restrict fsz, double* __restrict dn_, double* __restrict dsx,
    double* __restrict dsy, double* __restrict dsz, double* __restrict slow, double* __restrict fo,
    double* __restrict wsb, double* __restrict wdb) {
  std::int64_t nslow = 0;
  for (int p = 0; p < np; ++p) {
    const double n0 = nrm[p], n1 = nrm[p + kB], n2 = nrm[p + 2 * kB];
    const double u0 = du[p], u1 = du[p + kB], u2 = du[p + 2 * kB];
    const double kn = kc[p], ks = kc[p + kcs], TA = kc[p + 2 * kcs], CA = kc[p + 3 * kcs];
    // kBroken false: no pair of the block is broken (most blocks, away from the impact); br is then
    // 0 in every lane, as its load would give, and the broken pairs' branches fold away.
    const double br = kBroken ? brk[p] : 0.0, lost_far = kc[p + 4 * kcs];
    const bool broken = br != 0.0;
    const double ddn = u0 * n0 + u1 * n1 + u2 * n2;
    const double d0 = u0 - ddn * n0, d1 = u1 - ddn * n1, d2 = u2 - ddn * n2;
    const double fn0 = fn_[p], a0 = fsx[p], a1 = fsy[p], a2 = fsz[p];
    const double fsn = a0 * n0 + a1 * n1 + a2 * n2;
    double f0 = a0 - fsn * n0, f1 = a1 - fsn * n1, f2 = a2 - fsn * n2;
    const double fn = fn0 - kn * ddn;
    f0 -= ks * d0;
    f1 -= ks * d1;
    f2 -= ks * d2;
    const double mag2 = f0 * f0 + f1 * f1 + f2 * f2;
    const double cap = fn * tan_phi + CA;
    // semi_spring_step's tests of Eq. 16, as masks (no branches: the loop vectorises).
    const bool tension = (-fn > 0) & (-fn >= TA);
    const bool inside = (cap > 0) & (mag2 < cap * cap * (1.0 - 1e-10));
    const bool intact_ok = !broken & !(breakable & (tension | !inside));
    // A broken pair that is open (or no longer paired) carries nothing: semi_spring_step only
    // adds the increment to its deformation and zeroes its forces (a closed one is for it).
    const double dn0 = dn_[p], e0 = dsx[p], e1 = dsy[p], e2 = dsz[p];
    const double dnn = dn0 + ddn, e0n = e0 + d0, e1n = e1 + d1, e2n = e2 + d2;
    const bool lost_now = (br == 1.0) & (dnn >= 0) & (dnn * dnn + e0n * e0n + e1n * e1n + e2n * e2n > lost_far * lost_far);
    // A closed crack (broken, still paired, dn < 0) is a real surface in contact: the normal
    // penalty kn (-dn) and Coulomb friction, the shear force scaled back to tan phi F_n where it
    // slips (semi_spring_step's branch, in its operations; sqrt and division are exact in
    // every lane). Late in plain-1080 about 6 000 pairs a step, half of them slipping.
    const bool closed = kClosed & (br == 1.0) & !lost_now & (dnn < 0);
    const double fnc = -kn * dnn, capc = fnc * tan_phi, magc = std::sqrt(mag2);
    const double scale = blend(magc > 0, capc / magc, 0.0);
    const bool slip = magc > capc;
    const double fx = blend(closed, fnc, fn);
    const double h0 = blend(closed & slip, f0 * scale, f0), h1 = blend(closed & slip, f1 * scale, f1),
                 h2 = blend(closed & slip, f2 * scale, f2);
    const bool open = broken & !closed;
    const bool sl = !(intact_ok | open | closed);
    const double kd = kn * ddn;
    const double fd0 = -a_damp * (kd * n0 + ks * d0), fd1 = -a_damp * (kd * n1 + ks * d1),
                 fd2 = -a_damp * (kd * n2 + ks * d2);
    const double fe0 = fx * n0 + h0, fe1 = fx * n1 + h1, fe2 = fx * n2 + h2;
    // slow: 1 for semi_spring_step, 2 for an open pair now separated for good, 0 done.
    slow[p] = blend(sl, 1.0, blend(lost_now, 2.0, 0.0));
    nslow += static_cast<std::int64_t>(sl | lost_now);  // 64-bit: the lanes of the doubles
    fn_[p] = blend(sl, fn0, blend(open, 0.0, fx));
    fsx[p] = blend(sl, a0, blend(open, 0.0, h0));
    fsy[p] = blend(sl, a1, blend(open, 0.0, h1));
    fsz[p] = blend(sl, a2, blend(open, 0.0, h2));
    dn_[p] = blend(sl, dn0, dnn);
    dsx[p] = blend(sl, e0, e0n);
    dsy[p] = blend(sl, e1, e1n);
    dsz[p] = blend(sl, e2, e2n);
    fo[3 * p] = blend(open, 0.0, fe0 + fd0);
    fo[3 * p + 1] = blend(open, 0.0, fe1 + fd1);
    fo[3 * p + 2] = blend(open, 0.0, fe2 + fd2);
    // An open pair's work is exactly +0 in semi_spring_step (fe = +0): adding 0.0 here is the same.
    wsb[p] = blend(sl | open, 0.0, -(fe0 * u0 + fe1 * u1 + fe2 * u2));
    wdb[p] = blend(sl | open, 0.0, -(fd0 * u0 + fd1 * u1 + fd2 * u2));
  }
  return nslow;
}

/// The semi-spring kernel (semi_spring_step) on a block of np node pairs for the usual cases:
/// an intact pair that neither breaks nor slips this step, a broken pair that is open (or
/// separated for good) and so carries nothing, and a closed crack in contact, sticking or
/// slipping. Straight-line code the compiler vectorises
/// across pairs (an AVX-512 clone, 8 lanes, or an AVX2 one, 4, where the CPU has it; no FMA:
/// solver.cpp is built with -ffp-contract=off, so every lane does the scalar kernel's operations
/// in its order and the results are bit-identical to it). The AVX-512 clone pays where the
/// blocks have closed cracks (a square root and a division per lane): from step 150 000 of
/// plain-1080, 72 % of the pairs broken, 0.95 of the AVX2 clone's step time on 1 thread and 0.96 on 2
/// (bench/changes.md, session 17); at the intact start it was no faster (session 15). Any other pair
/// (an intact one breaking or slipping) is flagged in slow[] (1.0) with its state
/// left untouched, for semi_spring_step itself; an open pair that must now be separated from
/// its partner (the block contact takes it over) is flagged 2.0 (the caller sets its broken flag); returns how many are flagged (the caller
/// skips its scan of a block with none). nrm, du: 3 planes of kB (x, y, z of each pair); kc: the
/// pairs' constants (Solver::pair_const_ from the block's first pair), 5 planes kcs apart, kn,
/// ks, T A, C A and the separation distance lost_far; brk: the broken
/// flag (0, 1, 2) as a double;
/// fn, fs (x, y, z planes), dn, ds (x, y, z): the pairs' state (SolverState); fo (x, y, z per
/// pair): the force on b, out (only for pairs not flagged 1); w: the spring and damping work of the pairs
/// done here, added; any_paired_broken: some pair of the block has flag 1 (only then can one be a
/// closed crack, and only then do the lanes have the closed-crack branch); any_broken: some pair
/// of the block is broken (flag 1 or 2; only then do the lanes read the flags: a block of intact
/// pairs, most of the target until the cracks reach it, runs without the broken pairs' branches,
/// 52 of springs_intact's 264 instructions per element-step on plain-1080's intact start,
/// counts.sh). Every array is doubles
/// read with unit stride and every select is a blend (core/blend.hpp): the loop vectorises 4 wide
/// with AVX2 (a byte array in it would make GCC take 32 pairs at once and spill).
__attribute__((target_clones("avx512f", "avx2", "default"))) std::int64_t springs_intact(
    int np, const double* __restrict nrm, const double* __restrict du, const double* __restrict kc,
    std::int64_t kcs, const double* __restrict brk, double tan_phi, double a_damp, bool breakable,
    double* __restrict fn_, double* __restrict fsx,
    double* __restrict fsy, double* __restrict fsz, double* __restrict dn_, double* __restrict dsx,
    double* __restrict dsy, double* __restrict dsz, double* __restrict slow, double* __restrict fo,
    double* __restrict w, bool any_paired_broken, bool any_broken) {
  // No `omp simd`: GCC sizes an omp simd loop for the translation unit's default ISA (2 doubles),
  // not for the AVX2 clone. The work terms go into per-pair buffers and are summed afterwards.
  double wsb[kB], wdb[kB];
  const std::int64_t nslow =
      any_paired_broken
          ? springs_lanes<true, true>(np, nrm, du, kc, kcs, brk, tan_phi, a_damp, breakable, fn_, fsx, fsy, fsz,
                                      dn_, dsx, dsy, dsz, slow, fo, wsb, wdb)
      : any_broken
          ? springs_lanes<false, true>(np, nrm, du, kc, kcs, brk, tan_phi, a_damp, breakable, fn_, fsx, fsy, fsz,
                                       dn_, dsx, dsy, dsz, slow, fo, wsb, wdb)
          : springs_lanes<false, false>(np, nrm, du, kc, kcs, brk, tan_phi, a_damp, breakable, fn_, fsx, fsy,
                                        fsz, dn_, dsx, dsy, dsz, slow, fo, wsb, wdb);
  // The work terms in 4 partial sums (lane p mod 4), combined at the end. One chain in the pairs'
  // order, 384 dependent adds a block, was 10 % of this kernel's time (perf, session 8). The sum
  // regroups, so the history's work terms move in their last bits; no state depends on them.
  // As 4-double values: written as 4 scalar sums, GCC kept 8 scalar chains with shuffles, 76
  // instructions per 16 pairs for 8 vector adds (18 per element-step on plain-1080, counts.sh).
  v4d s4v = {0, 0, 0, 0}, d4v = {0, 0, 0, 0};
  int p = 0;
  for (; p + 4 <= np; p += 4) {
    s4v += load4(wsb + p);
    d4v += load4(wdb + p);
  }
  double s4[4], d4[4];
  store4(s4, s4v);
  store4(d4, d4v);
  for (; p < np; ++p) {
    s4[0] += wsb[p];
    d4[0] += wdb[p];
  }
  w[0] += (s4[0] + s4[1]) + (s4[2] + s4[3]);
  w[1] += (d4[0] + d4[1]) + (d4[2] + d4[3]);
  return nslow;
}

/// Central differences (Eq. 17-19) on n degrees of freedom: v += (f / m - alpha v) dt, u += v dt,
/// with im = 1 / m per degree of freedom. One flat loop the compiler vectorises (AVX2 clone, no
/// FMA: the scalar operations in their order). Returns 1 if a velocity is not finite; the caller
/// locates the node (its u is then not finite either: u + inf dt, u + NaN dt). vmax: raised to
/// the largest |v| (the contact's candidate list needs a bound on how far the nodes move).
/// The test for a non-finite state is on that largest |v|, not on every u (a finite u stays
/// finite under a finite v dt unless it overflows past 1.8e308 m, which would show as an
/// infinite force and velocity a step later): the test per u was 14 of the loop's 54
/// instructions per element-step on plain-1080 (counts.sh).
__attribute__((target_clones("avx2", "default"))) int integrate_dofs(
    std::int64_t n, const double* __restrict im, const double* __restrict f, double dt, double alpha,
    const std::int64_t* __restrict live, double* __restrict v, double* __restrict u, double* __restrict vmax,
    double* __restrict vmax_live) {
  // The largest |v| as the largest bit pattern of |v| (non-negative doubles order as their bits,
  // and above every finite one come +inf, then the NaNs): an integer max the vectoriser takes,
  // where a floating-point one (NaN rules) stops it. The same over the live blocks' degrees of
  // freedom (live: all ones there, 0 elsewhere), for the block contact's list.
  std::int64_t vm = 0, vl = 0;
  for (std::int64_t j = 0; j < n; ++j) {
    const double vj = v[j] + (f[j] * im[j] - alpha * v[j]) * dt;
    v[j] = vj;
    u[j] = u[j] + vj * dt;
    std::int64_t b;
    std::memcpy(&b, &vj, sizeof b);
    b &= std::numeric_limits<std::int64_t>::max();  // |vj|
    vm = b > vm ? b : vm;
    const std::int64_t bl = b & live[j];
    vl = bl > vl ? bl : vl;
  }
  constexpr std::int64_t kInfBits = 0x7FF0000000000000;  // +inf
  if (vm >= kInfBits) return 1;
  double a, al;
  std::memcpy(&a, &vm, sizeof a);
  std::memcpy(&al, &vl, sizeof al);
  *vmax = std::max(*vmax, a);
  *vmax_live = std::max(*vmax_live, al);
  return 0;
}

// Symmetry node pairs between a prefetch of a pair's node data and its use (symmetry_forces).
constexpr std::size_t kSymAhead = 24;

// Elements per block of the element loop (the vectorised pass, then the rest one by one).
constexpr int kElemBlock = 64;

// Elements per lane pass of elements_elastic: its planes (64 x 32 doubles, 16 kB) stay in L1.
constexpr int kElemLanes = 32;

/// r[i][c] -> r[c][i].
inline void transpose4(v4d r[4]) {
  const v4d t0 = __builtin_shuffle(r[0], r[1], v4i{0, 4, 2, 6});  // a0 b0 a2 b2
  const v4d t1 = __builtin_shuffle(r[0], r[1], v4i{1, 5, 3, 7});  // a1 b1 a3 b3
  const v4d t2 = __builtin_shuffle(r[2], r[3], v4i{0, 4, 2, 6});  // c0 d0 c2 d2
  const v4d t3 = __builtin_shuffle(r[2], r[3], v4i{1, 5, 3, 7});  // c1 d1 c3 d3
  r[0] = __builtin_shuffle(t0, t2, v4i{0, 1, 4, 5});
  r[1] = __builtin_shuffle(t1, t3, v4i{0, 1, 4, 5});
  r[2] = __builtin_shuffle(t0, t2, v4i{2, 3, 6, 7});
  r[3] = __builtin_shuffle(t1, t3, v4i{2, 3, 6, 7});
}

/// element_kernel on a block of concrete elements e0 .. e1 - 1 for the usual case: an element
/// alive, not inverted, surely not eroded (erosion_bound.hpp) and whose trial stress
/// mc_surely_elastic clears (elastic with the material law of Eq. 7: no principal stresses
/// needed). The elements' data are first copied into planes (one per component, kElemLanes
/// elements each: x0 + u, v, the erosion pre-check's constants, V0, alive, stress, C and T), then
/// a straight-line pass over the lanes that the compiler vectorises 4 wide (AVX2 clone) or 8 (AVX-512
/// clone) where the CPU has it, with no FMA: each lane does element_kernel's operations in its order, so the results
/// are bit-identical to it), then the forces and stresses are copied back. (Read in place, with a
/// stride of 12, GCC 12 does not vectorise the loop at all.) Any other element is flagged in slow[e - e0] with its stress untouched, for
/// element_kernel itself. mc: the Mohr-Coulomb law (nullptr: linear elastic with ec, as
/// element_kernel). The loop is instantiated for erosion on/off and plastic/elastic (kErode,
/// kPlastic): a loop-invariant `if` in it would stop the vectoriser.
template <bool kErode, bool kPlastic>
#if defined(__GNUC__)
inline __attribute__((always_inline))
#else
inline
#endif
void elements_elastic_lanes(int n, const double* __restrict in, double* __restrict out, double dt,
                            double beta, const MohrCoulomb* mc, const ElasticConsts ec) {
  constexpr int L = kElemLanes;
  // Planes of `in`: 0-11 x0 + u of the 4 nodes, 12-23 v, 24-30 the erosion pre-check's 1 / |e0|^2
  // of the 6 edges and thr (erosion_bound.hpp), 33 V0,
  // 34 alive (1 or 0), 35-40 stress, 41 C, 42 T. Of `out`: 0-11 forces, 12-17 the updated
  // stress, 18 slow (1: dead or inverted; 0.5: the circle of the elastic pre-check
  // cannot tell; 0: done), 19 stress work, 20 damping work, 21 the erosion pre-check cannot tell (1).
  const double tK = kPlastic ? mc->K : ec.K, tG = kPlastic ? mc->G : ec.G;  // the trial's moduli
  const double tan_phi = kPlastic ? mc->tan_phi : 0.0;
  const double N_phi = kPlastic ? mc->N_phi : 1.0, sqrt_N_phi = kPlastic ? mc->sqrt_N_phi : 1.0;
  const double pc_inv_kappa = kPlastic ? mc->pc_inv_kappa : 0.0;
  for (int j = 0; j < n; ++j) {
    double xe[12], ve[12];
    for (int q = 0; q < 12; ++q) {
      xe[q] = in[q * L + j];
      ve[q] = in[(12 + q) * L + j];
    }
    // tet_gradients of the current configuration.
    const double X0 = xe[0], X1 = xe[1], X2 = xe[2];
    const double a[3] = {xe[3] - X0, xe[4] - X1, xe[5] - X2};
    const double b[3] = {xe[6] - X0, xe[7] - X1, xe[8] - X2};
    const double c[3] = {xe[9] - X0, xe[10] - X1, xe[11] - X2};
    const double bxc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
    const double cxa[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
    const double axb[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double det = a[0] * bxc[0] + a[1] * bxc[1] + a[2] * bxc[2];
    const double id = blend(det != 0, 1.0 / det, 0.0);
    double g[4][3];
    for (int i = 0; i < 3; ++i) {
      g[1][i] = bxc[i] * id;
      g[2][i] = cxa[i] * id;
      g[3][i] = axb[i] * id;
      g[0][i] = -(g[1][i] + g[2][i] + g[3][i]);
    }
    const double vol = det / 6.0;
    bool sl = (in[34 * L + j] == 0.0) | !(vol > 1e-6 * in[33 * L + j]);
    bool yield_check = false;  // elastic unless the pre-check below cannot tell
    bool erosion_check = false;  // not eroded unless the pre-check cannot tell
    if constexpr (kErode) {
      // Surely not eroded by the strain along the six edges (erosion_bound.hpp); where that cannot
      // tell, element_kernel runs the exact test (the Green strain of F = Dm Dm0^-1). Computing
      // F and E here for every element was 12 % of the element pass (bench, erosion off).
      double inv0[6];
      for (int q = 0; q < 6; ++q) inv0[q] = in[(24 + q) * L + j];
      erosion_check = !surely_not_eroded(a, b, c, inv0, in[30 * L + j]);
    }
    double Lv[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i)
        for (int jj = 0; jj < 3; ++jj) Lv[i][jj] += ve[3 * k + i] * g[k][jj];
    const double D[6] = {Lv[0][0], Lv[1][1], Lv[2][2], 0.5 * (Lv[0][1] + Lv[1][0]), 0.5 * (Lv[1][2] + Lv[2][1]),
                         0.5 * (Lv[2][0] + Lv[0][2])};
    const double w01 = 0.5 * (Lv[0][1] - Lv[1][0]), w12 = 0.5 * (Lv[1][2] - Lv[2][1]),
                 w20 = 0.5 * (Lv[2][0] - Lv[0][2]);
    const double s00 = in[35 * L + j], s11 = in[36 * L + j], s22 = in[37 * L + j], s01 = in[38 * L + j],
                 s12 = in[39 * L + j], s20 = in[40 * L + j];
    const double r00 = 2.0 * (w01 * s01 - w20 * s20);
    const double r11 = 2.0 * (-w01 * s01 + w12 * s12);
    const double r22 = 2.0 * (w20 * s20 - w12 * s12);
    const double r01 = w01 * (s11 - s00) - w20 * s12 + w12 * s20;
    const double r12 = w12 * (s22 - s11) - w01 * s20 + w20 * s01;
    const double r20 = w20 * (s00 - s22) - w12 * s01 + w01 * s12;
    double st[6] = {s00 + r00 * dt, s11 + r11 * dt, s22 + r22 * dt, s01 + r01 * dt, s12 + r12 * dt, s20 + r20 * dt};
    double deps[6];
    for (int q = 0; q < 6; ++q) deps[q] = D[q] * dt;
    elastic_update(tK, tG, st, deps);
    if constexpr (kPlastic) {
      // MohrCoulomb::tension_cap and mc_surely_elastic, in masks.
      const double C = in[41 * L + j], T = in[42 * L + j];
      const double apex = blend(tan_phi > 0.0, C / tan_phi, T);
      const double Tc = blend(tan_phi > 0.0, blend(T < apex, T, apex), T);
      const double p = (st[0] + st[1] + st[2]) * (1.0 / 3.0);
      const double dx = st[0] - p, dy = st[1] - p, dz = st[2] - p;
      const double ss = dx * dx + dy * dy + dz * dz + 2.0 * (st[3] * st[3] + st[4] * st[4] + st[5] * st[5]);
      const double room_t = Tc - p;
      const double room_s = (p * (1.0 - N_phi) + 2.0 * C * sqrt_N_phi) * pc_inv_kappa;
      const double room = blend(room_t < room_s, room_t, room_s);
      const bool elastic = (room > 0.0) & ((2.0 / 3.0) * ss < room * room * (1.0 - 1e-10));
      yield_check = !elastic;
    }
    double pw, dw, fe[12];
    damped_nodal_forces(ec, beta, D, deps, st, vol, g, fe, pw, dw);
    for (int q = 0; q < 12; ++q) out[q * L + j] = fe[q];
    for (int q = 0; q < 6; ++q) out[(12 + q) * L + j] = st[q];
    out[18 * L + j] = blend(sl, 1.0, blend(yield_check, 0.5, 0.0));
    out[19 * L + j] = pw;
    out[20 * L + j] = dw;
    out[21 * L + j] = blend(erosion_check, 1.0, 0.0);
  }
}

// The AVX-512 clone (8 lanes; FMA not fused: -ffp-contract=off, lib/solver/CMakeLists.txt) ran the
// element phase of plain-1080 in 22.4-24.7 ns per element-step against 27.6-29.3 for the AVX2
// one on an AVX-512 host (1 thread; session 15, bench/changes.md); the same bits. The spring
// kernel's and the integration's AVX-512 clones were measured no faster (the integration slower)
// and are not built.
__attribute__((target_clones("avx512f", "avx2", "default"))) void elements_elastic(
    std::int64_t e0, std::int64_t e1, const double* __restrict x0, const double* __restrict u,
    const double* __restrict v, const double* __restrict dm0inv, const float* __restrict erosion_pre,
    const double* __restrict v0,
    const std::uint8_t* __restrict alive, double dt, double beta, double erode,
    double* __restrict sig, const MohrCoulomb* mc, const double* __restrict mcs,
    const ElasticConsts ec, double* __restrict f, std::uint8_t* __restrict slow,
    double* __restrict w) {
  constexpr int L = kElemLanes;
  const bool plastic = mc != nullptr, eroding = erode > 0;
  double in[43 * L], out[22 * L];
  double wp = 0, wdmp = 0;
  for (std::int64_t l0 = e0; l0 < e1; l0 += L) {
    const int n = static_cast<int>(std::min<std::int64_t>(L, e1 - l0));
    // x0 + u and v, four elements at a time: each element's 12 values are 3 groups of 4
    // components, one 4-double load each, transposed 4 x 4 into the planes (the scalar copy was
    // 72 of the pass's 285 instructions per element-step; the sums are the scalar ones).
    int j4 = 0;
    for (; j4 + 4 <= n; j4 += 4) {
      const std::int64_t e = l0 + j4;
      for (int h = 0; h < 3; ++h) {
        v4d rx[4], rv[4];
        for (int i = 0; i < 4; ++i) {
          const std::int64_t o = 12 * (e + i) + 4 * h;
          rx[i] = load4(x0 + o) + load4(u + o);
          rv[i] = load4(v + o);
        }
        transpose4(rx);
        transpose4(rv);
        for (int c = 0; c < 4; ++c) {
          store4(in + (4 * h + c) * L + j4, rx[c]);
          store4(in + (12 + 4 * h + c) * L + j4, rv[c]);
        }
      }
    }
    for (int j = j4; j < n; ++j) {
      const std::int64_t e = l0 + j;
      for (int q = 0; q < 12; ++q) {
        in[q * L + j] = x0[12 * e + q] + u[12 * e + q];
        in[(12 + q) * L + j] = v[12 * e + q];
      }
    }
    for (int j = 0; j < n; ++j) {
      const std::int64_t e = l0 + j;
      if (eroding)
        for (int q = 0; q < 7; ++q) in[(24 + q) * L + j] = erosion_pre[8 * e + q];
      in[33 * L + j] = v0[e];
      in[34 * L + j] = alive[e] != 0 ? 1.0 : 0.0;
      for (int q = 0; q < 6; ++q) in[(35 + q) * L + j] = sig[6 * e + q];
      if (plastic) {
        in[41 * L + j] = mcs[4 * e];
        in[42 * L + j] = mcs[4 * e + 1];
      }
    }
    if (eroding && plastic)
      elements_elastic_lanes<true, true>(n, in, out, dt, beta, mc, ec);
    else if (eroding)
      elements_elastic_lanes<true, false>(n, in, out, dt, beta, mc, ec);
    else if (plastic)
      elements_elastic_lanes<false, true>(n, in, out, dt, beta, mc, ec);
    else
      elements_elastic_lanes<false, false>(n, in, out, dt, beta, mc, ec);
    // The forces back, four elements at a time (the copy in, transposed back); the rest below.
    for (int j = 0; j < j4; j += 4) {
      const std::int64_t e = l0 + j;
      for (int h = 0; h < 3; ++h) {
        v4d r[4];
        for (int c = 0; c < 4; ++c) r[c] = load4(out + (4 * h + c) * L + j);
        transpose4(r);
        for (int i = 0; i < 4; ++i) store4(f + 12 * (e + i) + 4 * h, r[i]);
      }
    }
    // Back into the elements; the work terms summed in the elements' order.
    for (int j = 0; j < n; ++j) {
      const std::int64_t e = l0 + j;
      bool sl = out[18 * L + j] == 1.0;
      if (!sl && out[21 * L + j] != 0.0) {
        // The erosion pre-check could not tell: element_kernel's exact test, on the lanes' own
        // x0 + u (a strained element that is still elastic: the lanes have done the rest).
        double X[4][3];
        for (int k = 0; k < 4; ++k)
          for (int i = 0; i < 3; ++i) X[k][i] = in[(3 * k + i) * L + j];
        sl = green_strain_norm2(X, dm0inv + 9 * e) > erode * erode;
      }
      if (!sl && out[18 * L + j] == 0.5) {
        // The circle could not tell: the Lode-angle bound, one element at a time (it has a
        // square root and a division; for every element in the lanes it would cost more than
        // it saves). Most such elements of the impact zone are in uniaxial compression, where
        // the circle overstates the deviator's reach 1.6-2x; the bound says elastic for about
        // 3 in 4 of them (plain-1080's first 20 000 steps), which the lanes have then done.
        const double st[6] = {out[12 * L + j], out[13 * L + j], out[14 * L + j],
                              out[15 * L + j], out[16 * L + j], out[17 * L + j]};
        sl = !mc_elastic_by_lode_bound(*mc, mcs[4 * e], mc->tension_cap(mcs[4 * e], mcs[4 * e + 1]), st);
      }
      if (j >= j4)
        for (int q = 0; q < 12; ++q) f[12 * e + q] = out[q * L + j];
      if (!sl)
        for (int q = 0; q < 6; ++q) sig[6 * e + q] = out[(12 + q) * L + j];
      slow[e - e0] = sl;
      wp += blend(sl, 0.0, out[19 * L + j]);
      wdmp += blend(sl, 0.0, out[20 * L + j]);
    }
  }
  w[0] += wp;
  w[1] += wdmp;
}

}  // namespace

Solver::Solver(const Model& model, const RunParams& params) : m_(model), p_(params) {
  share_rng_.seed(p_.test_share_seed);
  const std::size_t nn = m_.num_nodes(), ne = m_.num_elems(), nvs = m_.num_vs();
  const std::size_t nce = m_.num_concrete_elems;
  for (std::size_t e = 0; e < nce; ++e)
    for (int k = 0; k < 4; ++k)
      if (m_.elem_nodes[4 * e + k] != static_cast<std::int32_t>(4 * e + k))
        throw InputError("model: concrete element " + std::to_string(e) +
                         " does not own its block nodes (rebuild the model with cdem-build)");
  {
    // A NaN would fail the range checks below with a misleading reason, or pass the options that
    // have none, and an infinity makes a run meaningless or one that never advances: every number
    // a run takes must be finite first.
    const std::pair<const char*, double> numbers[] = {
        {"--end-time", p_.end_time}, {"--dt-safety", p_.dt_safety}, {"--dt", p_.dt},
        {"--alpha", p_.alpha}, {"--beta", p_.beta}, {"--proj-beta", p_.proj_beta},
        {"--gamma-f", p_.gamma_f}, {"--eps-f", p_.eps_f}, {"--erosion-strain", p_.erosion_strain},
        {"--contact-factor", p_.contact_factor}, {"--contact-tolerance", p_.contact_tolerance},
        {"--contact-friction", p_.contact_friction}, {"--contact-beta", p_.contact_beta},
        {"--contact-damping-ratio", p_.contact_damping_ratio}, {"--rest-velocity", p_.rest_velocity},
        {"--rate-cap", p_.rate_cap}, {"--max-energy-error", p_.max_energy_error},
        {"--frame-interval", p_.frame_interval}};
    for (const auto& [name, value] : numbers)
      require(std::isfinite(value), std::string(name) + " must be a finite number");
  }
  require(p_.beta >= 0 && p_.alpha >= 0 && p_.proj_beta >= 0, "damping coefficients must not be negative");
  require(p_.max_energy_error >= 0, "--max-energy-error must not be negative (0: never stop on it)");
  require(p_.dt_safety > 0 && p_.dt_safety <= 1, "time-step safety factor must lie in (0, 1]");
  require(p_.end_time > 0, "end time must be positive");
  require(p_.erosion_strain >= 0, "erosion strain must not be negative");
  require(p_.contact_tolerance > 0, "contact search tolerance must be positive");
  require(p_.contact_factor > 0, "contact penalty factor must be positive");
  require(p_.contact_friction >= 0, "contact friction must not be negative");
  require(p_.gamma_f > 0 && p_.eps_f > 0, "fracture strains gamma_f and eps_f must be positive");
  require(p_.history_every > 0, "history interval must be positive");
  require(p_.dt >= 0, "--dt must not be negative (0: the estimated stable step)");
  require(p_.frame_interval >= 0, "--frame-interval must not be negative (0: only the last frame)");
  require(p_.checkpoint_every >= 0, "--checkpoint-every must not be negative (0: no checkpoints)");
  require(p_.max_steps >= 0, "--max-steps must not be negative (0: no limit)");
  require(p_.rest_velocity >= 0, "--rest-velocity must not be negative");

  K_c_ = m_.concrete.bulk();
  G_c_ = m_.concrete.shear();
  K_p_ = m_.projectile.bulk();
  G_p_ = m_.projectile.shear();
  mc_ = MohrCoulomb::from(m_.concrete.E, m_.concrete.nu, m_.concrete.cohesion, m_.concrete.tension,
                          m_.concrete.friction_deg, m_.concrete.dilation_deg, p_.gamma_f, p_.eps_f);

  inv_mass_.resize(nn);
  for (std::size_t i = 0; i < nn; ++i) inv_mass_[i] = 1.0 / m_.mass[i];
  // Per degree of freedom for the integration's flat loop: 1/m, and 0 where a roller holds the
  // velocity at zero (integrate()).
  dof_imass_.resize(3 * nn);
  for (std::size_t i = 0; i < nn; ++i)
    for (int d = 0; d < 3; ++d) {
      const bool fixed = (d == 0 && (m_.fix[i] & kFixX)) || (d == 1 && (m_.fix[i] & kFixY));
      dof_imass_[3 * i + d] = fixed ? 0.0 : inv_mass_[i];
      if (fixed) fixed_dofs_.push_back(static_cast<std::int64_t>(3 * i + d));
    }
  f_.assign(3 * nn, 0.0);
  // The live concrete blocks' degrees of freedom (integrate: drift_live_); the projectile's and,
  // once eroded, a block's are not.
  dof_live_.assign(3 * nn, 0);
  std::fill(dof_live_.begin(), dof_live_.begin() + static_cast<std::ptrdiff_t>(3 * m_.num_concrete_nodes), ~std::int64_t{0});

  // Initial element geometry: inverse edge matrices (for the total strain that decides
  // erosion) and volumes.
  // And, per concrete element, the vector element pass's erosion pre-check (erosion_bound.hpp),
  // 8 floats each.
  elem_dm0inv_.resize(9 * ne);
  elem_v0_.resize(ne);
  elem_erosion_pre_.assign(8 * nce, 0.0f);
  for (std::size_t e = 0; e < ne; ++e) {
    double X[4][3];
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) X[k][i] = m_.x0[3 * m_.elem_nodes[4 * e + k] + i];
    double grad[4][3];
    double vol = tet_gradients(X, grad);
    if (!(vol > 0)) throw InputError("model: element " + std::to_string(e) + " has non-positive volume");
    elem_v0_[e] = vol;
    // Rows of Dm^-1 are the gradients of N1..N3.
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) elem_dm0inv_[9 * e + 3 * r + c] = grad[r + 1][c];
    if (e < nce)
      erosion_bound_consts(X, p_.erosion_strain, &elem_erosion_pre_[8 * e], elem_erosion_pre_[8 * e + 6]);
  }

  // The spring gather's node offsets (oriented along each virtual surface's normal), the
  // surfaces' spring constants, and each node's pairs in the order of their indices (the order of the
  // gather, spring_forces).
  if (3 * m_.num_nodes() > std::numeric_limits<std::uint32_t>::max())
    throw InputError("model: too many nodes (" + std::to_string(m_.num_nodes()) + ") for 32-bit offsets");
  vs_gather_.resize(8 * nvs);
  // The pairs' spring constants as 5 planes of the pairs (the vectorised kernel reads them with
  // unit stride): kn, ks, T A/3, C A/3 and the separation distance of a broken pair.
  const std::size_t npr = 3 * nvs;
  pair_const_.resize(5 * npr);
  for (std::size_t s = 0; s < nvs; ++s) {
    const double* a0 = &m_.x0[3 * m_.vs_nodes[6 * s]];
    const double* a1 = &m_.x0[3 * m_.vs_nodes[6 * s + 2]];
    const double* a2 = &m_.x0[3 * m_.vs_nodes[6 * s + 4]];
    double n[3];
    face_normal(a0, a1, a2, n);
    const double* n0 = &m_.vs_normal[3 * s];
    const bool along = (n[0] * n0[0] + n[1] * n0[1] + n[2] * n0[2]) >= 0;  // the a-side face against the normal
    // The gather's offsets (3 x node: a double's index, zero-extended on load). Where the a-side
    // face is not oriented along the normal, its second and third nodes swap for it: the
    // cross product is then the negated one bit for bit (p1 q2 - p2 q1 is antisymmetric in
    // floating point too), and so is the unit normal: the orientation costs the loop nothing.
    // Only a component that is exactly zero comes out +0 where negating gives -0, the same
    // number in every sum, product and comparison that follows.
    std::uint32_t* g = &vs_gather_[8 * s];
    for (int q = 0; q < 6; ++q) g[q] = static_cast<std::uint32_t>(3 * m_.vs_nodes[6 * s + q]);
    g[6] = along ? g[2] : g[4];
    g[7] = along ? g[4] : g[2];
    const double area = m_.vs_area[s] / (p_.spring_area == "face" ? 1.0 : 3.0);
    const double c[5] = {m_.vs_kn[s], m_.vs_ks[s], area * m_.concrete.tension, area * m_.concrete.cohesion,
                         0.2 * std::sqrt(m_.vs_area[s])};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 5; ++j) pair_const_[j * npr + 3 * s + k] = c[j];
  }
  // The spring gather's AVX2 copy loads 4 doubles at each node offset: allowed in a block of
  // surfaces only where that load stays inside x0, u and v (offset + 3 < 3 x nodes).
  {
    const std::size_t nblk = (nvs + kSpringBlock - 1) / kSpringBlock;
    spring_vec_ok_.assign(nblk, 1);
    // The blocks' work sums (2 each): every spring block and element block writes its own each
    // step; an element block without symmetry faces keeps its zeros.
    spring_block_w_.assign(2 * nblk, 0.0);
    const std::size_t neb = (nce + kElemBlock - 1) / kElemBlock;
    elem_block_w_.assign(2 * neb, 0.0);
    sym_block_w_.assign(2 * neb, 0.0);
    for (std::size_t s = 0; s < nvs; ++s)
      for (int q = 0; q < 8; ++q)
        if (static_cast<std::size_t>(vs_gather_[8 * s + q]) + 3 >= 3 * nn) spring_vec_ok_[s / kSpringBlock] = 0;
  }
  {
    // Node -> its node pairs, as the index 3 p of the pair's force and, per node, a bit for each
    // where it is the pair's side a, in the order of the pairs' indices (the order of the gather,
    // spring_forces); unused entries point at the zero entry after the last pair, as side b (+0.0:
    // a sum with it is the sum without it, bit for bit).
    if (9 * nvs + 3 > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      throw InputError("model: too many virtual surfaces (" + std::to_string(nvs) + ") for 32-bit offsets");
    const std::int32_t none = static_cast<std::int32_t>(3 * 3 * nvs);
    node_pairs_.assign(3 * m_.num_concrete_nodes, none);
    node_side_a_.assign(m_.num_concrete_nodes, 0);
    std::vector<std::int32_t> fill(nn, 0);
    for (std::size_t s = 0; s < nvs; ++s)
      for (int k = 0; k < 3; ++k)
        for (int side = 0; side < 2; ++side) {
          const std::int32_t nd = m_.vs_nodes[6 * s + 2 * k + side];
          if (nd < 0 || static_cast<std::size_t>(nd) >= m_.num_concrete_nodes || fill[nd] >= 3)
            throw InputError("model: block node " + std::to_string(nd) +
                             " is not a concrete node on at most 3 virtual surfaces");
          if (side == 0) node_side_a_[nd] |= static_cast<std::uint8_t>(1u << fill[nd]);
          node_pairs_[3 * nd + fill[nd]++] = static_cast<std::int32_t>(3 * (3 * s + k));
        }
    // x, y, z per pair, then the zero pair, and one more zero: the node gather's AVX2 copy loads 4
    // doubles at a pair (lane 3, the next pair's x, is not used).
    sp_force_.assign(3 * (3 * nvs + 1) + 1, 0.0);
  }
  // Element -> its virtual surfaces (code s) and symmetry faces (code -1 - f), for erosion.
  {
    std::vector<std::int32_t> cnt(nce + 1, 0);
    for (std::size_t s = 0; s < nvs; ++s)
      for (int k = 0; k < 2; ++k) ++cnt[m_.vs_elems[2 * s + k] + 1];
    for (std::size_t f = 0; f < m_.num_sym(); ++f) ++cnt[m_.sym_nodes[3 * f] / 4 + 1];
    elem_vs_start_.assign(nce + 1, 0);
    for (std::size_t e = 0; e < nce; ++e) elem_vs_start_[e + 1] = elem_vs_start_[e] + cnt[e + 1];
    elem_vs_.resize(elem_vs_start_[nce]);
    std::vector<std::int32_t> at(nce, 0);
    for (std::size_t s = 0; s < nvs; ++s)
      for (int k = 0; k < 2; ++k) {
        const std::int32_t e = m_.vs_elems[2 * s + k];
        elem_vs_[elem_vs_start_[e] + at[e]++] = static_cast<std::int32_t>(s);
      }
    for (std::size_t f = 0; f < m_.num_sym(); ++f) {
      const std::int32_t e = m_.sym_nodes[3 * f] / 4;
      elem_vs_[elem_vs_start_[e] + at[e]++] = -1 - static_cast<std::int32_t>(f);
    }
    eroded_done_.assign(nce, 0);
  }

  for (std::size_t i = m_.num_concrete_nodes; i < nn; ++i) proj_nodes_.push_back(static_cast<std::int32_t>(i));

  // Contact: every concrete block node is a spring node against the projectile's surface. Its
  // penalty is inherited from the concrete like the semi-springs: factor x (K + 4G/3) x l, with
  // l the edge length of the node's block (docs/model.md).
  {
    std::vector<std::int32_t> slaves(m_.num_concrete_nodes);
    std::vector<double> k(m_.num_concrete_nodes);
    const double M = m_.concrete.p_modulus();
    double lmin = 1e300;
    for (std::size_t i = 0; i < m_.num_concrete_nodes; ++i) {
      slaves[i] = static_cast<std::int32_t>(i);
      double l = std::cbrt(6.0 * elem_v0_[i / 4] * std::sqrt(2.0));  // regular-tet edge of that volume
      lmin = std::min(lmin, l);
      k[i] = p_.contact_factor * M * l;
    }
    ContactParams cp;
    cp.tolerance = p_.contact_tolerance;
    cp.friction = p_.contact_friction;
    cp.max_depth = std::max(10 * p_.contact_tolerance, 0.5 * lmin);
    cp.beta = p_.contact_beta >= 0 ? p_.contact_beta : p_.beta / p_.contact_factor;
    if (p_.contact_damping_ratio > 0) {
      // The penalty is a constraint, not a material: its own oscillation with the node's mass is
      // damped at the ratio zeta (1: critically, no rebound off the spring), so that what
      // rebounds is the blocks' elasticity (docs/model.md).
      cp.node_beta.resize(slaves.size());
      for (std::size_t i = 0; i < slaves.size(); ++i)
        cp.node_beta[i] = 2.0 * p_.contact_damping_ratio * std::sqrt(m_.mass[slaves[i]] / k[i]);
    }
    const bool ogive_ok = p_.rigid_projectile && m_.mesh.shape.ogive && !proj_nodes_.empty();
    require(p_.contact_surface != "ogive" || ogive_ok,
            "--contact-surface ogive needs a rigid projectile (--rigid-projectile) meshed by cdem-mesh");
    if (ogive_ok && p_.contact_surface != "faceted") {
      const Ogive& o = m_.mesh.shape.geometry;
      const std::int32_t ref = proj_nodes_.front();
      contact_.setup_ogive(OgiveDistance(o.diameter, o.crh, o.length), m_.mesh.shape.tip_z, ref,
                           m_.x0[3 * ref + 2], slaves, k, cp);
    } else {
      contact_.setup(m_.proj_faces, slaves, k, cp);
    }
  }

  // Initial state.
  s_.u.assign(3 * nn, 0.0);
  s_.v = m_.v0;
  s_.sig.assign(6 * ne, 0.0);
  s_.mc.resize(4 * nce);
  for (std::size_t e = 0; e < nce; ++e) {
    s_.mc[4 * e] = m_.concrete.cohesion;
    s_.mc[4 * e + 1] = m_.concrete.tension;
    s_.mc[4 * e + 2] = s_.mc[4 * e + 3] = 0.0;
  }
  s_.alive.assign(ne, 1);
  s_.sp_fn.assign(3 * nvs, 0.0);
  s_.sp_fs.assign(9 * nvs, 0.0);  // planes: x of every pair, then y, then z
  s_.sp_dn.assign(3 * nvs, 0.0);
  s_.sp_ds.assign(9 * nvs, 0.0);
  s_.sp_broken.assign(3 * nvs, 0);
  s_.sym_fn.assign(3 * m_.num_sym(), 0.0);
  s_.sym_dn.assign(3 * m_.num_sym(), 0.0);
  s_.sym_broken.assign(3 * m_.num_sym(), 0);
  // Per symmetry node pair: its degree of freedom normal to the plane, and kn, T A / 3.
  sym_dof_.resize(3 * m_.num_sym());
  sym_const_.resize(6 * m_.num_sym());
  for (std::size_t sf = 0; sf < m_.num_sym(); ++sf)
    for (int k = 0; k < 3; ++k) {
      const std::size_t p = 3 * sf + k;
      const std::int32_t nd = m_.sym_nodes[p];
      if (nd < 0 || static_cast<std::size_t>(nd) >= nn || 3 * static_cast<std::int64_t>(nd) + 1 > INT32_MAX ||
          (m_.sym_axis[sf] != 0 && m_.sym_axis[sf] != 1))
        throw InputError("model: symmetry face " + std::to_string(sf) + " has a node or axis out of range");
      sym_dof_[p] = 3 * nd + m_.sym_axis[sf];
      sym_const_[2 * p] = m_.sym_kn[sf];
      sym_const_[2 * p + 1] = m_.concrete.tension * m_.sym_area[sf] / (p_.spring_area == "face" ? 1.0 : 3.0);
    }
  s_.work.assign(kWorkCount, 0.0);
  s_.contact_fs.assign(3 * m_.num_concrete_nodes, 0.0);
  if (p_.block_contact && m_.num_concrete_elems > 0) {
    BlockContactParams bp;
    bp.tolerance = p_.contact_tolerance;
    bp.tan_phi = std::tan(m_.concrete.friction_deg * M_PI / 180.0);
    bp.beta = p_.beta / m_.params.spring_factor;  // as the semi-springs (spring_forces)
    bp.spring_factor = m_.params.spring_factor;
    bp.particles = p_.particle_contact;
    blocks_.setup(m_, elem_v0_, bp);
  }
  work_local_.assign(kWorkCount, 0.0);

  ke0_ = 0;
  for (std::size_t i = 0; i < nn; ++i)
    ke0_ += 0.5 * m_.mass[i] * (s_.v[3 * i] * s_.v[3 * i] + s_.v[3 * i + 1] * s_.v[3 * i + 1] + s_.v[3 * i + 2] * s_.v[3 * i + 2]);

  fibers_.setup(m_, p_.beta);
  dt_stable_ = estimate_dt();
  dt_ = p_.dt > 0 ? p_.dt : p_.dt_safety * dt_stable_;
  s_.rate_t0.assign(3 * (m_.num_vs() + m_.num_sym()), 0.0);
  s_.crush.assign(2 * m_.num_concrete_elems, 0.0);
  if (p_.rate_tension && m_.num_concrete_elems > 0) {
    RateStrengthParams rp;
    rp.every = p_.rate_every;
    // f_c = 2 C sqrt(N_phi), the uniaxial compressive strength of the elements' Mohr-Coulomb.
    const double phi = m_.concrete.friction_deg * M_PI / 180.0;
    rp.dif = TensileDif::for_strength(2.0 * m_.concrete.cohesion * std::cos(phi) / (1.0 - std::sin(phi)), p_.rate_cap);
    const std::size_t npr = 3 * m_.num_vs();
    rate_.setup(m_, rp, pair_const_.data() + 2 * npr, sym_const_.data() + 1, 2);
  }
}

double Solver::estimate_dt() {
  // Central differences are stable for dt <= 2 / omega_max; stiffness-proportional damping lowers
  // that to (2 / omega)(sqrt(1 + xi^2) - xi), xi = beta omega / 2 (practice.md). omega_max is
  // bounded per node by the element's own highest frequency, 2 c_p / h_min, plus a Gershgorin
  // bound of the springs at the node, 2 sum(k) / m (Weyl's inequality adds the two).
  const std::size_t nn = m_.num_nodes(), ne = m_.num_elems();
  std::vector<double> w2(nn, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    const bool conc = e < m_.num_concrete_elems;
    if (!conc && p_.rigid_projectile) continue;  // a rigid body has no element modes
    const MaterialParams& mat = conc ? m_.concrete : m_.projectile;
    double X[4][3];
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) X[k][i] = m_.x0[3 * m_.elem_nodes[4 * e + k] + i];
    double amax = 0;
    for (int f = 0; f < 4; ++f) {
      const double* a = X[(f + 1) % 4];
      const double* b = X[(f + 2) % 4];
      const double* c = X[(f + 3) % 4];
      double n[3];
      amax = std::max(amax, 0.5 * cross_norm(a, b, c, n));
    }
    double h = 3.0 * elem_v0_[e] / amax;
    double c = std::sqrt(mat.p_modulus() / mat.density);
    double we = 2.0 * c / h;
    for (int k = 0; k < 4; ++k) {
      std::int32_t nd = m_.elem_nodes[4 * e + k];
      w2[nd] = std::max(w2[nd], we * we);
    }
  }
  std::vector<double> ksum(nn, 0.0);
  for (std::size_t s = 0; s < m_.num_vs(); ++s) {
    double k = std::max(m_.vs_kn[s], m_.vs_ks[s]);
    for (int q = 0; q < 6; ++q) ksum[m_.vs_nodes[6 * s + q]] += 2.0 * k;
  }
  // A symmetry spring ties a node to the plane with 2 kn (it opens by twice the node's motion).
  for (std::size_t s = 0; s < m_.num_sym(); ++s)
    for (int q = 0; q < 3; ++q) ksum[m_.sym_nodes[3 * s + q]] += 2.0 * m_.sym_kn[s];
  // The fibres' insertion springs pull on their element's nodes too: their share adds to the
  // node's row sum (Weyl), so a block node is bounded with everything that acts on it.
  fibers_.add_block_stiffness(ksum.data());
  const double kc = contact_.max_stiffness();
  // The damping ratio at a node's highest frequency: the elements carry beta, the springs
  // beta / f (spring_forces); take the element's share of omega^2 as its weight.
  const double beta_s = p_.beta / m_.params.spring_factor;
  double best = 1e300, wbest = 0, xibest = 0;
  std::size_t imax = 0;
  std::string what = "element";
  const double wf = fibers_.max_omega();
  if (wf > 0) {
    best = 2.0 / wf;
    wbest = wf;
    what = "fibres";
  }
  for (std::size_t i = 0; i < nn; ++i) {
    const double ws = ksum[i] / m_.mass[i];
    const double wc = i < m_.num_concrete_nodes ? kc / m_.mass[i] : 0.0;
    const double w = std::sqrt(w2[i] + ws + wc);
    const double be = i < m_.num_concrete_nodes ? p_.beta : p_.proj_beta;
    const double xi = 0.5 * w * (be * w2[i] + beta_s * ws) / (w * w);
    const double dt = 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
    if (dt < best) {
      best = dt;
      wbest = w;
      xibest = xi;
      imax = i;
      what = ws + wc > w2[i] ? "semi-springs" : (i < m_.num_concrete_nodes ? "concrete element" : "projectile element");
    }
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s at node %zu (omega_max %.3e rad/s, damping ratio %.3f)",
                what.c_str(), imax, wbest, xibest);
  dt_limit_ = buf;
  return best;
}

namespace {
/// Seconds on the steady clock (a thread's busy time in a phase, solver/balance.hpp).
inline double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// w += the blocks' work sums, wd += their damping work, in the blocks' order (bw: 2 per block).
void add_block_sums(const std::vector<double>& bw, double& w, double& wd) {
  for (std::size_t b = 0; 2 * b < bw.size(); ++b) {
    w += bw[2 * b];
    wd += bw[2 * b + 1];
  }
}
}  // namespace

const Ownership& Solver::ownership() {
  const int nt = std::max(1, omp_get_max_threads());
  if (own_.nt != nt) {
    const std::int64_t nvs = static_cast<std::int64_t>(m_.num_vs());
    const std::int64_t nce = static_cast<std::int64_t>(m_.num_concrete_elems);
    own_ = own_by_elements(nt, nce, kElemBlock, m_.vs_elems.data(), 2, nvs, kSpringBlock,
                           static_cast<std::int64_t>(m_.num_nodes()));
    // The symmetry faces by the element of their first block node (element e owns 4e .. 4e + 3).
    std::vector<std::int32_t> face_elem(m_.num_sym());
    for (std::size_t sf = 0; sf < face_elem.size(); ++sf) face_elem[sf] = m_.sym_nodes[3 * sf] / 4;
    own_sym_ = items_of_elements(own_, nce, kElemBlock, face_elem.data(), static_cast<std::int64_t>(face_elem.size()));
    // Each thread's faces by element block, in the faces' order within a block (stable): a block's
    // faces are then one run, whose work symmetry_forces sums in the same order for any thread count.
    for (int t = 0; t < nt; ++t)
      std::stable_sort(own_sym_.list.begin() + own_sym_.start[t], own_sym_.list.begin() + own_sym_.start[t + 1],
                       [&](std::int32_t a, std::int32_t b) { return face_elem[a] / kElemBlock < face_elem[b] / kElemBlock; });
    // The balanced phases start from these shares: the nodes' and the degrees of freedom's in
    // element blocks, those of the elements.
    busy_.assign(static_cast<std::size_t>(kBalCount) * nt, BusyClock{});
    bal_nodes_ = bal_dofs_ = own_.elem_block;
    balance_steps_ = 0;
  }
  return own_;
}

void Solver::set_shares(const std::vector<std::int64_t>& elem_blocks, const std::vector<std::int64_t>& spring_blocks,
                        const std::vector<std::int64_t>& node_blocks, const std::vector<std::int64_t>& dof_blocks) {
  const int nt = own_.nt;
  const std::int64_t nce = static_cast<std::int64_t>(m_.num_concrete_elems);
  require(static_cast<int>(elem_blocks.size()) == nt + 1 && static_cast<int>(spring_blocks.size()) == nt + 1 &&
              static_cast<int>(node_blocks.size()) == nt + 1 && static_cast<int>(dof_blocks.size()) == nt + 1,
          "set_shares: bounds for another thread count");
  require(elem_blocks.back() == own_.elem_block.back() && spring_blocks.back() == own_.spring_block.back() &&
              node_blocks.back() == own_.elem_block.back() && dof_blocks.back() == own_.elem_block.back(),
          "set_shares: the bounds do not cover every block");
  own_.elem_block = elem_blocks;
  own_.spring_block = spring_blocks;
  bal_nodes_ = node_blocks;
  bal_dofs_ = dof_blocks;
  for (int t = 0; t < nt; ++t) {  // a thread's nodes: those of its blocks' elements (element e owns 4e .. 4e + 3)
    own_.node[t] = std::min(4 * nce, 4 * kElemBlock * node_blocks[t]);
    own_.dof[t] = std::min(12 * nce, 12 * kElemBlock * dof_blocks[t]);
  }
}

void Solver::balance_threads() {
  if (own_.nt < 2) return;
  const int nt = own_.nt;
  if (p_.test_share_seed != 0) {
    // Tests: new random shares every step (empty ones too), which must give the same bits.
    std::vector<std::int64_t> b[kBalCount];
    for (int ph = 0; ph < kBalCount; ++ph) {
      const std::int64_t n = ph == kBalSprings ? own_.spring_block.back() : own_.elem_block.back();
      b[ph].assign(nt + 1, n);
      b[ph][0] = 0;
      for (int t = 1; t < nt; ++t) b[ph][t] = static_cast<std::int64_t>(share_rng_() % static_cast<std::uint64_t>(n + 1));
      std::sort(b[ph].begin(), b[ph].end());
    }
    set_shares(b[kBalElements], b[kBalSprings], b[kBalNodes], b[kBalDofs]);
    return;
  }
  if (!p_.balance || ++balance_steps_ < kBalanceEvery) return;
  balance_steps_ = 0;
  const BusyClock* busy = busy_.data();
  set_shares(rebalance(own_.elem_block, busy + kBalElements * nt, kBalanceGain),
             rebalance(own_.spring_block, busy + kBalSprings * nt, kBalanceGain),
             rebalance(bal_nodes_, busy + kBalNodes * nt, kBalanceGain),
             rebalance(bal_dofs_, busy + kBalDofs * nt, kBalanceGain));
  std::fill(busy_.begin(), busy_.end(), BusyClock{});
}

void Solver::step() {
  if (!synced_) {
    // The state may have been set from outside since construction (a checkpoint, cdem-bench's
    // --state): the blocks eroded in it are eroded here too (their pairs' flags are state).
    for (std::size_t e = 0; e < m_.num_concrete_elems; ++e)
      if (!s_.alive[e] && !eroded_done_[e]) {
        eroded_done_[e] = 1;
        std::fill(dof_live_.begin() + static_cast<std::ptrdiff_t>(12 * e),
                  dof_live_.begin() + static_cast<std::ptrdiff_t>(12 * e + 12), 0);
      }
    // The faces' strengths follow from their mean strain rates (state).
    if (rate_.active()) rate_.update(s_.sp_fn.data(), s_.sym_fn.data(), s_.time, s_.rate_t0.data(), false, ownership().nt);
    synced_ = true;
  }
  if (rate_.active() && s_.step % rate_.every() == 0)
    rate_.update(s_.sp_fn.data(), s_.sym_fn.data(), s_.time, s_.rate_t0.data(), true, ownership().nt);
  std::fill(work_local_.begin(), work_local_.end(), 0.0);
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  element_forces();
  auto t1 = clock::now();
  spring_forces();
  symmetry_forces();
  auto t2 = clock::now();
  if (fibers_.active()) work_local_[kWorkFiber] += fibers_.forces(s_.u.data(), s_.v.data(), s_.sig.data(), s_.alive.data(), dt_, f_.data());
  auto t3 = clock::now();
  contact_forces();
  auto t4 = clock::now();
  integrate();
  // (The fibre nodes advanced in fibres_.forces().)
  auto t5 = clock::now();
  balance_threads();
  phase_s_[kPhaseElements] += std::chrono::duration<double>(t1 - t0).count();
  phase_s_[kPhaseSprings] += std::chrono::duration<double>(t2 - t1).count();
  phase_s_[kPhaseFibers] += std::chrono::duration<double>(t3 - t2).count();
  phase_s_[kPhaseContact] += std::chrono::duration<double>(t4 - t3).count();
  phase_s_[kPhaseIntegrate] += std::chrono::duration<double>(t5 - t4).count();
  for (int w = 0; w < kWorkCount; ++w) s_.work[w] += work_local_[w];
  s_.time += dt_;
  ++s_.step;
}

const char* Solver::phase_name(int p) {
  static const char* names[kPhaseCount] = {"elements", "springs", "fibres", "contact", "integration"};
  return p >= 0 && p < kPhaseCount ? names[p] : "?";
}

void Solver::element_forces() {
  const std::int64_t nce = static_cast<std::int64_t>(m_.num_concrete_elems);
  const std::int64_t ne = static_cast<std::int64_t>(m_.num_elems());
  const double dt = dt_, beta = p_.beta, erode = p_.erosion_strain;
  const double* x0 = m_.x0.data();
  const double* u = s_.u.data();
  const double* v = s_.v.data();
  double* f = f_.data();
  double w_elem = 0, w_damp = 0;
  std::int64_t bad = -1;
  double* bw = elem_block_w_.data();
  bool newly_eroded = false;
  const bool plastic = p_.plastic;
  const ElasticConsts ec{K_c_, G_c_}, ep{K_p_, G_p_};
  std::int64_t n_scalar = 0;
  const Ownership& own = ownership();
#pragma omp parallel num_threads(own.nt) reduction(+ : n_scalar) reduction(max : bad) reduction(|| : newly_eroded)
  {
    std::uint8_t slow[kElemBlock];
    // This thread's element blocks (solver/ownership.hpp; the shares follow the threads' speed,
    // solver/balance.hpp), its busy time measured.
    for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
      const double c0 = wall_s();
      for (std::int64_t b = own.elem_block[t]; b < own.elem_block[t + 1]; ++b) {
        const std::int64_t e0 = b * kElemBlock, e1 = std::min(nce, e0 + kElemBlock);
        double w[2] = {0, 0};
        if (p_.scalar_kernels)
          std::fill(slow, slow + (e1 - e0), std::uint8_t{1});
        else
          elements_elastic(e0, e1, x0, u, v, elem_dm0inv_.data(), elem_erosion_pre_.data(), elem_v0_.data(),
                           s_.alive.data(), dt,
                           beta, erode, s_.sig.data(), plastic ? &mc_ : nullptr, s_.mc.data(), ec, f, slow, w);
        // The block's work (its own sums: the same for any thread count, see below).
        bw[2 * b] = w[0];
        bw[2 * b + 1] = w[1];
        // The rest one by one: dead, eroding, inverted or possibly yielding elements (most blocks
        // have none: their flags are tested 8 at a time, where one at a time was 9.7 instructions
        // per element-step on plain-1080, counts.sh).
        if (!any_nonzero(slow, static_cast<std::size_t>(e1 - e0))) continue;
        for (std::int64_t e = e0; e < e1; ++e) {
          if (!slow[e - e0]) continue;
          double* fe = f + 12 * e;  // element e owns block nodes 4e .. 4e+3
          if (!s_.alive[e]) {
            double* cr = &s_.crush[2 * e];
            if (cr[0] > 0 && cr[1] > 0) {  // crushed material (solver/crushed.hpp)
              const CrushedResult c = crushed_step(x0 + 12 * e, u + 12 * e, v + 12 * e, cr[0], cr[1], K_c_, beta, dt, fe);
              if (c.removed) {
                cr[1] = -1.0;  // removed in separate_eroded, which books its energy
                newly_eroded = true;
              }
              bw[2 * b] += c.work;
              bw[2 * b + 1] += c.damping_work;
            } else {
              for (int q = 0; q < 12; ++q) fe[q] = 0.0;
            }
            continue;
          }
          ++n_scalar;
          ElementResult r = element_kernel(x0 + 12 * e, u + 12 * e, v + 12 * e, nullptr, dt, beta,
                                           &elem_dm0inv_[9 * e], elem_v0_[e], erode, &s_.sig[6 * e],
                                           plastic ? &mc_ : nullptr, plastic ? &s_.mc[4 * e] : nullptr,
                                           ec, fe);
          if (r.status == ElementResult::kEroded) {
            s_.alive[e] = 0;
            newly_eroded = true;
            for (int q = 0; q < 12; ++q) fe[q] = 0.0;
          } else if (r.status == ElementResult::kInverted) {
            bad = std::max(bad, e);
          }
          bw[2 * b] += r.work;
          bw[2 * b + 1] += r.damping_work;
        }
      }
      busy_[kBalElements * own.nt + t].s += wall_s() - c0;
    }
  }
  // The work terms as the sum of the blocks' sums in the blocks' order: the same bits for any
  // thread count (a sum per thread would group the blocks by thread).
  add_block_sums(elem_block_w_, w_elem, w_damp);
  if (bad >= 0)
    throw UnstableError("element " + std::to_string(bad) + " inverted" + at(s_) +
                        " (erosion is off or the step is too large)");
  if (newly_eroded) separate_eroded();
  // The projectile: one block with shared nodes, assembled serially (it has few elements).
  for (std::size_t i = m_.num_concrete_nodes; i < m_.num_nodes(); ++i) f[3 * i] = f[3 * i + 1] = f[3 * i + 2] = 0.0;
  // A rigid projectile moves as one body: its internal element forces cancel (integrate()).
  for (std::int64_t e = p_.rigid_projectile ? ne : nce; e < ne; ++e) {
    double xe[12], ue[12], ve[12], fe[12];
    for (int k = 0; k < 4; ++k) {
      std::int32_t nd = m_.elem_nodes[4 * e + k];
      for (int i = 0; i < 3; ++i) {
        xe[3 * k + i] = x0[3 * nd + i];
        ue[3 * k + i] = u[3 * nd + i];
        ve[3 * k + i] = v[3 * nd + i];
      }
    }
    ElementResult r = element_kernel(xe, ue, ve, nullptr, dt, p_.proj_beta, &elem_dm0inv_[9 * e], elem_v0_[e],
                                     0.0, &s_.sig[6 * e], nullptr, nullptr, ep, fe);
    if (r.status == ElementResult::kInverted)
      throw UnstableError("projectile element " + std::to_string(e) + " inverted" + at(s_));
    for (int k = 0; k < 4; ++k) {
      std::int32_t nd = m_.elem_nodes[4 * e + k];
      for (int i = 0; i < 3; ++i) f[3 * nd + i] += fe[3 * k + i];
    }
    w_elem += r.work;
    w_damp += r.damping_work;
  }
  work_local_[kWorkElem] += w_elem;
  scalar_counts_[0] += n_scalar;
  work_local_[kWorkDamp] += w_damp;
}

void Solver::separate_eroded() {
  // An eroded element is removed from the force computation; its nodes keep their mass and stay
  // as particles. Its node pairs with a live neighbour become broken pairs (a crack surface in
  // contact: compression and friction, no tension or cohesion; a pair pressed together keeps its
  // force, since a closed pair's fn = kn (-dn) is the intact pair's), so the particles still push
  // on the faces they were bonded to, and the block contact takes them over where the pairs
  // separate. Pairs between two eroded elements are separated (particles do not meet particles).
  // The strain energy that leaves with the block (its elements' and what its pairs release) is
  // booked as erosion's, not as plasticity's or the interface's (Energy::erosion). Serial, in the
  // elements' order: the same sums for any thread count.
  const std::size_t nvs = m_.num_vs();
  auto pair_energy = [&](std::size_t p) {
    const double kn = m_.vs_kn[p / 3], ks = m_.vs_ks[p / 3];
    const double fs[3] = {s_.sp_fs[p], s_.sp_fs[3 * nvs + p], s_.sp_fs[6 * nvs + p]};
    return 0.5 * (s_.sp_fn[p] * s_.sp_fn[p] / kn + (fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]) / ks);
  };
  double lost_blocks = 0, lost_springs = 0;
  auto block_shape = [&](std::size_t e, double X[4][3]) {
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) X[k][i] = m_.x0[12 * e + 3 * k + i] + s_.u[12 * e + 3 * k + i];
  };
  if (p_.crushed)
    for (std::size_t e = 0; e < m_.num_concrete_elems; ++e) {
      double* cr = &s_.crush[2 * e];
      if (cr[1] >= 0) continue;
      // A crushed block removed (degenerate or inverted): its strain energy leaves with it.
      double X[4][3], V;
      block_shape(e, X);
      max_gradient(X, &V);
      lost_blocks += crushed_energy(V, cr[0], K_c_);
      cr[0] = cr[1] = 0.0;
    }
  for (std::size_t e = 0; e < m_.num_concrete_elems; ++e) {
    if (s_.alive[e] || eroded_done_[e]) continue;
    eroded_done_[e] = 1;
    lost_blocks += elastic_energy(&s_.sig[6 * e], K_c_, G_c_) * elem_v0_[e];
    if (p_.crushed) {
      // It stays as crushed material at its present pressure (compression only): V_c such that
      // K (V_c - V) / V_c is that pressure; what it keeps is not lost.
      double X[4][3], V;
      block_shape(e, X);
      const double gmax = max_gradient(X, &V);
      const double pe = std::min(0.5 * K_c_, std::max(0.0, -(s_.sig[6 * e] + s_.sig[6 * e + 1] + s_.sig[6 * e + 2]) / 3.0));
      if (V > 0) {
        s_.crush[2 * e] = V / (1.0 - pe / K_c_);
        s_.crush[2 * e + 1] = 1.5 * gmax;
        lost_blocks -= crushed_energy(V, s_.crush[2 * e], K_c_);
      }
    }
    std::fill(dof_live_.begin() + static_cast<std::ptrdiff_t>(12 * e), dof_live_.begin() + static_cast<std::ptrdiff_t>(12 * e + 12), 0);
    for (std::int32_t q = elem_vs_start_[e]; q < elem_vs_start_[e + 1]; ++q) {
      const std::int32_t code = elem_vs_[q];
      if (code >= 0) {
        const std::int32_t other = m_.vs_elems[2 * code] == static_cast<std::int32_t>(e) ? m_.vs_elems[2 * code + 1]
                                                                                        : m_.vs_elems[2 * code];
        // Crushed material meets its crushed neighbours through their crack faces too.
        const bool live_partner = s_.alive[other] != 0 || p_.crushed;
        for (int k = 0; k < 3; ++k) {
          const std::size_t p = 3 * static_cast<std::size_t>(code) + k;
          lost_springs += pair_energy(p);
          if (live_partner && s_.sp_broken[p] != 2) {
            if (s_.sp_broken[p] == 0 && s_.sp_fn[p] < 0) s_.sp_fn[p] = 0.0;  // no tension across a crack
            s_.sp_broken[p] = 1;
          } else {
            s_.sp_broken[p] = 2;
            s_.sp_fn[p] = 0.0;
            for (int i = 0; i < 3; ++i) s_.sp_fs[i * 3 * nvs + p] = 0.0;
          }
          lost_springs -= pair_energy(p);
        }
      } else {
        // Broken, but still held off the plane by its mirror image (symmetry_forces).
        const std::int32_t sf = -code - 1;
        for (int k = 0; k < 3; ++k) {
          const std::size_t p = 3 * sf + k;
          lost_springs += 0.25 * s_.sym_fn[p] * s_.sym_fn[p] / m_.sym_kn[sf];  // this quarter's half
          if (!s_.sym_broken[p]) s_.sym_fn[p] = 0.0;
          s_.sym_broken[p] = 1;
          lost_springs -= 0.25 * s_.sym_fn[p] * s_.sym_fn[p] / m_.sym_kn[sf];
        }
      }
    }
  }
  work_local_[kWorkEroded] += lost_blocks + lost_springs;
  work_local_[kWorkSpring] -= lost_springs;  // stored energy removed, not work dissipated by the interface
}

void Solver::spring_forces() {
  const std::int64_t nvs = static_cast<std::int64_t>(m_.num_vs());
  if (nvs == 0) return;
  // Stiffness damping on a semi-spring (Eq. 18): the damping of the continuum stiffness the
  // spring stands in for, beta k / f, not of the penalty k itself (a penalty made stiffer
  // would otherwise be damped without bound; docs/model.md).
  const double dt = dt_, beta = p_.beta / m_.params.spring_factor;
  const double tan_phi = std::tan(m_.concrete.friction_deg * M_PI / 180.0);
  const bool breakable = p_.breakable;
  const double* x0 = m_.x0.data();
  const double* u = s_.u.data();
  const double* v = s_.v.data();
  const std::uint32_t* vsg = vs_gather_.data();
  const double* pc = pair_const_.data();
  double* pf = sp_force_.data();
  double* sfn = s_.sp_fn.data();
  double* sfs = s_.sp_fs.data();
  double* sdn = s_.sp_dn.data();
  double* sds = s_.sp_ds.data();
  std::uint8_t* sbr = s_.sp_broken.data();
  const double a_damp = beta > 0 && dt > 0 ? beta / dt : 0.0;
  const std::int64_t npr = 3 * nvs;  // the planes' length
  double w_spring = 0, w_damp = 0;
  std::int64_t n_scalar = 0;
  double* bw = spring_block_w_.data();
  const Ownership& own = ownership();
#pragma omp parallel num_threads(own.nt) reduction(+ : n_scalar)
  {
    // Per-block buffers of the pairs' normals, relative increments, constants and forces.
    double nrm[9 * kSpringBlock], dub[9 * kSpringBlock], brk[3 * kSpringBlock], slow[3 * kSpringBlock];
    // This thread's spring blocks: at the start, the surfaces whose side a is one of its elements;
    // then as the shares follow the threads' speed (balance_threads).
    for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
      const double c0 = wall_s();
      for (std::int64_t b = own.spring_block[t]; b < own.spring_block[t + 1]; ++b) {
        const std::int64_t s0 = b * kSpringBlock, s1 = std::min<std::int64_t>(nvs, s0 + kSpringBlock);
        const int np = static_cast<int>(3 * (s1 - s0));
        // Gather: the current normal of the a-side face (the pair's faces stay close while the
        // springs hold) and each pair's relative displacement increment (solver/spring_gather.hpp).
        const std::int64_t p0 = 3 * s0;
        // Only a pair broken but still paired (flag 1) can be a closed crack. memchr scans the
        // block's flag bytes many at a time; the scalar scan of the doubles it replaces was 8 % of
        // springs_intact's samples (perf). A block with no broken pair needs no flags in its planes.
        const bool any_paired_broken = std::memchr(sbr + p0, 1, static_cast<std::size_t>(np)) != nullptr;
        const bool any_broken = any_nonzero(sbr + p0, static_cast<std::size_t>(np));
        spring_gather(SpringGatherIn{s0, s1, nvs, vsg, x0, u, v, sbr, dt},
                      SpringGatherOut{kB, nrm, dub, any_broken ? brk : nullptr}, !p_.scalar_kernels && spring_vec_ok_[b]);
        double w[2] = {0, 0};
        std::int64_t nslow = np;
        if (p_.scalar_kernels)
          std::fill(slow, slow + np, 1.0);
        else
          nslow = springs_intact(np, nrm, dub, pc + p0, npr, brk, tan_phi, a_damp, breakable, sfn + p0, sfs + p0,
                         sfs + npr + p0, sfs + 2 * npr + p0, sdn + p0, sds + p0, sds + npr + p0,
                         sds + 2 * npr + p0, slow, pf + 3 * p0, w, any_paired_broken, any_broken);
        // The rest (broken, breaking or slipping pairs) through the full kernel; most blocks have
        // none (away from the impact), and skip the scan.
        for (int q = 0; q < (nslow > 0 ? np : 0); ++q) {
          if (slow[q] == 0.0) continue;
          if (slow[q] == 2.0) {  // open, and now too far from its partner: separated (block contact)
            sbr[p0 + q] = 2;
            continue;
          }
          const std::int64_t p = p0 + q;
          const double* c = pc + p;  // its constants, a plane apart
          SpringConsts sc{c[0], c[npr], c[2 * npr], c[3 * npr], tan_phi, beta, breakable};
          sc.lost_far = c[4 * npr];
          const double nq[3] = {nrm[q], nrm[q + kB], nrm[q + 2 * kB]};
          const double dq[3] = {dub[q], dub[q + kB], dub[q + 2 * kB]};
          double fsq[3] = {sfs[p], sfs[npr + p], sfs[2 * npr + p]};
          double dsq[3] = {sds[p], sds[npr + p], sds[2 * npr + p]};
          double fq[3];
          ++n_scalar;
          const bool was_intact = sbr[p] == 0;
          const double fn_before = sfn[p];
          const SpringWork sw = semi_spring_step(sc, nq, dq, dt, sfn[p], fsq, sdn[p], dsq, sbr[p], fq);
          if (was_intact && sbr[p] && sfn[p] == 0.0 && rate_.active()) {  // failed in tension (Eq. 16 (1))
            const double r = rate_.rate(p, fn_before, s_.time, s_.rate_t0[p]);
            const int bin = r < 0.1 ? 0 : r < 1 ? 1 : r < 10 ? 2 : r < 100 ? 3 : r < 1000 ? 4 : 5;
#pragma omp atomic
            ++fail_rates_[bin];
          }
          for (int i = 0; i < 3; ++i) {
            sfs[i * npr + p] = fsq[i];
            sds[i * npr + p] = dsq[i];
            pf[3 * p + i] = fq[i];
          }
          w[0] += sw.work;
          w[1] += sw.damping_work;
        }
        bw[2 * b] = w[0];
        bw[2 * b + 1] = w[1];
      }
      busy_[kBalSprings * own.nt + t].s += wall_s() - c0;
    }
  }
  // The blocks' sums in the blocks' order (the same for any thread count).
  add_block_sums(spring_block_w_, w_spring, w_damp);
  work_local_[kWorkSpring] += w_spring;
  work_local_[kWorkDamp] += w_damp;
  scalar_counts_[1] += n_scalar;
  // Gather per node: the forces of its (at most) 3 pairs in the pairs' order, +F on side b and
  // -F on side a (negation is exact); an unused entry points at the zero pair after the last
  // (solver/spring_gather.hpp).
  // Each thread its own nodes (of its elements).
#pragma omp parallel num_threads(own.nt)
  for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
    const double c0 = wall_s();
    spring_node_gather(own.node[t], own.node[t + 1], node_pairs_.data(), node_side_a_.data(), pf, f_.data(),
                       !p_.scalar_kernels);
    busy_[kBalNodes * own.nt + t].s += wall_s() - c0;
  }
}

void Solver::symmetry_forces() {
  // Symmetry semi-springs (Model::sym_nodes): the node pair with the mirror image opens by
  // 2 du_n and carries no shear; it fails in tension at T A like any virtual surface (Eq. 16).
  // One pass over the pairs (3 per face) with each one's degree of freedom 3 node + axis and its
  // constants kn and T A / 3 laid out beside it (sym_dof_, sym_const_): 19.9 instructions per
  // element-step on plain-1080 where the faces' node, axis and constants were looked up per face.
  const std::size_t np = sym_dof_.size();
  if (np == 0) return;
  const double dt = dt_, beta = p_.beta / m_.params.spring_factor;
  const bool breakable = p_.breakable;
  double* f = f_.data();
  const double* v = s_.v.data();
  const std::int32_t* dof = sym_dof_.data();
  const double* kc = sym_const_.data();
  double* sdn = s_.sym_dn.data();
  double* sfn = s_.sym_fn.data();
  std::uint8_t* sbr = s_.sym_broken.data();
  double w_spring = 0, w_damp = 0;
  // The work per element block of the faces' element, in the faces' order (summed below in the
  // blocks' order: the same for any thread count). A pair's degree of freedom 3 (4 e + i) + axis
  // gives its element e as dof / 12.
  double* bw = sym_block_w_.data();
  // Each thread the faces of its elements, by element block and in the faces' order within one
  // (Solver::ownership; their pairs' nodes are its own; a degree of freedom belongs to one pair
  // only: a block has one face on a plane).
  const Ownership& own = ownership();
  const std::int32_t* faces = own_sym_.list.data();
#pragma omp parallel num_threads(own.nt)
  for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
    const std::int64_t ib = own_sym_.start[t + 1];
    // The current block's work (a run of the list), stored when the run ends.
    std::int64_t cb = -1;
    double ws = 0, wd = 0;
    for (std::int64_t i = own_sym_.start[t]; i < ib; ++i) {
      const std::int64_t fb = dof[3 * static_cast<std::size_t>(faces[i])] / (12 * kElemBlock);
      if (fb != cb) {
        if (cb >= 0) {
          bw[2 * cb] = ws;
          bw[2 * cb + 1] = wd;
        }
        cb = fb;
        ws = wd = 0;
      }
      for (int k = 0; k < 3; ++k) {
        const std::size_t p = 3 * static_cast<std::size_t>(faces[i]) + k;
        if (i + static_cast<std::int64_t>(kSymAhead / 3) < ib) {
          // The faces' nodes are sparse in the node arrays (the blocks on the symmetry planes): the
          // loads of v waited for memory (18 % of this loop's samples on one instruction, perf).
          const std::size_t q = 3 * static_cast<std::size_t>(faces[i + kSymAhead / 3]) + k;
          __builtin_prefetch(v + dof[q]);
          __builtin_prefetch(f + dof[q], 1);
        }
        const std::int32_t o = dof[p];
        const double kn = kc[2 * p], TA = kc[2 * p + 1];
        const double dopen = 2.0 * v[o] * dt;
        sdn[p] += dopen;
        double fn = sfn[p];
        bool active = true;
        if (!sbr[p]) {
          fn -= kn * dopen;
          if (breakable && -fn >= TA) {
            fn = 0.0;
            sbr[p] = 1;
            active = false;
          }
        } else if (sdn[p] < 0) {
          // The crack closed: contact with the mirror image. The mirror node is exactly the
          // node's image, so this pairing never goes astray: no node crosses the plane, broken
          // or eroded.
          fn = -kn * sdn[p];
        } else {
          fn = 0.0;
          active = false;
        }
        sfn[p] = fn;
        const double fd = active && dt > 0 ? -beta * kn * dopen / dt : 0.0;
        // Compression pushes the node off the plane, into the quarter.
        f[o] += fn + fd;
        // This quarter's share of the pair's work (the mirror does the other half).
        ws -= 0.5 * fn * dopen;
        wd -= 0.5 * fd * dopen;
      }
    }
    if (cb >= 0) {
      bw[2 * cb] = ws;
      bw[2 * cb + 1] = wd;
    }
  }
  add_block_sums(sym_block_w_, w_spring, w_damp);
  work_local_[kWorkSpring] += w_spring;
  work_local_[kWorkDamp] += w_damp;
}

void Solver::contact_forces() {
  if (blocks_.enabled()) {
    work_local_[kWorkFriction] += blocks_.apply(m_.x0.data(), s_.u.data(), s_.v.data(), s_.sp_broken.data(),
                                                s_.alive.data(), dt_, drift_live_, f_.data(), s_.block_keys,
                                                s_.block_vals);
    work_local_[kWorkDamp] += blocks_.damping_work();
  }
  if (contact_.ogive()) {
    work_local_[kWorkFriction] +=
        contact_.apply_ogive(m_.x0.data(), s_.u.data(), s_.v.data(), dt_, f_.data(), s_.contact_fs.data(), drift_);
    work_local_[kWorkDamp] += contact_.damping_work();
    return;
  }
  // Positions of this step (u at t).
  x_.resize(s_.u.size());
  const Ownership& own = ownership();
#pragma omp parallel num_threads(own.nt)
  for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
    for (std::int64_t i = own.dof[t]; i < own.dof[t + 1]; ++i) x_[i] = m_.x0[i] + s_.u[i];
    if (t == 0)
      for (std::int64_t i = own.rest_dof_begin; i < own.rest_dof_end; ++i) x_[i] = m_.x0[i] + s_.u[i];
  }
  double wf = contact_.apply(x_.data(), s_.v.data(), dt_, f_.data(), s_.contact_fs.data());
  work_local_[kWorkFriction] += wf;
}

void Solver::integrate() {
  // Eq. 17-19: a = M^-1 F, v(t + dt/2) = v + a dt, u(t + dt) = u + v dt; rollers on the
  // symmetry planes hold the normal velocity at zero.
  const std::int64_t nn = static_cast<std::int64_t>(m_.num_nodes());
  const double dt = dt_, alpha = p_.alpha;
  double* u = s_.u.data();
  double* v = s_.v.data();
  const double* f = f_.data();
  // A roller's degree of freedom has 1/m = 0 in dof_imass_ and starts the step at rest, so the
  // flat loop leaves it exactly at rest: v = 0 + (f 0 - alpha 0) dt = +0, u + 0 dt = u. Only a
  // velocity given to it from outside (an initial velocity across a symmetry plane) needs
  // clearing, as the roller would on the step.
  for (const std::int64_t j : fixed_dofs_) v[j] = 0.0;
  int nonfinite = 0;
  double vmax = 0, vmax_live = 0;
  // Each thread its own nodes' degrees of freedom (the projectile's: thread 0's).
  const Ownership& own = ownership();
  const std::int64_t* live = dof_live_.data();
#pragma omp parallel num_threads(own.nt) reduction(| : nonfinite) reduction(max : vmax, vmax_live)
  for (int t = omp_get_thread_num(); t < own.nt; t += omp_get_num_threads()) {
    const double c0 = wall_s();
    const std::int64_t j0 = own.dof[t], j1 = own.dof[t + 1];
    nonfinite |= integrate_dofs(j1 - j0, dof_imass_.data() + j0, f + j0, dt, alpha, live + j0, v + j0, u + j0, &vmax,
                                &vmax_live);
    if (t == 0) {  // the projectile's, which the serial rigid-body motion below reads and writes
      const std::int64_t r0 = own.rest_dof_begin, r1 = own.rest_dof_end;
      nonfinite |= integrate_dofs(r1 - r0, dof_imass_.data() + r0, f + r0, dt, alpha, live + r0, v + r0, u + r0,
                                  &vmax, &vmax_live);
    }
    busy_[kBalDofs * own.nt + t].s += wall_s() - c0;
  }
  // No node has moved along any axis by more than this since the start (the projectile's nodes
  // are counted before their rigid-body correction below; they are not contact candidates);
  // drift_live_: no node of a live concrete block.
  drift_ += vmax * dt;
  drift_live_ += vmax_live * dt;
  if (nonfinite) {
    std::int64_t bad = nn - 1;  // the last such node, as before
    while (bad > 0 && std::isfinite(u[3 * bad]) && std::isfinite(u[3 * bad + 1]) && std::isfinite(u[3 * bad + 2])) --bad;
    throw UnstableError("node " + std::to_string(bad) + " has a non-finite displacement" + at(s_));
  }
  if (p_.rigid_projectile && !proj_nodes_.empty()) {
    // Rigid projectile (--rigid-projectile): quarter symmetry leaves it one degree of freedom,
    // the translation along z; its acceleration is the resultant force over its mass. The
    // element loop above already moved each node with its own force: undo and move as one.
    double fz = 0, mass = 0, vz0 = 0;
    for (auto i : proj_nodes_) {
      fz += f[3 * i + 2];
      mass += m_.mass[i];
    }
    vz0 = v[3 * proj_nodes_[0] + 2] - f[3 * proj_nodes_[0] + 2] * inv_mass_[proj_nodes_[0]] * dt;
    const double vz = vz0 + fz / mass * dt;
    for (auto i : proj_nodes_) {
      for (int d = 0; d < 3; ++d) u[3 * i + d] -= v[3 * i + d] * dt;
      v[3 * i] = v[3 * i + 1] = 0.0;
      v[3 * i + 2] = vz;
      u[3 * i + 2] += vz * dt;
    }
  }
}

Energy Solver::energy() const {
  Energy en;
  const std::size_t nn = m_.num_nodes(), ne = m_.num_elems(), nvs = m_.num_vs();
  for (std::size_t i = 0; i < nn; ++i) {
    const double* v = &s_.v[3 * i];
    en.kinetic += 0.5 * m_.mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  for (std::size_t e = 0; e < ne; ++e) {
    if (!s_.alive[e]) continue;
    const bool conc = e < m_.num_concrete_elems;
    en.elastic += elastic_energy(&s_.sig[6 * e], conc ? K_c_ : K_p_, conc ? G_c_ : G_p_) * elem_v0_[e];
  }
  if (p_.crushed)
    for (std::size_t e = 0; e < m_.num_concrete_elems; ++e) {
      const double* cr = &s_.crush[2 * e];
      if (s_.alive[e] || !(cr[0] > 0) || !(cr[1] > 0)) continue;
      double X[4][3], g[4][3];
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 3; ++i) X[k][i] = m_.x0[12 * e + 3 * k + i] + s_.u[12 * e + 3 * k + i];
      en.elastic += crushed_energy(tet_gradients(X, g), cr[0], K_c_);
    }
  for (std::size_t p = 0; p < 3 * nvs; ++p) {
    const double kn = m_.vs_kn[p / 3], ks = m_.vs_ks[p / 3];
    const double fs[3] = {s_.sp_fs[p], s_.sp_fs[3 * nvs + p], s_.sp_fs[6 * nvs + p]};
    en.spring += 0.5 * (s_.sp_fn[p] * s_.sp_fn[p] / kn + (fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]) / ks);
  }
  for (std::size_t p = 0; p < 3 * m_.num_sym(); ++p)
    en.spring += 0.25 * s_.sym_fn[p] * s_.sym_fn[p] / m_.sym_kn[p / 3];  // this quarter's half
  en.contact = contact_.energy() + blocks_.energy();
  en.erosion = s_.work[kWorkEroded];
  en.plastic = s_.work[kWorkElem] - en.elastic - en.erosion;
  en.damping = s_.work[kWorkDamp];
  en.interface = s_.work[kWorkSpring] - en.spring;
  en.friction = s_.work[kWorkFriction];
  // Fibres: their kinetic energy plus the work done on their springs and rods (stored + dissipated).
  en.fiber = fibers_.kinetic_energy() + s_.work[kWorkFiber];
  return en;
}

double Solver::tip_depth() const {
  double zmin = 0;
  bool first = true;
  for (auto i : proj_nodes_) {
    double z = m_.x0[3 * i + 2] + s_.u[3 * i + 2];
    if (first || z < zmin) zmin = z;
    first = false;
  }
  return first ? 0.0 : -zmin;
}

double Solver::projectile_velocity() const {
  double mv = 0, mm = 0;
  for (auto i : proj_nodes_) {
    mv += m_.mass[i] * s_.v[3 * i + 2];
    mm += m_.mass[i];
  }
  return mm > 0 ? mv / mm : 0.0;
}

bool Solver::projectile_at_rest() const {
  if (proj_nodes_.empty()) return false;
  return projectile_velocity() >= -p_.rest_velocity;
}

std::int64_t Solver::broken_springs() const {
  std::int64_t n = 0;
  for (auto b : s_.sp_broken) n += b != 0;
  for (auto b : s_.sym_broken) n += b != 0;
  return n;
}

std::int64_t Solver::crack_faces() const {
  std::int64_t n = 0;
  for (std::size_t s = 0; s < m_.num_sym(); ++s)
    n += s_.sym_broken[3 * s] && s_.sym_broken[3 * s + 1] && s_.sym_broken[3 * s + 2];
  for (std::size_t s = 0; s < m_.num_vs(); ++s)
    n += s_.sp_broken[3 * s] && s_.sp_broken[3 * s + 1] && s_.sp_broken[3 * s + 2];
  return n;
}

std::int64_t Solver::eroded_elements() const {
  std::int64_t n = 0;
  for (auto a : s_.alive) n += a == 0;
  return n;
}

}  // namespace cdem
