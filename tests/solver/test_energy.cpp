// An undamped, unbreakable elastic impact keeps its energy: kinetic + strain + spring + contact
// energy stays within 1 % of the initial kinetic energy through impact and rebound.
#include <gtest/gtest.h>

#include <cmath>

#include "model/model.hpp"
#include "solver/solver.hpp"
#include "structured_mesh.hpp"

using namespace cdem;

TEST(Energy, UndampedElasticImpactConserves) {
  TetMesh mesh = test::box_mesh(4, 4, 4, {0, 0, -0.02}, {0.02, 0.02, 0}, Part::Target);
  test::append(mesh, test::box_mesh(1, 1, 2, {0, 0, 0}, {0.005, 0.005, 0.01}, Part::Projectile));
  ModelParams mp;
  mp.velocity = 20;
  Model m = build_model(mesh, MaterialParams{2500, 33.1e9, 0.2, 12.1e6, 1.0e6, 40, 10},
                        MaterialParams{7850, 196e9, 0.3, 0, 0, 0, 0}, mp);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.breakable = false;
  p.stop_at_rest = false;
  Solver s(m, p);
  const double e0 = s.initial_kinetic();
  double worst = 0, min_v = 0;
  bool touched = false;
  while (s.state().time < 2e-5) {
    s.step();
    Energy e = s.energy();
    const double stored = e.kinetic + e.elastic + e.spring + e.contact;
    worst = std::max(worst, std::abs(stored - e0) / e0);
    touched = touched || s.contact().active() > 0;
    min_v = std::max(min_v, s.projectile_velocity());
  }
  EXPECT_TRUE(touched) << "the projectile never reached the target";
  EXPECT_GT(min_v, 0.0) << "the projectile did not rebound";
  EXPECT_LT(worst, 0.01) << "energy drift " << worst;
  RecordProperty("energy_drift", std::to_string(worst));
}

TEST(Energy, ErosionBooksTheStrainEnergyItRemoves) {
  // One elastic block squeezed uniformly until it erodes (Green strain beyond erosion_strain):
  // the strain energy it held leaves the books as erosion's, not as plastic work. Elastic, the
  // block dissipates nothing: its stress work equals its strain energy up to the incremental
  // update's step error, before and after the erosion.
  TetMesh mesh;
  const double a = 0.01;
  mesh.nodes = {0, 0, 0, a, 0, 0, 0, a, 0, 0, 0, a};
  mesh.tets = {0, 1, 2, 3};
  mesh.tet_part = {0};
  ModelParams mp;
  mp.quarter = false;
  const Model m = build_model(mesh, MaterialParams{2500, 33.1e9, 0.2, 12.1e6, 1.0e6, 40, 10},
                              MaterialParams{7850, 196e9, 0.3, 0, 0, 0, 0}, mp);
  RunParams p;
  p.beta = 0;
  p.plastic = false;
  p.stop_at_rest = false;
  p.erosion_strain = 2e-3;
  Solver s(m, p);
  const double rate = 2.0;  // 1/s, uniform compression about the centroid
  double c[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) c[i] += 0.25 * m.x0[3 * k + i];
  double held = 0, before = 0;  // the strain energy and the plastic work before the erosion
  int steps = 0;
  while (s.state().alive[0] && steps < 200000) {
    held = s.energy().elastic;
    before = s.energy().plastic;
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) s.state().v[3 * k + i] = -rate * (m.x0[3 * k + i] + s.state().u[3 * k + i] - c[i]);
    s.step();
    ++steps;
  }
  ASSERT_FALSE(s.state().alive[0]) << "never eroded";
  const Energy e = s.energy();
  EXPECT_GT(held, 0.0);
  EXPECT_EQ(e.elastic, 0.0) << "an eroded block stores nothing";
  EXPECT_NEAR(e.erosion, held, 1e-12 * held) << "erosion takes what the block held";
  EXPECT_NEAR(e.plastic, before, 1e-12 * held) << "and nothing more is booked as plastic work";
  // What the elastic block shows as plastic work is the incremental update's step error
  // (measured: 0.4 % of the strain energy after 393 steps).
  EXPECT_LT(std::fabs(before), 0.01 * held);
}
