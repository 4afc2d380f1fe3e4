#pragma once
// The tetrahedral mesh every tool starts from: both parts (target, projectile) in one node and
// tet array, SI units (metres), quarter-model convention: symmetry planes x = 0 and y = 0, the
// impact face at z = 0, the target in z < 0, the projectile tip at the origin pointing -z.
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/ogive.hpp"

namespace cdem {

enum class Part : std::int32_t { Target = 0, Projectile = 1 };

/// Boundary face tags (one per boundary triangle).
enum class FaceTag : std::int32_t {
  SymmetryX = 1,   ///< on the symmetry plane x = 0
  SymmetryY = 2,   ///< on the symmetry plane y = 0
  ImpactFace = 3,  ///< the target's impacted face z = 0
  Outer = 4,       ///< any other outer face of the target
  Projectile = 5,  ///< the projectile's surface (off the symmetry planes)
};

/// The projectile's true shape when the mesher generated it (an imported mesh has none): the
/// contact of a rigid projectile uses it instead of the facets (contact/ogive_distance.hpp).
struct ProjectileShape {
  bool ogive = false;  ///< true: a tangent-ogive nose on a shank, axis along z, pointing -z
  Ogive geometry;
  double tip_z = 0;    ///< z of the tip
};

struct TetMesh {
  std::vector<double> nodes;         ///< 3 per node (x, y, z), metres
  std::vector<std::int32_t> tets;    ///< 4 node indices per tet, positive orientation
  std::vector<std::int32_t> tet_part;///< Part per tet
  std::vector<std::int32_t> faces;   ///< 3 node indices per boundary triangle
  std::vector<std::int32_t> face_tag;///< FaceTag per boundary triangle
  std::vector<std::int32_t> face_part;///< Part per boundary triangle
  ProjectileShape shape;             ///< the projectile's generating shape, if known

  std::size_t num_nodes() const { return nodes.size() / 3; }
  std::size_t num_tets() const { return tets.size() / 4; }
  std::size_t num_faces() const { return faces.size() / 3; }
  std::array<double, 3> node(std::size_t i) const {
    return {nodes[3 * i], nodes[3 * i + 1], nodes[3 * i + 2]};
  }
};

/// Signed volume of tet t (positive for the orientation cdem uses).
double tet_volume(const TetMesh& m, std::size_t t);

}  // namespace cdem
