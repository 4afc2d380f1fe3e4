#pragma once
// The fibres of a model (Sec. 3.4): fibre nodes as their own degrees of freedom, each tied to its
// insertion element (Eq. 22) by the weights w_i (Eq. 23), fibre segments as rod elements.
// Built by cdem-build --fibers from a fibers.h5 (cdem-fibers), stored in model.h5 under /fibers.
// The schema of /fibers (model and run files) and /final/fibers (run files) is here, its one
// place in the code; docs/fibers.md describes it for users.
#include <cstdint>
#include <string>
#include <vector>

#include "fiber/material.hpp"
#include "io/h5.hpp"

namespace cdem {

struct Model;

namespace fiber_schema {
inline const char* kGroup = "/fibers";
inline const char* kMaterial = "/fibers/material";   // attributes: FiberMaterial (as in fibers.h5)
inline const char* kNodeX = "/fibers/node_x";        // double (nf, 3): initial coordinates, m
inline const char* kNodeMass = "/fibers/node_mass";  // double (nf): lumped mass, kg
inline const char* kNodeElem = "/fibers/node_elem";  // int32 (nf): insertion element (model element)
inline const char* kNodeW = "/fibers/node_w";        // double (nf, 4): w_i, element node order
inline const char* kNodeAxis = "/fibers/node_axis";  // double (nf, 3): unit fibre axis
inline const char* kNodeArea = "/fibers/node_area";  // double (nf): A_bar = pi D L_bar (Eq. 26), m2
inline const char* kSegNodes = "/fibers/seg_nodes";  // int32 (ns, 2): fibre nodes of each segment
inline const char* kSegLength = "/fibers/seg_length";// double (ns): rest length, m
// Final state of a run (FiberCoupling::write_final).
inline const char* kFinal = "/final/fibers";
inline const char* kFinalU = "/final/fibers/node_u";              // double (nf, 3), m
inline const char* kFinalV = "/final/fibers/node_v";              // double (nf, 3), m/s (t - dt/2)
inline const char* kFinalPulled = "/final/fibers/pulled_out";     // uint8 (nf)
inline const char* kFinalFn = "/final/fibers/bond_fn";            // double (nf): F_n along +axis, N
inline const char* kFinalFs = "/final/fibers/bond_fs";            // double (nf, 3): F_s, N
inline const char* kFinalBroken = "/final/fibers/segment_broken"; // uint8 (ns)
inline const char* kFinalSegN = "/final/fibers/segment_force";    // double (ns): axial N, tension +, N
inline const char* kFinalReleased = "/final/fibers/released";     // uint8 (nf): insertion element eroded
}  // namespace fiber_schema

struct FiberModel {
  // Filled by build_fiber_model; empty when the model has no fibres.
  fiber::FiberMaterial material;
  double diameter = 0;             ///< D, m
  double length = 0;               ///< L, m
  int segments_per_fiber = 0;      ///< n: a fibre is n + 1 consecutive nodes, n consecutive segments
  /// Initial coordinates, 3 planes of the fibre nodes (coordinate d of node k at d nf + k, as the
  /// solver's fibre kernels read them; the model file has 3 per node).
  std::vector<double> x0;
  std::vector<double> mass;        ///< per fibre node: density x pi D^2 / 4 x L_bar
  std::vector<std::int32_t> elem;  ///< per fibre node: its insertion element (a concrete model element)
  std::vector<double> w;           ///< 4 per fibre node: w_i of elem_nodes[4 elem + i] (Eq. 23)
  std::vector<double> axis;        ///< unit fibre axis p, 3 planes of the fibre nodes like x0
  std::vector<double> area;        ///< per fibre node: A_bar = pi D L_bar (Eq. 26)
  std::vector<std::int32_t> seg_nodes;  ///< 2 per segment: fibre nodes a, b
  std::vector<double> seg_length;       ///< per segment: rest length l (the initial distance), m

  bool empty() const { return x0.empty(); }
  std::size_t num_nodes() const { return mass.size(); }
  std::size_t num_segments() const { return seg_length.size(); }
  std::size_t nodes_per_fiber() const { return static_cast<std::size_t>(segments_per_fiber) + 1; }
  std::size_t num_fibers() const { return segments_per_fiber > 0 ? num_nodes() / nodes_per_fiber() : 0; }
};

/// Builds the fibre part of a model from a fibers file (InputError if the file is for another
/// target or a fibre node lies outside every concrete element).
FiberModel build_fiber_model(const Model& model, const std::string& fibers_path);
/// Writes /fibers of a model file (nothing when empty).
void write_fiber_model(h5::File& f, const FiberModel& fm);
/// Reads /fibers if present (an empty FiberModel otherwise); InputError if inconsistent.
/// num_elems: the model's concrete elements (range check of node_elem; 0: not checked).
FiberModel read_fiber_model(const h5::File& f, std::size_t num_elems = 0);

/// Where the fibre view goes beside a model or run view: run.xdmf -> run-fibers.xdmf.
std::string fibers_xdmf_path(const std::string& xdmf_path);
/// XDMF view of the fibres of a model or run file: the segments as 2-node polylines over the
/// fibre nodes (node data mass, area; in a run also the final displacement and pulled_out, cell
/// data broken and the segments' axial force). Returns the files written (none without /fibers).
std::vector<std::string> write_fibers_xdmf(const std::string& h5_path, const std::string& xdmf_path);

}  // namespace cdem
