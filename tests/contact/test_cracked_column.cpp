// A fully cracked column of blocks (every node pair broken from the start) confined by rigid
// frictionless walls and pressed by a rigid frictionless piston: uniaxial strain. Its blocks
// touch only through crack surfaces (compression and Coulomb friction, no cohesion, no tension),
// yet it carries the load. What the ratio of axial to lateral stress must be follows from the
// geometry of the blocks:
//
// The column is a box of cubes split into six tetrahedra along the main diagonal (Freudenthal),
// so its crack surfaces lie on the cube faces and on the planes x = y, y = z and x = z. Under the
// axisymmetric stress (sigma_x = sigma_y = s_r, sigma_z = s_a, compression positive) the cube
// faces and the vertical planes x = y carry no shear. The planes x = z and y = z lie at 45 deg to
// the axis: on them the normal stress is (s_a + s_r) / 2 and the shear (s_a - s_r) / 2, so they
// slip when
//   s_a / s_r = (1 + tan phi) / (1 - tan phi)                                     (Coulomb)
// and no stress state with a larger ratio can be carried. Below that ratio the blocks and the
// closed cracks respond elastically; in uniaxial strain an elastic continuum would carry
//   s_a / s_r = (1 - nu) / nu = 4                                                 (elastic)
// (the crack springs, 100 times stiffer than the blocks, barely change it). Hence:
//   - friction 40 deg: the Coulomb ratio is 11.4 > 4, nothing slips and the column carries the
//     elastic ratio (within the few per cent that the springs' compliance and the anisotropy of
//     the blocks' arrangement allow);
//   - friction 10 deg: the Coulomb ratio is 1.43 < 4, so the 45-deg cracks slip from the first
//     load on. In an unbounded medium the stress would then follow the Coulomb line exactly. In a
//     box, slabs between the 45-deg planes cannot slide rigidly (their ends meet the walls, the
//     base and the piston); the slip has to be taken up by the blocks' elastic deformation near
//     the walls, which carries the stress above the line there. So the mean ratio lies between
//     the Coulomb and the elastic ratio, and falls toward the Coulomb ratio as the column holds
//     more blocks per wall (measured: 3.28 with 1 x 1 x 2 cubes, 2.13 with 2 x 2 x 4, 1.89 with
//     4 x 4 x 4, 1.73 with 4 x 4 x 8).
// Without the crack surfaces' compression the column would carry nothing at all.
#include <gtest/gtest.h>

#include <cmath>

#include "../solver/structured_mesh.hpp"
#include "../solver/table1.hpp"
#include "model/model.hpp"
#include "solver/solver.hpp"

using namespace cdem;

namespace {

struct Stresses {
  double axial = 0, lateral_x = 0, lateral_y = 0;  // volume means, compression positive, Pa
};

/// Presses the cracked column of n x n x 2n cubes of 5 mm to an axial strain of 4e-4 and returns
/// the mean stresses of its blocks at the end.
Stresses press_cracked_column(double friction_deg, int n = 2) {
  const double a = 0.005 * n, H = 2 * a;
  TetMesh mesh = test::box_mesh(n, n, 2 * n, {0, 0, -H}, {a, a, 0}, Part::Target);
  MaterialParams concrete = test::kConcrete;
  concrete.friction_deg = friction_deg;
  concrete.dilation_deg = std::min(concrete.dilation_deg, friction_deg);
  ModelParams mp;
  mp.quarter = true;  // rollers on x = 0 and y = 0: two of the four walls
  const Model m = build_model(mesh, concrete, test::kSteel, mp);
  RunParams p;
  p.plastic = false;  // elastic blocks: only the cracks can give
  p.stop_at_rest = false;
  Solver s(m, p);
  SolverState& st = s.state();
  for (auto& b : st.sp_broken) b = 1;  // every virtual surface a crack from the start
  // The piston moves the top down at v_p: strain rate 2.5 / s, slow against the column's P-wave
  // transit (about 5 us) so that the column is loaded quasi-statically.
  const double v_p = 0.05, strain_end = 4e-4, t_end = strain_end * H / v_p;
  const double eps = 1e-9;
  while (st.time < t_end) {
    s.step();
    for (std::size_t i = 0; i < m.num_concrete_nodes; ++i) {
      const double* x = &m.x0[3 * i];
      double* u = &st.u[3 * i];
      double* v = &st.v[3 * i];
      if (std::fabs(x[0] - a) < eps) u[0] = v[0] = 0;  // the walls x = a and y = a
      if (std::fabs(x[1] - a) < eps) u[1] = v[1] = 0;
      if (std::fabs(x[2] + H) < eps) u[2] = v[2] = 0;  // the base
      if (std::fabs(x[2]) < eps) {                     // the piston
        u[2] = -v_p * st.time;
        v[2] = -v_p;
      }
    }
  }
  // Mean block stress (Love-Weber: in equilibrium the volume mean of the blocks' stresses is the
  // stress that the walls and the piston carry).
  Stresses r;
  double vol = 0;
  for (std::size_t e = 0; e < m.num_concrete_elems; ++e) {
    double X[4][3];
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) X[k][i] = m.x0[3 * m.elem_nodes[4 * e + k] + i];
    double e1[3], e2[3], e3[3];
    for (int i = 0; i < 3; ++i) {
      e1[i] = X[1][i] - X[0][i];
      e2[i] = X[2][i] - X[0][i];
      e3[i] = X[3][i] - X[0][i];
    }
    const double V = std::fabs(e1[0] * (e2[1] * e3[2] - e2[2] * e3[1]) - e1[1] * (e2[0] * e3[2] - e2[2] * e3[0]) +
                               e1[2] * (e2[0] * e3[1] - e2[1] * e3[0])) / 6.0;
    r.lateral_x -= V * st.sig[6 * e];
    r.lateral_y -= V * st.sig[6 * e + 1];
    r.axial -= V * st.sig[6 * e + 2];
    vol += V;
  }
  r.axial /= vol;
  r.lateral_x /= vol;
  r.lateral_y /= vol;
  return r;
}

}  // namespace

