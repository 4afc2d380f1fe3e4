// The bodies of positions_block, bonds_block, rods_block and node_forces_block (coupling_block.hpp), included
// once per instruction set: coupling_block.cpp (baseline), coupling_block_v3.cpp (AVX2),
// coupling_block_v4.cpp (AVX-512), each compiled with its -march and -ffp-contract=off
// -fno-trapping-math -fno-math-errno (lib/fiber/CMakeLists.txt): no FMA (bit-identical to the
// scalar kernels of coupling.hpp / rod.hpp), and the selects and sqrt vectorise (neither option
// changes a value: they drop the FP exception flags and errno only). Only these functions may be
// defined here (no inline helpers: a copy compiled for AVX-512 must never be picked by the linker
// for another file). CDEM_FIBER_BLOCK_NS names the copy.
//
// Written for GCC's vectoriser: every old value loaded before any store, the stores last and
// unconditional, and no type narrower than 8 bytes (a byte would make the vector length that of
// a byte vector, 32 or 64 lanes, and the loop spill).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fiber/coupling_block.hpp"

namespace cdem::fiber::CDEM_FIBER_BLOCK_NS {

void positions_block(int n, const double* __restrict x0, const double* __restrict u, std::size_t s,
                     double* __restrict xp) {
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < n; ++k) xp[k + d * n] = x0[k + d * s] + u[k + d * s];
}

void bonds_block(
    int n, const double* __restrict due, const double* __restrict sigsum,
    const double* __restrict vp, const double* __restrict axis, std::size_t ps, const double* __restrict area,
    const std::int64_t* __restrict skip, std::int64_t* __restrict pulled_out,
    const BondBlockConsts& c, const BondArrays& s, double* __restrict force,
    double* __restrict work) {
  const double kna = c.kn_per_area, ksa = c.ks_per_area, mu = c.mu, dt = c.dt, bd = c.bd, coh0 = c.cohesion;
  const bool damp = bd > 0;
  double* __restrict sfn = s.fn;
  double* __restrict sf0 = s.fs[0];
  double* __restrict sf1 = s.fs[1];
  double* __restrict sf2 = s.fs[2];
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const double due0 = due[k], due1 = due[k + n], due2 = due[k + 2 * n];
    const double duf0 = vp[k] * dt, duf1 = vp[k + ps] * dt, duf2 = vp[k + 2 * ps] * dt;
    const double sigma_m = sigsum[k] / 3.0;
    const double ar = area[k];
    const double kn = kna * ar, ks = ksa * ar;  // bond_params (Eq. 26)
    const double p0 = axis[k], p1 = axis[k + ps], p2 = axis[k + 2 * ps];
    // bond_update (Eq. 24-27).
    const double dd0 = duf0 - due0, dd1 = duf1 - due1, dd2 = duf2 - due2;
    const double ddn = p0 * dd0 + p1 * dd1 + p2 * dd2;
    const double fn_old = sfn[k], a0 = sf0[k], a1 = sf1[k], a2 = sf2[k];
    const std::int64_t pul_old = pulled_out[k];
    const double coh_old = pul_old != 0 ? 0.0 : coh0;  // C_bar until pulled out, then 0
    const double fn = fn_old - kn * ddn;
    const double t0 = a0 - ks * (dd0 - ddn * p0);
    const double t1 = a1 - ks * (dd1 - ddn * p1);
    const double t2 = a2 - ks * (dd2 - ddn * p2);
    const double fsn = p0 * t0 + p1 * t1 + p2 * t2;
    const double fs0 = t0 - fsn * p0, fs1 = t1 - fsn * p1, fs2 = t2 - fsn * p2;
    const double afn = std::fabs(fn);
    const double pc = sigma_m < 0 ? -sigma_m : 0.0;
    const bool ev = afn > (coh_old + mu * pc) * ar;  // Eq. 25: f_p > 0
    const double fn_new = ev ? std::copysign(mu * pc * ar, fn) : fn;  // Eq. 27
    const bool pulled = (pul_old != 0) | ev;
    double F0 = fn_new * p0 + fs0, F1 = fn_new * p1 + fs1, F2 = fn_new * p2 + fs2;
    // Stiffness damping beta K (relative velocity); S_n undamped once pulled out.
    const double knd = pulled ? 0.0 : kn;
    const double g0 = F0 - bd * (knd * ddn * p0 + ks * (dd0 - ddn * p0));
    const double g1 = F1 - bd * (knd * ddn * p1 + ks * (dd1 - ddn * p1));
    const double g2 = F2 - bd * (knd * ddn * p2 + ks * (dd2 - ddn * p2));
    F0 = damp ? g0 : F0;
    F1 = damp ? g1 : F1;
    F2 = damp ? g2 : F2;
    const bool keep = skip[k] != 0;
    sfn[k] = keep ? fn_old : fn_new;
    sf0[k] = keep ? a0 : fs0;
    sf1[k] = keep ? a1 : fs1;
    sf2[k] = keep ? a2 : fs2;
    pulled_out[k] = keep ? pul_old : static_cast<std::int64_t>(pulled);
    force[k] = keep ? 0.0 : F0;  // a released node: no insertion springs
    force[k + n] = keep ? 0.0 : F1;
    force[k + 2 * n] = keep ? 0.0 : F2;
    work[k] = keep ? 0.0 : F0 * dd0 + F1 * dd1 + F2 * dd2;
  }
}

