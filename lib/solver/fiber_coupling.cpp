#include "solver/fiber_coupling.hpp"

#include <omp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "core/planes.hpp"
#include "fiber/coupling_block.hpp"
#include "model/model.hpp"
#include "solver/ownership.hpp"

namespace cdem {

namespace fs = fiber_schema;

namespace {

// Two doubles, for the reaction gather (GCC/Clang vector extension: lane-wise IEEE operations).
typedef double v2d __attribute__((vector_size(16)));

// Fibre nodes per block of forces() (about 1000: the block's scratch, 120 kB, and its share of
// the fibre arrays stay in L2; longer bursts per array than smaller blocks).
constexpr int kBlockNodes = 1024;
// How far ahead (fibre nodes, items) the two gathers ask for their random data.
constexpr std::size_t kPrefetch = 32;
// How far ahead (fibre nodes) react_block asks for its sums.
constexpr int kReactAhead = 16;

// omega raised so that 2 / omega is the stable step with stiffness damping xi = beta omega / 2:
// dt = (2 / omega)(sqrt(1 + xi^2) - xi) (practice.md).
double damped(double omega, double beta) {
  const double xi = 0.5 * beta * omega;
  return omega / (std::sqrt(1.0 + xi * xi) - xi);
}

// Central differences (Eq. 17-19) on the n fibre nodes of a block: v += f im dt, u += v dt for
// each component, the scalar operations in their order. ff: 3 planes of stride n; vv, uu: 3
// planes of stride s (the fibre arrays', from the block's first node); im: 1 / m per node. Four
// nodes of a plane at a time (AVX2 clone, no FMA: target "avx2" has none). Returns nonzero if some
// u is not finite (|u| <= DBL_MAX is false for inf and NaN).
__attribute__((target_clones("avx2", "default"))) std::int64_t advance_nodes(
    int n, const double* __restrict im, const double* __restrict ff, double dt, std::size_t s,
    double* __restrict vv, double* __restrict uu) {
  typedef double v4d __attribute__((vector_size(32)));
  typedef std::int64_t v4i __attribute__((vector_size(32)));
  const v4d vdt = {dt, dt, dt, dt}, big = {DBL_MAX, DBL_MAX, DBL_MAX, DBL_MAX};
  v4i bad = {0, 0, 0, 0};
  // Four nodes at a time, their 1 / m loaded once for the 3 planes.
  int p = 0;
  for (; p + 4 <= n; p += 4) {
    v4d m;
    std::memcpy(&m, im + p, sizeof m);
    for (int d = 0; d < 3; ++d) {
      const std::size_t o = d * s + p;
      v4d v0, f0, u0;
      std::memcpy(&v0, vv + o, sizeof v0);
      std::memcpy(&f0, ff + static_cast<std::size_t>(d) * n + p, sizeof f0);
      std::memcpy(&u0, uu + o, sizeof u0);
      const v4d vn = v0 + f0 * m * vdt;
      const v4d un = u0 + vn * vdt;
      std::memcpy(vv + o, &vn, sizeof vn);
      std::memcpy(uu + o, &un, sizeof un);
      const v4d au = (v4d)((v4i)un & (v4i){INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX});
      bad |= ~(v4i)(au <= big);
    }
  }
  std::int64_t nbad = (bad[0] | bad[1] | bad[2] | bad[3]) != 0;
  for (; p < n; ++p)
    for (int d = 0; d < 3; ++d) {
      const std::size_t o = d * s + p;
      vv[o] = vv[o] + ff[static_cast<std::size_t>(d) * n + p] * im[p] * dt;
      uu[o] = uu[o] + vv[o] * dt;
      nbad |= !(std::fabs(uu[o]) <= DBL_MAX);
    }
  return nbad;
}

// The arrays a block's gather reads (FiberCoupling::forces): the block nodes' velocities (3
// per block node; element e owns the block nodes 4 e .. 4 e + 3), sig_xx + sig_yy + sig_zz per
// element (FiberCoupling::elem_sigsum_), alive (per element, may be null), and per fibre node its insertion element, its 4
// weights, its released flag; dt.
struct BlockGather {
  const double* v;
  const double* sigsum;
  const std::uint8_t* alive;
  const std::int32_t* elem;
  const double* wt;
  const std::uint8_t* released;
  double dt;
};

// Per fibre node k = k0 + p of a block (p < nk) what it needs of its insertion element e: its
// increment at the node, sum_i w_i v_i dt (Eq. 23, interpolate_increment times dt), into 3
// planes due[p + d nk]; sig_xx + sig_yy + sig_zz (sigma_m, Eq. 25) into sigsum[p]; skip[p] (1: the
// node is released, or its element eroded). Returns nonzero if some node is skipped. The
// element's data is a random access: the element of the node kPrefetch ahead (up to node kend)
// is asked for.
// The sum over the 4 nodes of the element is done for x, y, z at once (one 4-double load per
// node, lane 3 unused; AVX2 clone): each lane does the scalar operations in their order (no FMA:
// target "avx2" has none), so the increment is bit for bit that of the scalar form.
__attribute__((target_clones("avx2", "default"))) std::int64_t gather_block(
    const BlockGather& g, std::size_t k0, int nk, std::size_t kend,
    double* __restrict due, double* __restrict sigsum, std::int64_t* __restrict skip) {
  typedef double v4d __attribute__((vector_size(32)));
  typedef std::int64_t v4i __attribute__((vector_size(32)));
  const double dt = g.dt;
  // The pointers the per-node work uses, in registers (the stores through skip would otherwise
  // make the compiler read them from g again at every node).
  const double* __restrict v = g.v;
  const double* __restrict esig = g.sigsum;
  const std::uint8_t* __restrict alive = g.alive;
  const std::int32_t* __restrict elem = g.elem;
  const double* __restrict wt = g.wt;
  const std::uint8_t* __restrict released = g.released;
  std::int64_t any = 0;
  // The loop for the elements with and without alive flags, and for the nodes that ask for the
  // element kPrefetch nodes ahead (those before pf_end: k + kPrefetch < kend) and the rest: the
  // tests of alive and of the bound at every node were 5 of its 53 instructions.
  const auto nodes = [&](auto with_alive, auto with_prefetch, int pa, int pb) __attribute__((always_inline)) {
    for (int p = pa; p < pb; ++p) {
      const std::size_t k = k0 + p;
      if constexpr (decltype(with_prefetch)::value) {
        const std::size_t en = static_cast<std::size_t>(elem[k + kPrefetch]);
        __builtin_prefetch(v + 12 * en);
        __builtin_prefetch(v + 12 * en + 11);
      }
      const std::size_t e = static_cast<std::size_t>(elem[k]);
      std::int64_t sk = released[k];
      if constexpr (decltype(with_alive)::value) sk |= alive[e] == 0;
      skip[p] = sk;
      any |= sk;
      // The element's 4 nodes' velocities, x y z in lanes 0-2: nodes 0-2 from 4-double loads
      // at 0, 3, 6; node 3 from one at 8 (the element's last 4 values), moved down a lane.
      const double* ve = v + 12 * e;
      v4d a, b, c, d;
      std::memcpy(&a, ve, sizeof a);
      std::memcpy(&b, ve + 3, sizeof b);
      std::memcpy(&c, ve + 6, sizeof c);
      std::memcpy(&d, ve + 8, sizeof d);
      d = __builtin_shuffle(d, v4i{1, 2, 3, 3});
      const double* w = wt + 4 * k;
      const v4d r = (((w[0] * a + w[1] * b) + w[2] * c) + w[3] * d) * dt;
      due[p] = r[0];
      due[p + nk] = r[1];
      due[p + 2 * nk] = r[2];
      sigsum[p] = esig[e];
    }
  };
  const int pf_end = kend > k0 + kPrefetch ? static_cast<int>(std::min<std::size_t>(nk, kend - kPrefetch - k0)) : 0;
  if (alive) {
    nodes(std::true_type{}, std::true_type{}, 0, pf_end);
    nodes(std::true_type{}, std::false_type{}, pf_end, nk);
  } else {
    nodes(std::false_type{}, std::true_type{}, 0, pf_end);
    nodes(std::false_type{}, std::false_type{}, pf_end, nk);
  }
  return any;
}

// The flags between the fibre arrays' bytes and the block kernels' int64 (0 or 1): n of them
// (AVX2 clone: 4 bytes to 4 int64 in one instruction; one by one, in the tail loop, each was a
// load, an extension and a store).
__attribute__((target_clones("avx2", "default"))) void widen_flags(int n, const std::uint8_t* __restrict in,
                                                                  std::int64_t* __restrict out) {
  for (int p = 0; p < n; ++p) out[p] = in[p];
}
__attribute__((target_clones("avx2", "default"))) void narrow_flags(int n, const std::int64_t* __restrict in,
                                                                   std::uint8_t* __restrict out) {
  for (int p = 0; p < n; ++p) out[p] = static_cast<std::uint8_t>(in[p]);
}

// The reactions of a block's n fibre nodes on their insertion elements, -w_i F, summed per
// element where one thread deals all of the element's fibre nodes (slot[e] >= 0): acc (12 per
// slot, component d on the element's node i at 4 d + i) += F_d w_i, node by node in the nodes'
// order. That is the order of the element's items (el_items_ holds them in ascending node order),
// and each lane does the item gather's operations: the sums are bit for bit the gather's.
// force: 3 planes of stride n (bonds_block's), w: 4 per node. The sums, 12 doubles an element, stay in the
// cache; the item gather read each node's force a second time, at random, from memory. The force
// of a node whose element is gathered after the loop (slot -1) goes to keep (3 per node), for
// that gather.
__attribute__((target_clones("avx2", "default"))) void react_block(
    int n, const double* __restrict force, const double* __restrict w, const std::int32_t* __restrict elem,
    const std::int32_t* __restrict slot, double* __restrict acc, double* __restrict keep) {
  typedef double v4d __attribute__((vector_size(32)));
  // The nodes before n - kReactAhead ask for the sums of the node kReactAhead ahead; the rest
  // (the bound tested once, not at every node).
  const auto nodes = [&](auto with_prefetch, int pa, int pb) __attribute__((always_inline)) {
    for (int p = pa; p < pb; ++p) {
      if constexpr (decltype(with_prefetch)::value) {
        const std::int32_t qa = slot[elem[p + kReactAhead]];
        if (qa >= 0) {
          __builtin_prefetch(acc + 12 * static_cast<std::size_t>(qa), 1);
          __builtin_prefetch(acc + 12 * static_cast<std::size_t>(qa) + 11, 1);
        }
      }
      const std::int32_t q = slot[elem[p]];
      if (q < 0) {
        for (int d = 0; d < 3; ++d) keep[3 * p + d] = force[p + d * n];
        continue;
      }
      v4d wv;
      std::memcpy(&wv, w + 4 * p, sizeof wv);
      double* a = acc + 12 * static_cast<std::size_t>(q);
      for (int d = 0; d < 3; ++d) {
        v4d ad;
        std::memcpy(&ad, a + 4 * d, sizeof ad);
        ad += force[p + d * n] * wv;
        std::memcpy(a + 4 * d, &ad, sizeof ad);
      }
    }
  };
  const int pf_end = std::max(0, n - kReactAhead);
  nodes(std::true_type{}, 0, pf_end);
  nodes(std::false_type{}, pf_end, n);
}

// work - the bonds' work wb of each fibre's npf nodes, then its rods' wr (its npf - 1 node
// pairs), fibre by fibre for nfl fibres of npf nodes: the order of the scalar loop. N > 0: npf
// is the constant N (the cases have 3 nodes per fibre: 2 segments), and the inner loops are
// straight code; with npf a variable they were 13 instructions a node. N = 0: any npf.
template <int N>
double subtract_fibre_work_n(double work, const double* wb, const double* wr, int nfl, int npf) {
  const int m = N > 0 ? N : npf;
  for (int fl = 0; fl < nfl; ++fl, wb += m, wr += m) {
    for (int j = 0; j < m; ++j) work -= wb[j];
    for (int j = 0; j < m - 1; ++j) work -= wr[j];
  }
  return work;
}
double subtract_fibre_work(double work, const double* wb, const double* wr, int nfl, int npf) {
  switch (npf) {
    case 2: return subtract_fibre_work_n<2>(work, wb, wr, nfl, npf);
    case 3: return subtract_fibre_work_n<3>(work, wb, wr, nfl, npf);
    case 4: return subtract_fibre_work_n<4>(work, wb, wr, nfl, npf);
    case 5: return subtract_fibre_work_n<5>(work, wb, wr, nfl, npf);
    default: return subtract_fibre_work_n<0>(work, wb, wr, nfl, npf);
  }
}

}  // namespace

std::pair<std::int64_t, std::int64_t> FiberCoupling::fibre_share(std::int64_t nt, std::int64_t t) const {
  // Whole blocks of block_fibres_ fibres, as schedule(static) deals the blocks: a block is the unit
  // of the work sums (forces()), whatever the thread count.
  const std::int64_t nfib = static_cast<std::int64_t>(nfib_), bf = block_fibres_;
  const auto [blo, bhi] = static_share((nfib + bf - 1) / bf, nt, t);
  return {std::min(nfib, blo * bf), std::min(nfib, bhi * bf)};
}

void FiberCoupling::deal_reactions(int nt) {
  // An element with fibre nodes of more than one thread's fibres is gathered after the loop
  // (slot -1); the others are summed in the loop, by their one thread.
  std::fill(slot_of_elem_.begin(), slot_of_elem_.end(), -1);
  std::vector<std::int32_t> owner(nfib_);  // per fibre: the thread forces() deals it to
  for (int t = 0; t < nt; ++t) {
    const auto [lo, hi] = fibre_share(nt, t);
    std::fill(owner.begin() + lo, owner.begin() + hi, t);
  }
  gathered_ = 0;
  for (std::size_t q = 0; q < el_.size(); ++q) {
    const std::int32_t t0 = owner[el_items_[el_start_[q]] / npf_];
    bool one = true;
    for (std::int32_t c = el_start_[q]; c < el_start_[q + 1]; ++c) one = one && owner[el_items_[c] / npf_] == t0;
    if (one) slot_of_elem_[el_[q]] = static_cast<std::int32_t>(q);
    else ++gathered_;
  }
  react_nt_ = nt;
}

void FiberCoupling::setup(const Model& m, double beta) {
  fm_ = &m.fibers;
  active_ = !m.fibers.empty();
  if (!active_) return;
  const FiberModel& fm = m.fibers;
  beta_ = beta;
  nf_ = fm.num_nodes();
  ns_ = fm.num_segments();
  npf_ = static_cast<int>(fm.nodes_per_fiber());
  nfib_ = fm.num_fibers();
  require(nfib_ * npf_ == nf_ && ns_ == nfib_ * (npf_ - 1), "model: the fibres are not whole");
  for (std::size_t k = 0; k < nf_; ++k)
    require(fm.elem[k] >= 0 && static_cast<std::size_t>(fm.elem[k]) < m.num_concrete_elems,
            "model: fibre node " + std::to_string(k) + " is not inserted in a concrete element");
  for (std::size_t s = 0; s < ns_; ++s) {
    // forces() walks fibre by fibre: segment j of fibre f joins its nodes j and j + 1.
    const std::size_t a = (s / (npf_ - 1)) * npf_ + s % (npf_ - 1);
    require(fm.seg_nodes[2 * s] == static_cast<std::int32_t>(a) &&
                fm.seg_nodes[2 * s + 1] == static_cast<std::int32_t>(a + 1),
            "model: fibre segment " + std::to_string(s) + " does not join consecutive nodes");
  }

  u_.assign(3 * nf_, 0.0);
  v_.assign(3 * nf_, 0.0);
  bf_.assign(3 * nf_, 0.0);
  inv_mass_.resize(nf_);
  const fiber::BondState b0 = fiber::initial_bond_state(fm.material);
  bond_fn_.assign(nf_, b0.fn);
  bond_fs_.assign(3 * nf_, 0.0);
  for (int d = 0; d < 3; ++d) std::fill_n(bond_fs_.begin() + d * nf_, nf_, b0.fs[d]);
  cohesion0_ = b0.cohesion;
  bond_pulled_.assign(nf_, b0.pulled_out);
  released_.assign(nf_, 0);
  for (std::size_t k = 0; k < nf_; ++k) inv_mass_[k] = 1.0 / fm.mass[k];
  pair_broken_.assign(nf_, 1);  // then 0 at every node that starts a segment
  for (std::size_t s = 0; s < ns_; ++s) pair_broken_[pair_of(s)] = 0;
  pair_n_.assign(nf_, 0.0);
  driven_.clear();
  drive_v_.clear();

  // CSR element -> fibre nodes, elements in ascending order, nodes in fibre order.
  const std::size_t ne = m.num_concrete_elems;
  std::vector<std::int32_t> count(ne, 0);
  for (std::size_t k = 0; k < nf_; ++k) ++count[fm.elem[k]];
  std::vector<std::int32_t> slot(ne, -1);
  el_.clear();
  el_start_.assign(1, 0);
  for (std::size_t e = 0; e < ne; ++e)
    if (count[e] > 0) {
      slot[e] = static_cast<std::int32_t>(el_.size());
      el_.push_back(static_cast<std::int32_t>(e));
      el_start_.push_back(el_start_.back() + count[e]);
    }
  el_items_.resize(nf_);
  std::vector<std::int32_t> fill(el_.size(), 0);
  for (std::size_t k = 0; k < nf_; ++k) {
    const std::int32_t q = slot[fm.elem[k]];
    el_items_[el_start_[q] + fill[q]++] = static_cast<std::int32_t>(k);
  }
  // The reactions' sums per slot (react_block), dealt for a thread count at the first forces().
  react_acc_.assign(12 * el_.size(), 0.0);
  slot_of_elem_.assign(ne, -1);
  elem_sigsum_.assign(ne, 0.0);
  react_nt_ = 0;
  // The rods per node pair (fiber/coupling_block.hpp): the rest length of segment j at node j of
  // its fibre (1 at the last node: no segment); E A_f and sigma_t A_f as rod_params has them.
  rod_rest_.assign(nf_, 1.0);
  for (std::size_t s = 0; s < ns_; ++s) rod_rest_[fm.seg_nodes[2 * s]] = fm.seg_length[s];
  {
    const double af = M_PI * fm.diameter * fm.diameter / 4.0;  // as rod_params
    rod_ea_ = fm.material.E * af;
    rod_break_ = fm.material.tensile_strength * af;
  }
  for (std::size_t s = 0; s < ns_; ++s) {  // the kernel's E A_f / l is rod_params' stiffness
    const fiber::RodParams r = fiber::rod_params(fm.material, fm.diameter, fm.seg_length[s]);
    require(r.stiffness == rod_stiffness(s) && r.breaking_force == rod_break_,
            "fibre coupling: rod constants of segment " + std::to_string(s) + " differ from rod_params");
  }
  // Blocks of whole fibres, a whole number of vectors of nodes; node_pos_[p]: the place in its
  // fibre of a block's node p.
  block_fibres_ = std::max(8, (kBlockNodes / npf_) & ~7);
  block_work_.assign((nfib_ + block_fibres_ - 1) / block_fibres_, 0.0);  // each written every step
  const std::size_t bn = static_cast<std::size_t>(block_fibres_) * npf_;
  node_pos_.resize(bn);
  for (std::size_t p = 0; p < bn; ++p) node_pos_[p] = static_cast<std::int64_t>(p % npf_);
  scratch_stride_ = 18 * bn + 8;
  scratch_flags_stride_ = 3 * bn + 8;
  scratch_.clear();
  scratch_flags_.clear();
  // Stable step (Gershgorin on M^-1 K of the fibre springs and rods, block-row norms).
  std::vector<double> krod(nf_, 0.0);
  for (std::size_t s = 0; s < ns_; ++s) {
    krod[fm.seg_nodes[2 * s]] += rod_stiffness(s);
    krod[fm.seg_nodes[2 * s + 1]] += rod_stiffness(s);
  }
  double w2 = 0;
  for (std::size_t k = 0; k < nf_; ++k) {
    const fiber::BondParams b = bond_params(k);
    w2 = std::max(w2, 2.0 * (std::max(b.kn, b.ks) + krod[k]) * inv_mass_[k]);
  }
  std::vector<double> kblock(m.num_nodes(), 0.0);
  add_block_stiffness(kblock.data());
  for (std::size_t i = 0; i < kblock.size(); ++i)
    if (kblock[i] > 0) w2 = std::max(w2, kblock[i] / m.mass[i]);
  omega_max_ = damped(std::sqrt(w2), beta_);
}

void FiberCoupling::add_block_stiffness(double* ksum) const {
  if (!active_) return;
  for (std::size_t k = 0; k < nf_; ++k) {
    const fiber::BondParams b = bond_params(k);
    const double kmax = std::max(b.kn, b.ks);
    const std::int32_t e = fm_->elem[k];
    for (int i = 0; i < 4; ++i) ksum[4 * e + i] += 2.0 * fm_->w[4 * k + i] * kmax;
  }
}

void FiberCoupling::drive(std::size_t k, const double vel[3]) {
  require(active_ && k < nf_, "drive: no fibre node " + std::to_string(k));
  if (driven_.empty()) {
    driven_.assign(nf_, 0);
    drive_v_.assign(3 * nf_, 0.0);
  }
  driven_[k] = 1;
  for (int d = 0; d < 3; ++d) drive_v_[3 * k + d] = vel[d];
}

double FiberCoupling::forces(const double* u, const double* v, const double* sig, const std::uint8_t* alive,
                             double dt, double* f) {
  (void)u;  // the block nodes enter through their increments v dt only
  const int npf = npf_, nseg = npf_ - 1;
  const double bd = dt > 0 ? beta_ / dt : 0.0;  // viscous force beta K (increment / dt)
  const double* x0 = fm_->x0.data();     // 3 planes of nf (FiberModel)
  const double* axis = fm_->axis.data();  // 3 planes of nf
  const double* wt = fm_->w.data();
  const std::int32_t* elem = fm_->elem.data();
  const double* area = fm_->area.data();
  const fiber::FiberMaterial& mat = fm_->material;
  const fiber::BondBlockConsts bc{mat.bond_stiffness, mat.lateral_stiffness, mat.bond_friction, dt, bd, cohesion0_};
  const fiber::RodBlockConsts rc{rod_ea_, rod_break_, dt, bd};
  const std::size_t nthr = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  if (scratch_.size() < nthr * scratch_stride_) {  // once per thread count, not per step
    scratch_.assign(nthr * scratch_stride_, 0.0);
    scratch_flags_.assign(nthr * scratch_flags_stride_, 0);
  }
  const std::size_t nf = nf_;
  double work = 0;
  std::int64_t nbad = 0;
  if (static_cast<int>(nthr) != react_nt_) deal_reactions(static_cast<int>(nthr));
  // Each block's work (its fibres' bonds, then rods, fibre by fibre), summed in the blocks' order
  // after the loop: the same bits for any thread count.
  double* bwk = block_work_.data();
  // The team is as large as the reactions were dealt for (else every element is gathered).
  int direct = 1;
#pragma omp parallel reduction(+ : nbad)
  {
    // sig_xx + sig_yy + sig_zz of each element with fibre nodes, once (sigma_m, Eq. 25): the
    // gather reads 8 B of an array that stays in L2, not a line of the stresses per node. (The
    // loop's barrier: every block below may read any element's.)
    {
      const std::int64_t nel = static_cast<std::int64_t>(el_.size());
      double* es = elem_sigsum_.data();
#pragma omp for schedule(static)
      for (std::int64_t q = 0; q < nel; ++q) {
        const double* s6 = sig + 6 * static_cast<std::size_t>(el_[q]);
        es[el_[q]] = s6[0] + s6[1] + s6[2];
      }
    }
    // This thread's fibres: whole blocks, as schedule(static) deals them (fibre_share).
    const std::int64_t nt = omp_get_num_threads(), t = omp_get_thread_num();
    const bool react_here = nt == react_nt_;
    if (t == 0) direct = react_here;
    const auto [flo, fhi] = fibre_share(nt, t);
    const std::size_t kend = static_cast<std::size_t>(fhi) * npf;
    const std::size_t bn = static_cast<std::size_t>(block_fibres_) * npf;  // nodes per block
    // Per block: bond work, due (3 planes of nk), sigma sum per node; per node pair: rod work,
    // force on the first node (3 planes of np); per node, its spring force, its total force and
    // its position (3 planes of nk each); flags.
    double* wb = scratch_.data() + static_cast<std::size_t>(t) * scratch_stride_;
    double* due = wb + bn;
    double* sigsum = due + 3 * bn;
    double* wr = sigsum + bn;
    double* fa = wr + bn;
    double* fbk = fa + 3 * bn;  // the spring force on the node (bonds_block)
    double* ffb = fbk + 3 * bn;  // its total force
    double* xp = ffb + 3 * bn;  // its position x0 + u (positions_block)
    std::int64_t* skip = scratch_flags_.data() + static_cast<std::size_t>(t) * scratch_flags_stride_;
    std::int64_t* pulled = skip + bn;
    std::int64_t* broken = pulled + bn;
    for (std::int64_t fb = flo; fb < fhi; fb += block_fibres_) {
      const std::int64_t fe = std::min<std::int64_t>(fhi, fb + block_fibres_);
      const std::size_t k0 = static_cast<std::size_t>(fb) * npf;
      const int nk = static_cast<int>((fe - fb) * npf), np = nk - 1;
      // What each node needs of its insertion element (gather_block). The fibre arrays
      // themselves are left to the hardware's stream prefetch: asking for the next block's share
      // of them here, 8 nodes at a time, made the fibre phase 14-20 % slower (bench/changes.md).
      const BlockGather g{v, elem_sigsum_.data(), alive, elem, wt, released_.data(), dt};
      const bool any_skip = gather_block(g, k0, nk, kend, due, sigsum, skip) != 0;
      // Node pair (j, j + 1) of a fibre is its segment j; the pair (last node, next fibre's first)
      // is none: broken for good in pair_broken_, so that it is computed harmlessly, and ignored.
      widen_flags(nk, bond_pulled_.data() + k0, pulled);
      widen_flags(nk, pair_broken_.data() + k0, broken);
      // Insertion springs S_n, S_s of each node against its element (Eq. 23-27), then the rods
      // between consecutive nodes from the current positions (breakage in tension).
      const fiber::BondArrays bs{bond_fn_.data() + k0,
                                 {bond_fs_.data() + k0, bond_fs_.data() + nf + k0, bond_fs_.data() + 2 * nf + k0}};
      const double* vk = v_.data() + k0;  // the fibre nodes' velocities, 3 planes of nf
      fiber::positions_block(nk, x0 + k0, u_.data() + k0, nf, xp);
      fiber::bonds_block(nk, due, sigsum, vk, axis + k0, nf, area + k0, skip, pulled, bc, bs, fbk, wb);
      // Their reactions on the elements that only this thread's fibre nodes load; the forces of
      // the others' nodes kept in bf_ for the gather after the loop (all of them if none is
      // summed here, or if asked to record them).
      if (react_here)
        react_block(nk, fbk, wt + 4 * k0, elem + k0, slot_of_elem_.data(), react_acc_.data(), bf_.data() + 3 * k0);
      if (!react_here || record_bf_)
        for (int p = 0; p < nk; ++p)
          for (int d = 0; d < 3; ++d) bf_[3 * (k0 + p) + d] = fbk[p + d * nk];
      fiber::rods_block(np, nk, xp, vk, nf, rod_rest_.data() + k0, rc, broken, pair_n_.data() + k0, fa, wr);
      // The nodes' total forces; then per fibre, in the order of the scalar loop, the work
      // (bonds, then rods), and the flags.
      fiber::node_forces_block(nk, node_pos_.data(), nseg, fbk, fa, np, ffb);
      // The block's fibre nodes advance now (Eq. 17-19), while their forces, u and v are in the
      // cache: a block holds whole fibres, so no other block reads them this step, and nothing
      // after forces() in the step reads the fibres' u or v.
      nbad += integrate_nodes(k0, nk, ffb, dt);
      narrow_flags(nk, pulled, bond_pulled_.data() + k0);
      narrow_flags(np, broken, pair_broken_.data() + k0);  // pair nk - 1: a fibre's last node
      // A skipped node's bond work is 0 (bonds_block), and work - (+0) is work, bit for bit: the
      // sum is the one that left such nodes out.
      bwk[fb / block_fibres_] = subtract_fibre_work(0.0, wb, wr, static_cast<int>(fe - fb), npf);
      if (any_skip)
        for (int p = 0; p < nk; ++p) {
          const std::size_t k = k0 + p;
          if (skip[p] && !released_[k]) {
            // Released: no insertion springs from now on (the kernel gave it no force).
            released_[k] = 1;
            bond_fn_[k] = 0.0;
            for (int d = 0; d < 3; ++d) bond_fs_[d * nf + k] = 0.0;
          }
        }
    }
  }
  for (std::size_t b = 0; b < block_work_.size(); ++b) work += bwk[b];
  if (nbad > 0) {
    const double* uu = u_.data();
    std::int64_t bad = static_cast<std::int64_t>(nf_) - 1;
    while (bad > 0 && std::isfinite(uu[bad]) && std::isfinite(uu[nf + bad]) && std::isfinite(uu[2 * nf + bad]))
      --bad;
    throw UnstableError("fibre node " + std::to_string(bad) + " (fibre " + std::to_string(bad / npf_) +
                        ") has a non-finite displacement (the step is too large for the fibres)");
  }
  // Reactions -w_i F on the insertion elements' nodes, per element (no two threads write one
  // block node): the block loop's sums, or, for an element whose fibre nodes are dealt to more
  // than one thread, the sum gathered here in its items' order (the same sum, bit for bit, for
  // any thread count). The items' forces are a random access into bf_: asked for kPrefetch
  // items ahead.
  const std::int64_t nel = static_cast<std::int64_t>(el_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t q = 0; q < nel; ++q) {
    double* fe = f + 12 * static_cast<std::size_t>(el_[q]);
    if (direct && slot_of_elem_[el_[q]] >= 0) {
      double* a = &react_acc_[12 * static_cast<std::size_t>(q)];
      for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 3; ++d) fe[3 * i + d] -= a[4 * d + i];
      std::fill_n(a, 12, 0.0);  // for the next step
      continue;
    }
    // acc[d][h]: component d of the reaction on the element's nodes 2h, 2h + 1: 12 sums in the
    // items' order, two lanes each (each lane does the scalar operations).
    v2d acc[3][2] = {};
    for (std::size_t c = el_start_[q]; c < static_cast<std::size_t>(el_start_[q + 1]); ++c) {
      if (c + kPrefetch < nf) {
        const double* Fn = &bf_[3 * static_cast<std::size_t>(el_items_[c + kPrefetch])];
        __builtin_prefetch(Fn);
        __builtin_prefetch(Fn + 2);
      }
      const std::size_t k = static_cast<std::size_t>(el_items_[c]);
      const double* F = &bf_[3 * k];
      v2d w01, w23;
      std::memcpy(&w01, &wt[4 * k], sizeof w01);
      std::memcpy(&w23, &wt[4 * k + 2], sizeof w23);
      for (int d = 0; d < 3; ++d) {
        const v2d Fd = {F[d], F[d]};
        acc[d][0] += w01 * Fd;
        acc[d][1] += w23 * Fd;
      }
    }
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d) fe[3 * i + d] -= acc[d][i / 2][i % 2];
  }
  return work;
}

