// The semi-spring of a virtual-surface node pair (Eq. 15-16) against closed forms, with Table 1's
// strengths on a 6 mm element's face and the stiffness formula of docs/material.md: a bonded pair
// pulled apart breaks at T A, a sheared pair slips at C A + F_n tan(phi); a broken pair carries
// no force while open but keeps its deformation (Eq. 21), and closed again is a crack surface in
// contact (Sec. 2.1): kn (-dn), friction tan(phi) F_n, no cohesion; elastic loading and unloading
// returns to zero; the work and damping of Eq. 18.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "interface/semi_spring.hpp"

using namespace cdem;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Table 1 concrete.
const double kE = 33.1e9, kNu = 0.2, kT = 1.0e6, kC = 12.1e6, kPhi = 40;
const double kK = kE / (3 * (1 - 2 * kNu)), kG = kE / (2 * (1 + kNu));
// A regular tet of edge 6 mm (the fine mesh size at the impact axis): face area and height.
const double kEdge = 6e-3;
const double kFace = std::sqrt(3.0) / 4 * kEdge * kEdge;
const double kVol = kEdge * kEdge * kEdge / (6 * std::sqrt(2.0));
const double kArea = kFace / 3;  // A of Eq. 16: the share of one node pair

SpringConsts table1_consts() {
  const double h = tet_height(kVol, kFace);
  const SpringStiffness k = spring_stiffness(kK, kG, kFace, h, 2 * h, 10.0);
  return SpringConsts{k.kn, k.ks, kT * kArea, kC * kArea, std::tan(kPi * kPhi / 180), 0.0, true};
}

// The state of one node pair, as the solver keeps it (structure-of-arrays there).
struct Pair {
  double fn = 0, fs[3] = {0, 0, 0}, dn = 0, ds[3] = {0, 0, 0};
  std::uint8_t broken = 0;
  double force[3] = {0, 0, 0};  // on b
  SpringWork step(const SpringConsts& c, const double du[3], const double n[3], double dt = 1e-7) {
    return semi_spring_step(c, n, du, dt, fn, fs, dn, ds, broken, force);
  }
};

// A unit normal not along an axis, and a unit tangent orthogonal to it.
const double kN[3] = {2.0 / 3, -1.0 / 3, 2.0 / 3};
const double kTan[3] = {1.0 / std::sqrt(5.0), 2.0 / std::sqrt(5.0), 0.0};

double norm3(const double a[3]) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Force on b = fn n + fs (no damping here).
void expect_force_is_fn_n_plus_fs(const Pair& s, const double n[3]) {
  const double scale = std::fabs(s.fn) + norm3(s.fs) + 1e-300;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.force[i], s.fn * n[i] + s.fs[i], 1e-14 * scale);
}

TEST(SemiSpring, StiffnessFormula) {
  const double h = tet_height(kVol, kFace);
  EXPECT_NEAR(h, kEdge * std::sqrt(2.0 / 3.0), 1e-15);  // regular tet
  const SpringStiffness k = spring_stiffness(kK, kG, kFace, 2 * h, h, 10.0);  // min(h_a, h_b)
  EXPECT_NEAR(k.kn, 10 * (kK + 4 * kG / 3) / h * kFace / 3, 1e-6 * k.kn);
  EXPECT_NEAR(k.ks, 10 * kG / h * kFace / 3, 1e-6 * k.ks);
  EXPECT_NEAR(k.kn / k.ks, (kK + 4 * kG / 3) / kG, 1e-12);
  // Table 1, 6 mm element, factor 10: 36.78 GPa x 10 / 4.899 mm x 5.196 mm2 = 3.90e8 N/m.
  EXPECT_NEAR(k.kn, 3.90e8, 0.01e8);
  // Symmetric in the two blocks.
  const SpringStiffness k2 = spring_stiffness(kK, kG, kFace, h, 2 * h, 10.0);
  EXPECT_EQ(k.kn, k2.kn);
  EXPECT_EQ(k.ks, k2.ks);
}

