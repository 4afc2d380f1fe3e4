// The scalar gather of the spring loop and the pick of the AVX2 copy (spring_gather.hpp).
#include "solver/spring_gather.hpp"

#include "core/blend.hpp"
#include "solver/element_kernel.hpp"

namespace cdem {

namespace {

// The scalar loop for surfaces s0 .. s1 - 1 (pairs counted from in.s0).
void gather_scalar(const SpringGatherIn& in, const SpringGatherOut& out, std::int64_t s0, std::int64_t s1) {
  const std::uint32_t* vsg = in.vsg;
  const double *x0 = in.x0, *u = in.u, *v = in.v;
  const int kB = out.stride;
  for (std::int64_t s = s0; s < s1; ++s) {
    const std::uint32_t* g = vsg + 8 * s;  // a0 b0 a1 b1 a2 b2, the normal's 2nd and 3rd node
    if (s + kGatherAhead < in.nvs) {
      // On a mesh that does not fit the cache, ask for the b side's velocities a few faces ahead.
      const std::uint32_t* ga = vsg + 8 * (s + kGatherAhead);
      __builtin_prefetch(v + ga[1]);
      __builtin_prefetch(v + ga[3]);
      __builtin_prefetch(v + ga[5]);
    }
    const std::uint32_t o[3] = {g[0], g[6], g[7]};
    double xa[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) xa[k][i] = x0[o[k] + i] + u[o[k] + i];
    double n[3];
    face_normal(xa[0], xa[1], xa[2], n);  // oriented from a to b (the node order above)
    for (int k = 0; k < 3; ++k) {
      const std::int64_t q = 3 * (s - in.s0) + k;
      const double* va = v + g[2 * k];
      const double* vb = v + g[2 * k + 1];
      for (int i = 0; i < 3; ++i) {
        out.nrm[q + i * kB] = n[i];
        out.dub[q + i * kB] = (vb[i] - va[i]) * in.dt;
      }
      if (out.brk) out.brk[q] = in.sbr[3 * s + k];  // as a double (0, 1, 2): no byte lanes in the kernel
    }
  }
}

}  // namespace

bool spring_gather_vectorised() {
#if CDEM_SPRING_GATHER_X86
  static const bool ok = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("x86-64-v3") != 0;
  }();
  return ok;
#else
  return false;
#endif
}

void spring_gather(const SpringGatherIn& in, const SpringGatherOut& out, bool vec) {
  std::int64_t s = in.s0;
#if CDEM_SPRING_GATHER_X86
  if (vec && spring_gather_vectorised()) {
    const std::int64_t s4 = in.s0 + ((in.s1 - in.s0) & ~std::int64_t{3});
    if (s4 > s) v3::spring_gather4(in, out, s, s4);
    s = s4;
  }
#else
  (void)vec;
#endif
  gather_scalar(in, out, s, in.s1);
}

void spring_node_gather(std::int64_t i0, std::int64_t i1, const std::int32_t* pair_x, const std::uint8_t* side_a,
                        const double* pair_force, double* f, bool vec) {
#if CDEM_SPRING_GATHER_X86
  if (vec && spring_gather_vectorised()) return v3::spring_node_gather(i0, i1, pair_x, side_a, pair_force, f);
#else
  (void)vec;
#endif
  for (std::int64_t i = i0; i < i1; ++i) {
    double a0 = 0, a1 = 0, a2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double* q = pair_force + pair_x[3 * i + k];
      const bool b = ((side_a[i] >> k) & 1) == 0;
      // Branch-free: side a or b is as good as random from node to node (core/blend.hpp).
      a0 += negate_unless(b, q[0]);
      a1 += negate_unless(b, q[1]);
      a2 += negate_unless(b, q[2]);
    }
    f[3 * i] += a0;
    f[3 * i + 1] += a1;
    f[3 * i + 2] += a2;
  }
}

}  // namespace cdem
