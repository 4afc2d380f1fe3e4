#pragma once
// What cdem-cracks needs from a run file (docs/formats.md, `run`): the mesh geometry, the
// virtual surfaces of the model, the symmetry faces of the quarter model (docs/model.md,
// "Quarter symmetry") and the final state of their node-pair springs.
#include <cstdint>
#include <vector>

#include "io/h5.hpp"

namespace cdem::crack {

struct CrackInput {
  // /mesh
  std::vector<double> mesh_nodes;         ///< (n, 3) undeformed mesh-node coordinates, m
  std::vector<std::int32_t> mesh_faces;   ///< (f, 3) boundary triangles
  std::vector<std::int32_t> face_tag;     ///< (f) FaceTag
  std::vector<std::int32_t> face_part;    ///< (f) 0 target, 1 projectile
  // /model
  std::vector<std::int32_t> node_orig;    ///< (nb) mesh node each block node was split from
  std::vector<std::int32_t> elem_nodes;   ///< (ne, 4) block nodes of each element (may be empty)
  std::vector<std::int32_t> elem_part;    ///< (ne) part of each element (may be empty)
  std::vector<std::int32_t> vs_orig_nodes;///< (nvs, 3) mesh nodes of each virtual surface
  std::vector<double> vs_area;            ///< (nvs) face area, m2
  std::vector<double> vs_normal;          ///< (nvs, 3) unit normal (may be empty)
  std::vector<std::int32_t> vs_elems;     ///< (nvs, 2) blocks a and b of each face (may be empty)
  // Symmetry faces: concrete faces on x = 0 or y = 0, each bonded to its mirror image in the
  // full target (Model::sym_*). All empty in files written before they existed.
  std::vector<std::int32_t> sym_orig_nodes;///< (nsym, 3) mesh nodes of each symmetry face
  std::vector<std::int32_t> sym_axis;     ///< (nsym) 0 plane x = 0, 1 plane y = 0
  std::vector<double> sym_area;           ///< (nsym) full face area, m2
  // /final
  std::vector<double> spring_dn;          ///< (nvs, 3) normal deformation, opening positive, m
  std::vector<double> spring_ds;          ///< (nvs, 3) tangential deformation magnitude, m
  std::vector<std::uint8_t> spring_broken;///< (nvs, 3) 1 if the node pair has failed
  std::vector<double> node_u;             ///< (nb, 3) final block-node displacement, m
  std::vector<double> sym_dn;             ///< (nsym, 3) opening of each pair (2 x the node's
                                          ///< displacement off the plane), opening positive, m
  std::vector<std::uint8_t> sym_broken;   ///< (nsym, 3) nonzero if the pair has failed
  /// (ne) 0 for an element eroded during the run (may be empty: none). An eroded element is
  /// the tunnel's material, gone: a face between it and a live block is the tunnel wall, not a
  /// crack, and its nodes fly off as free particles, not part of the crater (docs/cracks.md).
  std::vector<std::uint8_t> elem_alive;

  std::size_t num_mesh_nodes() const { return mesh_nodes.size() / 3; }
  std::size_t num_vs() const { return vs_area.size(); }
  std::size_t num_block_nodes() const { return node_orig.size(); }
  std::size_t num_sym() const { return sym_area.size(); }
};

/// Reads and checks (shapes, index ranges) everything above from a file of kind "run".
/// InputError naming the file and the dataset otherwise (a run without final spring states
/// names the missing /final dataset). The symmetry datasets are optional: absent means no
/// symmetry faces; a model with symmetry faces but no /final/sym_dn or /final/sym_broken is an
/// error naming the missing dataset.
CrackInput read_crack_input(const h5::File& f);

/// Checks an in-memory CrackInput (the same checks as read_crack_input); `where` prefixes
/// the messages.
void check_crack_input(const CrackInput& in, const std::string& where);

}  // namespace cdem::crack
