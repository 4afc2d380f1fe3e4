#pragma once
// The explicit CDEM time-step loop of Fig. 3: element stresses (Eq. 7-14), semi-springs on the
// virtual surfaces (Eq. 15-16), node-to-face contact on real surfaces (Fig. 2b), and the
// central-difference update with stiffness-proportional damping (Eq. 17-19).
//
// Everything the loop touches is a flat array sized once at set-up: no allocation, no virtual
// calls and no maps inside step().
#include <array>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "contact/block_contact.hpp"
#include "contact/projectile_contact.hpp"
#include "material/mohr_coulomb.hpp"
#include "model/model.hpp"
#include "solver/fiber_coupling.hpp"
#include "solver/balance.hpp"
#include "solver/ownership.hpp"
#include "solver/rate_strength.hpp"
#include "solver/run_params.hpp"

namespace cdem {

/// Energies and dissipated work, J (quarter model).
struct Energy {
  double kinetic = 0;      ///< 1/2 m v^2 of every node
  double elastic = 0;      ///< strain energy stored in the elements
  double spring = 0;       ///< energy stored in the semi-springs
  double contact = 0;      ///< energy stored in the contact penalty springs
  double plastic = 0;      ///< work dissipated by element plasticity
  double damping = 0;      ///< work dissipated by stiffness damping (Eq. 18)
  double interface = 0;    ///< work dissipated by spring breakage and slip
  double friction = 0;     ///< work dissipated by contact friction
  double fiber = 0;        ///< fibres: kinetic + stored energy + work dissipated by pull-out and breakage
  /// Strain energy removed with the eroded blocks: theirs, and their pairs' springs' where
  /// erosion released them (Solver::separate_eroded).
  double erosion = 0;
  double total() const {
    return kinetic + elastic + spring + contact + plastic + damping + interface + friction + fiber + erosion;
  }
};

/// The mutable state of a run; everything a checkpoint holds.
struct SolverState {
  std::int64_t step = 0;
  double time = 0;
  std::vector<double> u, v;            ///< 3 per node: displacement, velocity (at t - dt/2)
  std::vector<double> sig;             ///< 6 per element: stress (Voigt xx yy zz xy yz zx)
  std::vector<double> mc;              ///< 4 per concrete element: C, T, gamma_p, eps_p
  std::vector<std::uint8_t> alive;     ///< per element: 0 once eroded
  std::vector<double> sp_fn;           ///< per node pair: normal force (compression positive)
  std::vector<double> sp_fs;           ///< 3 per node pair: shear force on side b, as 3 planes (x of every pair, then y, z)
  std::vector<double> sp_dn;           ///< per node pair: normal deformation (opening positive)
  std::vector<double> sp_ds;           ///< 3 per node pair: tangential deformation, as 3 planes like sp_fs
  std::vector<std::uint8_t> sp_broken; ///< per node pair
  std::vector<double> sym_fn;          ///< per symmetry node pair: normal force (compression positive)
  std::vector<double> sym_dn;          ///< per symmetry node pair: opening (2 x the node's distance off the plane)
  std::vector<std::uint8_t> sym_broken;///< per symmetry node pair
  std::vector<double> work;            ///< accumulated work terms (see Solver::Work)
  std::vector<double> contact_fs;      ///< 3 per concrete node: contact friction force
  /// The block contacts (BlockContact::apply): node << 32 | block per contact, ascending, and 4
  /// values each (the penetration offset, the friction force).
  std::vector<std::int64_t> block_keys;
  std::vector<double> block_vals;
  /// Per node pair (of the virtual surfaces, then of the symmetry faces): the time its tension
  /// began (solver/rate_strength.hpp; zeros with --static-tension).
  std::vector<double> rate_t0;
  /// 2 per concrete element (RunParams::crushed): the zero-pressure volume of the crushed block
  /// and the limit of its shape function gradients (solver/crushed.hpp); 0 while intact or once
  /// removed, a negative limit while waiting to be removed.
  std::vector<double> crush;
};

class Solver {
 public:
  Solver(const Model& model, const RunParams& params);

  /// Advances one step; throws UnstableError naming the node or element, the time and step.
  void step();

