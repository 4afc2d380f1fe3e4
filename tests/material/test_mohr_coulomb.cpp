// Mohr-Coulomb with tension cut-off and softening (Eq. 7-14, FLAC3D's formulation) on one
// material point driven by prescribed strain increments, against closed forms: Table 1's
// uniaxial compressive strength 2 C sqrt(N_phi) = 51.90 MPa and tensile strength T = 1.0 MPa
// (reference/checks.md), the return onto the yield surface, the softening of Eq. 14 against
// plastic strains measured from the total strain and the elastic compliance (not from the
// kernel's internals), the branch choice of the h index, and the elastic pre-check.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/error.hpp"
#include "material/mohr_coulomb.hpp"

using namespace cdem;

namespace {

constexpr double kPi = 3.14159265358979323846;
const double kE = 33.1e9, kNu = 0.2, kC = 12.1e6, kT = 1.0e6, kPhi = 40, kPsi = 10;

MohrCoulomb table1(double gamma_f = kDefaultGammaF, double eps_f = kDefaultEpsF) {
  return MohrCoulomb::from(kE, kNu, kC, kT, kPhi, kPsi, gamma_f, eps_f);
}

// Principal values of a Voigt tensor by Eigen's iterative solver: an evaluation independent of
// the kernel's closed form.
Eigen::Vector3d eig(const double a[6]) {
  Eigen::Matrix3d A;
  A << a[0], a[3], a[5], a[3], a[1], a[4], a[5], a[4], a[2];
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A, Eigen::EigenvaluesOnly).eigenvalues();
}

// Elastic strain of a stress by the compliance of E, nu (tensor shear components).
void compliance(const double sig[6], double eps[6]) {
  const double tr = sig[0] + sig[1] + sig[2];
  for (int i = 0; i < 3; ++i) eps[i] = ((1 + kNu) * sig[i] - kNu * tr) / kE;
  for (int i = 3; i < 6; ++i) eps[i] = sig[i] * (1 + kNu) / kE;  // sig / 2G
}

// Voigt (tensor components) <-> matrix, and rotation of a Voigt tensor: Q^T S Q.
Eigen::Matrix3d mat(const double a[6]) {
  Eigen::Matrix3d A;
  A << a[0], a[3], a[5], a[3], a[1], a[4], a[5], a[4], a[2];
  return A;
}
void voigt(const Eigen::Matrix3d& A, double a[6]) {
  a[0] = A(0, 0); a[1] = A(1, 1); a[2] = A(2, 2);
  a[3] = A(0, 1); a[4] = A(1, 2); a[5] = A(2, 0);
}

// One material point under uniaxial stress along the local axis x' of the frame Q (columns:
// local axes in global coordinates): the axial strain is prescribed, the lateral strain
// increments are solved by Newton (finite-difference Jacobian) so that the local sig_y'y' =
// sig_z'z' = 0 after the step's update. With Q a generic rotation every stress is a full tensor
// with two equal principal values: the hardest case for the principal decomposition.
struct UniaxialPoint {
  MohrCoulomb m;
  MCState st;
  Eigen::Matrix3d Q;
  double sig[6] = {0, 0, 0, 0, 0, 0};  // global
  double eps[3] = {0, 0, 0};           // total local normal strains
  double lat[2];                       // last lateral increments: the next Newton start
  int mode = 0;
  double C_used = 0, T_used = 0;       // strengths in force during the last step

  UniaxialPoint(const MohrCoulomb& mm, const Eigen::Matrix3d& q)
      : m(mm), st(mc_initial_state(mm)), Q(q) {
    lat[0] = lat[1] = 0;
  }

  void local_stress(const double g[6], double l[6]) const { voigt(Q.transpose() * mat(g) * Q, l); }

  int eval(double dx, double y, double z, double out[6], MCState& so) const {
    std::memcpy(out, sig, sizeof sig);
    so = st;
    double d[6];
    voigt(Q * Eigen::Vector3d(dx, y, z).asDiagonal() * Q.transpose(), d);
    return mc_update(m, so, out, d);
  }

  void step(double dx) {
    double y = lat[0], z = lat[1];
    if (y == 0 && z == 0) y = z = -kNu * dx;
    double out[6], loc[6];
    MCState so;
    const double tol = 1e-6;  // Pa: 2e-14 of the compressive strength
    bool ok = false;
    for (int it = 0; it < 100; ++it) {
      eval(dx, y, z, out, so);
      local_stress(out, loc);
      const double ry = loc[1], rz = loc[2];
      if (std::fabs(ry) < tol && std::fabs(rz) < tol) { ok = true; break; }
      const double h = 1e-6 * std::max(std::fabs(dx), 1e-12);
      double o1[6], o2[6], l1[6], l2[6];
      MCState s1;
      eval(dx, y + h, z, o1, s1);
      eval(dx, y, z + h, o2, s1);
      local_stress(o1, l1);
      local_stress(o2, l2);
      const double J00 = (l1[1] - ry) / h, J10 = (l1[2] - rz) / h;
      const double J01 = (l2[1] - ry) / h, J11 = (l2[2] - rz) / h;
      const double det = J00 * J11 - J01 * J10;
      y -= (J11 * ry - J01 * rz) / det;
      z -= (-J10 * ry + J00 * rz) / det;
    }
    ASSERT_TRUE(ok) << "lateral Newton did not converge at eps_x'x' = " << eps[0];
    C_used = st.C;
    T_used = st.T;
    mode = eval(dx, y, z, out, so);
    std::memcpy(sig, out, sizeof sig);
    st = so;
    eps[0] += dx;
    eps[1] += y;
    eps[2] += z;
    lat[0] = y;
    lat[1] = z;
  }