std::int64_t FiberCoupling::integrate_nodes(std::size_t k0, int nk, const double* ff, double dt) {
  double* uu = u_.data();
  double* vv = v_.data();
  const double* im = inv_mass_.data();
  const std::size_t nf = nf_;
  std::int64_t nbad = 0;
  if (driven_.empty()) {
    // The usual case: v += f / m dt, u += v dt (Eq. 17-19).
    nbad = advance_nodes(nk, im + k0, ff, dt, nf, vv + k0, uu + k0);
  } else {
    for (int p = 0; p < nk; ++p) {
      const std::size_t k = k0 + p;
      const double mk = im[k];
      const bool drv = driven_[k] != 0;
      for (int d = 0; d < 3; ++d) {
        const double vi = drv ? drive_v_[3 * k + d] : vv[d * nf + k] + ff[p + d * nk] * mk * dt;
        vv[d * nf + k] = vi;
        uu[d * nf + k] += vi * dt;
      }
      nbad += !(std::isfinite(uu[k]) && std::isfinite(uu[nf + k]) && std::isfinite(uu[2 * nf + k]));
    }
  }
  return nbad;
}

std::vector<double> FiberCoupling::displacement() const { return planes_to_rows(u_); }
std::vector<double> FiberCoupling::velocity() const { return planes_to_rows(v_); }

