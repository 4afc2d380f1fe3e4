// The rigid ogive contact in the solver: an undamped, unbreakable elastic impact of a rigid
// ogive-nose projectile keeps its energy (kinetic + strain + spring + contact) within 1 % of the
// initial kinetic energy, and the concrete pushes back on the projectile (it slows down and
// rebounds). The projectile's mass comes from a box of tets; its contact surface is the ogive.
// The drift that remains is reversible and grows with the impact speed (0.3 % at 10 m/s, 0.7 %
// at 20, 1.6 % at 50, back to 0.2 % after the rebound): the strain energy of the hypoelastic
// (updated-Lagrangian) elements under the tip's point load, not the contact.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/ogive_distance.hpp"
#include "core/error.hpp"
#include "model/model.hpp"
#include "solver/solver.hpp"
#include "../solver/structured_mesh.hpp"

using namespace cdem;

namespace {

Model rigid_ogive_model(double velocity) {
  TetMesh mesh = test::box_mesh(8, 8, 4, {0, 0, -0.01}, {0.02, 0.02, 0}, Part::Target);
  test::append(mesh, test::box_mesh(1, 1, 2, {0, 0, 0}, {0.004, 0.004, 0.012}, Part::Projectile));
  mesh.shape.ogive = true;
  mesh.shape.geometry.crh = 1.0;
  mesh.shape.geometry.diameter = 0.008;
  mesh.shape.geometry.length = 0.012;
  mesh.shape.tip_z = 0.0;
  ModelParams mp;
  mp.velocity = velocity;
  return build_model(mesh, MaterialParams{2500, 33.1e9, 0.2, 12.1e6, 1.0e6, 40, 10},
                     MaterialParams{7850, 196e9, 0.3, 0, 0, 0, 0}, mp);
}

RunParams elastic_rigid() {
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  p.rigid_projectile = true;
  p.contact_surface = "ogive";
  return p;
}

}  // namespace

TEST(RigidOgive, UndampedElasticImpactConserves) {
  Model m = rigid_ogive_model(20);
  Solver s(m, elastic_rigid());
  ASSERT_TRUE(s.contact().ogive());
  const double e0 = s.initial_kinetic();
  double worst = 0, v_max = -1e300, depth_max = 0;
  bool touched = false;
  while (s.state().time < 4e-5) {
    s.step();
    Energy e = s.energy();
    const double stored = e.kinetic + e.elastic + e.spring + e.contact;
    worst = std::max(worst, std::abs(stored - e0) / e0);
    touched = touched || s.contact().active() > 0;
    v_max = std::max(v_max, s.projectile_velocity());
    depth_max = std::max(depth_max, s.tip_depth());
  }
  EXPECT_TRUE(touched) << "the projectile never reached the target";
  EXPECT_GT(depth_max, 1e-4) << "the tip barely entered";
  EXPECT_GT(v_max, 0.0) << "the projectile did not rebound";
  EXPECT_LT(worst, 0.01) << "energy drift " << worst;
  RecordProperty("energy_drift", std::to_string(worst));
}

TEST(RigidOgive, RefusedWithoutARigidProjectile) {
  Model m = rigid_ogive_model(10);
  RunParams p = elastic_rigid();
  p.rigid_projectile = false;
  EXPECT_THROW({ Solver s(m, p); }, InputError);
}

namespace {

/// Restitution of a mass on a linear spring-dashpot (damping ratio zeta) that carries no tension:
/// the mass leaves where k x + c x' = 0. x(t) in closed form; the first such t > 0 by bisection.
double restitution(double zeta) {
  const double w = 1.0;  // the ratio is independent of the frequency
  auto state = [&](double t, double& x, double& xd) {  // x(0) = 0, x'(0) = 1
    if (zeta < 1) {
      const double wd = w * std::sqrt(1 - zeta * zeta), e = std::exp(-zeta * w * t);
      x = e * std::sin(wd * t) / wd;
      xd = e * (std::cos(wd * t) - zeta * w / wd * std::sin(wd * t));
    } else if (zeta == 1) {
      x = t * std::exp(-w * t);
      xd = (1 - w * t) * std::exp(-w * t);
    } else {
      const double q = w * std::sqrt(zeta * zeta - 1), r1 = -zeta * w + q, r2 = -zeta * w - q;
      x = (std::exp(r1 * t) - std::exp(r2 * t)) / (r1 - r2);
      xd = (r1 * std::exp(r1 * t) - r2 * std::exp(r2 * t)) / (r1 - r2);
    }
  };
  auto force = [&](double t) {
    double x, xd;
    state(t, x, xd);
    return w * w * x + 2 * zeta * w * xd;
  };
  double lo = 1e-9, hi = 1e-9;
  while (force(hi) > 0) hi *= 1.1;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  double x, xd;
  state(hi, x, xd);
  return -xd;
}

}  // namespace

TEST(RigidOgive, RestitutionOfTheClosedForm) {
  // The closed forms: at zeta = 0.5 the release is at w_d t = 2 pi / 3 and e = exp(-pi / (3 sqrt(3/4))) = 0.2984; at
  // zeta = 1 at w t = 2 and e = exp(-2).
  EXPECT_NEAR(restitution(0.5), std::exp(-M_PI / (3 * std::sqrt(0.75))) * 1.0, 1e-9);  // |cos - tan(30) sin| = 1
  EXPECT_NEAR(restitution(1.0), std::exp(-2.0), 1e-9);
  EXPECT_NEAR(restitution(1e-9), 1.0, 1e-6);
}

TEST(RigidOgive, DampedContactRestitutionOfAParticle) {
  // The target eroded from the start: its nodes are free particles. The tip meets the ones on the
  // axis head on, and each leaves it at the restitution of a spring-dashpot with no tension
  // (above) at its damping ratio: the node's spring is damped at zeta along the contact normal
  // n; on the axis n is the gradient of the axis-smoothed gap, (0, 0, n_z) with |n_z| < 1 at the
  // tip, which scales both the spring and the dashpot along z and leaves the ratio zeta |n_z|.
  const OgiveDistance body(0.008, 1.0, 0.012);
  double nr, nz;
  body(0.0, 1e-7, nr, nz);  // just inside the tip
  for (const double zeta : {0.5, 1.0}) {
    Model m = rigid_ogive_model(20);
    RunParams p = elastic_rigid();
    p.contact_damping_ratio = zeta;
    p.dt = 2e-10;  // some 60 steps per contact: the closed form's continuous time within 1 %
    Solver s(m, p);
    for (std::size_t e = 0; e < m.num_concrete_elems; ++e) s.state().alive[e] = 0;
    for (auto& b : s.state().sp_broken) b = 2;  // particles, apart from each other
    std::vector<std::int32_t> axis;
    for (std::size_t i = 0; i < m.num_concrete_nodes; ++i)
      if (std::hypot(m.x0[3 * i], m.x0[3 * i + 1]) < 1e-12 && std::fabs(m.x0[3 * i + 2]) < 1e-12)
        axis.push_back(static_cast<std::int32_t>(i));
    ASSERT_FALSE(axis.empty());
    const double v_in = s.projectile_velocity();  // -20 m/s
    while (s.state().time < 1e-6) s.step();
    const double v_proj = s.projectile_velocity();
    const double expected = restitution(zeta * std::fabs(nz));
    for (std::int32_t i : axis) {
      const double e = (v_proj - s.state().v[3 * i + 2]) / (0.0 - v_in);
      EXPECT_NEAR(e, expected, 0.01 * expected) << "zeta " << zeta << " (|n_z| " << std::fabs(nz) << "), node " << i;
    }
  }
}
