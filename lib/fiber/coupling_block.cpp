// The baseline copy of the block kernels and the pick of the copy for this CPU: the x86-64-v4
// (AVX-512) or v3 (AVX2) copy where the CPU has it (CDEM_FIBER_BLOCK_X86: the build has them).
#define CDEM_FIBER_BLOCK_NS v1
#include "fiber/coupling_block_impl.hpp"

namespace cdem::fiber {

#if CDEM_FIBER_BLOCK_X86
CDEM_FIBER_DECLARE_BLOCK_COPY(v3)
CDEM_FIBER_DECLARE_BLOCK_COPY(v4)
#endif

namespace {

// The instruction-set level of the copy to run: 4 (AVX-512), 3 (AVX2) or 1; decided once.
int level() {
#if CDEM_FIBER_BLOCK_X86
  static const int l = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return 4;
    if (__builtin_cpu_supports("x86-64-v3")) return 3;
    return 1;
  }();
  return l;
#else
  return 1;
#endif
}

}  // namespace

#if CDEM_FIBER_BLOCK_X86
#define CDEM_FIBER_BLOCK_CALL(f, ...)                  \
  switch (level()) {                                   \
    case 4: return v4::f(__VA_ARGS__);                 \
    case 3: return v3::f(__VA_ARGS__);                 \
    default: return v1::f(__VA_ARGS__);                \
  }
#else
#define CDEM_FIBER_BLOCK_CALL(f, ...) return v1::f(__VA_ARGS__);
#endif

void positions_block(int n, const double* x0, const double* u, std::size_t s, double* xp) {
  CDEM_FIBER_BLOCK_CALL(positions_block, n, x0, u, s, xp)
}

void bonds_block(int n, const double* due, const double* sigsum, const double* vp, const double* axis,
                 std::size_t ps, const double* area, const std::int64_t* skip, std::int64_t* pulled_out,
                 const BondBlockConsts& c, const BondArrays& s, double* force, double* work) {
  CDEM_FIBER_BLOCK_CALL(bonds_block, n, due, sigsum, vp, axis, ps, area, skip, pulled_out, c, s, force, work)
}

void rods_block(int np, int ns, const double* xp, const double* vp, std::size_t vs, const double* rest,
                const RodBlockConsts& c, std::int64_t* broken, double* seg_n, double* fa, double* work) {
  CDEM_FIBER_BLOCK_CALL(rods_block, np, ns, xp, vp, vs, rest, c, broken, seg_n, fa, work)
}

void node_forces_block(int n, const std::int64_t* pos, std::int64_t last, const double* force,
                       const double* fa, int np, double* ff) {
  CDEM_FIBER_BLOCK_CALL(node_forces_block, n, pos, last, force, fa, np, ff)
}

}  // namespace cdem::fiber
