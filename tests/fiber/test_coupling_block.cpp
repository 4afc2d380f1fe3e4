// The block kernels of the fibre coupling (lib/fiber/coupling_block.hpp: bonds, rods; one copy per
// x86-64 level) against the scalar law they replace (coupling.hpp's bond_update, rod.hpp's
// rod_force, and FiberCoupling's stiffness damping of both), bit for bit, on random states that
// cover pull-out events (Eq. 25-27), nodes already pulled out, released (skipped) nodes, rods
// breaking at sigma_t A_f, rods already broken and rods of zero length. The solver's results are
// bit-identical to the scalar code only if this holds for the copy the CPU runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "fiber/coupling.hpp"
#include "fiber/coupling_block.hpp"
#include "fiber/rod.hpp"

namespace cdem::fiber {
CDEM_FIBER_DECLARE_BLOCK_COPY(v1)
#if CDEM_FIBER_BLOCK_X86
CDEM_FIBER_DECLARE_BLOCK_COPY(v3)
CDEM_FIBER_DECLARE_BLOCK_COPY(v4)
#endif
}  // namespace cdem::fiber

using namespace cdem::fiber;
using BF = decltype(&cdem::fiber::v1::bonds_block);
using RF = decltype(&cdem::fiber::v1::rods_block);
using PF = decltype(&cdem::fiber::v1::positions_block);

namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, 8) == 0; }

struct Counts {
  int bad = 0;
  long events = 0, breaks = 0, nz = 0;
};