void rods_block(
    int np, int ns, const double* __restrict xp, const double* __restrict vp, std::size_t vs,
    const double* __restrict rest, const RodBlockConsts& c,
    std::int64_t* __restrict broken, double* __restrict seg_n, double* __restrict fa, double* __restrict work) {
  const double ea = c.ea, brk = c.breaking_force, dt = c.dt, bd = c.bd;
  const bool damp = bd > 0;
  const double* __restrict xp1 = xp + ns;
  const double* __restrict xp2 = xp + 2 * ns;
  const double* __restrict vp1 = vp + vs;
  const double* __restrict vp2 = vp + 2 * vs;
#pragma omp simd
  for (int q = 0; q < np; ++q) {
    const double xa0 = xp[q], xa1 = xp1[q], xa2 = xp2[q];
    const double xb0 = xp[q + 1], xb1 = xp1[q + 1], xb2 = xp2[q + 1];
    // rod_force, with rod_params' E A / l.
    const double l0 = rest[q];
    const double stiff = ea / l0;
    const double d0 = xb0 - xa0, d1 = xb1 - xa1, d2 = xb2 - xa2;
    const double len = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    const double nax = stiff * (len - l0);
    const std::int64_t br = broken[q] | static_cast<std::int64_t>(nax > brk);
    const bool on = !br & (len > 0);
    const double sc = nax / len;  // tension pulls a towards b
    double f0 = on ? sc * d0 : 0.0, f1 = on ? sc * d1 : 0.0, f2 = on ? sc * d2 : 0.0;
    const double r0 = (vp[q] - vp[q + 1]) * dt, r1 = (vp1[q] - vp1[q + 1]) * dt,
                 r2 = (vp2[q] - vp2[q + 1]) * dt;  // du_a - du_b
    // Extension rate along the rod resisted by beta E A / l.
    const double cd = -bd * stiff * (r0 * d0 + r1 * d1 + r2 * d2) / (len * len);
    const bool dmp = damp & on;
    f0 = dmp ? f0 + cd * d0 : f0;
    f1 = dmp ? f1 + cd * d1 : f1;
    f2 = dmp ? f2 + cd * d2 : f2;
    broken[q] = br;
    seg_n[q] = br ? 0.0 : nax;
    fa[q] = f0;
    fa[q + np] = f1;
    fa[q + 2 * np] = f2;
    work[q] = f0 * r0 + f1 * r1 + f2 * r2;
  }
}

void node_forces_block(int n, const std::int64_t* __restrict pos, std::int64_t last,
                       const double* __restrict force, const double* __restrict fa, int np,
                       double* __restrict ff) {
  const double* __restrict fo0 = force;
  const double* __restrict fo1 = force + n;
  const double* __restrict fo2 = force + 2 * n;
  const double* __restrict fa0 = fa;
  const double* __restrict fa1 = fa + np;
  const double* __restrict fa2 = fa + 2 * np;
  double* __restrict o0 = ff;
  double* __restrict o1 = ff + n;
  double* __restrict o2 = ff + 2 * n;
#pragma omp simd
  for (int k = 1; k < n; ++k) {
    // In segment order: segment j - 1 (node k its second node), then segment j (its first).
    const bool prev = pos[k] != 0, next = pos[k] != last;
    const double t0 = prev ? fo0[k] - fa0[k - 1] : fo0[k], t1 = prev ? fo1[k] - fa1[k - 1] : fo1[k],
                 t2 = prev ? fo2[k] - fa2[k - 1] : fo2[k];
    o0[k] = next ? t0 + fa0[k] : t0;
    o1[k] = next ? t1 + fa1[k] : t1;
    o2[k] = next ? t2 + fa2[k] : t2;
  }
  // Node 0 starts its fibre.
  for (int d = 0; d < 3 && n > 0; ++d) ff[d * n] = pos[0] != last ? force[d * n] + fa[d * np] : force[d * n];
}

}  // namespace cdem::fiber::CDEM_FIBER_BLOCK_NS
