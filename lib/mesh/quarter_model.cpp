#include "mesh/quarter_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "mesh/boundary.hpp"
#include "mesh/cgal_mesher.hpp"

namespace cdem {

namespace {

// Facets of the polyhedral approximation over the quarter circle: chords of pi/192 rad keep
// the faceting's own volume deficit (about theta^2 / 6) near 5e-5, far below the mesh's.
constexpr int kCylinderSegments = 96;
constexpr int kProjectileSegments = 48;
constexpr int kNosePoints = 32;
// Bound on the distance between a surface facet and the curved surface, as a fraction of the
// radius. Chords of sagitta e on a circle of radius R cut off about (4/3) e / R of the disc's
// area: 0.004 R keeps the cylinder's volume within about 0.5 % (test: 1 %). The projectile
// takes 0.008 R (measured deficit 0.7 %, test: 2 %): at 0.004 R its surface comes out much finer
// than its interior and the sliver perturbation takes seconds instead of a fraction of one.
constexpr double kDistanceFraction = 0.004;
constexpr double kProjectileDistanceFraction = 0.008;

// The same bound on the circular feature edges (the rims of flat faces), where Mesh_3 places
// nodes by edge length only: a chord l of a circle of radius R has sagitta l^2 / (8 R), so
// l <= sqrt(8 R e). Applied off the axis (distance > R / 4), where the curved features are.
std::function<double(double, double, double)> capped_on_circles(
    std::function<double(double, double, double)> size, double R, double fraction) {
  const double cap = std::sqrt(8 * R * fraction * R);
  return [size, R, cap](double x, double y, double z) {
    const double h = size(x, y, z);
    return std::hypot(x, y) > 0.25 * R ? std::min(h, cap) : h;
  };
}

void append(TetMesh& m, const SolidMesh& s, Part part) {
  const auto offset = static_cast<std::int32_t>(m.num_nodes());
  m.nodes.insert(m.nodes.end(), s.nodes.begin(), s.nodes.end());
  for (auto i : s.tets) m.tets.push_back(i + offset);
  m.tet_part.insert(m.tet_part.end(), s.tets.size() / 4, static_cast<std::int32_t>(part));
}

}  // namespace

TriSurface target_surface(const MeshSpec& s) {
  if (s.target == TargetShape::Cylinder)
    return quarter_revolution_surface({{s.target_radius, -s.target_length}, {s.target_radius, 0.0}},
                                      kCylinderSegments);
  return quarter_box_surface(s.half_width(), s.depth());
}

TriSurface projectile_surface(const MeshSpec& s) {
  return quarter_revolution_surface(ogive_profile(s.ogive, s.proj_gap, kNosePoints),
                                    kProjectileSegments);
}

TetMesh generate_quarter_model(const MeshSpec& s) {
  TetMesh m;
  const SizeField field = s.size_field();
  SolidMeshCriteria tc;
  tc.size = [field](double x, double y, double z) { return field(x, y, z); };
  tc.exude = s.exude;
  tc.perturb = s.perturb;
  tc.sliver_bound = s.sliver_bound;
  tc.seed = s.seed;
  if (s.target == TargetShape::Cylinder) {
    tc.facet_distance = kDistanceFraction * s.target_radius;
    tc.edge_size = capped_on_circles(tc.size, s.target_radius, kDistanceFraction);
  }
  append(m, mesh_solid(target_surface(s), tc), Part::Target);

  if (s.projectile) {
    SolidMeshCriteria pc;
    const double h = s.proj_size;
    pc.size = [h](double, double, double) { return h; };
    pc.exude = s.exude;
    pc.perturb = s.perturb;
    pc.sliver_bound = s.sliver_bound;
    pc.seed = s.seed;
    pc.facet_distance = kProjectileDistanceFraction * 0.5 * s.ogive.diameter;
    pc.edge_size =
        capped_on_circles(pc.size, 0.5 * s.ogive.diameter, kProjectileDistanceFraction);
    append(m, mesh_solid(projectile_surface(s), pc), Part::Projectile);
  }

  // The mesher's surface points are on the input planes to rounding (1e-17 m); put them on them
  // exactly, so symmetry and impact faces are planar to the bit and volumes exact.
  const double tol = plane_tolerance(m);
  const int target = static_cast<int>(Part::Target), proj = static_cast<int>(Part::Projectile);
  for (int part : {target, proj}) {
    snap_to_plane(m, part, 0, 0.0, tol);
    snap_to_plane(m, part, 1, 0.0, tol);
  }
  snap_to_plane(m, target, 2, 0.0, tol);
  snap_to_plane(m, target, 2, -s.depth(), tol);
  if (s.target == TargetShape::Box) {
    snap_to_plane(m, target, 0, s.half_width(), tol);
    snap_to_plane(m, target, 1, s.half_width(), tol);
  }
  if (s.projectile) snap_to_plane(m, proj, 2, s.proj_gap + s.ogive.length, tol);
  if (s.projectile) {
    m.shape.ogive = true;
    m.shape.geometry = s.ogive;
    m.shape.tip_z = s.proj_gap;
  }
  orient_tets(m);
  canonical_order(m);
  extract_boundary(m);
  return m;
}

}  // namespace cdem