Counts compare(PF positions_block, BF bonds_block, RF rods_block) {
  Counts out;
  int& bad = out.bad;
  long& events = out.events;
  long& breaks = out.breaks;
  long& nz = out.nz;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1), P(0, 1);
  FiberMaterial mat;
  {
    for (int trial = 0; trial < 200; ++trial) {
      const int n = 8 + rng() % 300;
      const double dt = 1e-8 * (0.5 + P(rng)), beta = (trial % 3 == 0) ? 0.0 : 2e-7, bd = dt > 0 ? beta / dt : 0.0;
      const double scale = std::pow(10.0, -3 + 4 * P(rng));
      std::vector<double> due(3 * n), sigsum(n), vf(3 * n), axis(3 * n), area(n);
      std::vector<BondState> ref(n);
      std::vector<double> fn(n), fs(3 * n), force(3 * n), work(n);
      std::vector<std::int64_t> skip(n), pulled(n);
      for (int k = 0; k < n; ++k) {
        for (int d = 0; d < 3; ++d) { due[k + d * n] = U(rng) * scale * dt; vf[3 * k + d] = U(rng) * scale; }
        double a[3] = {U(rng), U(rng), U(rng)}; const double l = std::sqrt(a[0]*a[0]+a[1]*a[1]+a[2]*a[2]);
        for (int d = 0; d < 3; ++d) axis[3 * k + d] = a[d] / l;
        sigsum[k] = U(rng) * 3e7;
        area[k] = 1e-5 * (0.5 + P(rng));
        BondState& s = ref[k];
        s.pulled_out = P(rng) < 0.2;
        s.cohesion = s.pulled_out ? 0.0 : mat.bond_cohesion;
        s.fn = U(rng) * 200 * scale; for (int d = 0; d < 3; ++d) s.fs[d] = U(rng) * 100 * scale;
        fn[k] = s.fn; for (int d = 0; d < 3; ++d) fs[k + d * n] = s.fs[d]; pulled[k] = s.pulled_out;
        skip[k] = P(rng) < 0.05;
      }
      BondBlockConsts bc{mat.bond_stiffness, mat.lateral_stiffness, mat.bond_friction, dt, bd, mat.bond_cohesion};
      BondArrays ba{fn.data(), {fs.data(), fs.data() + n, fs.data() + 2 * n}};
      // The kernel keeps no cohesion: C_bar until pulled out, then 0 (as bond_update leaves it).
      auto coh = [&](int k) { return pulled[k] ? 0.0 : mat.bond_cohesion; };
      // The velocities and axes as the kernels read them: 3 planes (and the positions, for the
      // rods below, from planes of the rest positions and displacements).
      std::vector<double> x0(3 * n), u(3 * n), xp(3 * n), vp(3 * n), axp(3 * n), x0p(3 * n), up(3 * n);
      for (int k = 0; k < n; ++k) for (int d = 0; d < 3; ++d) { x0[3 * k + d] = (d == 0 ? k * 1e-2 : 0.0) + U(rng) * 1e-4; u[3 * k + d] = U(rng) * 1e-5 * scale; }
      for (int k = 0; k < n; ++k) for (int d = 0; d < 3; ++d) { vp[k + d * n] = vf[3 * k + d]; axp[k + d * n] = axis[3 * k + d]; }
      auto planes = [&] {
        for (int k = 0; k < n; ++k) for (int d = 0; d < 3; ++d) { x0p[k + d * n] = x0[3 * k + d]; up[k + d * n] = u[3 * k + d]; }
        positions_block(n, x0p.data(), up.data(), n, xp.data());
        for (int k = 0; k < n; ++k)
          for (int d = 0; d < 3; ++d)
            if (!same(xp[k + d * n], x0[3 * k + d] + u[3 * k + d])) ++bad;
      };
      planes();
      bonds_block(n, due.data(), sigsum.data(), vp.data(), axp.data(), n, area.data(), skip.data(), pulled.data(), bc, ba, force.data(), work.data());
      for (int k = 0; k < n; ++k) {
        BondState s = ref[k];
        if (skip[k]) {
          if (!same(fn[k], s.fn) || pulled[k] != s.pulled_out || !same(coh(k), s.cohesion)) ++bad;
          for (int d = 0; d < 3; ++d) if (!same(force[k + d * n], 0.0)) ++bad;
          if (!same(work[k], 0.0)) ++bad;  // the caller subtracts it: +0, so it counts nothing
          continue;
        }
        const double due_k[3] = {due[k], due[k + n], due[k + 2 * n]};
        const double duf[3] = {vf[3 * k] * dt, vf[3 * k + 1] * dt, vf[3 * k + 2] * dt};
        const double sigma_m = sigsum[k] / 3.0;
        const BondParams bp = bond_params(mat, area[k]);
        double F[3];
        const bool ev = bond_update(s, bp, &axis[3 * k], duf, due_k, sigma_m, F);
        events += ev;
        const double dd[3] = {duf[0] - due_k[0], duf[1] - due_k[1], duf[2] - due_k[2]};
        if (bd > 0) {
          const double* p = &axis[3 * k];
          const double ddn = p[0] * dd[0] + p[1] * dd[1] + p[2] * dd[2];
          const double kn = s.pulled_out ? 0.0 : bp.kn, ks = bp.ks;
          for (int d = 0; d < 3; ++d) F[d] -= bd * (kn * ddn * p[d] + ks * (dd[d] - ddn * p[d]));
        }
        const double w = F[0] * dd[0] + F[1] * dd[1] + F[2] * dd[2];
        bool ok = same(fn[k], s.fn) && same(coh(k), s.cohesion) && pulled[k] == s.pulled_out && same(work[k], w);
        for (int d = 0; d < 3; ++d) ok = ok && same(fs[k + d * n], s.fs[d]) && same(force[k + d * n], F[d]);
        if (!ok) { if (bad < 5) ADD_FAILURE() << "bond mismatch, trial " << trial << " node " << k; ++bad; }
      }
      // Rods: n nodes in a chain, random rest lengths, stretch around the breaking force.
      const double D = 0.5e-3, af = M_PI * D * D / 4.0;
      RodBlockConsts rc{mat.E * af, mat.tensile_strength * af, dt, bd};
      std::vector<double> rest(n), segn(n), fa(3 * n), wr(n);
      std::vector<std::int64_t> broken(n);
      for (int k = 0; k < n; ++k) broken[k] = P(rng) < 0.1;
      for (int k = 0; k + 1 < n; ++k) {
        double dx[3]; for (int d = 0; d < 3; ++d) dx[d] = (x0[3*k+3+d] + u[3*k+3+d]) - (x0[3*k+d] + u[3*k+d]);
        const double len = std::sqrt(dx[0]*dx[0]+dx[1]*dx[1]+dx[2]*dx[2]);
        rest[k] = len * (1 - 1.6e-2 * P(rng) * (P(rng) < 0.5 ? 1 : -1));  // strain up to 0.8 %: sigma_t / E = 0.8 %
        if (k % 17 == 5) { for (int d = 0; d < 3; ++d) u[3 * k + 3 + d] = u[3 * k + d] - x0[3*k+3+d] + x0[3*k+d]; rest[k] = 1e-2; }  // zero length
      }
      rest[n - 1] = 1.0;
      planes();  // u changed for the zero-length rods
      std::vector<std::int64_t> br0 = broken;
      rods_block(n - 1, n, xp.data(), vp.data(), n, rest.data(), rc, broken.data(), segn.data(), fa.data(), wr.data());
      for (int q = 0; q + 1 < n; ++q) {
        const RodParams r = rod_params(mat, D, rest[q]);
        const double xa[3] = {x0[3*q] + u[3*q], x0[3*q+1] + u[3*q+1], x0[3*q+2] + u[3*q+2]};
        const double xb[3] = {x0[3*q+3] + u[3*q+3], x0[3*q+4] + u[3*q+4], x0[3*q+5] + u[3*q+5]};
        std::uint8_t b = static_cast<std::uint8_t>(br0[q]);
        double f[3];
        const double N = rod_force(xa, xb, r, b, f);
        breaks += (b && !br0[q]); nz += (q % 17 == 5);
        const double rel[3] = {(vf[3*q] - vf[3*q+3]) * dt, (vf[3*q+1] - vf[3*q+4]) * dt, (vf[3*q+2] - vf[3*q+5]) * dt};
        if (bd > 0 && !b) {
          const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
          const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
          if (len > 0) { const double c = -bd * r.stiffness * (rel[0] * d[0] + rel[1] * d[1] + rel[2] * d[2]) / (len * len); for (int i = 0; i < 3; ++i) f[i] += c * d[i]; }
        }
        const double w = f[0] * rel[0] + f[1] * rel[1] + f[2] * rel[2];
        bool ok = same(segn[q], N) && broken[q] == b && same(wr[q], w);
        for (int d = 0; d < 3; ++d) ok = ok && same(fa[q + d * (n - 1)], f[d]);
        if (!ok) { if (bad < 10) ADD_FAILURE() << "rod mismatch, trial " << trial << " pair " << q << ": N " << segn[q] << " against " << N; ++bad; }
      }
    }
  }
  return out;
}