// Eq. 16 (1): pulled apart at a constant opening per step, the pair breaks on the first step
// whose tensile force reaches T A, then carries nothing while open, its opening still counted.
TEST(SemiSpring, TensionBreaksAtTA) {
  const SpringConsts c = table1_consts();
  const double TA = c.tension;  // Table 1: 1.0 MPa x 5.196 mm2 = 5.196 N
  EXPECT_NEAR(TA, 5.196, 0.001);
  Pair s;
  const double dd = TA / c.kn / 137.3;  // ~137 steps to break
  const double du[3] = {dd * kN[0], dd * kN[1], dd * kN[2]};
  double last_tension = 0;
  int k = 0;
  for (; k < 1000; ++k) {
    s.step(c, du, kN);
    if (s.broken) break;
    last_tension = -s.fn;
    ASSERT_LT(last_tension, TA);
    // Force on b pulls it back toward a (along -n); a gets the opposite.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.force[i], -last_tension * kN[i], 1e-12);
  }
  ASSERT_LT(k, 1000) << "never broke";
  // The step that broke it: (k + 1) dd kn >= T A > k dd kn, exactly.
  EXPECT_GE((k + 1) * dd * c.kn, TA * (1 - 1e-12));
  EXPECT_LT(k * dd * c.kn, TA);
  EXPECT_NEAR(last_tension, TA, 0.01 * TA);
  EXPECT_NEAR(last_tension, TA, c.kn * dd * 1.0001);
  EXPECT_EQ(s.broken, 1);
  EXPECT_EQ(s.fn, 0.0);
  EXPECT_EQ(norm3(s.fs), 0.0);
  EXPECT_EQ(norm3(s.force), 0.0) << "a tensile break transmits nothing on its step";
  // Broken and open: no force, deformation still accumulated (for Eq. 21), in either direction.
  for (int j = 0; j < 50; ++j) {
    s.step(c, du, kN);
    EXPECT_EQ(norm3(s.force), 0.0);
  }
  EXPECT_NEAR(s.dn, (k + 1 + 50) * dd, 1e-9 * dd);
  const double back[3] = {-3 * du[0], -3 * du[1], -3 * du[2]};
  for (int j = 0; j < 10; ++j) {
    s.step(c, back, kN);
    EXPECT_EQ(norm3(s.force), 0.0) << "still open (dn > 0): no force";
  }
  EXPECT_NEAR(s.dn, (k + 1 + 50 - 30) * dd, 1e-9 * dd);
  EXPECT_LT(norm3(s.ds), 1e-9 * dd);
  EXPECT_EQ(s.broken, 1);
}

// Sec. 2.1: a broken pair closed again (dn < 0) is a real surface in contact: normal force
// kn (-dn), Coulomb friction capped at tan(phi) F_n, no cohesion, no tension.
TEST(SemiSpring, BrokenClosedPairIsAFrictionalContact) {
  const SpringConsts c = table1_consts();
  Pair s;
  // Break it in tension with one large opening.
  const double d0 = 2 * c.tension / c.kn;
  const double open[3] = {d0 * kN[0], d0 * kN[1], d0 * kN[2]};
  s.step(c, open, kN);
  ASSERT_EQ(s.broken, 1);
  // Close it past contact: dn = -delta.
  const double delta = 20.0 / c.kn;  // 20 N of compression once closed
  const double close[3] = {-(d0 + delta) * kN[0], -(d0 + delta) * kN[1], -(d0 + delta) * kN[2]};
  s.step(c, close, kN);
  ASSERT_LT(s.dn, 0.0);
  EXPECT_NEAR(s.fn, -c.kn * s.dn, 1e-12 * s.fn);
  EXPECT_NEAR(s.fn, 20.0, 1e-6);
  EXPECT_LT(norm3(s.fs), 1e-12 * s.fn);  // a pure closing: no shear (rounding of dd_s only)
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.force[i], 20.0 * kN[i], 1e-6) << "pushes b off a";
  // Slide it: the friction grows with ks x slip until tan(phi) F_n, never to C A.
  const double fric = s.fn * c.tan_phi;  // 16.78 N, far below C A = 62.9 N
  const double dd = fric / c.ks / 50.3;
  const double dus[3] = {dd * kTan[0], dd * kTan[1], dd * kTan[2]};
  int k = 0;
  for (; k < 200; ++k) {
    s.step(c, dus, kN);
    EXPECT_NEAR(s.fn, 20.0, 1e-6);  // a tangential slide does not change dn
    EXPECT_LE(norm3(s.fs), fric * (1 + 1e-12));
    expect_force_is_fn_n_plus_fs(s, kN);
    if (k < 50) EXPECT_NEAR(norm3(s.fs), (k + 1) * dd * c.ks, 1e-9 * fric);
  }
  EXPECT_NEAR(norm3(s.fs), fric, 1e-12 * fric);
  EXPECT_NEAR(dot3(s.fs, kTan), -fric, 1e-12 * fric) << "friction opposes the slide";
  EXPECT_NEAR(norm3(s.ds), 200 * dd, 1e-9 * dd);
  // Reversing the slide unloads elastically first (ks x reversal), from the cap.
  const double rev[3] = {-dus[0], -dus[1], -dus[2]};
  s.step(c, rev, kN);
  EXPECT_NEAR(norm3(s.fs), fric - c.ks * dd, 1e-9 * fric);
  // Open again: no tension, no friction, deformation kept.
  const double dn_before = s.dn;
  const double reopen[3] = {2 * delta * kN[0], 2 * delta * kN[1], 2 * delta * kN[2]};
  s.step(c, reopen, kN);
  EXPECT_GT(s.dn, 0.0);
  EXPECT_NEAR(s.dn, dn_before + 2 * delta, 1e-12 * delta);
  EXPECT_EQ(s.fn, 0.0);
  EXPECT_EQ(norm3(s.force), 0.0);
  EXPECT_EQ(s.broken, 1);
}

