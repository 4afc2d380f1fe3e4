// The AVX2 copy of the spring loop's gather (spring_gather.hpp), built with -march=x86-64-v3 and
// no FMA contraction (lib/solver/CMakeLists.txt): four surfaces at a time. Every lane does the
// scalar loop's operations in its order (cross_norm and face_normal of element_kernel.hpp, then
// (v_b - v_a) dt), so the planes it writes are the scalar loop's bit for bit.
#include <immintrin.h>

#include <cstring>

#include "solver/spring_gather.hpp"

namespace cdem::v3 {

namespace {

typedef double v4d __attribute__((vector_size(32)));
typedef long long v4i __attribute__((vector_size(32)));

inline v4d load(const double* p) {
  v4d r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store(double* p, v4d x) { std::memcpy(p, &x, sizeof x); }

// Four rows (x, y, z, w) into the columns x, y, z (lane j: row j); w is dropped.
inline void transpose(v4d r0, v4d r1, v4d r2, v4d r3, v4d& x, v4d& y, v4d& z) {
  const v4d t0 = __builtin_shuffle(r0, r1, v4i{0, 4, 2, 6});  // x0 x1 z0 z1
  const v4d t1 = __builtin_shuffle(r0, r1, v4i{1, 5, 3, 7});  // y0 y1 w0 w1
  const v4d t2 = __builtin_shuffle(r2, r3, v4i{0, 4, 2, 6});  // x2 x3 z2 z3
  const v4d t3 = __builtin_shuffle(r2, r3, v4i{1, 5, 3, 7});  // y2 y3 w2 w3
  x = __builtin_shuffle(t0, t2, v4i{0, 1, 4, 5});
  y = __builtin_shuffle(t1, t3, v4i{0, 1, 4, 5});
  z = __builtin_shuffle(t0, t2, v4i{2, 3, 6, 7});
}

// A surface's value to each of its 3 pairs: lanes of 4 surfaces (c) into the 12 pairs' order,
// 4 pairs per plane slot.
inline void to_pairs(v4d c, double* p) {
  store(p, __builtin_shuffle(c, v4i{0, 0, 0, 1}));
  store(p + 4, __builtin_shuffle(c, v4i{1, 1, 2, 2}));
  store(p + 8, __builtin_shuffle(c, v4i{2, 3, 3, 3}));
}

}  // namespace

void spring_gather4(const SpringGatherIn& in, const SpringGatherOut& out, std::int64_t s0, std::int64_t s1) {
  const std::uint32_t* vsg = in.vsg;
  const double *x0 = in.x0, *u = in.u, *v = in.v;
  const int kB = out.stride;
  const v4d dt = {in.dt, in.dt, in.dt, in.dt};
  const v4d zero = {0, 0, 0, 0}, one = {1, 1, 1, 1};
  for (std::int64_t s = s0; s < s1; s += 4) {
    const std::uint32_t* g = vsg + 8 * s;  // surface s + j at g + 8 j
    // One bounds test for the four surfaces but near the end (four were 5 instructions per element-step).
    const bool all_ahead = s + 3 + kGatherAhead < in.nvs;
    for (int j = 0; j < 4; ++j)
      if (all_ahead || s + j + kGatherAhead < in.nvs) {
        const std::uint32_t* ga = g + 8 * (j + kGatherAhead);
        __builtin_prefetch(v + ga[1]);
        __builtin_prefetch(v + ga[3]);
        __builtin_prefetch(v + ga[5]);
      }
    // The a-side face's nodes a0 and the two that span the normal, x0 + u, in lanes of surfaces.
    v4d px[3], py[3], pz[3];
    for (int k = 0; k < 3; ++k) {
      const int slot = k == 0 ? 0 : 5 + k;  // offsets g[0], g[6], g[7]
      v4d r[4];
      for (int j = 0; j < 4; ++j) {
        const std::uint32_t o = g[8 * j + slot];
        r[j] = load(x0 + o) + load(u + o);
      }
      transpose(r[0], r[1], r[2], r[3], px[k], py[k], pz[k]);
    }
    // face_normal(a0, a1, a2): cross_norm's operations in its order.
    const v4d e1x = px[1] - px[0], e1y = py[1] - py[0], e1z = pz[1] - pz[0];
    const v4d e2x = px[2] - px[0], e2y = py[2] - py[0], e2z = pz[2] - pz[0];
    v4d nx = e1y * e2z - e1z * e2y;
    v4d ny = e1z * e2x - e1x * e2z;
    v4d nz = e1x * e2y - e1y * e2x;
    const v4d l = (v4d)_mm256_sqrt_pd((__m256d)(nx * nx + ny * ny + nz * nz));
    const v4d il = (v4d)((v4i)(one / l) & (l > zero));  // l > 0 ? 1 / l : 0
    nx *= il;
    ny *= il;
    nz *= il;
    const std::int64_t q0 = 3 * (s - in.s0);
    to_pairs(nx, out.nrm + q0);
    to_pairs(ny, out.nrm + q0 + kB);
    to_pairs(nz, out.nrm + q0 + 2 * kB);
    // The 12 pairs' increments (v_b - v_a) dt, transposed 4 pairs at a time (pair q = 3 j + k).
    v4d d[12];
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t* gj = g + 8 * j;
        d[3 * j + k] = (load(v + gj[2 * k + 1]) - load(v + gj[2 * k])) * dt;
      }
    for (int h = 0; h < 3; ++h) {
      v4d x, y, z;
      transpose(d[4 * h], d[4 * h + 1], d[4 * h + 2], d[4 * h + 3], x, y, z);
      store(out.dub + q0 + 4 * h, x);
      store(out.dub + q0 + 4 * h + kB, y);
      store(out.dub + q0 + 4 * h + 2 * kB, z);
      // The broken flags of those 4 pairs, as doubles (0, 1, 2: exact), where the kernel reads them.
      if (!out.brk) continue;
      std::int32_t b4;
      std::memcpy(&b4, in.sbr + 3 * s + 4 * h, sizeof b4);
      store(out.brk + q0 + 4 * h, (v4d)_mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(b4))));
    }
  }
}

