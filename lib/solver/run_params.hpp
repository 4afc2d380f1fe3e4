#pragma once
// Run-control and numerical parameters of cdem-run. One documented set serves every case
// (docs/model.md gives the reason for each default).
#include <cstdint>
#include <string>

namespace cdem {

struct RunParams {
  double end_time = 2e-3;         ///< s: the run stops here at the latest
  double dt_safety = 0.5;         ///< fraction of the estimated stable step (Sec. 2.5 is silent)
  double dt = 0;                  ///< if > 0, use this step instead of the estimate
  double alpha = 0.0;             ///< mass damping (Eq. 18: alpha = 0)
  double beta = 2e-7;             ///< stiffness damping of the target (Eq. 18: beta = 2e-7)
  double proj_beta = 0.0;         ///< stiffness damping of the (linear elastic) projectile
  double gamma_f = 0.1;           ///< shear fracture strain of Eq. 14 (docs/material.md)
  double eps_f = 0.05;            ///< volumetric tensile fracture strain of Eq. 14 (docs/material.md)
  double erosion_strain = 0.1;    ///< element removed from the force computation beyond this strain (0: never; docs/model.md)
  double contact_factor = 10.0;   ///< node-to-face penalty = factor x concrete P-modulus x node length
  double contact_tolerance = 1e-4;///< m, search tolerance of the node-to-face contact (Fig. 2b)
  double contact_friction = 0.0;  ///< Coulomb friction coefficient, projectile-concrete
  /// Stiffness damping of the contact springs, s; < 0: beta / contact_factor, i.e. beta times
  /// the element stiffness the penalty is inherited from (as the semi-springs: beta / spring factor).
  double contact_beta = -1.0;
  /// If > 0: the projectile contact's spring of each node damped at this ratio of its critical
  /// damping with the node's mass (in place of contact_beta).
  double contact_damping_ratio = 0.0;
  /// Contact between the concrete blocks' real surfaces (contact/block_contact.hpp): fragments and
  /// eroded particles meet the faces of the other blocks. false: only the semi-springs' partners.
  bool block_contact = true;
  /// The block contact's spring nodes include the eroded blocks' nodes (particles); false: a
  /// particle meets the projectile and, through its broken pairs, the faces it was bonded to.
  bool particle_contact = false;
  /// Target surface of the projectile contact: "faceted" (the mesh's faces), "ogive" (the exact
  /// body of a rigid projectile the mesher generated), "auto" (ogive where it applies).
  std::string contact_surface = "auto";
  bool stop_at_rest = true;       ///< stop when the projectile's centre of mass no longer moves into the target
  double rest_velocity = 0.0;     ///< m/s: "at rest" threshold on the centre of mass speed along -z
  bool rigid_projectile = false; ///< the projectile as a rigid body (translation along z only)
  bool plastic = true;            ///< concrete elements Mohr-Coulomb (false: elastic)
  bool breakable = true;          ///< virtual-surface springs may fail (false: unbreakable)
  /// The virtual surfaces' tensile strength rises with the rate of their tension (Eq. 16's T(t);
  /// solver/rate_strength.hpp, material/dynamic_increase.hpp; docs/model.md gives the reason).
  bool rate_tension = true;
  /// An eroded block stays as crushed material: no tension, no shear, a pressure when compressed
  /// (solver/crushed.hpp); its pairs stay as crack faces in contact. false: its nodes are particles.
  bool crushed = false;
  /// The contact area A-hat of a node pair's spring in Eq. 16: "node", a third of the face (a face
  /// breaks at T A); "face", the whole face (a face breaks at 3 T A). A reading of the paper
  /// kept for the fidelity study (docs/model.md).
  std::string spring_area = "node";
  int rate_every = 20;            ///< steps between updates of the pairs' tensile strength
  double rate_cap = 0.0;          ///< 1/s, the factor stops growing beyond this rate (0: never)
  /// The run stops as unstable (exit 3) once the energy balance is out by more than this
  /// fraction of the impact energy (0: never). The cases stay within 2 %; a step 5 or 10 times the
  /// stable one creates many times the impact energy within ten steps (docs/model.md, "Stop
  /// criterion and output").
  double max_energy_error = 0.5;
  std::int64_t history_every = 100;   ///< steps between history rows
  double frame_interval = 5e-5;       ///< s between displacement frames (0: only the last)
  std::int64_t checkpoint_every = 0;  ///< steps between checkpoints (0: none)
  std::int64_t max_steps = 0;         ///< stop after this many steps (0: no limit)
  bool quiet = false;
  /// Tests only: every element and node pair through element_kernel and semi_spring_step, the
  /// vectorised passes of the solver off (they must give the same bits).
  bool scalar_kernels = false;
  /// Each phase's thread shares follow the threads' measured speed (solver/balance.hpp); false:
  /// the equal shares of solver/ownership.hpp throughout. The results are the same bits either way.
  bool balance = true;
  /// Tests only: if not 0, the seed of random thread shares drawn anew every step (they must give
  /// the same bits as any other shares).
  std::uint64_t test_share_seed = 0;
};

}  // namespace cdem