void expect_bitwise(PF p, BF b, RF r) {
  const Counts c = compare(p, b, r);
  EXPECT_EQ(c.bad, 0) << "values that differ from the scalar law";
  EXPECT_GT(c.events, 1000) << "the states must exercise pull-out";
  EXPECT_GT(c.breaks, 1000) << "the states must exercise breakage";
  EXPECT_GT(c.nz, 100) << "the states must have zero-length rods";
}

}  // namespace

TEST(CouplingBlock, DispatchedCopyIsBitIdenticalToTheScalarLaw) { expect_bitwise(&positions_block, &bonds_block, &rods_block); }

TEST(CouplingBlock, BaselineCopyIsBitIdenticalToTheScalarLaw) { expect_bitwise(&v1::positions_block, &v1::bonds_block, &v1::rods_block); }

#if CDEM_FIBER_BLOCK_X86
TEST(CouplingBlock, Avx2CopyIsBitIdenticalToTheScalarLaw) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("x86-64-v3")) GTEST_SKIP() << "no AVX2 on this CPU";
  expect_bitwise(&v3::positions_block, &v3::bonds_block, &v3::rods_block);
}

TEST(CouplingBlock, Avx512CopyIsBitIdenticalToTheScalarLaw) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("x86-64-v4")) GTEST_SKIP() << "no AVX-512 on this CPU";
  expect_bitwise(&v4::positions_block, &v4::bonds_block, &v4::rods_block);
}
#endif