  double axial() const {
    double l[6];
    local_stress(sig, l);
    return l[0];
  }

  // Local plastic strain = total - compliance x stress; ep[3..5] the local shear parts.
  void plastic_strain(double ep[6]) const {
    double l[6], ee[6];
    local_stress(sig, l);
    compliance(l, ee);
    for (int i = 0; i < 3; ++i) ep[i] = eps[i] - ee[i];
    for (int i = 3; i < 6; ++i) ep[i] = -ee[i];
  }
};

Eigen::Matrix3d generic_rotation() {
  return Eigen::Quaterniond(Eigen::Vector4d(0.3, -0.5, 0.7, 0.2).normalized()).toRotationMatrix();
}

// FLAC3D's shear measure of a plastic strain with fixed principal directions:
// sqrt(1/2 sum (e_i - e_m)^2).
double shear_measure(const double ep[3]) {
  const double em = (ep[0] + ep[1] + ep[2]) / 3;
  return std::sqrt(0.5 * ((ep[0] - em) * (ep[0] - em) + (ep[1] - em) * (ep[1] - em) +
                          (ep[2] - em) * (ep[2] - em)));
}

TEST(MohrCoulomb, TableOneConstants) {
  const MohrCoulomb m = table1();
  // checks.md: N_phi = 4.5989, sqrt = 2.1445, N_psi = 1.4203; N = tan^2(45 + angle/2).
  EXPECT_NEAR(m.N_phi, std::pow(std::tan((45 + kPhi / 2) * kPi / 180), 2), 1e-12);
  EXPECT_NEAR(m.N_psi, std::pow(std::tan((45 + kPsi / 2) * kPi / 180), 2), 1e-12);
  EXPECT_NEAR(m.N_phi, 4.5989, 5e-5);
  EXPECT_NEAR(m.sqrt_N_phi, 2.1445, 5e-5);
  EXPECT_NEAR(m.N_psi, 1.4203, 5e-5);
  EXPECT_NEAR(2 * m.C0 * m.sqrt_N_phi / 1e6, 51.90, 0.005);
  EXPECT_NEAR(m.alpha_P, std::sqrt(1 + m.N_phi * m.N_phi) + m.N_phi, 1e-12);
  // The apex C / tan(phi) = 14.42 MPa is above T: Table 1's T is in force.
  EXPECT_EQ(m.tension_cap(m.C0, m.T0), m.T0);
  EXPECT_NEAR(m.tension_cap(m.C0, 1e9), kC / std::tan(kPhi * kPi / 180), 1e-6);
}