fiber::BondState FiberCoupling::bond(std::size_t k) const {
  fiber::BondState s;
  s.fn = bond_fn_[k];
  for (int d = 0; d < 3; ++d) s.fs[d] = bond_fs_[d * nf_ + k];
  s.cohesion = bond_pulled_[k] || released_[k] ? 0.0 : cohesion0_;
  s.pulled_out = bond_pulled_[k];
  return s;
}

double FiberCoupling::kinetic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < nf_; ++k) {
    const double v[3] = {v_[k], v_[nf_ + k], v_[2 * nf_ + k]};
    e += 0.5 * fm_->mass[k] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  return e;
}

double FiberCoupling::stored_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < nf_; ++k) {
    const fiber::BondState s = bond(k);
    const fiber::BondParams b = bond_params(k);
    e += 0.5 * (s.fn * s.fn / b.kn + (s.fs[0] * s.fs[0] + s.fs[1] * s.fs[1] + s.fs[2] * s.fs[2]) / b.ks);
  }
  for (std::size_t s = 0; s < ns_; ++s) {
    const std::size_t q = pair_of(s);
    if (!pair_broken_[q]) e += 0.5 * pair_n_[q] * pair_n_[q] / rod_stiffness(s);
  }
  return e;
}

std::int64_t FiberCoupling::pulled_out() const {
  std::int64_t n = 0;
  for (auto p : bond_pulled_) n += p != 0;
  return n;
}