// Eq. 16 (2): pressed with F_n, then sheared at a constant slip per step, the pair breaks on
// the step whose shear force reaches F_n tan(phi) + C A; that step transmits exactly the capped
// force. Afterwards no cohesion: pressed, the crack carries friction tan(phi) F_n; open, nothing.
TEST(SemiSpring, ShearSlipsAtCAPlusFnTanPhi) {
  const SpringConsts c = table1_consts();
  for (double fn_target : {0.0, 20.0, 80.0, -3.0}) {  // N; -3: tension below T A = 5.2 N
    SCOPED_TRACE(fn_target);
    Pair s;
    const double dn = -fn_target / c.kn;  // closing (negative opening) gives compression
    const double dun[3] = {dn * kN[0], dn * kN[1], dn * kN[2]};
    s.step(c, dun, kN);
    ASSERT_EQ(s.broken, 0);
    ASSERT_NEAR(s.fn, fn_target, 1e-9 * (1 + std::fabs(fn_target)));
    const double fmax = s.fn * c.tan_phi + c.cohesion;  // Table 1: 62.87 N + F_n tan 40
    const double dd = fmax / c.ks / 211.7;
    const double dus[3] = {dd * kTan[0], dd * kTan[1], dd * kTan[2]};
    double last = 0;
    int k = 0;
    for (; k < 2000; ++k) {
      s.step(c, dus, kN);
      if (s.broken) break;
      last = norm3(s.fs);
      // The shear force on b opposes b's slip.
      EXPECT_NEAR(dot3(s.fs, kTan), -last, 1e-9 * last);
      expect_force_is_fn_n_plus_fs(s, kN);
    }
    ASSERT_LT(k, 2000);
    EXPECT_EQ(s.broken, 1);
    EXPECT_NEAR(norm3(s.fs), fmax, 1e-12 * fmax) << "capped force on the breaking step";
    expect_force_is_fn_n_plus_fs(s, kN);
    EXPECT_NEAR(s.fn, fn_target, 1e-9 * (1 + std::fabs(fn_target)));
    EXPECT_NEAR(last, fmax, 0.01 * fmax);
    EXPECT_LT(last, fmax);
    EXPECT_GE((k + 1) * dd * c.ks, fmax * (1 - 1e-12));
    // Broken for ever, no cohesion from now on.
    s.step(c, dus, kN);
    EXPECT_EQ(s.broken, 1);
    if (fn_target > 0) {
      // Still closed (dn < 0): contact, friction at tan(phi) F_n.
      EXPECT_NEAR(s.fn, fn_target, 1e-9 * fn_target);
      EXPECT_NEAR(norm3(s.fs), fn_target * c.tan_phi, 1e-9 * fn_target);
      expect_force_is_fn_n_plus_fs(s, kN);
    } else {
      // dn >= 0: open, nothing.
      EXPECT_EQ(s.fn, 0.0);
      EXPECT_EQ(norm3(s.force), 0.0);
    }
    EXPECT_NEAR(norm3(s.ds), (k + 2) * dd, 1e-9 * dd);
  }
}