TEST(CrackedColumn, CarriesTheElasticRatioWhenTheCracksCannotSlip) {
  const Stresses r = press_cracked_column(40.0);
  const double nu = test::kConcrete.nu, tan_phi = std::tan(40.0 * M_PI / 180.0);
  const double elastic = (1 - nu) / nu, coulomb = (1 + tan_phi) / (1 - tan_phi);
  ASSERT_LT(elastic, coulomb);
  // The load: M times the strain (M = K + 4G/3), the uniaxial-strain modulus of the blocks.
  const double M = test::kConcrete.E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  EXPECT_NEAR(r.axial, M * 4e-4, 0.05 * M * 4e-4) << "the cracked column carries the load";
  EXPECT_NEAR(r.axial / r.lateral_x, elastic, 0.05 * elastic);
  EXPECT_NEAR(r.axial / r.lateral_y, elastic, 0.05 * elastic);
  RecordProperty("ratio_x", std::to_string(r.axial / r.lateral_x));
  RecordProperty("ratio_y", std::to_string(r.axial / r.lateral_y));
}

TEST(CrackedColumn, SlipsTowardTheCoulombRatioWhenTheCracksCanSlip) {
  const double phi = 10.0, tan_phi = std::tan(phi * M_PI / 180.0);
  const double nu = test::kConcrete.nu;
  const double elastic = (1 - nu) / nu, coulomb = (1 + tan_phi) / (1 - tan_phi);
  ASSERT_GT(elastic, coulomb);
  const Stresses coarse = press_cracked_column(phi, 1), fine = press_cracked_column(phi, 2);
  for (const Stresses& r : {coarse, fine}) {
    EXPECT_GT(r.axial, 1e6) << "the cracked column carries the load";
    EXPECT_NEAR(r.lateral_x, r.lateral_y, 1e-6 * r.lateral_x) << "the column's symmetry";
    // Never beyond the Coulomb line (rounding of the mean: 1 %), and the slip took the ratio well
    // below the elastic one: without friction on the cracks it would fall to 1, without slip it
    // would stay at 4.
    EXPECT_GT(r.axial / r.lateral_x, 0.99 * coulomb);
    EXPECT_LT(r.axial / r.lateral_x, 0.9 * elastic);
  }
  EXPECT_LT(fine.axial / fine.lateral_x - coulomb, 0.75 * (coarse.axial / coarse.lateral_x - coulomb))
      << "more blocks per wall: closer to the Coulomb line";
  RecordProperty("ratio_1x1x2", std::to_string(coarse.axial / coarse.lateral_x));
  RecordProperty("ratio_2x2x4", std::to_string(fine.axial / fine.lateral_x));
}