std::int64_t FiberCoupling::released() const {
  std::int64_t n = 0;
  for (auto r : released_) n += r != 0;
  return n;
}

std::int64_t FiberCoupling::broken_segments() const {
  std::int64_t n = 0;
  for (std::size_t s = 0; s < ns_; ++s) n += pair_broken_[pair_of(s)] != 0;
  return n;
}

void FiberCoupling::segment_arrays(std::vector<std::uint8_t>& broken, std::vector<double>& force) const {
  broken.resize(ns_);
  force.resize(ns_);
  for (std::size_t s = 0; s < ns_; ++s) {
    broken[s] = pair_broken_[pair_of(s)];
    force[s] = pair_n_[pair_of(s)];
  }
}

void FiberCoupling::write_state(h5::File& f, const std::string& g) const {
  if (!active_) return;
  f.write(g + "/u", planes_to_rows(u_), 3);
  f.write(g + "/v", planes_to_rows(v_), 3);
  f.write(g + "/bond_fn", bond_fn_);
  f.write(g + "/bond_fs", planes_to_rows(bond_fs_), 3);
  std::vector<double> coh(nf_);
  for (std::size_t k = 0; k < nf_; ++k) coh[k] = bond(k).cohesion;
  f.write(g + "/bond_cohesion", coh);
  f.write(g + "/pulled_out", bond_pulled_);
  // (No bond forces: the step writes them before it reads them. Checkpoints of earlier versions
  // have them; read_state ignores them.)
  std::vector<std::uint8_t> brk;
  std::vector<double> segn;
  segment_arrays(brk, segn);
  f.write(g + "/segment_broken", brk);
  f.write(g + "/segment_force", segn);
  f.write(g + "/released", released_);
}

