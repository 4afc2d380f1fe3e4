#pragma once
// Node-to-face contact on real surfaces (Sec. 2.1, Fig. 2b): a concrete block node (the spring
// node) within the search tolerance of a projectile surface face (the target face) gets a
// normal penalty spring along the face normal, with Coulomb friction, and its reaction goes to
// the face's nodes by the weights of the interpolation node.
//
// Broad phase: a uniform grid over the projectile's faces, rebuilt every step from the current
// positions (the projectile is small: a few hundred faces), and a bounding-box test on every
// concrete node: O(n) per step, no allocation after the first step. The exact ogive body of a
// rigid projectile instead keeps a candidate list (a Verlet list) over many steps.
#include <cstdint>
#include <vector>

#include "contact/ogive_distance.hpp"

namespace cdem {

struct ContactParams {
  double tolerance = 1e-4;  ///< m: search tolerance
  double friction = 0.0;    ///< Coulomb coefficient
  double max_depth = 0.0;   ///< m: deepest penetration still pushed out (set from the mesh)
  double beta = 0.0;        ///< s: stiffness damping of the normal contact spring (Eq. 18), ogive contact
  /// Per slave node (ogive contact): its spring's own damping, s, in place of beta where not
  /// empty (a damping ratio zeta of the node's mass on its spring: 2 zeta sqrt(m / k)).
  std::vector<double> node_beta;
};

class ProjectileContact {
 public:
  /// faces: 3 node indices per projectile surface face, outward; slaves: the spring nodes;
  /// stiffness: penalty per slave node (N/m).
  void setup(const std::vector<std::int32_t>& faces, const std::vector<std::int32_t>& slaves,
             const std::vector<double>& stiffness, const ContactParams& p);

  /// The target surface as the exact ogive-nose body of a rigid projectile (ogive_distance.hpp)
  /// instead of the faces: its tip at tip_z when the projectile node ref_node is at ref_z.
  /// The reactions go to ref_node (a rigid body integrates the resultant of its nodes' forces).
  void setup_ogive(const OgiveDistance& body, double tip_z, std::int32_t ref_node, double ref_z,
                   const std::vector<std::int32_t>& slaves, const std::vector<double>& stiffness,
                   const ContactParams& p);
  bool ogive() const { return ogive_; }
  /// The ogive contact: positions x0 + u, velocities v; as apply() otherwise. drift: a bound on
  /// how far any slave node has moved along any axis since the start (the sum over the steps of
  /// dt max |v_i|), which lets the candidate list live over many steps; < 0: no bound (every
  /// node is tested on every call).
  double apply_ogive(const double* x0, const double* u, const double* v, double dt, double* f, double* fs,
                     double drift = -1.0);
  /// Times the ogive contact's candidate list was built.
  std::int64_t list_builds() const { return list_builds_; }

  /// Adds the contact forces for current positions x (3 per node) and velocities v to f.
  /// fs: 3 per slave node, the friction force carried between steps. Returns
  /// the friction work and stores the contact energy.
  double apply(const double* x, const double* v, double dt, double* f, double* fs);

  double energy() const { return energy_; }
  /// Work dissipated by the contact damping in the last apply_ogive(), J.
  double damping_work() const { return damping_work_; }
  std::int64_t active() const { return active_; }
  double max_penetration() const { return max_pen_; }
  /// Sum of the contact forces on the spring nodes of the last step.
  void total_force(double F[3]) const;
  const std::vector<std::int32_t>& slaves() const { return slaves_; }
  /// The largest stiffness-to-mass ratio a contact spring can reach (for the stable step).
  double max_stiffness() const;

 private:
  void build_grid(const double* x);

  bool ogive_ = false;
  OgiveDistance body_;
  double tip_z_ = 0, ref_z_ = 0, eps_axis_ = 0;
  std::int32_t ref_node_ = -1;
  // The ogive contact's candidates (slave indices, ascending), the drift and the body's
  // translation when they were listed, and the margin as a fraction of the body's radius
  // (docs/model.md: numerical, any value gives the same forces; it only sets how often the
  // list is rebuilt against how long it is).
  std::vector<std::int32_t> candidates_;
  bool list_valid_ = false;
  double list_drift_ = 0, list_w_ = 0;
  static constexpr double kListMargin = 0.4;
  std::int64_t list_builds_ = 0;

  std::vector<std::int32_t> faces_, slaves_;
  std::vector<double> k_;
  ContactParams p_;
  // Per step: face normals, grid.
  std::vector<double> fn_;                    // 3 per face: unit outward normal
  std::vector<double> lo_, hi_;               // grid box
  double cell_ = 0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::int32_t> cell_start_, cell_faces_, cell_count_;
  std::vector<std::int32_t> hit_face_;       // per slave: face in contact (-1 none)
  std::vector<double> hit_force_, hit_w_;    // per slave: force on the slave, 3 weights
  double energy_ = 0, max_pen_ = 0, damping_work_ = 0;
  std::int64_t active_ = 0;
};

}  // namespace cdem