// Elastic loading and unloading along any path returns to zero force and zero deformation.
TEST(SemiSpring, LoadingAndUnloadingReturnsToZero) {
  const SpringConsts c = table1_consts();
  Pair s;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> nd;
  const int n = 400;
  std::vector<std::array<double, 3>> steps(n);
  const double scale = 0.02 * c.tension / c.kn;  // small: stays well inside the strength
  double fmax = 0;
  for (auto& d : steps) {
    for (double& x : d) x = scale * nd(rng);
    d[0] -= 0.5 * scale * kN[0];  // drift into compression so the path stays intact
    d[1] -= 0.5 * scale * kN[1];
    d[2] -= 0.5 * scale * kN[2];
    s.step(c, d.data(), kN);
    ASSERT_EQ(s.broken, 0);
    fmax = std::max(fmax, std::fabs(s.fn) + norm3(s.fs));
    // Eq. 15 in total form for a fixed normal: fn = -kn dn, fs = -ks ds.
    EXPECT_NEAR(s.fn, -c.kn * s.dn, 1e-9 * fmax);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.fs[i], -c.ks * s.ds[i], 1e-9 * fmax);
  }
  EXPECT_GT(fmax, 0.1 * c.tension);
  for (int k = n - 1; k >= 0; --k) {
    const double back[3] = {-steps[k][0], -steps[k][1], -steps[k][2]};
    s.step(c, back, kN);
    ASSERT_EQ(s.broken, 0);
  }
  EXPECT_LT(std::fabs(s.fn), 1e-12 * fmax);
  EXPECT_LT(norm3(s.fs), 1e-12 * fmax);
  EXPECT_LT(std::fabs(s.dn), 1e-12 * scale * n);
  EXPECT_LT(norm3(s.ds), 1e-12 * scale * n);
  EXPECT_NEAR(spring_energy(c, s.fn, s.fs), 0.0, 1e-20);
}

// A rotating face keeps the in-plane part of the stored shear force: |fs| = f0 cos(a) after a
// rotation by a, and no normal component, so the rotation creates no spurious normal force.
TEST(SemiSpring, ShearForceFollowsTheFacePlane) {
  const SpringConsts c = table1_consts();
  Pair s;
  const double n0[3] = {0, 0, 1};
  const double du[3] = {1e-8, 0, 0};
  s.step(c, du, n0);
  const double f0 = norm3(s.fs);
  ASSERT_NEAR(f0, c.ks * 1e-8, 1e-9 * f0);
  const double a = 0.01;  // rad, about y
  const double n1[3] = {std::sin(a), 0, std::cos(a)};
  const double zero[3] = {0, 0, 0};
  s.step(c, zero, n1);
  ASSERT_EQ(s.broken, 0);
  EXPECT_NEAR(norm3(s.fs), f0 * std::cos(a), 1e-12 * f0);
  EXPECT_NEAR(dot3(s.fs, n1), 0.0, 1e-12 * f0);
  EXPECT_NEAR(dot3(s.force, n1), 0.0, 1e-12 * f0);
}

// Unbreakable springs: breakable = false, or infinite strengths.
TEST(SemiSpring, InfiniteStrengthNeverBreaks) {
  const double du[3] = {1e-3, 2e-3, 3e-3};  // ~1e5 x the strength per step
  SpringConsts off = table1_consts();
  off.breakable = false;
  SpringConsts inf = table1_consts();
  inf.tension = inf.cohesion = std::numeric_limits<double>::infinity();
  for (const SpringConsts& c : {off, inf}) {
    Pair s;
    for (int k = 0; k < 10; ++k) {
      s.step(c, du, kN);
      EXPECT_EQ(s.broken, 0);
    }
    // Still Eq. 15 exactly: fn = -kn dn, fs = -ks ds.
    EXPECT_NEAR(s.fn, -c.kn * s.dn, 1e-12 * c.kn * std::fabs(s.dn));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.fs[i], -c.ks * s.ds[i], 1e-12 * c.ks * norm3(s.ds));
  }
}

// Zero strength (T = 0 or C = 0) does not break a pair while it carries exactly zero force; the
// least tension or shear then breaks it.
TEST(SemiSpring, ZeroStrengthGuard) {
  const double zero[3] = {0, 0, 0};
  SpringConsts z = table1_consts();
  z.tension = z.cohesion = 0;
  z.tan_phi = 0;
  for (int which = 0; which < 3; ++which) {  // T = C = 0; only T = 0; only C = 0
    SpringConsts c = table1_consts();
    if (which != 2) c.tension = 0;
    if (which != 1) c.cohesion = 0;
    for (const SpringConsts& cc : {c, z}) {
      Pair s;
      for (int k = 0; k < 5; ++k) {
        s.step(cc, zero, kN);
        EXPECT_EQ(s.broken, 0);
        EXPECT_EQ(norm3(s.force), 0.0);
      }
    }
  }
  // T = 0: the least opening breaks it; C = 0, tan(phi) = 0: the least slip does.
  const double eps = 1e-15;
  const double open[3] = {eps * kN[0], eps * kN[1], eps * kN[2]};
  const double slide[3] = {eps * kTan[0], eps * kTan[1], eps * kTan[2]};
  Pair a, b;
  a.step(z, open, kN);
  EXPECT_EQ(a.broken, 1);
  b.step(z, slide, kN);
  EXPECT_EQ(b.broken, 1);
  // C = 0 with friction: pure compression carries no shear and does not break.
  SpringConsts f = table1_consts();
  f.cohesion = 0;
  Pair p;
  const double press[3] = {-1e-9 * kN[0], -1e-9 * kN[1], -1e-9 * kN[2]};
  p.step(f, press, kN);
  EXPECT_EQ(p.broken, 0);
  EXPECT_NEAR(p.fn, f.kn * 1e-9, 1e-12 * f.kn * 1e-9);
}

