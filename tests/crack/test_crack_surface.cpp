// Crack surfaces and widths (Sec. 3.2, Eq. 21) from known spring deformations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "crack/crack_surface.hpp"
#include "crack/impact_face.hpp"
#include "synthetic_run.hpp"

using namespace cdem;
using namespace cdem::crack;

TEST(CrackWidth, PureOpeningGivesTheOpening) {
  const double w = 3.7e-5;
  double dn[3] = {w, w, w}, ds[3] = {0, 0, 0};
  EXPECT_DOUBLE_EQ(crack_width(dn, ds), w);
}

TEST(CrackWidth, MeanOfThePairMagnitudes) {
  // Pairs: (3, 4) -> 5, (0, 5) -> 5, (-6, 8) -> 10 (micrometres): d = 20 / 3.
  double dn[3] = {3e-6, 0.0, -6e-6}, ds[3] = {4e-6, 5e-6, 8e-6};
  EXPECT_NEAR(crack_width(dn, ds), 20e-6 / 3.0, 1e-20);
}

TEST(CrackSurfaces, OnlyFacesWithAllThreeSpringsBroken) {
  auto r = test::make_box_run(2);
  const std::size_t nvs = r.in.num_vs();
  ASSERT_GT(nvs, 6u);
  r.break_face(0, 1e-5, 0.0);
  r.break_face(3, 3e-6, 4e-6);
  // Face 5: two of three springs broken, not a crack surface.
  r.in.spring_broken[3 * 5] = r.in.spring_broken[3 * 5 + 1] = 1;
  r.in.spring_dn[3 * 5] = 1.0;
  CrackSurfaces c = find_crack_surfaces(r.in);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.vs[0], 0);
  EXPECT_EQ(c.vs[1], 3);
  EXPECT_DOUBLE_EQ(c.width[0], 1e-5);
  EXPECT_NEAR(c.width[1], 5e-6, 1e-21);
  EXPECT_DOUBLE_EQ(c.opening[1], 3e-6);
  EXPECT_DOUBLE_EQ(c.area[0], r.in.vs_area[0]);
  auto cen = r.vs_centroid(3);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(c.centroid[3 + j], cen[j], 1e-15);
    EXPECT_DOUBLE_EQ(c.normal[3 + j], r.in.vs_normal[9 + j]);
  }
}

TEST(CrackSurfaces, NormalFromTheMeshWhenNotStored) {
  auto r = test::make_box_run(2);
  r.break_face(1, 1e-5, 0.0);
  auto stored = std::vector<double>(r.in.vs_normal.begin() + 3, r.in.vs_normal.begin() + 6);
  r.in.vs_normal.clear();
  CrackSurfaces c = find_crack_surfaces(r.in);
  ASSERT_EQ(c.size(), 1u);
  double dot = 0;
  for (int j = 0; j < 3; ++j) dot += c.normal[j] * stored[j];
  EXPECT_NEAR(std::abs(dot), 1.0, 1e-14);  // the same line, sign arbitrary
}

TEST(MeshNodeDisplacement, AveragesTargetBlockNodesOnly) {
  crack::CrackInput in;
  in.mesh_nodes = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1};
  // Two target tets (block nodes 0-3, 4-7) sharing mesh nodes 0-2, one projectile tet (8-11)
  // whose block node 8 was also split from mesh node 0 (as if the parts shared a node).
  in.node_orig = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 4};
  in.elem_nodes = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  in.elem_part = {0, 0, 1};
  in.node_u.assign(36, 0.0);
  in.node_u[3 * 0 + 2] = -1.0;
  in.node_u[3 * 4 + 2] = -3.0;
  in.node_u[3 * 8 + 2] = -100.0;  // projectile: must not count
  std::vector<std::int32_t> count;
  auto u = mesh_node_displacement(in, &count);
  EXPECT_DOUBLE_EQ(u[2], -2.0);
  EXPECT_EQ(count[0], 2);
  EXPECT_EQ(count[4], 0);
}

