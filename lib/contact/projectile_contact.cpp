#include "contact/projectile_contact.hpp"

#include "contact/coulomb.hpp"
#include "contact/triangle.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace cdem {

namespace {

// Squared distance from p to the triangle abc and the barycentric weights of the closest point
// (Ericson, Real-Time Collision Detection, 5.1.5).
inline double closest_point_weights(const double* p, const double* a, const double* b,
                                    const double* c, double w[3]) {
  double ab[3], ac[3], ap[3];
  for (int i = 0; i < 3; ++i) {
    ab[i] = b[i] - a[i];
    ac[i] = c[i] - a[i];
    ap[i] = p[i] - a[i];
  }
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  double v = 0, t = 0;
  if (d1 <= 0 && d2 <= 0) {
    v = 0, t = 0;
  } else {
    double bp[3], cp[3];
    for (int i = 0; i < 3; ++i) {
      bp[i] = p[i] - b[i];
      cp[i] = p[i] - c[i];
    }
    const double d3 = dot(ab, bp), d4 = dot(ac, bp), d5 = dot(ab, cp), d6 = dot(ac, cp);
    const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) {
      v = 1, t = 0;
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      v = d1 / (d1 - d3), t = 0;
    } else if (d6 >= 0 && d5 <= d6) {
      v = 0, t = 1;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      v = 0, t = d2 / (d2 - d6);
    } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
      t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      v = 1 - t;
    } else {
      const double den = 1.0 / (va + vb + vc);
      v = vb * den;
      t = vc * den;
    }
  }
  w[0] = 1 - v - t;
  w[1] = v;
  w[2] = t;
  double d = 0;
  for (int i = 0; i < 3; ++i) {
    const double q = a[i] + v * ab[i] + t * ac[i] - p[i];
    d += q * q;
  }
  return d;
}

}  // namespace

void ProjectileContact::setup(const std::vector<std::int32_t>& faces,
                              const std::vector<std::int32_t>& slaves,
                              const std::vector<double>& stiffness, const ContactParams& p) {
  faces_ = faces;
  slaves_ = slaves;
  k_ = stiffness;
  p_ = p;
  const std::size_t nf = faces_.size() / 3, ns = slaves_.size();
  fn_.assign(3 * nf, 0.0);
  hit_face_.assign(ns, -1);
  hit_force_.assign(3 * ns, 0.0);
  hit_w_.assign(3 * ns, 0.0);
  lo_.assign(3, 0.0);
  hi_.assign(3, 0.0);
}

void ProjectileContact::total_force(double F[3]) const {
  F[0] = F[1] = F[2] = 0.0;
  for (std::size_t s = 0; s < hit_face_.size(); ++s)
    if (hit_face_[s] >= 0)
      for (int i = 0; i < 3; ++i) F[i] += hit_force_[3 * s + i];
}

double ProjectileContact::max_stiffness() const {
  double k = 0;
  for (double x : k_) k = std::max(k, x);
  return k;
}

