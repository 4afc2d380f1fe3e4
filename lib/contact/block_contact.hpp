#pragma once
// Contact between the concrete blocks' real surfaces (Sec. 2.1, Fig. 2b): the discontinuum half of
// CDEM. Every node of a live concrete block (a spring node; with BlockContactParams::particles,
// the eroded blocks' nodes too) against every real face of any other live block: a node that has
// crossed a face's plane, by less than the depth limit, with its projection (the interpolation
// node) inside the face and behind the block's other real faces, gets a normal penalty spring
// along the face normal, Coulomb friction with the concrete's friction angle, no tension and no
// cohesion, damped as the semi-springs are (Eq. 18). The reaction goes to the face's three nodes
// by the interpolation weights. docs/model.md ("Contact between the blocks") has the equations.
//
// Real faces: the free faces of the target, the faces of a virtual surface with a broken pair,
// and so the faces that erosion exposes (an eroded block's pairs are broken). The faces on the
// symmetry planes are not (the symmetry springs hold them).
//
// Two rules keep the search from acting where the semi-springs do:
// - a node and the face across its own node pair: while the pair is paired (intact, or broken
//   and within reach of its partner) the pair's law is their contact (semi_spring.hpp); once the
//   pair has separated (open and moved apart), this contact takes over, from zero force;
// - a live node and a face with a corner at the node's own mesh vertex (every block has its own
//   copy of a vertex): not tested (the face neighbours' pairs act there); a particle is, once it
//   is the corner radius R_v from the face's copy of that vertex.
//
// Broad phase: a Verlet list of (live node, real face) candidates over a uniform cell grid of the
// vertices (the box of their live copies), rebuilt when the bound on any live node's travel since
// the build reaches the margin; faces that become real between builds are added at once. The
// particles, which move fast, keep lists of their own from a grid of the real faces. The forces
// do not depend on the lists (they hold every pair the narrow phase can accept) and are summed in
// the order of (node, block): the same bits for any thread count and any list history.
#include <cstdint>
#include <vector>

namespace cdem {

struct Model;

struct BlockContactParams {
  double tolerance = 1e-4;   ///< m: the search tolerance (the depth limit is 2 tol; R_v at least tol)
  double tan_phi = 0;        ///< Coulomb friction of the faces (the concrete's friction angle)
  double beta = 0;           ///< s: stiffness damping of the contact spring (beta / spring factor)
  double spring_factor = 100;///< the semi-springs' factor (free faces' stiffness)
  /// The nodes of eroded blocks (particles) meet the real faces too; false: they meet the faces
  /// they were bonded to through their broken pairs only (docs/model.md: why).
  bool particles = false;
};

class BlockContact {
 public:
  /// elem_volume: the initial volume of every element (concrete first).
  void setup(const Model& m, const std::vector<double>& elem_volume, const BlockContactParams& p);
  bool enabled() const { return !face_nodes_.empty(); }

  /// Adds the contact forces for positions x0 + u and velocities v to f. sp_broken: the node
  /// pairs' flags (0 intact, 1 broken, 2 separated), alive: per element; drift_live: a bound on
  /// how far any node of a live block has moved along any axis since the start (Solver). keys,
  /// vals: the contacts of the last step, in and out (SolverState): node << 32 | block,
  /// ascending, and 4 values each, the offset (m) and the friction force (N, 3). Returns the
  /// friction work; damping_work(), energy() after.
  double apply(const double* x0, const double* u, const double* v, const std::uint8_t* sp_broken,
               const std::uint8_t* alive, double dt, double drift_live, double* f,
               std::vector<std::int64_t>& keys,
               std::vector<double>& vals);

  double energy() const { return energy_; }
  double damping_work() const { return damping_work_; }
  std::int64_t active() const { return active_; }
  double max_penetration() const { return max_pen_; }
  /// Since setup: the mean candidates a step, the most contacts in a step, the deepest
  /// penetration, and the wall seconds of the builds (and additions) and of the narrow phase.
  struct Stats {
    double max_pen = 0, build_s = 0, narrow_s = 0, forces_s = 0, full_build_s = 0;
    double mean_verlet = 0, mean_particle = 0;  ///< candidates a step: the Verlet list's, the particles'
    std::int64_t max_active = 0, builds = 0, steps = 0;
  };
  Stats stats() const;