void FiberCoupling::read_state(const h5::File& f, const std::string& g) {
  if (!active_) {
    require(!f.has(g + "/u"), f.path() + ": checkpoint has fibres, the model has none");
    return;
  }
  require(f.has(g + "/u"), f.path() + ": checkpoint has no fibre state (" + g + ")");
  auto read = [&](const std::string& name, auto& out, std::size_t n) {
    using T = typename std::decay_t<decltype(out)>::value_type;
    std::vector<T> r = f.read<T>(g + "/" + name);
    require(r.size() == n, f.path() + ": checkpoint does not match the model (" + g + "/" + name + ")");
    out.swap(r);
  };
  std::vector<double> fn, fsv, coh, uv;
  std::vector<std::uint8_t> pulled;
  read("u", uv, 3 * nf_);
  u_ = rows_to_planes(uv);
  read("v", uv, 3 * nf_);
  v_ = rows_to_planes(uv);
  read("bond_fn", fn, nf_);
  read("bond_fs", fsv, 3 * nf_);
  read("bond_cohesion", coh, nf_);
  read("pulled_out", pulled, nf_);
  std::vector<std::uint8_t> brk;
  std::vector<double> segn;
  read("segment_broken", brk, ns_);
  read("segment_force", segn, ns_);
  for (std::size_t s = 0; s < ns_; ++s) {
    pair_broken_[pair_of(s)] = brk[s];
    pair_n_[pair_of(s)] = segn[s];
  }
  // Checkpoints written before the release on erosion have no such column: none released.
  if (f.has(g + "/released")) read("released", released_, nf_);
  else released_.assign(nf_, 0);
  bond_fn_.swap(fn);
  bond_fs_ = rows_to_planes(fsv);
  // The cohesion is not kept per node (pulled out or released: 0, else C_bar); a checkpoint's
  // column must agree.
  for (std::size_t k = 0; k < nf_; ++k)
    if (coh[k] != (pulled[k] || released_[k] ? 0.0 : cohesion0_))
      throw InputError(f.path() + ": checkpoint's bond cohesion of fibre node " + std::to_string(k) +
                       " does not match its pulled-out and released flags");
  bond_pulled_.swap(pulled);
}

void FiberCoupling::write_final(h5::File& f) const {
  if (!active_) return;
  f.write(fs::kFinalU, planes_to_rows(u_), 3);
  f.write(fs::kFinalV, planes_to_rows(v_), 3);
  f.write(fs::kFinalPulled, bond_pulled_);
  f.write(fs::kFinalFn, bond_fn_);
  f.write(fs::kFinalFs, planes_to_rows(bond_fs_), 3);
  std::vector<std::uint8_t> brk;
  std::vector<double> segn;
  segment_arrays(brk, segn);
  f.write(fs::kFinalBroken, brk);
  f.write(fs::kFinalSegN, segn);
  f.write(fs::kFinalReleased, released_);
  f.set_attr(fs::kFinal, "pulled_out", pulled_out());
  f.set_attr(fs::kFinal, "released", released());
  f.set_attr(fs::kFinal, "broken_segments", broken_segments());
  f.set_attr(fs::kFinal, "kinetic_energy", kinetic_energy());
  f.set_attr(fs::kFinal, "stored_energy", stored_energy());
}

}  // namespace cdem