void ProjectileContact::build_grid(const double* x) {
  const std::size_t nf = faces_.size() / 3;
  const double pad = std::max(p_.tolerance, p_.max_depth);
  for (int i = 0; i < 3; ++i) {
    lo_[i] = 1e300;
    hi_[i] = -1e300;
  }
  double max_extent = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const double* a = x + 3 * faces_[3 * f];
    const double* b = x + 3 * faces_[3 * f + 1];
    const double* c = x + 3 * faces_[3 * f + 2];
    double e1[3], e2[3], n[3];
    for (int i = 0; i < 3; ++i) {
      e1[i] = b[i] - a[i];
      e2[i] = c[i] - a[i];
      double l = std::min({a[i], b[i], c[i]}), h = std::max({a[i], b[i], c[i]});
      lo_[i] = std::min(lo_[i], l);
      hi_[i] = std::max(hi_[i], h);
      max_extent = std::max(max_extent, h - l);
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; ++i) fn_[3 * f + i] = nn > 0 ? n[i] / nn : 0.0;
  }
  for (int i = 0; i < 3; ++i) {
    lo_[i] -= pad;
    hi_[i] += pad;
  }
  cell_ = std::max(max_extent + 2 * pad, 1e-9);
  nx_ = std::max(1, static_cast<int>((hi_[0] - lo_[0]) / cell_) + 1);
  ny_ = std::max(1, static_cast<int>((hi_[1] - lo_[1]) / cell_) + 1);
  nz_ = std::max(1, static_cast<int>((hi_[2] - lo_[2]) / cell_) + 1);
  const std::size_t nc = static_cast<std::size_t>(nx_) * ny_ * nz_;
  cell_count_.assign(nc, 0);
  // Two passes (count, fill): a face goes into every cell its padded box overlaps.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      cell_start_.assign(nc + 1, 0);
      for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] = cell_start_[c] + cell_count_[c];
      cell_faces_.resize(cell_start_[nc]);
      std::fill(cell_count_.begin(), cell_count_.end(), 0);
    }
    for (std::size_t f = 0; f < nf; ++f) {
      int lo[3], hi[3];
      const int dims[3] = {nx_, ny_, nz_};
      for (int i = 0; i < 3; ++i) {
        double l = 1e300, h = -1e300;
        for (int k = 0; k < 3; ++k) {
          double c = x[3 * faces_[3 * f + k] + i];
          l = std::min(l, c);
          h = std::max(h, c);
        }
        lo[i] = std::clamp(static_cast<int>((l - pad - lo_[i]) / cell_), 0, dims[i] - 1);
        hi[i] = std::clamp(static_cast<int>((h + pad - lo_[i]) / cell_), 0, dims[i] - 1);
      }
      for (int a = lo[0]; a <= hi[0]; ++a)
        for (int b = lo[1]; b <= hi[1]; ++b)
          for (int c = lo[2]; c <= hi[2]; ++c) {
            std::size_t cell = (static_cast<std::size_t>(c) * ny_ + b) * nx_ + a;
            if (pass == 1) cell_faces_[cell_start_[cell] + cell_count_[cell]] = static_cast<std::int32_t>(f);
            ++cell_count_[cell];
          }
    }
  }
}

