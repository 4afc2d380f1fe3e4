// Contact between the concrete blocks' real surfaces (contact/block_contact.hpp, Fig. 2b): a node
// pressed into a block feels k times its further penetration and never a pull; it slides at the
// friction angle of the concrete; a block thrown at another at 100 m/s bounces off without
// passing into it, keeping momentum and energy when undamped; an eroded particle shot at a wall
// of blocks stops at the wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "../solver/structured_mesh.hpp"
#include "../solver/table1.hpp"
#include "contact/block_contact.hpp"
#include "contact/overlap.hpp"
#include "solver/element_kernel.hpp"
#include "model/model.hpp"
#include "solver/solver.hpp"

using namespace cdem;

namespace {

const double kTanPhi = std::tan(40.0 * M_PI / 180.0);  // Table 1's friction angle

/// Appends one tetrahedron (positively oriented) of the target to a mesh.
void add_tet(TetMesh& m, const std::array<std::array<double, 3>, 4>& x) {
  const std::int32_t off = static_cast<std::int32_t>(m.num_nodes());
  for (const auto& p : x) m.nodes.insert(m.nodes.end(), p.begin(), p.end());
  for (int k = 0; k < 4; ++k) m.tets.push_back(off + k);
  m.tet_part.push_back(static_cast<std::int32_t>(Part::Target));
  if (tet_volume(m, m.num_tets() - 1) < 0) std::swap(m.tets[m.tets.size() - 1], m.tets[m.tets.size() - 2]);
}

/// The model's element whose block node lies at x (the model orders its elements along a curve).
std::int32_t element_at(const Model& m, const std::array<double, 3>& x) {
  for (std::size_t i = 0; i < m.num_concrete_nodes; ++i)
    if (std::hypot(m.x0[3 * i] - x[0], m.x0[3 * i + 1] - x[1], m.x0[3 * i + 2] - x[2]) < 1e-12)
      return static_cast<std::int32_t>(i);
  return -1;
}

/// The contact stiffness of a node inside block e, as docs/model.md defines it: the mean over the
/// block's four faces of half the face's semi-spring stiffness (a virtual surface's kn, or for a
/// free face f (K + 4G/3) A^2 / (9 V), the semi-spring of a face of height 3 V / A).
double expected_block_stiffness(const Model& m, std::int32_t e) {
  double X[4][3];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) X[k][i] = m.x0[3 * (4 * e + k) + i];
  const double* a = X[0];
  double e1[3], e2[3], e3[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = X[1][i] - a[i];
    e2[i] = X[2][i] - a[i];
    e3[i] = X[3][i] - a[i];
  }
  const double V = std::fabs(e1[0] * (e2[1] * e3[2] - e2[2] * e3[1]) - e1[1] * (e2[0] * e3[2] - e2[2] * e3[0]) +
                             e1[2] * (e2[0] * e3[1] - e2[1] * e3[0])) / 6.0;
  double sum = 0;
  for (int q = 0; q < 4; ++q) {
    const int n0 = 4 * e + (q + 1) % 4, n1 = 4 * e + (q + 2) % 4, n2 = 4 * e + (q + 3) % 4;
    // Is the face a virtual surface? Then its pairs' kn.
    double k = -1;
    for (std::size_t s = 0; s < m.num_vs() && k < 0; ++s)
      for (int side = 0; side < 2; ++side) {
        int hits = 0;
        for (int j = 0; j < 3; ++j) {
          const int nd = m.vs_nodes[6 * s + 2 * j + side];
          hits += nd == n0 || nd == n1 || nd == n2;
        }
        if (hits == 3) k = m.vs_kn[s];
      }
    if (k < 0) {
      double p[3], r[3];
      for (int i = 0; i < 3; ++i) {
        p[i] = m.x0[3 * n1 + i] - m.x0[3 * n0 + i];
        r[i] = m.x0[3 * n2 + i] - m.x0[3 * n0 + i];
      }
      const double A = 0.5 * std::hypot(p[1] * r[2] - p[2] * r[1], p[2] * r[0] - p[0] * r[2], p[0] * r[1] - p[1] * r[0]);
      k = m.params.spring_factor * m.concrete.p_modulus() * A * A / (9.0 * V);
    }
    sum += 0.5 * k;
  }
  return 0.25 * sum;
}

