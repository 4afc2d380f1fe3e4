#pragma once
// How deep the concrete blocks interpenetrate: the check of the contact, independent of it. For
// every node, the depth to which it lies inside another live block (a tetrahedron is convex: the
// node is inside when it is behind all four face planes, by the least of the four distances).
// A node at a copy of its own vertex lies on the other block's boundary (depth 0); a copy pushed
// into the other block counts. The live blocks' nodes and the particles (eroded blocks' nodes)
// are reported apart.
#include <cstdint>

#include "model/model.hpp"

namespace cdem {

struct Overlap {
  double depth = 0;          ///< m, the deepest penetration found
  std::int32_t node = -1;    ///< the node
  std::int32_t block = -1;   ///< the block it is inside
};

struct Overlaps {
  Overlap live, particle;
  /// A live node inside a block that has no copy of the node's own vertex (away from the
  /// corners that the block contact leaves to the semi-springs: block_contact.hpp).
  Overlap live_apart;
};

/// The deepest node of each kind inside a live concrete block other than its own, at positions
/// x0 + u; alive: per element. Broad phase: the blocks' boxes in a uniform grid (O(n)).
Overlaps deepest_overlaps(const Model& m, const double* u, const std::uint8_t* alive);

}  // namespace cdem
