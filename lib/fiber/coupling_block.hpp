#pragma once
// The fibre-block coupling law of coupling.hpp (Eq. 23-27) and the rods of rod.hpp on a block of
// fibre nodes at once, for the solver's inner loop (FiberCoupling::forces). Straight-line code
// that the compiler vectorises across nodes (an AVX2 / AVX-512 copy where the CPU has it,
// coupling_block.cpp): every lane does the scalar kernels' operations in their order, with no
// FMA contraction, so the results are bit-identical to bond_update / rod_force followed by
// FiberCoupling's stiffness damping. Branches are selects, so a pull-out (Eq. 25-27), an already
// pulled-out node or a breaking / broken rod go through the same code.
//
// Layout: the per-node inputs (axis, rest positions, displacements, velocities) are planes, one
// array per component (FiberCoupling keeps them so), as is the bond state, and what a node needs
// of its insertion element (its increment at the node, its mean stress) comes in planes that the
// caller gathered (the element's data is a random access, better done by a
// scalar loop with prefetching than by vector gathers). Flags are int64 (0 or 1): a byte in the
// loop would make the vector length that of a byte vector.
#include <cstddef>
#include <cstdint>

#include "fiber/rod.hpp"

namespace cdem::fiber {

/// The constants of a block of bond springs: K_n = kn_per_area A_bar, K_s = ks_per_area A_bar,
/// mu_bar (bond_params); dt; bd = beta / dt, the stiffness damping (0: none); cohesion: the
/// material's C_bar, the cohesion of every node not pulled out (a pulled-out node's is 0: Eq. 27,
/// bond_update), so that it need not be stored per node.
struct BondBlockConsts {
  double kn_per_area = 0, ks_per_area = 0, mu = 0;
  double dt = 0, bd = 0;
  double cohesion = 0;
};

/// Bond state of the fibre nodes, structure of arrays (BondState's fields but pulled_out and the
/// cohesion, which pulled_out gives).
struct BondArrays {
  double* fn = nullptr;
  double* fs[3] = {nullptr, nullptr, nullptr};
};

/// The n fibre nodes' current positions x0 + u into 3 planes of stride n: xp[k + d n] = x0[k + d s]
/// + u[k + d s] (the sum rod_force takes), from the fibre arrays' planes (stride s: the number of
/// fibre nodes).
void positions_block(int n, const double* x0, const double* u, std::size_t s, double* xp);

/// Eq. 24-27 and the bond damping for the n fibre nodes k = 0 .. n - 1 of a block (all pointers
/// start at the block's first node). due: the insertion element's displacement increment at the
/// node, sum_i w_i v_i dt (Eq. 23, interpolate_increment times dt), 3 planes of stride n; sigsum:
/// sig_xx + sig_yy + sig_zz of the element (sigma_m = sigsum / 3); vp (the fibre nodes'
/// velocities: the increment is vp dt) and axis, 3 planes of stride ps each (the fibre arrays'
/// own); area (A_bar).
/// pulled_out[k]: BondState::pulled_out (0 or 1), in and out. A node with skip[k] != 0 (released)
/// keeps its state and gets force 0 and work 0. The others: state updated, force (3 planes of
/// stride n) = the spring force on the fibre node, work[k] = F . (du_f - sum_i w_i du_i) (the caller
/// subtracts it, in its order).
void bonds_block(int n, const double* due, const double* sigsum, const double* vp, const double* axis,
                 std::size_t ps, const double* area, const std::int64_t* skip, std::int64_t* pulled_out,
                 const BondBlockConsts& c, const BondArrays& s, double* force, double* work);

/// The constants of a block of rods: E A_f, sigma_t A_f (rod_params: the rod's stiffness is
/// E A_f / l, computed here as rod_params computes it); dt; bd = beta / dt (0: no damping).
struct RodBlockConsts {
  double ea = 0, breaking_force = 0;
  double dt = 0, bd = 0;
};

/// rod_force and the rods' stiffness damping for the np node pairs q = (q, q + 1) of a block (all
/// pointers start at the block's first node; xp: positions, 3 planes of stride ns > np, as
/// positions_block writes them; vp: velocities, 3 planes of stride vs): rest[q], the rest length of the segment from
/// node q to node q + 1. A pair that is no segment (the last node of a fibre
/// and the next fibre's first) is computed too and left to the caller to ignore. broken (0 or 1,
/// in and out), seg_n (axial force, tension +): per pair. Writes the force on node q to fa (3
/// planes of stride np: fa[q], fa[q + np], fa[q + 2 np]; node q + 1 gets -fa) and work[q] =
/// fa . (du_q - du_{q+1}).
void rods_block(int np, int ns, const double* xp, const double* vp, std::size_t vs, const double* rest,
                const RodBlockConsts& c, std::int64_t* broken, double* seg_n, double* fa,
                double* work);

/// The total force on each of the n fibre nodes of a block, as the scalar loop sums it: the
/// spring force (force, 3 planes of stride n), minus the rod force of the segment before the node
/// (fa of the pair k - 1), plus that of the segment after it (pair k; fa: 3 planes of stride np,
/// as rods_block writes them). pos[k]: the node's place in its fibre, 0 .. last. Writes ff (3
/// planes of stride n).
void node_forces_block(int n, const std::int64_t* pos, std::int64_t last, const double* force,
                       const double* fa, int np, double* ff);

/// Declares the three kernels of one instruction-set copy, namespace ns (v1 baseline, v3 AVX2, v4
/// AVX-512: coupling_block*.cpp define them), for the dispatch and for the tests of each copy.
#define CDEM_FIBER_DECLARE_BLOCK_COPY(ns)                                                              \
  namespace ns {                                                                                      \
  void positions_block(int, const double*, const double*, std::size_t, double*);                      \
  void bonds_block(int, const double*, const double*, const double*, const double*, std::size_t,      \
                   const double*, const std::int64_t*, std::int64_t*, const BondBlockConsts&,         \
                   const BondArrays&, double*, double*);                                              \
  void rods_block(int, int, const double*, const double*, std::size_t, const double*,                 \
                  const RodBlockConsts&, std::int64_t*, double*, double*, double*);                   \
  void node_forces_block(int, const std::int64_t*, std::int64_t, const double*, const double*, int,   \
                         double*);                                                                    \
  }

}  // namespace cdem::fiber