/// A unit cube of the target (6 tets, [0, 10 mm]^2 x [-10 mm, 0]) and a tetrahedron above it with
/// its apex 1 um over a point inside one of the cube's top faces.
struct Probe {
  Model m;
  std::int32_t apex = -1, tet = -1;  // the apex node and its element
  BlockContact bc;
  std::vector<double> u, v, f;
  std::vector<std::uint8_t> br, alive;
  std::vector<std::int64_t> keys;
  std::vector<double> vals;
  double dt = 1e-7;

  explicit Probe(double beta) {
    TetMesh mesh = test::box_mesh(1, 1, 1, {0, 0, -0.01}, {0.01, 0.01, 0}, Part::Target);
    const std::array<double, 3> tip{0.0037, 0.0061, 1e-6};
    add_tet(mesh, {tip, std::array<double, 3>{0.002, 0.004, 0.004}, std::array<double, 3>{0.006, 0.004, 0.004},
                   std::array<double, 3>{0.004, 0.008, 0.004}});
    ModelParams mp;
    mp.quarter = false;
    m = build_model(mesh, test::kConcrete, test::kSteel, mp);
    apex = element_at(m, tip);
    tet = apex / 4;
    std::vector<double> vol(m.num_elems());
    for (std::size_t e = 0; e < m.num_elems(); ++e) {
      double X[4][3], g[4][3];
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 3; ++i) X[k][i] = m.x0[3 * m.elem_nodes[4 * e + k] + i];
      vol[e] = tet_gradients(X, g);
    }
    BlockContactParams p;
    p.tolerance = 1e-4;
    p.tan_phi = kTanPhi;
    p.beta = beta;
    p.spring_factor = m.params.spring_factor;
    bc.setup(m, vol, p);
    u.assign(3 * m.num_nodes(), 0.0);
    v.assign(3 * m.num_nodes(), 0.0);
    br.assign(3 * m.num_vs(), 0);
    alive.assign(m.num_elems(), 1);
  }
  /// Moves the probe tet by (dx, dy, dz) with velocity vel and evaluates the contact.
  void move(double dx, double dy, double dz, const double vel[3]) {
    for (int k = 0; k < 4; ++k) {
      const std::int32_t nd = 4 * tet + k;
      u[3 * nd] += dx;
      u[3 * nd + 1] += dy;
      u[3 * nd + 2] += dz;
      for (int i = 0; i < 3; ++i) v[3 * nd + i] = vel[i];
    }
    f.assign(3 * m.num_nodes(), 0.0);
    bc.apply(m.x0.data(), u.data(), v.data(), br.data(), alive.data(), dt, 0.0, f.data(), keys, vals);
  }
  /// The block of the cube whose contact the apex has (-1 none).
  std::int32_t target() const { return keys.empty() ? -1 : static_cast<std::int32_t>(keys[0] & 0xffffffff); }
};

}  // namespace

TEST(BlockContact, PressedNodeFeelsKTimesFurtherPenetration) {
  Probe pr(0.0);
  const double still[3] = {0, 0, 0};
  pr.move(0, 0, 0, still);
  EXPECT_EQ(pr.bc.active(), 0) << "1 um above the face";
  // First touch at 1 um deep: a contact found already penetrated starts from zero force.
  pr.move(0, 0, -2e-6, still);
  ASSERT_EQ(pr.bc.active(), 1);
  EXPECT_EQ(pr.f[3 * pr.apex + 2], 0.0);
  // 10 um deep: F = k (10 - 1) um along the face normal (+z), the reaction on the cube.
  pr.move(0, 0, -9e-6, still);
  ASSERT_EQ(pr.bc.active(), 1);
  const double k = expected_block_stiffness(pr.m, pr.target());
  const double F = pr.f[3 * pr.apex + 2];
  EXPECT_NEAR(F, k * 9e-6, 0.01 * k * 9e-6) << "k = " << k;
  EXPECT_NEAR(pr.f[3 * pr.apex], 0.0, 1e-9 * F);
  EXPECT_NEAR(pr.f[3 * pr.apex + 1], 0.0, 1e-9 * F);
  double R = 0;
  for (std::size_t i = 0; i < pr.m.num_nodes(); ++i)
    if (static_cast<std::int32_t>(i / 4) != pr.tet) R += pr.f[3 * i + 2];
  EXPECT_NEAR(R, -F, 1e-9 * F) << "the reaction on the cube's face nodes";
  EXPECT_NEAR(pr.bc.energy(), 0.5 * k * 81e-12, 0.01 * 0.5 * k * 81e-12);
  // Pulled back out: no force at all (no tension).
  pr.move(0, 0, 1.2e-5, still);
  EXPECT_EQ(pr.bc.active(), 0);
  for (double x : pr.f) EXPECT_EQ(x, 0.0);
}