// Symmetry faces of the quarter model (docs/model.md, "Quarter symmetry"): a face on x = 0 or
// y = 0 whose three pairs with the mirror image have all failed is a crack surface.
TEST(SymmetryCrackSurfaces, CountedAfterTheVirtualSurfacesWithWidthNormalAndArea) {
  auto r = test::make_box_run(2, /*quarter=*/true);
  // Two planes, 2 x 2 squares of 2 triangles each.
  ASSERT_EQ(r.in.num_sym(), 16u);
  r.break_face(2, 1e-5, 0.0);
  // Symmetry face 3: pairs open by 2, -4 and 6 (1e-5 m): d = (2 + 4 + 6) / 3 = 4 (Eq. 21, |dn|,
  // no shear); the signed mean opening is 4/3.
  const double dn[3] = {2e-5, -4e-5, 6e-5};
  for (int k = 0; k < 3; ++k) {
    r.in.sym_broken[3 * 3 + k] = 1;
    r.in.sym_dn[3 * 3 + k] = dn[k];
  }
  // Symmetry face 5: two of three pairs broken, intact.
  r.in.sym_broken[3 * 5] = r.in.sym_broken[3 * 5 + 2] = 1;
  r.in.sym_dn[3 * 5] = 1.0;
  CrackSurfaces c = find_crack_surfaces(r.in);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.num_symmetry(), 1u);
  EXPECT_EQ(c.vs[0], 2);
  EXPECT_EQ(c.sym[0], -1);
  EXPECT_EQ(c.sym_axis[0], -1);
  EXPECT_EQ(c.vs[1], -1);
  EXPECT_EQ(c.sym[1], 3);
  const int axis = r.in.sym_axis[3];
  EXPECT_EQ(c.sym_axis[1], axis);
  EXPECT_NEAR(c.width[1], 4e-5, 1e-20);
  EXPECT_NEAR(c.opening[1], 4e-5 / 3.0, 1e-20);
  EXPECT_DOUBLE_EQ(c.area[1], 0.125);  // the full face, h^2 / 2 with h = 0.5: counted once
  for (int j = 0; j < 3; ++j) EXPECT_EQ(c.normal[3 + j], j == axis ? 1.0 : 0.0);
  double cen[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) cen[j] += r.mesh.nodes[3 * r.in.sym_orig_nodes[9 + k] + j] / 3.0;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(c.centroid[3 + j], cen[j], 1e-15);
  EXPECT_EQ(c.centroid[3 + axis], 0.0);  // on its plane
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c.nodes[3 + k], r.in.sym_orig_nodes[9 + k]);
}

TEST(SymmetryCrackSurfaces, AbsentDatasetsMeanNone) {
  auto r = test::make_box_run(2);  // no symmetry datasets, as in older run files
  EXPECT_EQ(r.in.num_sym(), 0u);
  r.break_face(0, 1e-5, 0.0);
  EXPECT_NO_THROW(check_crack_input(r.in, "old"));
  CrackSurfaces c = find_crack_surfaces(r.in);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.num_symmetry(), 0u);
}

TEST(SymmetryCrackSurfaces, InconsistentInputRejected) {
  {
    auto r = test::make_box_run(1, true);
    r.in.sym_axis[0] = 2;
    EXPECT_THROW(check_crack_input(r.in, "bad"), InputError);
  }
  {
    auto r = test::make_box_run(1, true);
    r.in.sym_dn.resize(r.in.sym_dn.size() - 3);
    EXPECT_THROW(check_crack_input(r.in, "bad"), InputError);
  }
  {
    auto r = test::make_box_run(1, true);
    r.in.sym_orig_nodes[0] = static_cast<std::int32_t>(r.in.num_mesh_nodes());
    EXPECT_THROW(check_crack_input(r.in, "bad"), InputError);
  }
}

TEST(CrackSurfaces, FacesNextToAnErodedElementAreTheTunnelNotACrack) {
  auto r = test::make_box_run(2);
  const std::size_t nvs = r.in.num_vs(), ne = r.in.elem_part.size();
  ASSERT_GE(ne, 3u);
  r.break_face(0, 1e-5, 0.0);
  r.break_face(3, 2e-5, 0.0);
  // Face 0 lies between elements 0 and 1, face 3 between 1 and 2 (labels for the test), every
  // other face between 0 and 2; element 1 eroded.
  r.in.vs_elems.assign(2 * nvs, 0);
  for (std::size_t f = 0; f < nvs; ++f) r.in.vs_elems[2 * f + 1] = 2;
  r.in.vs_elems[1] = 1;
  r.in.vs_elems[6] = 1;
  r.in.elem_alive.assign(ne, 1);
  EXPECT_EQ(find_crack_surfaces(r.in).size(), 2u);
  r.in.elem_alive[1] = 0;
  EXPECT_EQ(find_crack_surfaces(r.in).size(), 0u);
  r.in.elem_alive[1] = 1;
  r.in.elem_alive[0] = 0;  // face 3 (1-2) stays a crack, face 0 (0-1) is the tunnel's wall
  CrackSurfaces c = find_crack_surfaces(r.in);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.vs[0], 3);
}

TEST(Crater, IgnoresTheNodesOfErodedElements) {
  auto r = test::make_box_run(2);
  const std::size_t ne = r.in.elem_part.size();
  // Every target block node pushed 1 mm in, but element 0's nodes flew 1 m away (eroded).
  for (std::size_t b = 0; b < r.in.num_block_nodes(); ++b) r.in.node_u[3 * b + 2] = -1e-3;
  for (int k = 0; k < 4; ++k) r.in.node_u[3 * r.in.elem_nodes[k] + 2] = -1.0;
  r.in.elem_alive.assign(ne, 1);
  r.in.elem_alive[0] = 0;
  r.in.vs_elems.assign(2 * r.in.num_vs(), 1);
  Crater c = crater(r.in);
  ASSERT_GT(c.size(), 0u);
  for (std::size_t p = 0; p < c.size(); ++p) EXPECT_NEAR(c.xyd[3 * p + 2], 1e-3, 1e-15);
}