double ProjectileContact::apply(const double* x, const double* v, double dt, double* f, double* fs) {
  if (faces_.empty() || slaves_.empty()) return 0.0;
  build_grid(x);
  const std::int64_t ns = static_cast<std::int64_t>(slaves_.size());
  const double tol = p_.tolerance, depth = std::max(p_.max_depth, tol), mu = p_.friction;
  double energy = 0, friction_work = 0, max_pen = 0;
  std::int64_t active = 0;
#pragma omp parallel for schedule(static) reduction(+ : energy, friction_work, active) reduction(max : max_pen)
  for (std::int64_t s = 0; s < ns; ++s) {
    const std::int32_t node = slaves_[s];
    const double* p = x + 3 * node;
    hit_face_[s] = -1;
    if (p[0] < lo_[0] || p[0] > hi_[0] || p[1] < lo_[1] || p[1] > hi_[1] || p[2] < lo_[2] ||
        p[2] > hi_[2]) {
      fs[3 * s] = fs[3 * s + 1] = fs[3 * s + 2] = 0.0;
      continue;
    }
    int ci = std::min(nx_ - 1, static_cast<int>((p[0] - lo_[0]) / cell_));
    int cj = std::min(ny_ - 1, static_cast<int>((p[1] - lo_[1]) / cell_));
    int ck = std::min(nz_ - 1, static_cast<int>((p[2] - lo_[2]) / cell_));
    std::size_t cell = (static_cast<std::size_t>(ck) * ny_ + cj) * nx_ + ci;
    // The target face: among the faces whose plane the node has crossed within the depth
    // limit and onto which it projects (the interpolation node of Fig. 2b), the one it lies
    // least deep behind; for the convex projectile a node outside such a face's plane is outside
    // the body. A node that projects onto none (it sits in the wedge behind an edge of the
    // faceted nose) takes the face nearest to it by point-to-triangle distance, so that it is
    // not missed until it is deep inside.
    double best_g = -1e300, bw[3] = {0, 0, 0};
    std::int32_t best = -1;
    double near_d2 = 1e300, near_g = 0, near_w[3] = {0, 0, 0};
    std::int32_t nearest = -1;
    bool in_front = false;  // in front of some face plane: outside the convex body
    for (std::int32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
      const std::int32_t fc = cell_faces_[q];
      const double* n = &fn_[3 * fc];
      const double* a = x + 3 * faces_[3 * fc];
      const double* b = x + 3 * faces_[3 * fc + 1];
      const double* c = x + 3 * faces_[3 * fc + 2];
      double g = (p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2];
      in_front = in_front || g > 0;
      if (g > tol || g < -depth) continue;
      double w[3];
      const double d2 = closest_point_weights(p, a, b, c, w);
      if (d2 < near_d2) {
        near_d2 = d2;
        near_g = g;
        nearest = fc;
        for (int k = 0; k < 3; ++k) near_w[k] = w[k];
      }
      if (g <= best_g) continue;
      // Barycentric coordinates of the projection onto the plane.
      double e0[3], e1[3], r[3];
      for (int i = 0; i < 3; ++i) {
        e0[i] = b[i] - a[i];
        e1[i] = c[i] - a[i];
        r[i] = p[i] - g * n[i] - a[i];
      }
      double wp[3];
      if (!projection_weights(e0, e1, r, wp)) continue;
      const double w0 = wp[0], w1 = wp[1], w2 = wp[2];
      const double eps = -1e-3;
      if (w0 < eps || w1 < eps || w2 < eps) continue;
      best_g = g;
      best = fc;
      bw[0] = w0;
      bw[1] = w1;
      bw[2] = w2;
    }
    if (best < 0 && nearest >= 0 && !in_front) {
      best = nearest;
      best_g = near_g;
      for (int k = 0; k < 3; ++k) bw[k] = near_w[k];
    }
    double* fsi = fs + 3 * s;
    if (best < 0 || best_g >= 0) {
      fsi[0] = fsi[1] = fsi[2] = 0.0;
      continue;
    }
    const double* n = &fn_[3 * best];
    const double pen = -best_g, k = k_[s];
    const double Fn = k * pen;
    double F[3] = {Fn * n[0], Fn * n[1], Fn * n[2]};
    if (mu > 0) {
      // Coulomb friction: incremental tangential spring against the relative slip, capped.
      double vr[3];
      for (int i = 0; i < 3; ++i) {
        double vf = 0;
        for (int c = 0; c < 3; ++c) vf += bw[c] * v[3 * faces_[3 * best + c] + i];
        vr[i] = v[3 * node + i] - vf;
      }
      const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
      friction_work += coulomb_friction(fsi, n, vr, vn, k, dt, mu * Fn);
      for (int i = 0; i < 3; ++i) F[i] += fsi[i];
    } else {
      fsi[0] = fsi[1] = fsi[2] = 0.0;
    }
    hit_face_[s] = best;
    for (int i = 0; i < 3; ++i) {
      hit_force_[3 * s + i] = F[i];
      hit_w_[3 * s + i] = bw[i];
      f[3 * node + i] += F[i];
    }
    energy += 0.5 * Fn * pen;
    max_pen = std::max(max_pen, pen);
    ++active;
  }
  // Reactions on the projectile's face nodes: gathered serially (few contacts, shared nodes).
  for (std::int64_t s = 0; s < ns; ++s) {
    const std::int32_t fc = hit_face_[s];
    if (fc < 0) continue;
    for (int c = 0; c < 3; ++c) {
      const std::int32_t nd = faces_[3 * fc + c];
      for (int i = 0; i < 3; ++i) f[3 * nd + i] -= hit_w_[3 * s + c] * hit_force_[3 * s + i];
    }
  }
  energy_ = energy;
  active_ = active;
  max_pen_ = max_pen;
  return friction_work;
}

void ProjectileContact::setup_ogive(const OgiveDistance& body, double tip_z, std::int32_t ref_node,
                                    double ref_z, const std::vector<std::int32_t>& slaves,
                                    const std::vector<double>& stiffness, const ContactParams& p) {
  setup({}, slaves, stiffness, p);
  ogive_ = true;
  body_ = body;
  tip_z_ = tip_z;
  ref_node_ = ref_node;
  ref_z_ = ref_z;
  eps_axis_ = 0.01 * body_.a;
  candidates_.clear();
  list_valid_ = false;
}