namespace {

/// kSideMasks[code][k]: the sign bit in every lane where bit k of code is set (the node is side a
/// of its k-th pair: -F), else 0: one aligned load per pair instead of building the mask from
/// the pair's index (5 of the 11 instructions a pair took).
struct SideMasks {
  alignas(32) long long m[8][3][4];
  constexpr SideMasks() : m{} {
    for (int c = 0; c < 8; ++c)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 4; ++l) m[c][k][l] = ((c >> k) & 1) ? static_cast<long long>(0x8000000000000000ull) : 0;
  }
};
constexpr SideMasks kSideMasks{};

/// Node i's sum in lanes 0-2: 0 + F1 + F2 + F3 as the scalar loop adds them, each F with its sign
/// bit flipped where node i is the pair's side a (lane 3: no use).
inline v4d node_sum(std::int64_t i, const std::int32_t* pair_x, const std::uint8_t* side_a, const double* pair_force) {
  const long long(*m)[4] = kSideMasks.m[side_a[i] & 7];
  v4d acc = {0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    v4i mk;
    std::memcpy(&mk, m[k], sizeof mk);
    acc += (v4d)((v4i)load(pair_force + pair_x[3 * i + k]) ^ mk);
  }
  return acc;
}

}  // namespace

void spring_node_gather(std::int64_t i0, std::int64_t i1, const std::int32_t* pair_x, const std::uint8_t* side_a,
                        const double* pair_force, double* f) {
  std::int64_t i = i0;
  // Four nodes at a time: their 12 forces f[3 i .. 3 i + 11] are 3 rows of 4, the sums shuffled
  // into them (the same f + sum per component). One node at a time, each of its 3 components was a
  // load, a lane extract, an add and a store: 30 of the 105 instructions per element-step.
  for (; i + 4 <= i1; i += 4) {
    const v4d a0 = node_sum(i, pair_x, side_a, pair_force), a1 = node_sum(i + 1, pair_x, side_a, pair_force),
              a2 = node_sum(i + 2, pair_x, side_a, pair_force), a3 = node_sum(i + 3, pair_x, side_a, pair_force);
    double* fi = f + 3 * i;
    store(fi, load(fi) + __builtin_shuffle(a0, a1, v4i{0, 1, 2, 4}));          // x0 y0 z0 x1
    store(fi + 4, load(fi + 4) + __builtin_shuffle(a1, a2, v4i{1, 2, 4, 5}));  // y1 z1 x2 y2
    store(fi + 8, load(fi + 8) + __builtin_shuffle(a2, a3, v4i{2, 4, 5, 6}));  // z2 x3 y3 z3
  }
  for (; i < i1; ++i) {
    const v4d acc = node_sum(i, pair_x, side_a, pair_force);
    f[3 * i] += acc[0];
    f[3 * i + 1] += acc[1];
    f[3 * i + 2] += acc[2];
  }
}

}  // namespace cdem::v3
