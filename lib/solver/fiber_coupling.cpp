#include "solver/fiber_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "model/model.hpp"

namespace cdem {

namespace fs = fiber_schema;

namespace {

// omega raised so that 2 / omega is the stable step with stiffness damping xi = beta omega / 2:
// dt = (2 / omega)(sqrt(1 + xi^2) - xi) (practice.md).
double damped(double omega, double beta) {
  const double xi = 0.5 * beta * omega;
  return omega / (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace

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
  ff_.assign(3 * nf_, 0.0);
  bf_.assign(3 * nf_, 0.0);
  inv_mass_.resize(nf_);
  bond_.assign(nf_, fiber::initial_bond_state(fm.material));
  released_.assign(nf_, 0);
  for (std::size_t k = 0; k < nf_; ++k) inv_mass_[k] = 1.0 / fm.mass[k];
  rp_.resize(ns_);
  for (std::size_t s = 0; s < ns_; ++s) rp_[s] = fiber::rod_params(fm.material, fm.diameter, fm.seg_length[s]);
  seg_broken_.assign(ns_, 0);
  seg_n_.assign(ns_, 0.0);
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
  item_of_.resize(nf_);
  item_w_.resize(4 * nf_);
  item_f_.assign(3 * nf_, 0.0);
  for (std::size_t c = 0; c < nf_; ++c) {
    const std::int32_t k = el_items_[c];
    item_of_[k] = static_cast<std::int32_t>(c);
    for (int i = 0; i < 4; ++i) item_w_[4 * c + i] = fm.w[4 * k + i];
  }

  // Stable step (Gershgorin on M^-1 K of the fibre springs and rods, block-row norms).
  std::vector<double> krod(nf_, 0.0);
  for (std::size_t s = 0; s < ns_; ++s) {
    krod[fm.seg_nodes[2 * s]] += rp_[s].stiffness;
    krod[fm.seg_nodes[2 * s + 1]] += rp_[s].stiffness;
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
  const std::int64_t nfib = static_cast<std::int64_t>(nfib_);
  const int npf = npf_, nseg = npf_ - 1;
  const double bd = dt > 0 ? beta_ / dt : 0.0;  // viscous force beta K (increment / dt)
  const double* x0 = fm_->x0.data();
  const double* axis = fm_->axis.data();
  const double* wt = fm_->w.data();
  const std::int32_t* elem = fm_->elem.data();
  const double* area = fm_->area.data();
  const fiber::FiberMaterial& mat = fm_->material;
  double work = 0;
#pragma omp parallel for schedule(static) reduction(+ : work)
  for (std::int64_t fi = 0; fi < nfib; ++fi) {
    const std::size_t k0 = static_cast<std::size_t>(fi) * npf;
    // Insertion springs S_n, S_s of each node against its element (Eq. 23-27).
    for (int j = 0; j < npf; ++j) {
      const std::size_t k = k0 + j;
      const std::int32_t e = elem[k];
      if (released_[k] || (alive && !alive[e])) {
        // Released (erosion of the insertion element): no insertion springs from now on.
        if (!released_[k]) {
          released_[k] = 1;
          bond_[k].fn = 0.0;
          bond_[k].fs[0] = bond_[k].fs[1] = bond_[k].fs[2] = 0.0;
          bond_[k].cohesion = 0.0;
        }
        double* fi = &item_f_[3 * static_cast<std::size_t>(item_of_[k])];
        for (int d = 0; d < 3; ++d) bf_[3 * k + d] = ff_[3 * k + d] = fi[d] = 0.0;
        continue;
      }
      const double* ve = v + 12 * static_cast<std::size_t>(e);  // element e owns nodes 4e..4e+3
      // sum_i w_i du_i (Eq. 23), interpolated from the velocities (linear: the same as from v dt).
      const double* vi[4] = {ve, ve + 3, ve + 6, ve + 9};
      double due[3];
      fiber::interpolate_increment(&wt[4 * k], vi, due);
      for (int d = 0; d < 3; ++d) due[d] *= dt;
      const double duf[3] = {v_[3 * k] * dt, v_[3 * k + 1] * dt, v_[3 * k + 2] * dt};
      const double* s6 = sig + 6 * static_cast<std::size_t>(e);
      const double sigma_m = (s6[0] + s6[1] + s6[2]) / 3.0;
      const fiber::BondParams bp = fiber::bond_params(mat, area[k]);  // K_n, K_s = k A_bar (Eq. 26)
      double F[3];
      fiber::bond_update(bond_[k], bp, &axis[3 * k], duf, due, sigma_m, F);
      const double dd[3] = {duf[0] - due[0], duf[1] - due[1], duf[2] - due[2]};
      if (bd > 0) {
        const double* p = &axis[3 * k];
        const double ddn = p[0] * dd[0] + p[1] * dd[1] + p[2] * dd[2];
        const double kn = bond_[k].pulled_out ? 0.0 : bp.kn, ks = bp.ks;
        for (int d = 0; d < 3; ++d) F[d] -= bd * (kn * ddn * p[d] + ks * (dd[d] - ddn * p[d]));
      }
      double* fi = &item_f_[3 * static_cast<std::size_t>(item_of_[k])];
      for (int d = 0; d < 3; ++d) {
        bf_[3 * k + d] = F[d];
        ff_[3 * k + d] = F[d];
        fi[d] = F[d];
      }
      work -= F[0] * dd[0] + F[1] * dd[1] + F[2] * dd[2];
    }
    // Rods between consecutive nodes, from the current positions; breakage in tension.
    for (int j = 0; j < nseg; ++j) {
      const std::size_t s = static_cast<std::size_t>(fi) * nseg + j;
      const std::size_t a = k0 + j, b = a + 1;
      const double xa[3] = {x0[3 * a] + u_[3 * a], x0[3 * a + 1] + u_[3 * a + 1], x0[3 * a + 2] + u_[3 * a + 2]};
      const double xb[3] = {x0[3 * b] + u_[3 * b], x0[3 * b + 1] + u_[3 * b + 1], x0[3 * b + 2] + u_[3 * b + 2]};
      double fa[3];
      seg_n_[s] = fiber::rod_force(xa, xb, rp_[s], seg_broken_[s], fa);
      const double rel[3] = {(v_[3 * a] - v_[3 * b]) * dt, (v_[3 * a + 1] - v_[3 * b + 1]) * dt,
                             (v_[3 * a + 2] - v_[3 * b + 2]) * dt};  // du_a - du_b
      if (bd > 0 && !seg_broken_[s]) {
        const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (len > 0) {
          // Extension rate along the rod resisted by beta E A / l; a is pulled towards b.
          const double c = -bd * rp_[s].stiffness * (rel[0] * d[0] + rel[1] * d[1] + rel[2] * d[2]) / (len * len);
          for (int q = 0; q < 3; ++q) fa[q] += c * d[q];
        }
      }
      for (int q = 0; q < 3; ++q) {
        ff_[3 * a + q] += fa[q];
        ff_[3 * b + q] -= fa[q];
      }
      work -= fa[0] * rel[0] + fa[1] * rel[1] + fa[2] * rel[2];
    }
  }
  // Reactions -w_i F on the insertion elements' nodes, gathered per element (deterministic).
  const std::int64_t nel = static_cast<std::int64_t>(el_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t q = 0; q < nel; ++q) {
    double acc[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (std::int32_t c = el_start_[q]; c < el_start_[q + 1]; ++c) {
      const double* F = &item_f_[3 * static_cast<std::size_t>(c)];
      const double* wc = &item_w_[4 * static_cast<std::size_t>(c)];
      for (int i = 0; i < 4; ++i) {
        const double wi = wc[i];
        for (int d = 0; d < 3; ++d) acc[3 * i + d] += wi * F[d];
      }
    }
    double* fe = f + 12 * static_cast<std::size_t>(el_[q]);
    for (int r = 0; r < 12; ++r) fe[r] -= acc[r];
  }
  return work;
}

void FiberCoupling::integrate(double dt) {
  const std::int64_t nf = static_cast<std::int64_t>(nf_);
  const bool any_driven = !driven_.empty();
  std::int64_t bad = -1;
#pragma omp parallel for schedule(static) reduction(max : bad)
  for (std::int64_t k = 0; k < nf; ++k) {
    const double im = inv_mass_[k];
    const bool drv = any_driven && driven_[k];
    for (int d = 0; d < 3; ++d) {
      double vi = drv ? drive_v_[3 * k + d] : v_[3 * k + d] + ff_[3 * k + d] * im * dt;
      v_[3 * k + d] = vi;
      u_[3 * k + d] += vi * dt;
    }
    if (!std::isfinite(u_[3 * k]) || !std::isfinite(u_[3 * k + 1]) || !std::isfinite(u_[3 * k + 2]))
      bad = std::max(bad, k);
  }
  if (bad >= 0)
    throw UnstableError("fibre node " + std::to_string(bad) + " (fibre " + std::to_string(bad / npf_) +
                        ") has a non-finite displacement (the step is too large for the fibres)");
}

double FiberCoupling::kinetic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < nf_; ++k) {
    const double* v = &v_[3 * k];
    e += 0.5 * fm_->mass[k] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  return e;
}

double FiberCoupling::stored_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < nf_; ++k) {
    const fiber::BondState& s = bond_[k];
    const fiber::BondParams b = bond_params(k);
    e += 0.5 * (s.fn * s.fn / b.kn + (s.fs[0] * s.fs[0] + s.fs[1] * s.fs[1] + s.fs[2] * s.fs[2]) / b.ks);
  }
  for (std::size_t s = 0; s < ns_; ++s)
    if (!seg_broken_[s]) e += 0.5 * seg_n_[s] * seg_n_[s] / rp_[s].stiffness;
  return e;
}

std::int64_t FiberCoupling::pulled_out() const {
  std::int64_t n = 0;
  for (const auto& s : bond_) n += s.pulled_out != 0;
  return n;
}

std::int64_t FiberCoupling::released() const {
  std::int64_t n = 0;
  for (auto r : released_) n += r != 0;
  return n;
}

std::int64_t FiberCoupling::broken_segments() const {
  std::int64_t n = 0;
  for (auto b : seg_broken_) n += b != 0;
  return n;
}

void FiberCoupling::write_state(h5::File& f, const std::string& g) const {
  if (!active_) return;
  std::vector<double> fn(nf_), fsv(3 * nf_), coh(nf_);
  std::vector<std::uint8_t> pulled(nf_);
  for (std::size_t k = 0; k < nf_; ++k) {
    fn[k] = bond_[k].fn;
    for (int d = 0; d < 3; ++d) fsv[3 * k + d] = bond_[k].fs[d];
    coh[k] = bond_[k].cohesion;
    pulled[k] = bond_[k].pulled_out;
  }
  f.write(g + "/u", u_, 3);
  f.write(g + "/v", v_, 3);
  f.write(g + "/bond_fn", fn);
  f.write(g + "/bond_fs", fsv, 3);
  f.write(g + "/bond_cohesion", coh);
  f.write(g + "/pulled_out", pulled);
  f.write(g + "/bond_force", bf_, 3);
  f.write(g + "/segment_broken", seg_broken_);
  f.write(g + "/segment_force", seg_n_);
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
  std::vector<double> fn, fsv, coh;
  std::vector<std::uint8_t> pulled;
  read("u", u_, 3 * nf_);
  read("v", v_, 3 * nf_);
  read("bond_fn", fn, nf_);
  read("bond_fs", fsv, 3 * nf_);
  read("bond_cohesion", coh, nf_);
  read("pulled_out", pulled, nf_);
  read("bond_force", bf_, 3 * nf_);
  read("segment_broken", seg_broken_, ns_);
  read("segment_force", seg_n_, ns_);
  // Checkpoints written before the release on erosion have no such column: none released.
  if (f.has(g + "/released")) read("released", released_, nf_);
  else released_.assign(nf_, 0);
  for (std::size_t k = 0; k < nf_; ++k) {
    bond_[k].fn = fn[k];
    for (int d = 0; d < 3; ++d) bond_[k].fs[d] = fsv[3 * k + d];
    bond_[k].cohesion = coh[k];
    bond_[k].pulled_out = pulled[k];
  }
}

void FiberCoupling::write_final(h5::File& f) const {
  if (!active_) return;
  std::vector<double> fn(nf_), fsv(3 * nf_);
  std::vector<std::uint8_t> pulled(nf_);
  for (std::size_t k = 0; k < nf_; ++k) {
    fn[k] = bond_[k].fn;
    for (int d = 0; d < 3; ++d) fsv[3 * k + d] = bond_[k].fs[d];
    pulled[k] = bond_[k].pulled_out;
  }
  f.write(fs::kFinalU, u_, 3);
  f.write(fs::kFinalV, v_, 3);
  f.write(fs::kFinalPulled, pulled);
  f.write(fs::kFinalFn, fn);
  f.write(fs::kFinalFs, fsv, 3);
  f.write(fs::kFinalBroken, seg_broken_);
  f.write(fs::kFinalSegN, seg_n_);
  f.write(fs::kFinalReleased, released_);
  f.set_attr(fs::kFinal, "pulled_out", pulled_out());
  f.set_attr(fs::kFinal, "released", released());
  f.set_attr(fs::kFinal, "broken_segments", broken_segments());
  f.set_attr(fs::kFinal, "kinetic_energy", kinetic_energy());
  f.set_attr(fs::kFinal, "stored_energy", stored_energy());
}

}  // namespace cdem