double ProjectileContact::apply_ogive(const double* x0, const double* u, const double* v, double dt,
                                      double* f, double* fs, double drift) {
  if (slaves_.empty()) return 0.0;
  // The rigid body's translation along z (quarter symmetry leaves it no other motion).
  const double w = x0[3 * ref_node_ + 2] + u[3 * ref_node_ + 2] - ref_z_;
  const double tip = tip_z_ + w, top = tip + body_.L;
  const double rmax = body_.a + p_.tolerance;
  const double vp[3] = {v[3 * ref_node_], v[3 * ref_node_ + 1], v[3 * ref_node_ + 2]};
  const double mu = p_.friction, beta = p_.beta;
  // The candidates (a Verlet list): the slave nodes within the margin M of the body's bounding
  // cylinder when the list was built. A node moves by at most `drift` (per component, summed
  // over the steps) and the body by |w - w0|, so a node off the list stays outside the
  // cylinder while sqrt(3) (drift - drift0) + |w - w0| < M: the list then holds every node the
  // broad phase below can accept, and the forces are those of a test of every node every step.
  const double M = kListMargin * body_.a;
  if (drift < 0 || !list_valid_ || !(std::sqrt(3.0) * (drift - list_drift_) + std::fabs(w - list_w_) < M)) {
    candidates_.clear();
    const double rl = rmax + M;
    for (std::size_t s = 0; s < slaves_.size(); ++s) {
      const std::int32_t node = slaves_[s];
      const double px = x0[3 * node] + u[3 * node], py = x0[3 * node + 1] + u[3 * node + 1];
      const double pz = x0[3 * node + 2] + u[3 * node + 2];
      if (pz < tip - p_.tolerance - M || pz > top + p_.tolerance + M || px * px + py * py > rl * rl) {
        hit_face_[s] = -1;  // as the broad phase would have it on every step until the next build
        fs[3 * s] = fs[3 * s + 1] = fs[3 * s + 2] = 0.0;
      } else {
        candidates_.push_back(static_cast<std::int32_t>(s));
      }
    }
    list_drift_ = drift;
    list_w_ = w;
    list_valid_ = true;
    ++list_builds_;
  }
  // One thread, in the slaves' order: the reaction on the body is then the same sum at any
  // thread count (the few hundred candidates cost little).
  double friction_work = 0, damp_work = 0, max_pen = 0, R[3] = {0, 0, 0}, energy = 0;
  std::int64_t active = 0;
  for (const std::int32_t s : candidates_) {
    const std::int32_t node = slaves_[s];
    const double px = x0[3 * node] + u[3 * node], py = x0[3 * node + 1] + u[3 * node + 1];
    const double pz = x0[3 * node + 2] + u[3 * node + 2];
    hit_face_[s] = -1;
    double* fsi = fs + 3 * s;
    // Broad phase: the body's bounding cylinder.
    const double r2 = px * px + py * py;
    if (pz < tip - p_.tolerance || pz > top + p_.tolerance || r2 > rmax * rmax) {
      fsi[0] = fsi[1] = fsi[2] = 0.0;
      continue;
    }
    // The distance from the axis, rounded off within eps of it: the tip is a conical point,
    // and the exact r = |(x, y)| makes the contact potential 1/2 k g^2 infinitely stiff
    // across the axis (its Hessian grows as 1/r), which the explicit step cannot follow
    // (a node on the axis gains energy). sqrt(r^2 + eps^2) - eps is smooth there, and its
    // gradient (x, y) / sqrt(r^2 + eps^2) keeps the force the potential's gradient.
    const double eps = eps_axis_, re = std::sqrt(r2 + eps * eps);
    const double r = re - eps;
    double nr, nz;
    const double g = body_(r, pz - tip, nr, nz);
    if (g >= 0) {
      fsi[0] = fsi[1] = fsi[2] = 0.0;
      continue;
    }
    const double ex = px / re, ey = py / re;
    const double n[3] = {nr * ex, nr * ey, nz};
    const double pen = -g, k = k_[s];
    double vr[3];
    for (int i = 0; i < 3; ++i) vr[i] = v[3 * node + i] - vp[i];
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    // The contact spring is damped like every spring of the model (Eq. 18: beta k times the
    // relative velocity); the total never pulls (a contact carries no tension).
    const double Fd = std::max(-k * pen, -(p_.node_beta.empty() ? beta : p_.node_beta[s]) * k * vn);
    const double Fn = k * pen + Fd;
    damp_work -= Fd * vn * dt;
    double F[3] = {Fn * n[0], Fn * n[1], Fn * n[2]};
    if (mu > 0) {
      // Coulomb friction: incremental tangential spring against the relative slip, capped.
      friction_work += coulomb_friction(fsi, n, vr, vn, k, dt, mu * Fn);
      for (int i = 0; i < 3; ++i) F[i] += fsi[i];
    } else {
      fsi[0] = fsi[1] = fsi[2] = 0.0;
    }
    hit_face_[s] = 0;
    for (int i = 0; i < 3; ++i) {
      hit_force_[3 * s + i] = F[i];
      f[3 * node + i] += F[i];
      R[i] += F[i];
    }

    energy += 0.5 * k * pen * pen;
    max_pen = std::max(max_pen, pen);
    ++active;
  }
  for (int i = 0; i < 3; ++i) f[3 * ref_node_ + i] -= R[i];
  energy_ = energy;
  active_ = active;
  max_pen_ = max_pen;
  damping_work_ = damp_work;
  return friction_work;
}

}  // namespace cdem
