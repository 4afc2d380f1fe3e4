#pragma once
// The fibre-block coupling in the time-step loop (Sec. 3.4, Eq. 23-27): per fibre node the
// insertion springs S_n and S_s against its insertion element, pull-out (Eq. 25-27) with the
// element's mean stress, rod forces of the fibre segments and their breakage; the fibre nodes'
// own explicit update. Deterministic and allocation-free per step.
//
// Time levels as in the solver (Eq. 17-19): u at t, v at t - dt/2, so v dt is the displacement
// increment u(t) - u(t - dt) that the incremental springs of Eq. 24 take. Work convention as the
// semi-springs': the work done ON the springs and rods by all the nodes they join is
// -F(t) . (relative increment), stored + dissipated (pull-out, breakage, damping); the reactions
// on the block nodes do their share of it, so kinetic + this work balances the total energy.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fiber/coupling.hpp"
#include "fiber/rod.hpp"
#include "io/h5.hpp"
#include "model/fiber_model.hpp"

namespace cdem {

struct Model;

class FiberCoupling {
 public:
  /// Sets up from the model's fibres (no-op when it has none). beta: stiffness damping (Eq. 18)
  /// on the bond springs and rods, as a viscous force beta K (relative velocity); the axial bond
  /// spring is not damped once pulled out (it then carries friction only). InputError if a fibre
  /// node's insertion element is not a concrete element of m.
  void setup(const Model& m, double beta);
  bool active() const { return active_; }
  /// The largest natural frequency the fibre springs and rods add, rad/s, for the stable step:
  /// a Gershgorin bound per fibre node, 2 (max(K_n, K_s) + sum of the rods' E A / l) / m, and the
  /// fibre springs' share at the block nodes, 2 sum_k w_i max(K_n, K_s) / m_i; each raised by the
  /// damping factor so that 2 / max_omega() is the damped stable step (practice.md).
  double max_omega() const { return omega_max_; }
  /// Adds the fibre springs' stiffness at each block node, 2 sum_k w_i max(K_n, K_s) (N/m, the
  /// convention of the solver's ksum: omega^2 = ksum / m), for a per-node sum with the element's
  /// and semi-springs' bound (Weyl).
  void add_block_stiffness(double* ksum) const;
  /// Computes the coupling and rod forces for this step from the block nodes' displacement u and
  /// velocity v (3 per block node), the element stresses sig (6 per element), and adds the
  /// reactions to the block-node forces f, and advances the fibre nodes with the forces of this
  /// step (Eq. 17-19; block by block, while they are in the cache). Returns the work done on the
  /// fibre springs this step. UnstableError if a fibre node's displacement is no longer finite.
  /// alive (1 per element, may be null: all alive): a fibre node whose insertion element is
  /// eroded is released, for good: the concrete that held it is gone, so its insertion springs
  /// drop their force (their stored energy counts as dissipated) and carry nothing from then on;
  /// the node stays joined to its fibre by the rods.
  double forces(const double* u, const double* v, const double* sig, const std::uint8_t* alive,
                double dt, double* f);
  /// Kinetic and stored energy of the fibres, J.
  double kinetic_energy() const;
  double stored_energy() const;
  std::int64_t pulled_out() const;       ///< fibre nodes that have pulled out (Eq. 27)
  std::int64_t broken_segments() const;  ///< fibre segments broken in tension
  std::int64_t released() const;         ///< fibre nodes released by the erosion of their element
  /// Checkpoint and final state (groups of a run or checkpoint file).
  void write_state(h5::File& f, const std::string& group) const;
  void read_state(const h5::File& f, const std::string& group);
  void write_final(h5::File& f) const;

  // --- inspection (tests, views)
  std::size_t num_nodes() const { return nf_; }
  std::size_t num_segments() const { return ns_; }
  std::vector<double> displacement() const;  ///< 3 per fibre node, at t (a copy)
  std::vector<double> velocity() const;      ///< 3 per fibre node, at t - dt/2 (a copy)
  fiber::BondState bond(std::size_t k) const;  ///< a copy (the state is kept per component)
  /// K_n, K_s, A_bar, mu of fibre node k (from the material and A_bar: not stored per node).
  fiber::BondParams bond_params(std::size_t k) const { return fiber::bond_params(fm_->material, fm_->area[k]); }
  /// Total spring force on fibre node k at the last forces() (its element's node i got -w_i times
  /// it), N; kept for every node only after record_bond_forces(true) (the step itself needs it
  /// only for the nodes of the elements gathered after the block loop).
  const double* bond_force(std::size_t k) const { return &bf_[3 * k]; }
  void record_bond_forces(bool on) { record_bf_ = on; }
  double segment_force(std::size_t s) const { return pair_n_[pair_of(s)]; }  ///< axial N, tension +
  bool segment_broken(std::size_t s) const { return pair_broken_[pair_of(s)] != 0; }
  /// Elements whose reactions forces() gathers after its block loop for the thread count of its
  /// last call (their fibre nodes belong to more than one thread's fibres); the others are summed
  /// in the loop.
  std::size_t gathered_elements() const { return gathered_; }
  /// Holds fibre node k at the velocity vel from the next step on (a prescribed-velocity
  /// condition, e.g. to pull a fibre out). Not part of the checkpoint.
  void drive(std::size_t k, const double vel[3]);