 private:
  struct Entry {
    std::int32_t node, face;
    std::int32_t corner;  ///< the face's node at the node's own vertex, or -1
    std::int32_t pair;    ///< the node's pair across this face (3 s + k), or -1
  };
  void build(const double* x0, const double* u, const std::uint8_t* sp_broken, const std::uint8_t* alive,
             double drift_live);
  void query_face(std::int32_t face, const double* x0, const double* u, double pad);
  void build_face_grid(const double* x0, const double* u, const std::uint8_t* sp_broken, const std::uint8_t* alive,
                       double drift_live);
  bool at_corner(std::int32_t node, std::int32_t face) const;
  std::int32_t cell_of(const double* lo, const double* hi) const;
  void store_face_box(std::int32_t face, const double* x0, const double* u);
  void face_cells(std::int32_t face, const double* x0, const double* u, double pad, int c0[3], int c1[3]) const;
  struct Hit {
    Entry en;
    double h[7];  ///< g, n (3), w (3)
  };
  /// The narrow phase of one candidate: appends a hit to out if the node is in contact.
  void narrow(const Entry& en, const double* x0, const double* u, const std::uint8_t* sp_broken,
              const std::uint8_t* alive, double rv2, double depth, std::vector<Hit>& out) const;
  Entry particle_entry(std::int32_t node, std::int32_t face) const;
  std::int32_t pair_across(std::int32_t node, std::int32_t s) const;
  /// The unit outward normal of a face at positions x0 + u and the signed distance of p from its
  /// plane (negative behind it); false for a degenerate face.
  bool face_plane(const double* x0, const double* u, std::int32_t face, const double* p, double n[3], double& g) const;
  bool face_real(std::int32_t face, const std::uint8_t* sp_broken, const std::uint8_t* alive) const;

  BlockContactParams p_;
  std::size_t nce_ = 0, nvs_ = 0;
  std::vector<std::int32_t> face_nodes_;  ///< 3 per face, outward
  std::vector<std::int32_t> face_vs_;     ///< per face: its virtual surface, -1 free, -2 symmetry
  std::vector<std::int32_t> vs_faces_;    ///< 2 per virtual surface: its faces (sides a, b)
  std::vector<double> k_block_;           ///< per block: the contact stiffness of a node in it, N/m
  double shear_ratio_ = 0;                ///< k_t / k_n = G / (K + 4G/3)
  std::vector<std::int32_t> node_vertex_;        ///< per concrete node: its mesh vertex
  std::vector<std::int32_t> vtx_start_, vtx_nodes_;  ///< vertex -> its copies (CSR)
  std::vector<std::int32_t> node_vs_;     ///< 3 per concrete node: (s << 2 | k) of its pairs, -1
  double radius_ = 0, margin_ = 0, depth_ = 0;

  // The grid of items, built with the list.
  double lo_[3] = {0, 0, 0}, cell_ = 1;
  int dims_[3] = {1, 1, 1};
  std::vector<std::int32_t> cell_start_, cell_items_, item_cell_;
  std::vector<std::int32_t> items_;      ///< a vertex (its live copies), or -1 - node (one live copy)
  std::vector<double> item_box_;         ///< 6 per item: its box at the build
  // The face grid: the real faces by cell, at the build; the faces that became real since.
  std::vector<std::int32_t> fcell_start_, fcell_faces_, fcell_fill_, real_faces_, extra_faces_;
  std::vector<std::int32_t> particles_;  ///< the nodes of eroded blocks
  std::vector<std::int32_t> new_real_;   ///< this step's new real faces
  std::vector<std::vector<Hit>> tl_;     ///< per thread: its hits of the step
  std::vector<Hit> hits_;                ///< the step's contacts, in (node, face) order
  std::vector<double> face_box_;         ///< 6 per face: its box at the build (real faces)
  // Per particle: its faces (from the face grid), the position they were found from, valid.
  std::vector<std::vector<std::int32_t>> part_faces_;
  std::vector<double> part_anchor_;
  std::vector<std::uint8_t> part_valid_;
  double pmargin_ = 0;                   ///< M_p: the particles' lists' margin
  double fmargin_ = 0;                   ///< M_f: the face grid's margin
  double fgrid_drift_ = 0;
  bool fgrid_valid_ = false;
  std::vector<std::uint8_t> was_alive_;


  double build_drift_ = 0;
  bool valid_ = false;
  std::int64_t builds_ = 0;

  std::vector<Entry> list_;
  std::vector<std::uint8_t> vs_real_;    ///< per virtual surface: a pair broken (as of the last step)
  std::vector<std::uint8_t> br_seen_;    ///< the pairs' flags as of the last step

  std::vector<std::int64_t> new_keys_;
  std::vector<double> new_vals_;
  double energy_ = 0, damping_work_ = 0, max_pen_ = 0;
  std::int64_t active_ = 0;
  double max_pen_run_ = 0, build_s_ = 0, narrow_s_ = 0, forces_s_ = 0, full_build_s_ = 0;
  double verlet_sum_ = 0, particle_sum_ = 0;
  std::int64_t steps_ = 0, max_active_run_ = 0;


};

}  // namespace cdem
