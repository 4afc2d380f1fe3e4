// Node-to-face contact on a real surface (Fig. 2b): a steel block striking a concrete block does
// not pass through it beyond the search tolerance; pressed and slid, it slides at the friction
// coefficient.
#include <gtest/gtest.h>

#include <cmath>

#include "model/model.hpp"
#include "solver/solver.hpp"
#include "table1.hpp"
#include "structured_mesh.hpp"

using namespace cdem;
using test::kConcrete;
using test::kSteel;

TEST(Contact, ImpactStaysWithinSearchTolerance) {
  TetMesh mesh = test::box_mesh(4, 4, 4, {0, 0, -0.02}, {0.02, 0.02, 0}, Part::Target);
  test::append(mesh, test::box_mesh(2, 2, 2, {0.0025, 0.0025, 0}, {0.0075, 0.0075, 0.005}, Part::Projectile));
  ModelParams mp;
  mp.velocity = 300;
  mp.quarter = false;
  Model m = build_model(mesh, kConcrete, kSteel, mp);
  RunParams p;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  Solver s(m, p);
  double worst = 0;
  std::int64_t touching = 0;
  while (s.state().time < 1e-5) {
    s.step();
    worst = std::max(worst, s.contact().max_penetration());
    touching += s.contact().active() > 0;
  }
  EXPECT_GT(touching, 10);
  EXPECT_LT(worst, p.contact_tolerance) << "deepest penetration " << worst << " m";
  RecordProperty("max_penetration", std::to_string(worst));
}

TEST(Contact, SlidesAtTheFrictionCoefficient) {
  TetMesh mesh = test::box_mesh(4, 4, 2, {0, 0, -0.01}, {0.02, 0.02, 0}, Part::Target);
  test::append(mesh, test::box_mesh(2, 2, 1, {0.005, 0.005, 0}, {0.015, 0.015, 0.005}, Part::Projectile));
  ModelParams mp;
  mp.quarter = false;
  Model m = build_model(mesh, kConcrete, kSteel, mp);
  RunParams p;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  p.contact_friction = 0.3;
  Solver s(m, p);
  // Concrete held still, the steel block driven down slowly and sideways fast: it presses into
  // the face and slides.
  double F[3] = {0, 0, 0};
  for (int k = 0; k < 400; ++k) {
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      double* v = &s.state().v[3 * i];
      if (i < m.num_concrete_nodes) {
        v[0] = v[1] = v[2] = 0;
      } else {
        v[0] = 1.0;
        v[1] = 0;
        v[2] = -0.01;
      }
    }
    s.step();
    s.contact().total_force(F);
  }
  ASSERT_GT(s.contact().active(), 0);
  ASSERT_LT(F[2], 0) << "the concrete is pushed down";
  const double ft = std::hypot(F[0], F[1]);
  EXPECT_NEAR(ft / std::abs(F[2]), 0.3, 0.003) << "Ft " << ft << " N, Fn " << F[2] << " N";
  EXPECT_GT(F[0], 0) << "friction drags the concrete along the slide";
}