  const SolverState& state() const { return s_; }
  SolverState& state() { return s_; }
  double dt() const { return dt_; }
  /// The estimate of the stable step before the safety factor, and what limits it.
  double dt_stable() const { return dt_stable_; }
  const std::string& dt_limit() const { return dt_limit_; }

  // Quantities for the history.
  Energy energy() const;
  double tip_depth() const;          ///< m, depth of the projectile's tip below z = 0
  double projectile_velocity() const;///< m/s, centre-of-mass velocity along z
  std::int64_t broken_springs() const;
  std::int64_t crack_faces() const;
  std::int64_t eroded_elements() const;
  double initial_kinetic() const { return ke0_; }
  /// True once the projectile no longer moves into the target.
  bool projectile_at_rest() const;

  const Model& model() const { return m_; }
  const ProjectileContact& contact() const { return contact_; }
  const BlockContact& block_contact() const { return blocks_; }
  const FiberCoupling& fibers() const { return fibers_; }
  FiberCoupling& fibers() { return fibers_; }

  /// Wall seconds spent in each phase of step() so far.
  enum Phase { kPhaseElements, kPhaseSprings, kPhaseFibers, kPhaseContact, kPhaseIntegrate, kPhaseCount };
  const std::array<double, kPhaseCount>& phase_seconds() const { return phase_s_; }
  static const char* phase_name(int p);

  enum Work { kWorkElem, kWorkDamp, kWorkSpring, kWorkContact, kWorkFriction, kWorkFiber, kWorkEroded, kWorkCount };

  /// How often step() took the scalar paths since this solver was made (not checkpointed): [0]
  /// concrete elements through element_kernel (yielding, or too close to yield for the vector
  /// pass's pre-checks; eroding or inverted), [1] node pairs through semi_spring_step
  /// (intact pairs breaking or slipping). The vector passes do the rest; these are the numbers
  /// to watch when the run is slower than the bench (bench/changes.md, session 9).
  const std::array<std::int64_t, 2>& scalar_counts() const { return scalar_counts_; }
  /// Unless --static-tension: how many node pairs failed in tension at a rate (1/s) below
  /// 0.1, in [0.1, 1), [1, 10), [10, 100), [100, 1000) and above (this solver's steps).
  const std::array<std::int64_t, 6>& tensile_failure_rates() const { return fail_rates_; }

 private:
  void element_forces();
  void spring_forces();
  void symmetry_forces();
  void separate_eroded();
  void contact_forces();
  void integrate();
  double estimate_dt();
  /// The threads' parts of the step (solver/ownership.hpp), for omp_get_max_threads() threads.
  const Ownership& ownership();
  /// Every kBalanceEvery steps, each phase's thread shares moved towards the threads' measured
  /// speed (solver/balance.hpp); random shares every step under RunParams::test_share_seed.
  void balance_threads();
  /// The shares of own_'s phases: element blocks, spring blocks, and the nodes' and degrees of
  /// freedom's in element blocks (a thread's nodes are those of its blocks' elements).
  void set_shares(const std::vector<std::int64_t>& elem_blocks, const std::vector<std::int64_t>& spring_blocks,
                  const std::vector<std::int64_t>& node_blocks, const std::vector<std::int64_t>& dof_blocks);

  const Model& m_;
  RunParams p_;
  SolverState s_;
  double dt_ = 0, dt_stable_ = 0, ke0_ = 0;
  std::string dt_limit_;