TEST(BlockContact, DampedContactNeverPulls) {
  // beta large: the viscous force of a fast separation would exceed the elastic one.
  Probe pr(1e-3);
  const double still[3] = {0, 0, 0}, up[3] = {0, 0, 50.0};
  pr.move(0, 0, -2e-6, still);
  pr.move(0, 0, -9e-6, still);
  ASSERT_GT(pr.f[3 * pr.apex + 2], 0.0);
  pr.move(0, 0, 1e-6, up);  // still 9 um deep, moving out at 50 m/s
  ASSERT_EQ(pr.bc.active(), 1);
  EXPECT_GE(pr.f[3 * pr.apex + 2], 0.0) << "a contact pushes or carries nothing";
  EXPECT_LT(pr.f[3 * pr.apex + 2], 1e-9) << "the damping cancels the elastic force, no more";
}

TEST(BlockContact, SlidesAtTheFrictionAngle) {
  Probe pr(0.0);
  const double still[3] = {0, 0, 0};
  pr.move(0, 0, -2e-6, still);
  pr.move(0, 0, -9e-6, still);
  const double k = expected_block_stiffness(pr.m, pr.target());
  // Slide along x at 1 m/s: the tangential spring (k G / (K + 4G/3)) loads until it slips at
  // tan(phi) F_n, F_n = k 9 um.
  const double vx[3] = {1.0, 0, 0};
  double Ft = 0, Fn = 0;
  for (int s = 0; s < 600; ++s) {
    pr.move(1.0 * pr.dt, 0, 0, vx);
    ASSERT_EQ(pr.bc.active(), 1) << "step " << s;
    Ft = pr.f[3 * pr.apex];
    Fn = pr.f[3 * pr.apex + 2];
  }
  EXPECT_NEAR(Fn, k * 9e-6, 1e-3 * k * 9e-6);
  EXPECT_LT(Ft, 0.0) << "friction opposes the slide";
  EXPECT_NEAR(-Ft / Fn, kTanPhi, 0.01 * kTanPhi);
}

namespace {

/// A 20 x 20 x 10 mm block of the target and a 10 mm cube of it 10 um above, offset so that the
/// cube's nodes fall inside the block's top faces; the cube moves down at `speed`.
Model two_blocks() {
  TetMesh mesh = test::box_mesh(4, 4, 2, {0, 0, -0.01}, {0.02, 0.02, 0}, Part::Target);
  test::append(mesh, test::box_mesh(2, 2, 2, {0.0051, 0.0053, 1e-5}, {0.0151, 0.0153, 0.01001}, Part::Target));
  ModelParams mp;
  mp.quarter = false;
  return build_model(mesh, test::kConcrete, test::kSteel, mp);
}

struct Motion {
  double p = 0, e = 0, mass_up = 0, vz_up = 0;
};

}  // namespace

TEST(BlockContact, ThrownBlockBouncesOffKeepingMomentumAndEnergy) {
  const Model m = two_blocks();
  RunParams p;
  p.beta = 0;  // undamped
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  Solver s(m, p);
  auto upper = [&](std::size_t i) { return m.x0[3 * i + 2] > 1e-6; };
  for (std::size_t i = 0; i < m.num_concrete_nodes; ++i)
    if (upper(i)) s.state().v[3 * i + 2] = -100.0;
  auto motion = [&]() {
    Motion r;
    const Energy e = s.energy();
    r.e = e.kinetic + e.elastic + e.spring + e.contact + e.friction;
    for (std::size_t i = 0; i < m.num_concrete_nodes; ++i) {
      r.p += m.mass[i] * s.state().v[3 * i + 2];
      if (upper(i)) {
        r.mass_up += m.mass[i];
        r.vz_up += m.mass[i] * s.state().v[3 * i + 2];
      }
    }
    r.vz_up /= r.mass_up;
    return r;
  };
  const Motion m0 = motion();
  double worst_pen = 0, worst_e = 0, worst_p = 0;
  std::int64_t touching = 0;
  while (s.state().time < 4e-5) {
    s.step();
    worst_pen = std::max(worst_pen, s.block_contact().max_penetration());
    touching += s.block_contact().active() > 0;
    const Motion mt = motion();
    worst_e = std::max(worst_e, std::fabs(mt.e - m0.e) / m0.e);
    worst_p = std::max(worst_p, std::fabs(mt.p - m0.p) / std::fabs(m0.p));
  }
  const Motion m1 = motion();
  EXPECT_GT(touching, 10) << "the blocks never met";
  EXPECT_GT(m1.vz_up, 0.0) << "the cube did not bounce off";
  EXPECT_LT(worst_pen, p.contact_tolerance) << "deepest penetration " << worst_pen << " m";
  EXPECT_LT(worst_p, 0.01) << "momentum drift";
  // The energy after the collision (the blocks apart, ringing): kinetic + strain + springs, with
  // the little that friction took. While they touch, the kinetic energy of the leapfrog's
  // half-step velocities is out of phase with the stiff contact springs' energy by up to ~2 %.
  EXPECT_EQ(s.block_contact().active(), 0) << "still in contact at the end";
  EXPECT_LT(std::fabs(m1.e - m0.e) / m0.e, 0.01) << "energy after the collision";
  EXPECT_LT(s.energy().friction, 0.05 * m0.e) << "friction took a large share of an almost normal impact";
  RecordProperty("max_penetration", std::to_string(worst_pen));
  RecordProperty("energy_drift_during_contact", std::to_string(worst_e));
  RecordProperty("energy_drift_after", std::to_string(std::fabs(m1.e - m0.e) / m0.e));
}