 private:
  bool active_ = false;
  const FiberModel* fm_ = nullptr;
  std::size_t nf_ = 0, ns_ = 0, nfib_ = 0;
  int npf_ = 0;  // nodes per fibre
  double beta_ = 0, omega_max_ = 0;
  // The fibre nodes' displacement and velocity as 3 planes of nf (component d of node k at d nf
  // + k), like the model's rest positions and axes (FiberModel): the block kernels read each
  // component of 4 nodes with one load (from 3 per node, the shuffles were a third of the
  // bonds' and the integration's instructions).
  std::vector<double> u_, v_;
  // 3 per fibre node: the spring force on the node this step, for the nodes whose element is
  // gathered after the block loop (all of them with record_bf_). Written for every node, it was
  // 48 B per node and step of traffic (the write and its line's read) that the step does not use.
  std::vector<double> bf_;
  bool record_bf_ = false;
  std::vector<double> inv_mass_;
  // Bond state (fiber::BondState) as structure of arrays for the block kernel: F_n, F_s (3 planes
  // of nf: component d of node k at d nf + k), C_bar, pulled out.
  std::vector<double> bond_fn_, bond_fs_;
  double cohesion0_ = 0;  // C_bar of a node neither pulled out nor released (theirs is 0)
  std::vector<std::uint8_t> bond_pulled_;
  std::vector<std::uint8_t> released_;  // per fibre node: 1 once its insertion element is eroded
  // The rods per node pair q = (q, q + 1) of the fibre nodes, as the block kernel has them: the
  // broken flag and the axial force of this step of segment j of a fibre at its node j; at each
  // fibre's last node (no segment) broken 1 and force 0 for good. rods_block reads and writes
  // them in place (per segment, they were a copy in and out per block). pair_of(s): segment s.
  std::vector<std::uint8_t> pair_broken_;
  std::vector<double> pair_n_;
  std::size_t pair_of(std::size_t s) const { return s + s / static_cast<std::size_t>(npf_ - 1); }
  /// The segments' broken flags and axial forces, per segment (the files' layout).
  void segment_arrays(std::vector<std::uint8_t>& broken, std::vector<double>& force) const;
  // Elements holding fibre nodes and, per element, its fibre nodes (CSR): the reactions are
  // summed per element in this order, so no two threads add to one block node.
  std::vector<std::int32_t> el_, el_start_, el_items_;
  // The reactions summed in the block loop (react_block, fiber_coupling.cpp): per slot q of el_
  // 12 sums (component d on the element's node i at 4 d + i), zero between steps; per concrete
  // element its slot, or -1 where it has no fibre nodes or they are not all one thread's (those
  // are gathered from bf_ after the loop), as dealt for react_nt_ threads by deal_reactions.
  std::vector<double> react_acc_;
  std::vector<std::int32_t> slot_of_elem_;
  std::vector<double> elem_sigsum_;  // per concrete element: sig_xx + sig_yy + sig_zz this step (forces())
  int react_nt_ = 0;
  std::size_t gathered_ = 0;
  void deal_reactions(int nt);
  // forces() works through blocks of block_fibres_ whole fibres (fiber/coupling_block.hpp): the
  // rods per node pair, rod_rest_ (per node: the rest length of the segment to the next node),
  // rod_ea_ = E A_f, rod_break_ = sigma_t A_f; per thread a scratch of scratch_stride_ doubles
  // and scratch_flags_stride_ int64 (flags: skipped, pulled out, broken; the kernels take no
  // bytes).
  int block_fibres_ = 0;
  std::vector<double> block_work_;  // per block of block_fibres_ fibres: its work this step (forces())
  /// Thread t's fibres [first, second) of nt threads: whole blocks of block_fibres_.
  std::pair<std::int64_t, std::int64_t> fibre_share(std::int64_t nt, std::int64_t t) const;
  std::vector<std::int64_t> node_pos_;
  std::vector<double> rod_rest_;
  double rod_ea_ = 0, rod_break_ = 0;
  /// E A_f / l of segment s, as rod_params computes it (setup checks that it is the same).
  double rod_stiffness(std::size_t s) const { return rod_ea_ / fm_->seg_length[s]; }
  /// Central differences on the nk fibre nodes from k0 with their forces ff (3 planes of stride
  /// nk, from ff[0]); returns nonzero if some node has a non-finite displacement.
  std::int64_t integrate_nodes(std::size_t k0, int nk, const double* ff, double dt);
  std::size_t scratch_stride_ = 0, scratch_flags_stride_ = 0;
  std::vector<double> scratch_;
  std::vector<std::int64_t> scratch_flags_;
  std::vector<std::uint8_t> driven_;  // empty unless drive() was called
  std::vector<double> drive_v_;
};

}  // namespace cdem