void expect_input_error(double C, double T, double phi, double psi, double gf, double ef,
                        const std::string& word) {
  try {
    MohrCoulomb::from(kE, kNu, C, T, phi, psi, gf, ef);
    ADD_FAILURE() << "no error for " << word;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

TEST(MohrCoulomb, RejectsUnphysicalValues) {
  expect_input_error(-1, kT, kPhi, kPsi, 0.1, 0.05, "cohesion");
  expect_input_error(kC, -1, kPhi, kPsi, 0.1, 0.05, "tensile strength");
  expect_input_error(kC, kT, 90, kPsi, 0.1, 0.05, "friction");
  expect_input_error(kC, kT, -5, 0, 0.1, 0.05, "friction");
  expect_input_error(kC, kT, kPhi, 45, 0.1, 0.05, "dilation");
  expect_input_error(kC, kT, kPhi, -1, 0.1, 0.05, "dilation");
  expect_input_error(kC, kT, kPhi, kPsi, 0, 0.05, "gamma_f");
  expect_input_error(kC, kT, kPhi, kPsi, 0.1, -1, "eps_f");
  try {
    MohrCoulomb::from(0, kNu, kC, kT, kPhi, kPsi);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Young"), std::string::npos);
  }
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(MohrCoulomb::from(kE, kNu, kC, kT, kPhi, kPsi, inf, inf));
}

// An elastic step is Eq. 7 exactly, bit for bit, and leaves the state alone.
TEST(MohrCoulomb, ElasticStepIsEquationSeven) {
  const MohrCoulomb m = table1();
  MCState st = mc_initial_state(m);
  const double s0[6] = {-10e6, -4e6, -6e6, 1e6, -2e6, 0.5e6};
  const double d[6] = {-1e-5, 3e-6, 2e-6, 1e-6, -4e-6, 2e-6};
  double sig[6], ref[6];
  std::memcpy(sig, s0, sizeof sig);
  std::memcpy(ref, s0, sizeof ref);
  double dp[6];
  EXPECT_EQ(mc_update(m, st, sig, d, dp), kMCElastic);
  // Eq. 7 written out: 2G deps + (K - 2G/3) dtheta delta.
  const double th = d[0] + d[1] + d[2];
  for (int i = 0; i < 6; ++i) {
    const double e = s0[i] + 2 * m.G * d[i] + (i < 3 ? (m.K - 2 * m.G / 3) * th : 0.0);
    EXPECT_NEAR(sig[i], e, 1e-9 * 1e7);
  }
  elastic_update(m.K, m.G, ref, d);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(sig[i], ref[i]);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(dp[i], 0.0);
  EXPECT_EQ(st.C, m.C0);
  EXPECT_EQ(st.T, m.T0);
  EXPECT_EQ(st.gamma_p, 0.0);
  EXPECT_EQ(st.eps_p, 0.0);
  // The same through the full path (no pre-check).
  MCState st2 = mc_initial_state(m);
  double sig2[6];
  std::memcpy(sig2, s0, sizeof sig2);
  EXPECT_EQ(mc_update_full(m, st2, sig2, d), kMCElastic);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(sig2[i], ref[i]);
}

// Uniaxial compression: the peak is 2 C sqrt(N_phi) = 51.90 MPa; after yield the stress is on
// f_s = 0; the plastic strains follow FLAC3D's flow rule (1, 0, -N_psi); C softens by Eq. 14
// with gamma_p measured from the plastic strain, and reaches zero.
void uniaxial_compression(const Eigen::Matrix3d& Q) {
  const MohrCoulomb m = table1();
  UniaxialPoint pt(m, Q);
  const double fc = 2 * kC * m.sqrt_N_phi;  // 51.90 MPa
  const double de = -2e-6;                  // peak at ~ -1.57e-3: ~780 elastic steps
  double peak = 0;
  int plastic_steps = 0, first_plastic = -1;
  double worst_fs = 0, worst_soft = 0, worst_flow = 0, worst_gamma = 0;
  for (int k = 0; k < 200000 && pt.st.C > 0; ++k) {
    pt.step(de);
    if (::testing::Test::HasFatalFailure()) return;
    peak = std::max(peak, -pt.axial());
    if (pt.mode == kMCElastic) {
      EXPECT_EQ(plastic_steps, 0) << "elastic step after yield at " << k;  // monotonic loading
      continue;
    }
    ASSERT_EQ(pt.mode, kMCShear) << "step " << k;
    if (first_plastic < 0) first_plastic = k;
    ++plastic_steps;
    // On the yield surface of the strengths in force during the step.
    const Eigen::Vector3d s = eig(pt.sig);
    const double fs = s(0) - s(2) * m.N_phi + 2 * pt.C_used * m.sqrt_N_phi;
    worst_fs = std::max(worst_fs, std::fabs(fs) / fc);
    // Plastic strains from the total strain and the compliance.
    double ep[6];
    pt.plastic_strain(ep);
    const double lat_big = std::fabs(ep[1]) > std::fabs(ep[2]) ? ep[1] : ep[2];
    const double lat_small = std::fabs(ep[1]) > std::fabs(ep[2]) ? ep[2] : ep[1];
    worst_flow = std::max(worst_flow, std::fabs(lat_big / ep[0] + m.N_psi));  // -N_psi
    worst_flow = std::max(worst_flow, std::fabs(lat_small / ep[0]));          // 0
    const double pr[3] = {ep[0], lat_small, lat_big};
    const double gamma = shear_measure(pr);
    worst_gamma = std::max(worst_gamma, std::fabs(pt.st.gamma_p - gamma) / gamma);
    // Eq. 14 with the measured gamma_p.
    const double C_expect = kC * std::max(0.0, 1 - gamma / m.gamma_f);
    worst_soft = std::max(worst_soft, std::fabs(pt.st.C - C_expect) / kC);
  }
  EXPECT_NEAR(peak, fc, 0.005 * fc);
  EXPECT_NEAR(peak, fc, 1e-9 * fc) << "the first yield is exactly on the surface";
  EXPECT_NEAR(first_plastic * -de, fc / kE, 2 * -de) << "yield strain fc / E";
  EXPECT_GT(plastic_steps, 100);
  EXPECT_LT(worst_fs, 1e-9);
  EXPECT_LT(worst_flow, 1e-6);
  EXPECT_LT(worst_gamma, 1e-6);
  EXPECT_LT(worst_soft, 1e-6);
  // Softened to zero: C = 0 exactly, and with it the apex cap removes the tensile strength; the
  // uniaxial strength is gone.
  EXPECT_EQ(pt.st.C, 0.0);
  EXPECT_GE(pt.st.gamma_p, m.gamma_f);
  pt.step(de);
  pt.step(de);
  EXPECT_LT(std::fabs(pt.axial()), 1e-6 * fc);
}

TEST(MohrCoulomb, UniaxialCompression) { uniaxial_compression(Eigen::Matrix3d::Identity()); }
TEST(MohrCoulomb, UniaxialCompressionRotated) { uniaxial_compression(generic_rotation()); }

// Uniaxial tension: the peak is T = 1.0 MPa; after yield sigma_xx = T(t); eps_p is the plastic
// axial strain and T softens by Eq. 14 to zero.
void uniaxial_tension(const Eigen::Matrix3d& Q) {
  const MohrCoulomb m = table1(kDefaultGammaF, 0.005);  // eps_f small: fewer steps to zero
  UniaxialPoint pt(m, Q);
  const double de = 1e-7;  // yield at T / E = 3.0e-5: ~300 elastic steps
  double peak = 0;
  int plastic_steps = 0;
  double worst_on = 0, worst_eps = 0, worst_soft = 0;
  for (int k = 0; k < 100000 && pt.st.T > 0; ++k) {
    pt.step(de);
    if (::testing::Test::HasFatalFailure()) return;
    peak = std::max(peak, pt.axial());
    if (pt.mode == kMCElastic) {
      EXPECT_EQ(plastic_steps, 0);
      continue;
    }
    ASSERT_EQ(pt.mode, kMCTension) << "step " << k;
    ++plastic_steps;
    worst_on = std::max(worst_on, std::fabs(pt.axial() - pt.T_used) / kT);
    double ep[6];
    pt.plastic_strain(ep);
    worst_eps = std::max(worst_eps, std::fabs(pt.st.eps_p - ep[0]) / ep[0]);
    // Tension flow is along sigma3 only: no lateral plastic strain.
    EXPECT_LT(std::fabs(ep[1]) + std::fabs(ep[2]), 1e-9 * ep[0]);
    EXPECT_LT(std::fabs(ep[3]) + std::fabs(ep[4]) + std::fabs(ep[5]), 1e-9 * ep[0]);
    const double T_expect = kT * std::max(0.0, 1 - ep[0] / m.eps_f);
    worst_soft = std::max(worst_soft, std::fabs(pt.st.T - T_expect) / kT);
  }
  EXPECT_NEAR(peak, kT, 0.005 * kT);
  EXPECT_NEAR(peak, kT, 1e-9 * kT);
  EXPECT_GT(plastic_steps, 100);
  EXPECT_LT(worst_on, 1e-9);
  EXPECT_LT(worst_eps, 1e-6);
  EXPECT_LT(worst_soft, 1e-6);
  EXPECT_EQ(pt.st.T, 0.0);
  EXPECT_GE(pt.st.eps_p, m.eps_f);
  EXPECT_EQ(pt.st.C, kC) << "tension does not soften the cohesion";
  pt.step(de);
  EXPECT_LT(std::fabs(pt.axial()), 1e-6 * kT);
}

TEST(MohrCoulomb, UniaxialTension) { uniaxial_tension(Eigen::Matrix3d::Identity()); }
TEST(MohrCoulomb, UniaxialTensionRotated) { uniaxial_tension(generic_rotation()); }

// Eq. 14 on one known plastic step: a diagonal trial stress (principal axes = x, y, z) beyond
// the shear surface; lambda from Eq. 11 by hand, gamma_p from FLAC3D's measure, C from Eq. 14.
TEST(MohrCoulomb, SofteningOfOneKnownStep) {
  const MohrCoulomb m = table1(0.01, 0.02);
  MCState st = mc_initial_state(m);
  double sig[6] = {-80e6, -5e6, -2e6, 0, 0, 0};
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  double dp[6];
  ASSERT_EQ(mc_update(m, st, sig, zero, dp), kMCShear);
  const double fs = -80e6 + 2e6 * m.N_phi + 2 * kC * m.sqrt_N_phi;
  const double a1 = m.alpha1, a2 = m.alpha2, Np = m.N_psi;
  const double lam = fs / ((a1 - a2 * Np) - (-a1 * Np + a2) * m.N_phi);
  EXPECT_NEAR(sig[0], -80e6 - lam * (a1 - a2 * Np), 1e-6);
  EXPECT_NEAR(sig[1], -5e6 - lam * a2 * (1 - Np), 1e-6);
  EXPECT_NEAR(sig[2], -2e6 - lam * (-a1 * Np + a2), 1e-6);
  EXPECT_NEAR(dp[0], lam, 1e-12 * std::fabs(lam));
  EXPECT_EQ(dp[1], 0.0);
  EXPECT_NEAR(dp[2], -lam * Np, 1e-12 * std::fabs(lam));
  const double pr[3] = {lam, 0, -lam * Np};
  EXPECT_NEAR(st.gamma_p, shear_measure(pr), 1e-12 * shear_measure(pr));
  EXPECT_NEAR(st.C, kC * (1 - st.gamma_p / 0.01), 1e-6);
  EXPECT_EQ(st.T, kT);
  // The flat-array overload gives the same.
  double flat[4] = {kC, kT, 0, 0};
  double sig2[6] = {-80e6, -5e6, -2e6, 0, 0, 0};
  ASSERT_EQ(mc_update(m, flat, sig2, zero), kMCShear);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(sig2[i], sig[i]);
  EXPECT_EQ(flat[0], st.C);
  EXPECT_EQ(flat[2], st.gamma_p);
  // Plastic work density sig : dp > 0 (tensor shear counted twice by contract).
  EXPECT_GT(contract(sig, dp), 0.0);
  // The plastic strain is the stress correction through the compliance:
  // sig_trial - sig = D dp.
  double corr[6] = {-80e6 - sig[0], -5e6 - sig[1], -2e6 - sig[2], 0, 0, 0}, ec[6];
  compliance(corr, ec);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ec[i], dp[i], 1e-12 * std::fabs(lam));
}

// The corner between the shear and tension branches: h decides (Eq. 10).
TEST(MohrCoulomb, CornerRegionsPickTheBranchOfH) {
  const MohrCoulomb m = table1();
  const double csn = 2 * kC * m.sqrt_N_phi;
  const double sigP = kT * m.N_phi - csn;  // sigma1 at the corner (sigma3 = T)
  for (double delta : {1e3, 1e5, 1e6, 5e6}) {
    // Beyond both surfaces, h < 0: shear.
    {
      const double s[3] = {sigP - 2 * delta / m.alpha_P, sigP - 2 * delta / m.alpha_P, kT + delta};
      const MCIndices ix = mc_indices(m, kC, kT, s);
      ASSERT_LT(ix.fs, 0);
      ASSERT_GT(ix.ft, 0);
      ASSERT_LT(ix.h, 0);
      EXPECT_EQ(mc_return(m, kC, kT, s).mode, kMCShear) << delta;
      MCState st = mc_initial_state(m);
      double sig[6] = {s[0], s[1], s[2], 0, 0, 0};
      const double z[6] = {0, 0, 0, 0, 0, 0};
      EXPECT_EQ(mc_update(m, st, sig, z), kMCShear);
      EXPECT_NEAR(sig[0] - sig[2] * m.N_phi + csn, 0.0, 1e-9 * csn);
    }
    // Beyond both surfaces, h > 0: tension; sigma3 returns to T exactly.
    {
      const double s[3] = {sigP - 0.5 * delta / m.alpha_P, sigP - 0.5 * delta / m.alpha_P,
                           kT + delta};
      const MCIndices ix = mc_indices(m, kC, kT, s);
      ASSERT_LT(ix.fs, 0);
      ASSERT_GT(ix.ft, 0);
      ASSERT_GT(ix.h, 0);
      EXPECT_EQ(mc_return(m, kC, kT, s).mode, kMCTension) << delta;
      MCState st = mc_initial_state(m);
      double sig[6] = {s[0], s[1], s[2], 0, 0, 0};
      const double z[6] = {0, 0, 0, 0, 0, 0};
      EXPECT_EQ(mc_update(m, st, sig, z), kMCTension);
      EXPECT_NEAR(sig[2], kT, 1e-9 * kT);
      EXPECT_NEAR(sig[0], s[0] - delta * m.alpha2 / m.alpha1, 1e-9 * csn);
    }
  }
  // Exactly at the corner: on both surfaces, elastic.
  const double c[3] = {sigP, sigP, kT};
  EXPECT_EQ(mc_return(m, kC, kT, c).mode, kMCElastic);
  // h = 0 exactly goes to shear (h <= 0): on a material with values exact in binary
  // (phi = 0: N_phi = 1, alpha_P = 1 + sqrt 2 is not exact, so set the indices by hand).
  MohrCoulomb mh = m;
  mh.alpha_P = 2.0;
  mh.N_phi = 1.0;
  mh.sqrt_N_phi = 1.0;
  mh.tan_phi = 0.0;
  // C = 4, T = 1: sigma_P = 1 - 8 = -7; s1 = -7.5, s3 = 2: f_t = 1, h = 1 + 2 (-0.5) = 0,
  // f_s = -7.5 - 2 + 8 = -1.5.
  const double e[3] = {-7.5, -7.5, 2.0};
  const MCIndices ix = mc_indices(mh, 4.0, 1.0, e);
  ASSERT_EQ(ix.h, 0.0);
  ASSERT_LT(ix.fs, 0.0);
  EXPECT_EQ(mc_return(mh, 4.0, 1.0, e).mode, kMCShear);
  const double e2[3] = {-7.5 + 1e-12, -7.5, 2.0};
  EXPECT_EQ(mc_return(mh, 4.0, 1.0, e2).mode, kMCTension);
}

// Biaxial and triaxial tension: the return goes to the edge sigma2 = sigma3 = T and to the
// point sigma = T; and the apex cap C / tan(phi) on a material whose T exceeds it.
TEST(MohrCoulomb, MultiaxialTensionAndApex) {
  const MohrCoulomb m = table1();
  const double z[6] = {0, 0, 0, 0, 0, 0};
  {
    MCState st = mc_initial_state(m);
    double sig[6] = {-1e6, 3e6, 4e6, 0, 0, 0};
    ASSERT_EQ(mc_update(m, st, sig, z), kMCTension);
    EXPECT_NEAR(sig[1], kT, 1e-9 * kT);
    EXPECT_NEAR(sig[2], kT, 1e-9 * kT);
    // lambda2 + lambda3 = (f_t2 + f_t3) / (alpha1 + alpha2); sigma1 -= alpha2 (lambda2 + lambda3).
    const double lsum = (2e6 + 3e6) / (m.alpha1 + m.alpha2);
    EXPECT_NEAR(sig[0], -1e6 - m.alpha2 * lsum, 1e-6);
    EXPECT_NEAR(st.eps_p, lsum, 1e-12 * lsum);
  }
  {
    MCState st = mc_initial_state(m);
    double sig[6] = {2e6, 3e6, 4e6, 0, 0, 0};
    ASSERT_EQ(mc_update(m, st, sig, z), kMCTension);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(sig[i], kT, 1e-9 * kT);
    EXPECT_NEAR(st.eps_p, (1e6 + 2e6 + 3e6) / (3 * m.K), 1e-12);
  }
  {
    // Only sigma3 above T, sigma2 above T before but not after Eq. 13: Eq. 13 alone.
    MCState st = mc_initial_state(m);
    const double s2 = kT + 0.5 * 3e6 * m.alpha2 / m.alpha1;
    double sig[6] = {-1e6, s2, kT + 3e6, 0, 0, 0};
    ASSERT_EQ(mc_update(m, st, sig, z), kMCTension);
    EXPECT_NEAR(sig[2], kT, 1e-9 * kT);
    EXPECT_NEAR(sig[1], s2 - 3e6 * m.alpha2 / m.alpha1, 1e-6);
    EXPECT_NEAR(st.eps_p, 3e6 / m.alpha1, 1e-15);
  }
  {
    // T0 = 20 MPa exceeds the apex 12.1 / tan 40 = 14.42 MPa: hydrostatic tension stops there.
    const MohrCoulomb mt = MohrCoulomb::from(kE, kNu, kC, 20e6, kPhi, kPsi);
    MCState st = mc_initial_state(mt);
    double sig[6] = {16e6, 16e6, 16e6, 0, 0, 0};
    ASSERT_EQ(mc_update(mt, st, sig, z), kMCTension);
    const double apex = kC / std::tan(kPhi * kPi / 180);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(sig[i], apex, 1e-9 * apex);
  }
}

// Random trial stresses: the pre-check never skips a yielding state (results bit-identical to
// the full path), it does skip a good share of the elastic ones, and every non-corner shear
// return lands on f_s = 0 to 1e-9 (checked by an independent eigen-solver).
TEST(MohrCoulomb, RandomStatesPrecheckAndReturn) {
  const MohrCoulomb m = table1();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N;
  int n_elastic = 0, n_skipped = 0, n_skipped2 = 0, n_shear = 0, n_tension = 0, n_corner = 0;
  int n_lode = 0, n_lode_not_circle = 0, n_circle = 0;
  double worst_fs = 0, worst_ft = 0, worst_cons = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    MCState st = mc_initial_state(m);
    if (k % 3 == 1) { st.C = kC * U(rng); st.T = kT * U(rng); }
    if (k % 17 == 5) { st.C = 0; st.T = 0; }
    // Mean stress in [-80, 5] MPa, deviatoric principal values up to ~60 MPa, random axes.
    const double p = -80e6 + 85e6 * U(rng);
    const double amp = 60e6 * U(rng) * U(rng);
    Eigen::Vector3d d(N(rng), N(rng), N(rng));
    d -= Eigen::Vector3d::Constant(d.mean());
    if (d.norm() > 0) d *= amp / d.norm();
    const Eigen::Matrix3d Q =
        Eigen::Quaterniond(Eigen::Vector4d(N(rng), N(rng), N(rng), N(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Matrix3d S = Q * (d + Eigen::Vector3d::Constant(p)).asDiagonal() * Q.transpose();
    const double s0[6] = {S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(2, 0)};
    // A strain increment too, so that the trial differs from the start.
    double de[6];
    for (double& x : de) x = 1e-5 * N(rng);

    double a[6], b[6], tr[6], dpa[6], dpb[6];
    std::memcpy(a, s0, sizeof a);
    std::memcpy(b, s0, sizeof b);
    std::memcpy(tr, s0, sizeof tr);
    elastic_update(m.K, m.G, tr, de);
    MCState sa = st, sb = st;
    const double C_used = st.C, Tc = m.tension_cap(st.C, st.T);
    const bool skip1 = mc_surely_elastic(m, C_used, Tc, tr);
    const bool skip2 = !skip1 && mc_elastic_by_invariants(m, C_used, Tc, tr, stress_invariants(tr));
    const bool skip = skip1 || skip2;
    n_skipped2 += skip2;
    const bool lode = mc_elastic_by_lode_bound(m, C_used, Tc, tr);
    n_lode += lode;
    n_lode_not_circle += lode && !skip1;
    n_circle += skip1;
    const int ma = mc_update(m, sa, a, de, dpa);
    const int mb = mc_update_full(m, sb, b, de, dpb);
    ASSERT_EQ(ma, mb) << k;
    for (int i = 0; i < 6; ++i) {
      ASSERT_EQ(a[i], b[i]) << k;
      ASSERT_EQ(dpa[i], dpb[i]) << k;
    }
    ASSERT_EQ(sa.C, sb.C);
    ASSERT_EQ(sa.T, sb.T);
    ASSERT_EQ(sa.gamma_p, sb.gamma_p);
    ASSERT_EQ(sa.eps_p, sb.eps_p);
    const Eigen::Vector3d et = eig(tr);
    const MCIndices ix = mc_indices(m, C_used, st.T, et.data());
    if (lode) {
      ASSERT_GE(ix.fs, 0) << "the Lode-angle bound skipped a shear-yielding state " << k;
      ASSERT_LE(ix.ft, 0) << "the Lode-angle bound skipped a tension-yielding state " << k;
      ASSERT_EQ(ma, kMCElastic);
    }
    if (skip) {
      ++n_skipped;
      ASSERT_GE(ix.fs, 0) << "pre-check skipped a shear-yielding state " << k;
      ASSERT_LE(ix.ft, 0) << "pre-check skipped a tension-yielding state " << k;
      ASSERT_EQ(ma, kMCElastic);
    }
    const double scale = std::max(2 * C_used * m.sqrt_N_phi, et.cwiseAbs().maxCoeff());
    // sig_new = sig_trial - D dp: the correction is elastic moduli times the plastic strain.
    double corr[6];
    for (int i = 0; i < 6; ++i) corr[i] = tr[i] - a[i];
    double ec[6];
    compliance(corr, ec);
    for (int i = 0; i < 6; ++i)
      worst_cons = std::max(worst_cons, std::fabs(ec[i] - dpa[i]) * kE / scale);
    if (ma == kMCElastic) {
      ++n_elastic;
    } else if (ma == kMCShear) {
      ++n_shear;
      // The corrected principal values in the trial's order; a corner if the order changed.
      MCReturn r = mc_return(m, C_used, st.T, et.data());
      const double c0 = et(0) + r.ds[0], c1 = et(1) + r.ds[1], c2 = et(2) + r.ds[2];
      if (!(c0 <= c1 && c1 <= c2)) { ++n_corner; continue; }
      const Eigen::Vector3d e = eig(a);
      const double fs = e(0) - e(2) * m.N_phi + 2 * C_used * m.sqrt_N_phi;
      worst_fs = std::max(worst_fs, std::fabs(fs) / scale);
    } else {
      ++n_tension;
      const Eigen::Vector3d e = eig(a);
      worst_ft = std::max(worst_ft, std::fabs(e(2) - Tc) / std::max(scale, 1.0));
    }
  }
  EXPECT_GT(n_skipped, n / 5) << "the pre-check should skip many elastic states";
  EXPECT_GT(n_skipped2, n / 100) << "the second pre-check should catch states near the surface";
  // The Lode-angle bound is the exact test but for its 1.3 % and the margin: of the elastic
  // states the circle cannot tell, it tells nearly all (the rest lie within ~1 % of the surface).
  EXPECT_GT(n_lode_not_circle, 0.9 * (n_elastic - n_circle));
  EXPECT_GT(n_lode, 0.97 * n_elastic);
  EXPECT_GT(n_shear, n / 40);
  EXPECT_GT(n_tension, n / 50);
  EXPECT_LT(worst_fs, 1e-9);
  EXPECT_LT(worst_ft, 1e-9);
  EXPECT_LT(worst_cons, 1e-9);
  std::printf("random states: %d elastic (%d by the pre-checks, %d of them by the second; "
              "%d by the Lode-angle bound, %d of them not by the circle), "
              "%d shear (%d at a corner), %d tension; worst |f_s| %.2e, |f_t| %.2e\n",
              n_elastic, n_skipped, n_skipped2, n_lode, n_lode_not_circle, n_shear, n_corner, n_tension,
              worst_fs, worst_ft);
}

// Trial states within 1e-12 .. 1e-4 of the shear surface, many with two equal principal
// values (where the trigonometric roots of the second pre-check are least accurate, and where
// the Lode-angle bound is tightest, c = +-1): the pre-checks never change the result, the
// Lode-angle bound never calls a yielding state elastic, and the mode follows the sign of f_s.
TEST(MohrCoulomb, NearSurfaceStatesPrecheckIsExact) {
  const MohrCoulomb m = table1();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N;
  const double csn = 2 * kC * m.sqrt_N_phi;
  int n_in = 0, n_out = 0;
  for (int k = 0; k < 100000; ++k) {
    const double p = -60e6 * U(rng);
    Eigen::Vector3d d(N(rng), N(rng), N(rng));
    if (k % 3 == 1) d(1) = d(2);
    if (k % 3 == 2) d(1) = d(0);
    d -= Eigen::Vector3d::Constant(d.mean());
    std::sort(d.data(), d.data() + 3);
    // f_s(kappa) = p (1 - N_phi) + kappa (d1 - N_phi d3) + csn: pick kappa for f_s = target.
    const double B = d(0) - m.N_phi * d(2);
    if (B >= 0) continue;
    const double eps = std::pow(10.0, -12 + 8 * U(rng)) * (U(rng) < 0.5 ? -1 : 1);
    const double target = eps * csn;
    const double kappa = (target - p * (1 - m.N_phi) - csn) / B;
    if (kappa <= 0) continue;
    const Eigen::Vector3d sp = Eigen::Vector3d::Constant(p) + kappa * d;
    if (sp(2) >= kT) continue;  // shear surface only
    const Eigen::Matrix3d Q =
        Eigen::Quaterniond(Eigen::Vector4d(N(rng), N(rng), N(rng), N(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Matrix3d S = Q * sp.asDiagonal() * Q.transpose();
    double a[6] = {S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(2, 0)}, b[6];
    std::memcpy(b, a, sizeof a);
    const double z[6] = {0, 0, 0, 0, 0, 0};
    MCState sa = mc_initial_state(m), sb = sa;
    const bool lode = mc_elastic_by_lode_bound(m, kC, m.tension_cap(kC, kT), a);
    const int ma = mc_update(m, sa, a, z), mb = mc_update_full(m, sb, b, z);
    ASSERT_EQ(ma, mb) << k;
    if (lode) ASSERT_EQ(mb, kMCElastic) << "the Lode-angle bound skipped a yielding state " << k;
    for (int i = 0; i < 6; ++i) ASSERT_EQ(a[i], b[i]) << k;
    ASSERT_EQ(sa.C, sb.C);
    if (std::fabs(eps) > 1e-9) {  // well above round-off: the mode is the sign of f_s
      EXPECT_EQ(ma, eps > 0 ? kMCElastic : kMCShear) << k << " eps " << eps;
      (eps > 0 ? n_in : n_out)++;
    }
  }
  EXPECT_GT(n_in, 1000);
  EXPECT_GT(n_out, 1000);
}

// The tangents of h(c) = cos(acos(c) / 3) bound it from above on all of [-1, 1], by at most
// the 0.0065 mc_elastic_by_lode_bound states, and touch it at their points.
TEST(MohrCoulomb, LodeTangentsBoundTheRoots) {
  const MohrCoulomb m = table1();
  double worst_above = 0, worst_below = 0;
  for (int i = 0; i <= 400000; ++i) {
    const double c = -1.0 + 2.0 * i / 400000.0;
    const double h = std::cos(std::acos(c) / 3.0);
    double b = 1e300;
    for (int k = 0; k < MohrCoulomb::kLodeTangents; ++k) b = std::min(b, m.lode_a[k] + m.lode_b[k] * c);
    worst_above = std::max(worst_above, b - h);
    worst_below = std::max(worst_below, h - b);
  }
  EXPECT_LT(worst_below, 1e-15) << "a tangent lies below h";
  EXPECT_LT(worst_above, 0.0066);
  EXPECT_GT(worst_above, 0.006);  // (the gap at c = -1, where h's slope is unbounded)
}

// Uniaxial compression, the state of the impact zone: the closed form 2 C sqrt(N_phi) = 51.9 MPa
// is the strength. The Lode-angle bound calls 98 % of it elastic and 99.9 % not (its 1.3 %),
// and never 100.1 %; the circle (mc_surely_elastic) cannot tell even at 70 %.
TEST(MohrCoulomb, LodeBoundInUniaxialCompression) {
  const MohrCoulomb m = table1();
  const double fc = 2 * kC * m.sqrt_N_phi, Tc = m.tension_cap(kC, kT);
  ASSERT_NEAR(fc, 51.9e6, 0.05e6);
  const Eigen::Matrix3d Q = generic_rotation();
  auto state = [&](double frac) {
    const Eigen::Matrix3d S = Q * Eigen::Vector3d(-frac * fc, 0, 0).asDiagonal() * Q.transpose();
    return std::array<double, 6>{S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(2, 0)};
  };
  EXPECT_TRUE(mc_elastic_by_lode_bound(m, kC, Tc, state(0.98).data()));
  EXPECT_FALSE(mc_elastic_by_lode_bound(m, kC, Tc, state(0.999).data()));
  EXPECT_FALSE(mc_elastic_by_lode_bound(m, kC, Tc, state(1.001).data()));
  EXPECT_FALSE(mc_surely_elastic(m, kC, Tc, state(0.7).data()));
  // Uniaxial tension at 90 % of T: the bound says elastic (h(1) = 1 is a tangent point).
  const Eigen::Matrix3d St = Q * Eigen::Vector3d(0.9 * kT, 0, 0).asDiagonal() * Q.transpose();
  const double t[6] = {St(0, 0), St(1, 1), St(2, 2), St(0, 1), St(1, 2), St(2, 0)};
  EXPECT_TRUE(mc_elastic_by_lode_bound(m, kC, Tc, t));
}

}  // namespace

namespace {

// The optional edge return (MohrCoulomb::edge_return, not FLAC3D's): every shear return, the
// corner cases included, lands on the surface of the re-sorted principal stresses, and the
// correction is the elastic moduli times the plastic strain. With it off, the corner cases of a
// triaxial path stay outside (FLAC3D's behaviour, measured, not asserted beyond its sign).
TEST(MohrCoulomb, EdgeReturnLandsOnTheSurface) {
  MohrCoulomb m = table1();
  m.edge_return = true;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N;
  int n_shear = 0, n_edge = 0;
  double worst = 0, worst_cons = 0;
  for (int k = 0; k < 100000; ++k) {
    const double p = -80e6 + 85e6 * U(rng);
    Eigen::Vector3d d(N(rng), N(rng), N(rng));
    if (k % 4 == 1) d(1) = d(2);
    if (k % 4 == 2) d(1) = d(0);
    d -= Eigen::Vector3d::Constant(d.mean());
    if (d.norm() > 0) d *= 60e6 * U(rng) / d.norm();
    const Eigen::Matrix3d Q =
        Eigen::Quaterniond(Eigen::Vector4d(N(rng), N(rng), N(rng), N(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Matrix3d S = Q * (d + Eigen::Vector3d::Constant(p)).asDiagonal() * Q.transpose();
    double a[6] = {S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(2, 0)}, tr[6], dp[6];
    std::memcpy(tr, a, sizeof a);
    const double z[6] = {0, 0, 0, 0, 0, 0};
    MCState st = mc_initial_state(m);
    const Eigen::Vector3d et = eig(tr);
    MohrCoulomb flac = m;
    flac.edge_return = false;
    const MCReturn r1 = mc_return(flac, kC, kT, et.data());
    if (mc_update(m, st, a, z, dp) != kMCShear) continue;
    ++n_shear;
    const bool corner = !(et(0) + r1.ds[0] <= et(1) + r1.ds[1] && et(1) + r1.ds[1] <= et(2) + r1.ds[2]);
    n_edge += corner;
    const Eigen::Vector3d e = eig(a);
    const double csn = 2 * kC * m.sqrt_N_phi;
    const double scale = std::max(csn, et.cwiseAbs().maxCoeff());
    worst = std::max(worst, std::fabs(e(0) - e(2) * m.N_phi + csn) / scale);
    double corr[6], ec[6];
    for (int i = 0; i < 6; ++i) corr[i] = tr[i] - a[i];
    compliance(corr, ec);
    for (int i = 0; i < 6; ++i) worst_cons = std::max(worst_cons, std::fabs(ec[i] - dp[i]) * kE / scale);
    // gamma_p of the general measure.
    double pe[3];
    MCReturn r2 = mc_return(m, kC, kT, et.data());
    for (int i = 0; i < 3; ++i) pe[i] = r2.dep[i];
    EXPECT_NEAR(st.gamma_p, shear_measure(pe), 1e-9 * shear_measure(pe));
  }
  EXPECT_GT(n_edge, 1000);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_cons, 1e-9);
  std::printf("edge return: %d shear returns, %d at an edge; worst |f_s| %.2e\n", n_shear, n_edge,
              worst);

  // A triaxial-compression path (lateral strain equal: sigma2 = sigma3 on every step).
  for (bool edge : {false, true}) {
    MohrCoulomb mm = MohrCoulomb::from(kE, kNu, kC, kT, kPhi, kPsi,
                                       std::numeric_limits<double>::infinity(),
                                       std::numeric_limits<double>::infinity());
    mm.edge_return = edge;
    MCState st = mc_initial_state(mm);
    double sig[6] = {0, 0, 0, 0, 0, 0};
    const double de = -1e-4, d[6] = {de, -0.35 * de, -0.35 * de, 0, 0, 0};
    double worst_fs = 0;
    for (int k = 0; k < 200; ++k) {
      if (mc_update(mm, st, sig, d) == kMCElastic) continue;
      const Eigen::Vector3d e = eig(sig);
      worst_fs = std::min(worst_fs, e(0) - e(2) * mm.N_phi + 2 * kC * mm.sqrt_N_phi);
    }
    if (edge) {
      EXPECT_GT(worst_fs, -1e-9 * 400e6);
      EXPECT_NEAR(sig[1], sig[2], 1e-9 * 400e6) << "the edge keeps sigma2 = sigma3";
    } else {
      EXPECT_LT(worst_fs, -1e6) << "FLAC3D's single-plane return leaves the corner outside";
    }
    std::printf("triaxial path, de = -1e-4, edge_return %d: worst f_s %.3g MPa\n", edge,
                worst_fs / 1e6);
  }
}

}  // namespace