TEST(BlockContact, ErodedParticleStopsAtTheWall) {
  // A wall of blocks (20 x 20 x 10 mm) and, 0.1 mm above it, one tetrahedron whose element is
  // eroded from the start: its four nodes are free particles, shot at the wall at 100 m/s.
  TetMesh mesh = test::box_mesh(4, 4, 2, {0, 0, -0.01}, {0.02, 0.02, 0}, Part::Target);
  add_tet(mesh, {std::array<double, 3>{0.0071, 0.0083, 1e-4}, std::array<double, 3>{0.0121, 0.0083, 1e-4},
                 std::array<double, 3>{0.0096, 0.0123, 1e-4}, std::array<double, 3>{0.0096, 0.0097, 0.004}});
  ModelParams mp;
  mp.quarter = false;
  const Model m = build_model(mesh, test::kConcrete, test::kSteel, mp);
  RunParams p;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  p.particle_contact = true;
  Solver s(m, p);
  std::int32_t e_p = -1;
  for (std::size_t e = 0; e < m.num_concrete_elems; ++e)
    if (m.x0[3 * (4 * e) + 2] > 5e-5 && m.x0[3 * (4 * e + 1) + 2] > 5e-5) e_p = static_cast<std::int32_t>(e);
  ASSERT_GE(e_p, 0);
  s.state().alive[e_p] = 0;
  for (int k = 0; k < 4; ++k) s.state().v[3 * (4 * e_p + k) + 2] = -100.0;
  double lowest = 1.0;
  while (s.state().time < 6e-5) {
    s.step();
    for (int k = 0; k < 4; ++k) lowest = std::min(lowest, m.x0[3 * (4 * e_p + k) + 2] + s.state().u[3 * (4 * e_p + k) + 2]);
  }
  EXPECT_GT(lowest, -p.contact_tolerance) << "a particle went into the wall";
  for (int k = 0; k < 4; ++k) EXPECT_GT(s.state().v[3 * (4 * e_p + k) + 2], -1.0) << "particle " << k << " still falls";
  RecordProperty("lowest_particle_z", std::to_string(lowest));
}

TEST(BlockContact, OverlapCheckMeasuresTheDepthInsideABlock) {
  // The independent check (contact/overlap.hpp): the probe's apex pushed 0.5 mm into the cube is
  // 0.5 mm - 1 um inside it (its top face the nearest), nothing when it is above.
  Probe pr(0.0);
  Overlaps o = deepest_overlaps(pr.m, pr.u.data(), pr.alive.data());
  EXPECT_EQ(o.live.depth, 0.0);
  const double still[3] = {0, 0, 0};
  pr.move(0, 0, -5e-4, still);
  o = deepest_overlaps(pr.m, pr.u.data(), pr.alive.data());
  EXPECT_NEAR(o.live.depth, 5e-4 - 1e-6, 1e-12);
  EXPECT_EQ(o.live.node, pr.apex);
  EXPECT_NE(o.live.block, pr.tet);
  // Eroded, the probe's nodes are particles: reported apart.
  pr.alive[pr.tet] = 0;
  o = deepest_overlaps(pr.m, pr.u.data(), pr.alive.data());
  EXPECT_EQ(o.live.depth, 0.0);
  EXPECT_NEAR(o.particle.depth, 5e-4 - 1e-6, 1e-12);
}