// Work on the springs (SpringWork, for the energy balance) and the viscous damping of Eq. 18,
// on a linear closing in n steps of dd: the work with the end-of-step force is
// kn dd^2 n (n + 1) / 2, the stored energy kn (n dd)^2 / 2; the damping force is
// (beta / dt) kn dd along n and does (beta / dt) kn dd^2 per step.
TEST(SemiSpring, WorkAndDamping) {
  SpringConsts c = table1_consts();
  c.beta = 2e-8;
  const double dt = 1e-7;
  const int n = 100;
  const double dd = 0.5 * c.tension / c.kn / n;
  const double du[3] = {-dd * kN[0], -dd * kN[1], -dd * kN[2]};
  Pair s;
  double work = 0, dwork = 0;
  for (int k = 1; k <= n; ++k) {
    const SpringWork w = s.step(c, du, kN, dt);
    work += w.work;
    dwork += w.damping_work;
    const double fd = c.beta / dt * c.kn * dd;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.force[i], (s.fn + fd) * kN[i], 1e-12 * (s.fn + fd));
    EXPECT_NEAR(w.damping_work, fd * dd, 1e-12 * fd * dd);
  }
  const double e = 0.5 * c.kn * (n * dd) * (n * dd);
  EXPECT_NEAR(spring_energy(c, s.fn, s.fs), e, 1e-12 * e);
  EXPECT_NEAR(work, c.kn * dd * dd * n * (n + 1) / 2, 1e-12 * e);
  EXPECT_NEAR(dwork, n * c.beta / dt * c.kn * dd * dd, 1e-12 * e);
  // A broken open pair is not damped either.
  Pair b;
  const double open[3] = {4 * c.tension / c.kn * kN[0], 4 * c.tension / c.kn * kN[1],
                          4 * c.tension / c.kn * kN[2]};
  const SpringWork w = b.step(c, open, kN, dt);
  ASSERT_EQ(b.broken, 1);
  EXPECT_EQ(norm3(b.force), 0.0);
  EXPECT_EQ(w.work, 0.0);
  EXPECT_EQ(w.damping_work, 0.0);
}

}  // namespace

TEST(SemiSpring, ABrokenPairStaysPairedWhileClosedAndSeparatesOpenAndApart) {
  SpringConsts c = table1_consts();
  c.lost_far = 0.2 * std::sqrt(kFace);  // the solver's: a fifth of the face's size
  const double n[3] = {0, 0, 1};
  Pair p;
  const double pull[3] = {0, 0, 2 * c.tension / c.kn};
  p.step(c, pull, n);
  ASSERT_EQ(p.broken, 1);
  // Pressed back far beyond the contact tolerance (and slid beyond lost_far): still paired, and
  // pushing with kn (-dn), however deep.
  const double press[3] = {0.0, 0.0, -2 * c.tension / c.kn - 5e-4};
  p.step(c, press, n);
  const double slide[3] = {2 * c.lost_far, 0, 0};
  p.step(c, slide, n);
  EXPECT_EQ(p.broken, 1) << "a closed pair is never separated";
  EXPECT_NEAR(p.fn, c.kn * 5e-4, 1e-9 * c.kn * 5e-4);
  // Open again, beyond lost_far from its partner: separated, carrying nothing.
  const double open[3] = {0, 0, 6e-4};
  const SpringWork w = p.step(c, open, n);
  EXPECT_EQ(p.broken, 2);
  EXPECT_EQ(p.fn, 0.0);
  EXPECT_EQ(w.work, 0.0);
  // Open but near its partner (within lost_far): still paired.
  Pair q;
  q.step(c, pull, n);
  const double a_bit[3] = {0.5 * c.lost_far, 0, 0};
  q.step(c, a_bit, n);
  EXPECT_EQ(q.broken, 1);
}