  // Set-up constants.
  std::vector<double> inv_mass_;
  std::vector<double> dof_imass_;          ///< 3 per node: 1/m, 0 on a roller's degree of freedom
  std::vector<std::int64_t> fixed_dofs_;   ///< the rollers' degrees of freedom (3 node + axis)
  double drift_ = 0;                       ///< sum over the steps of dt max |v_i|: a bound on any node's travel
  double drift_live_ = 0;                  ///< the same over the live concrete blocks' nodes (block contact)
  std::vector<std::int64_t> dof_live_;     ///< 3 per node: all ones on a live concrete block's node, else 0
  bool synced_ = false;                    ///< step() has taken the eroded blocks from the state
  std::vector<double> f_;             ///< 3 per node: force of this step
  std::vector<double> elem_dm0inv_;   ///< 9 per element: inverse of the initial edge matrix
  /// 8 per concrete element: the erosion pre-check's 1 / |e0|^2 of its 6 edges and thr, then 0
  /// (solver/erosion_bound.hpp): the vector pass reads these instead of Dm^-1.
  std::vector<float> elem_erosion_pre_;
  std::vector<double> elem_v0_;       ///< initial volume
  /// 8 per virtual surface, the spring gather's offsets (3 x node): a0 b0 a1 b1 a2 b2, then the
  /// a-side nodes that span the normal (Model::vs_normal) with a0: a1 a2, or a2 a1 where the
  /// a-side face is oriented against it.
  std::vector<std::uint32_t> vs_gather_;
  /// Per block of the spring loop: 1 where the gather's AVX2 copy may read 4 doubles at every
  /// offset of its surfaces (solver/spring_gather.hpp).
  std::vector<std::uint8_t> spring_vec_ok_;
  /// The spring constants of each node pair, as 5 planes of the pairs: kn, ks, T A/3, C A/3 and
  /// the separation distance of a broken pair (SpringConsts).
  std::vector<double> pair_const_;
  /// Spring forces of this step: the force on side b of each node pair (a gets -F), x, y, z per
  /// pair, for pairs + 1 (the last pair is a zero) and one more zero (the per-node gather's AVX2
  /// copy reads a pair's force with one 4-double load). Each pair writes only its own entries: no
  /// races. (x, y, z, 0 per pair, aligned, was 8 B a pair more to write and read back.)
  std::vector<double> sp_force_;
  /// 3 per concrete node: its node pairs as the index 3 p of their force in sp_force_, in the
  /// pairs' order; a block node lies on at most 3 faces of its block, so on at most 3 pairs.
  /// Unused: the last (zero) pair. node_side_a_: per concrete node, bit k set where it is side a
  /// of its k-th pair (it gets -F). The gather is a dense sum per node in the pairs' order
  /// (deterministic for any thread count).
  std::vector<std::int32_t> node_pairs_;
  std::vector<std::uint8_t> node_side_a_;
  std::vector<std::int32_t> sym_dof_;     ///< per symmetry node pair: 3 node + axis (the plane's normal)
  std::vector<double> sym_const_;         ///< per symmetry node pair: kn, T A / 3
  std::vector<std::int32_t> proj_nodes_;
  std::vector<std::int32_t> elem_vs_start_, elem_vs_;  ///< element -> virtual surfaces / symmetry faces
  std::vector<std::uint8_t> eroded_done_;
  std::vector<double> work_local_;    ///< this step's work terms (added to SolverState::work)
  /// Work terms, 2 each (work, damping work): of each element block's elements, of each element
  /// block's symmetry faces, of each spring block. Each phase sums them in the blocks' order: the
  /// energy budget is then the same, bit for bit, for any thread count.
  std::vector<double> elem_block_w_, sym_block_w_, spring_block_w_;
  std::array<std::int64_t, 2> scalar_counts_{};  ///< scalar_counts()
  std::array<std::int64_t, 6> fail_rates_{};     ///< tensile_failure_rates()
  std::vector<double> x_;             ///< 3 per node: current positions
  double K_c_, G_c_, K_p_, G_p_;
  MohrCoulomb mc_;
  ProjectileContact contact_;
  BlockContact blocks_;
  RateStrength rate_;  ///< the faces' rate-dependent tensile strength (RunParams::rate_tension)
  FiberCoupling fibers_;
  std::array<double, kPhaseCount> phase_s_{};
  Ownership own_;  ///< ownership(): the threads' ranges, for own_.nt threads
  OwnedItems own_sym_;  ///< ownership(): the symmetry faces of each thread's elements (fixed shares)
  /// The phases whose thread shares follow the threads' speed (balance_threads), and each
  /// thread's busy seconds in them since the last move: busy_[phase * own_.nt + t].
  enum BalancedPhase { kBalElements, kBalSprings, kBalNodes, kBalDofs, kBalCount };
  static constexpr int kBalanceEvery = 256;   ///< steps between moves (about 0.2 s of plain-1080)
  static constexpr double kBalanceGain = 0.5; ///< share of the way a move goes (damps the timing noise)
  std::vector<BusyClock> busy_;
  std::vector<std::int64_t> bal_nodes_, bal_dofs_;  ///< the nodes' and dofs' shares, in element blocks
  int balance_steps_ = 0;
  std::mt19937_64 share_rng_{0};
};

}  // namespace cdem
