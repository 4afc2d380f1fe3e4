#include "contact/block_contact.hpp"

#include <omp.h>

#include <chrono>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "contact/coulomb.hpp"
#include "contact/triangle.hpp"
#include "core/error.hpp"
#include "model/model.hpp"

namespace cdem {

namespace {

constexpr double kSqrt3 = 1.7320508075688772;

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline void node_x(const double* x0, const double* u, std::int32_t n, double p[3]) {
  for (int i = 0; i < 3; ++i) p[i] = x0[3 * n + i] + u[3 * n + i];
}

inline double dist2(const double* a, const double* b) {
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return d0 * d0 + d1 * d1 + d2 * d2;
}

}  // namespace

void BlockContact::setup(const Model& m, const std::vector<double>& vol, const BlockContactParams& p) {
  p_ = p;
  nce_ = m.num_concrete_elems;
  nvs_ = m.num_vs();
  const std::size_t nf = 4 * nce_, ncn = m.num_concrete_nodes;
  require(p.tolerance > 0, "block contact: the search tolerance must be positive");
  face_nodes_.resize(3 * nf);
  face_vs_.assign(nf, -1);
  std::vector<double> k_face(nf, 0.0);  // per face: the normal stiffness of its contact spring
  vs_faces_.assign(2 * nvs_, -1);
  const double M = m.concrete.p_modulus();
  shear_ratio_ = m.concrete.shear() / M;
  std::vector<double> ext(nf), area_(nf);
  double glo[3] = {1e300, 1e300, 1e300}, ghi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t e = 0; e < nce_; ++e)
    for (int q = 0; q < 4; ++q) {
      std::int32_t nd[3] = {static_cast<std::int32_t>(4 * e + (q + 1) % 4),
                            static_cast<std::int32_t>(4 * e + (q + 2) % 4),
                            static_cast<std::int32_t>(4 * e + (q + 3) % 4)};
      const double* a = &m.x0[3 * nd[0]];
      const double* b = &m.x0[3 * nd[1]];
      const double* c = &m.x0[3 * nd[2]];
      const double* o = &m.x0[3 * (4 * e + q)];
      double e1[3], e2[3], d[3];
      for (int i = 0; i < 3; ++i) {
        e1[i] = b[i] - a[i];
        e2[i] = c[i] - a[i];
        d[i] = o[i] - a[i];
      }
      const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      if (n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0) std::swap(nd[1], nd[2]);  // outward: away from node q
      const std::size_t f = 4 * e + q;
      for (int k = 0; k < 3; ++k) face_nodes_[3 * f + k] = nd[k];
      const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      // A free face's spring as a virtual surface's would be (semi_spring.hpp, spring_stiffness):
      // f (K + 4G/3) / h A / 3 with h = 3 V / A the block's height over the face.
      k_face[f] = p.spring_factor * M * area * area / (9.0 * vol[e]);
      double lo = 0, hi = 0, mx = 0;
      for (int i = 0; i < 3; ++i) {
        lo = std::min({a[i], b[i], c[i]});
        hi = std::max({a[i], b[i], c[i]});
        mx = std::max(mx, hi - lo);
        glo[i] = std::min(glo[i], lo);
        ghi[i] = std::max(ghi[i], hi);
      }
      ext[f] = mx;
      area_[f] = area;
    }
  auto local_face = [&](const std::int32_t* nodes, int stride, std::int32_t e) {
    int sum = 0;
    for (int k = 0; k < 3; ++k) sum += nodes[stride * k] - 4 * e;
    return static_cast<std::size_t>(4 * e + (6 - sum));
  };
  for (std::size_t s = 0; s < nvs_; ++s)
    for (int side = 0; side < 2; ++side) {
      const std::int32_t e = m.vs_elems[2 * s + side];
      const std::size_t f = local_face(&m.vs_nodes[6 * s + side], 2, e);
      face_vs_[f] = static_cast<std::int32_t>(s);
      vs_faces_[2 * s + side] = static_cast<std::int32_t>(f);
      k_face[f] = m.vs_kn[s];  // the pair's own stiffness: a crack face meets what it met bonded
    }
  for (std::size_t sf = 0; sf < m.num_sym(); ++sf) {
    const std::int32_t e = m.sym_nodes[3 * sf] / 4;
    face_vs_[local_face(&m.sym_nodes[3 * sf], 1, e)] = -2;
  }
  // Each face pair in contact is seen from both sides (the nodes of each against the faces of the
  // other): half the pair's stiffness on each side gives the pair's in all.
  for (double& k : k_face) k *= 0.5;
  // One stiffness per target block, the mean of its faces': the penetration of a convex block
  // (the depth below its nearest real face) is continuous as the nearest face changes, and so is
  // 1/2 k pen^2.
  k_block_.resize(nce_);
  for (std::size_t e = 0; e < nce_; ++e)
    k_block_[e] = 0.25 * (k_face[4 * e] + k_face[4 * e + 1] + k_face[4 * e + 2] + k_face[4 * e + 3]);

  // Vertices and their copies; the pairs of every node.
  node_vertex_.assign(m.node_orig.begin(), m.node_orig.begin() + static_cast<std::ptrdiff_t>(ncn));
  const std::int32_t nvert = ncn ? *std::max_element(node_vertex_.begin(), node_vertex_.end()) + 1 : 0;
  vtx_start_.assign(nvert + 1, 0);
  for (auto v : node_vertex_) ++vtx_start_[v + 1];
  for (std::int32_t v = 0; v < nvert; ++v) vtx_start_[v + 1] += vtx_start_[v];
  vtx_nodes_.resize(ncn);
  {
    std::vector<std::int32_t> at(vtx_start_.begin(), vtx_start_.end() - 1);
    for (std::size_t i = 0; i < ncn; ++i) vtx_nodes_[at[node_vertex_[i]]++] = static_cast<std::int32_t>(i);
  }
  node_vs_.assign(3 * ncn, -1);
  for (std::size_t s = 0; s < nvs_; ++s)
    for (int k = 0; k < 3; ++k)
      for (int side = 0; side < 2; ++side) {
        const std::int32_t nd = m.vs_nodes[6 * s + 2 * k + side];
        for (int j = 0; j < 3; ++j)
          if (node_vs_[3 * nd + j] < 0) {
            node_vs_[3 * nd + j] = static_cast<std::int32_t>(s << 2 | k);
            break;
          }
      }
  // The corner radius: the distance at which a broken pair lets go of its partner (0.2 sqrt(A),
  // semi_spring.hpp), for the median face; at least the search tolerance.
  std::nth_element(area_.begin(), area_.begin() + static_cast<std::ptrdiff_t>(nf / 2), area_.end());
  radius_ = nf ? std::max(p.tolerance, 0.2 * std::sqrt(area_[nf / 2])) : p.tolerance;
  margin_ = 5.0 * p.tolerance;
  pmargin_ = 2.0 * p.tolerance;
  fmargin_ = 10.0 * p.tolerance;
  depth_ = 2.0 * p.tolerance;
  vs_real_.assign(nvs_, 0);
  br_seen_.assign(3 * nvs_, 0);

  // The grid: cells of half the median face extent over the target (nodes beyond it fall into
  // the edge cells), at most 2 million.
  if (nf == 0) return;
  std::nth_element(ext.begin(), ext.begin() + static_cast<std::ptrdiff_t>(nf / 2), ext.end());
  cell_ = std::max(0.5 * ext[nf / 2], 1e-6);
  for (;;) {
    double cells = 1;
    for (int i = 0; i < 3; ++i) {
      lo_[i] = glo[i];
      dims_[i] = std::max(1, static_cast<int>((ghi[i] - glo[i]) / cell_) + 1);
      cells *= dims_[i];
    }
    if (cells <= 2e6) break;
    cell_ *= 1.25;
  }
  cell_start_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
  fcell_start_.assign(cell_start_.size(), 0);
  face_box_.assign(6 * nf, 0.0);
  was_alive_.assign(nce_, 1);
}

BlockContact::Stats BlockContact::stats() const {
  Stats s;
  s.max_pen = max_pen_run_;
  s.build_s = build_s_;
  s.narrow_s = narrow_s_;
  s.forces_s = forces_s_;
  s.max_active = max_active_run_;
  s.builds = builds_;
  s.steps = steps_;
  s.full_build_s = full_build_s_;
  s.mean_verlet = steps_ ? verlet_sum_ / static_cast<double>(steps_) : 0.0;
  s.mean_particle = steps_ ? particle_sum_ / static_cast<double>(steps_) : 0.0;
  return s;
}

bool BlockContact::face_plane(const double* x0, const double* u, std::int32_t face, const double* p, double n[3],
                              double& g) const {
  const std::int32_t* fn = &face_nodes_[3 * face];
  double a[3], e0[3], e1[3];
  node_x(x0, u, fn[0], a);
  for (int i = 0; i < 3; ++i) {
    e0[i] = x0[3 * fn[1] + i] + u[3 * fn[1] + i] - a[i];
    e1[i] = x0[3 * fn[2] + i] + u[3 * fn[2] + i] - a[i];
  }
  n[0] = e0[1] * e1[2] - e0[2] * e1[1];
  n[1] = e0[2] * e1[0] - e0[0] * e1[2];
  n[2] = e0[0] * e1[1] - e0[1] * e1[0];
  const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(nn > 0)) return false;
  for (int i = 0; i < 3; ++i) n[i] /= nn;
  g = (p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2];
  return true;
}

bool BlockContact::face_real(std::int32_t face, const std::uint8_t* br, const std::uint8_t* alive) const {
  if (!alive[face / 4]) return false;
  const std::int32_t s = face_vs_[face];
  if (s == -1) return true;
  if (s < 0) return false;
  return (br[3 * s] | br[3 * s + 1] | br[3 * s + 2]) != 0;
}

void BlockContact::build(const double* x0, const double* u, const std::uint8_t* br, const std::uint8_t* alive,
                         double drift_live) {
  // Items: the live copies of each vertex as one box, or, where they have spread beyond a
  // quarter cell, each live copy on its own. Binned by the cell of the box's centre (a counting
  // sort). The particles (the nodes of eroded blocks) are not items: they move fast and meet the
  // faces through the face grid every step.
  const std::int32_t nvert = static_cast<std::int32_t>(vtx_start_.size()) - 1;
  const std::size_t nc = cell_start_.size() - 1;
  const double h_max = 0.25 * cell_;
  items_.clear();
  item_box_.clear();
  for (std::int32_t v = 0; v < nvert; ++v) {
    double b[6] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    int live = 0;
    for (std::int32_t q = vtx_start_[v]; q < vtx_start_[v + 1]; ++q) {
      const std::int32_t nd = vtx_nodes_[q];
      if (!alive[nd / 4]) continue;
      ++live;
      double p[3];
      node_x(x0, u, nd, p);
      for (int i = 0; i < 3; ++i) {
        b[i] = std::min(b[i], p[i]);
        b[3 + i] = std::max(b[3 + i], p[i]);
      }
    }
    if (!live) continue;
    if (std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]}) <= 2.0 * h_max) {
      items_.push_back(v);
      item_box_.insert(item_box_.end(), b, b + 6);
      continue;
    }
    for (std::int32_t q = vtx_start_[v]; q < vtx_start_[v + 1]; ++q) {
      const std::int32_t nd = vtx_nodes_[q];
      if (!alive[nd / 4]) continue;
      double p[3];
      node_x(x0, u, nd, p);
      items_.push_back(-1 - nd);
      item_box_.insert(item_box_.end(), {p[0], p[1], p[2], p[0], p[1], p[2]});
    }
  }
  const std::size_t ni = items_.size();
  item_cell_.resize(ni);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t k = 0; k < ni; ++k) {
    item_cell_[k] = cell_of(&item_box_[6 * k], &item_box_[6 * k + 3]);
    ++cell_start_[item_cell_[k] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(ni);
  {
    std::vector<std::int32_t> at(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < ni; ++k) cell_items_[at[item_cell_[k]]++] = static_cast<std::int32_t>(k);
  }
  // The list: every real face against the live copies near it of the vertices that are not its
  // corners; the face grid: every real face in the cells its box (padded for the particles'
  // search) overlaps.
  list_.clear();
  for (std::size_t f = 0; f < face_vs_.size(); ++f)
    if (face_real(static_cast<std::int32_t>(f), br, alive)) {
      query_face(static_cast<std::int32_t>(f), x0, u, depth_ + margin_);
    }
  build_drift_ = drift_live;
  valid_ = true;
  ++builds_;
}

void BlockContact::build_face_grid(const double* x0, const double* u, const std::uint8_t* br,
                                   const std::uint8_t* alive, double drift_live) {
  // The real faces in every cell that their box, padded for the particles' search, overlaps;
  // their boxes now. Valid while no live node has moved by M_f / 2 since.
  real_faces_.clear();
  for (std::size_t f = 0; f < face_vs_.size(); ++f)
    if (face_real(static_cast<std::int32_t>(f), br, alive)) real_faces_.push_back(static_cast<std::int32_t>(f));
  extra_faces_.clear();
  const std::size_t nc = cell_start_.size() - 1;
  std::fill(fcell_start_.begin(), fcell_start_.end(), 0);
  fcell_faces_.clear();
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t c = 0; c < nc; ++c) fcell_start_[c + 1] += fcell_start_[c];
      fcell_faces_.resize(fcell_start_[nc]);
      fcell_fill_.assign(fcell_start_.begin(), fcell_start_.end() - 1);
    }
    for (const std::int32_t f : real_faces_) {
      int c0[3], c1[3];
      face_cells(f, x0, u, depth_ + fmargin_ + pmargin_, c0, c1);
      for (int kz = c0[2]; kz <= c1[2]; ++kz)
        for (int ky = c0[1]; ky <= c1[1]; ++ky)
          for (int kx = c0[0]; kx <= c1[0]; ++kx) {
            const std::size_t cell = (static_cast<std::size_t>(kz) * dims_[1] + ky) * dims_[0] + kx;
            if (pass == 0)
              ++fcell_start_[cell + 1];
            else
              fcell_faces_[fcell_fill_[cell]++] = f;
          }
    }
  }
  for (const std::int32_t f : real_faces_) store_face_box(f, x0, u);
  std::fill(part_valid_.begin(), part_valid_.end(), 0);
  fgrid_drift_ = drift_live;
  fgrid_valid_ = true;
}

void BlockContact::store_face_box(std::int32_t face, const double* x0, const double* u) {
  const std::int32_t* fn = &face_nodes_[3 * face];
  double P[3][3];
  for (int k = 0; k < 3; ++k) node_x(x0, u, fn[k], P[k]);
  double* b = &face_box_[6 * static_cast<std::size_t>(face)];
  for (int i = 0; i < 3; ++i) {
    b[i] = std::min({P[0][i], P[1][i], P[2][i]});
    b[3 + i] = std::max({P[0][i], P[1][i], P[2][i]});
  }
}

std::int32_t BlockContact::cell_of(const double* lo, const double* hi) const {
  int ijk[3];
  for (int i = 0; i < 3; ++i) {
    const double c = 0.5 * (lo[i] + hi[i]);
    ijk[i] = std::clamp(static_cast<int>(std::floor((c - lo_[i]) / cell_)), 0, dims_[i] - 1);
  }
  return (ijk[2] * dims_[1] + ijk[1]) * dims_[0] + ijk[0];
}

void BlockContact::face_cells(std::int32_t face, const double* x0, const double* u, double pad, int c0[3],
                              int c1[3]) const {
  const std::int32_t* fn = &face_nodes_[3 * face];
  double P[3][3];
  for (int k = 0; k < 3; ++k) node_x(x0, u, fn[k], P[k]);
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min({P[0][i], P[1][i], P[2][i]}) - pad, hi = std::max({P[0][i], P[1][i], P[2][i]}) + pad;
    c0[i] = std::clamp(static_cast<int>(std::floor((lo - lo_[i]) / cell_)), 0, dims_[i] - 1);
    c1[i] = std::clamp(static_cast<int>(std::floor((hi - lo_[i]) / cell_)), 0, dims_[i] - 1);
  }
}

bool BlockContact::at_corner(std::int32_t node, std::int32_t face) const {
  const std::int32_t v = node_vertex_[node];
  const std::int32_t* fn = &face_nodes_[3 * face];
  return node_vertex_[fn[0]] == v || node_vertex_[fn[1]] == v || node_vertex_[fn[2]] == v;
}

void BlockContact::query_face(std::int32_t face, const double* x0, const double* u, double pad) {
  const std::int32_t* fn = &face_nodes_[3 * face];
  double P[3][3];
  for (int k = 0; k < 3; ++k) node_x(x0, u, fn[k], P[k]);
  double lo[3], hi[3];
  int c0[3], c1[3];
  const double h = 0.25 * cell_;  // the largest half-size of an item's box
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min({P[0][i], P[1][i], P[2][i]}) - pad;
    hi[i] = std::max({P[0][i], P[1][i], P[2][i]}) + pad;
    c0[i] = std::clamp(static_cast<int>(std::floor((lo[i] - h - lo_[i]) / cell_)), 0, dims_[i] - 1);
    c1[i] = std::clamp(static_cast<int>(std::floor((hi[i] + h - lo_[i]) / cell_)), 0, dims_[i] - 1);
  }
  const std::int32_t fv[3] = {node_vertex_[fn[0]], node_vertex_[fn[1]], node_vertex_[fn[2]]};
  const std::int32_t fe = face / 4, s = face_vs_[face];
  // Besides the box, the distance from the face's plane. Until the next build the node and the
  // face's nodes move by less than M / 2 each, so the plane turns by less than M / h (h the
  // face's smallest altitude) and a point of the box, within L of the face's first node, sees
  // its distance change by less than b = M (1 + L / h): a node more than b in front of the plane
  // or depth + b behind it cannot come within reach.
  double n[3] = {0, 0, 0}, reach = 0;
  bool plane_test = false;
  {
    double e0[3], e1[3];
    for (int i = 0; i < 3; ++i) {
      e0[i] = P[1][i] - P[0][i];
      e1[i] = P[2][i] - P[0][i];
    }
    n[0] = e0[1] * e1[2] - e0[2] * e1[1];
    n[1] = e0[2] * e1[0] - e0[0] * e1[2];
    n[2] = e0[0] * e1[1] - e0[1] * e1[0];
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double lmax = 0;
    for (int k = 0; k < 3; ++k) lmax = std::max(lmax, std::sqrt(dist2(P[k], P[(k + 1) % 3])));
    const double h = nn > 0 ? nn / lmax : 0.0;  // twice the area over the longest edge
    if (h > 0) {
      plane_test = true;
      for (int i = 0; i < 3; ++i) n[i] /= nn;
      const double L = kSqrt3 * (lmax + pad);
      reach = margin_ * (1.0 + L / h);
    }
  }
  const double front = reach, back = -(depth_ + reach);
  auto take = [&](std::int32_t node) {
    if (node / 4 == fe) return;  // a block does not meet itself
    double p[3];
    node_x(x0, u, node, p);
    if (p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1] || p[2] < lo[2] || p[2] > hi[2]) return;
    if (plane_test) {
      const double g = (p[0] - P[0][0]) * n[0] + (p[1] - P[0][1]) * n[1] + (p[2] - P[0][2]) * n[2];
      if (g > front || g < back) return;
    }
    list_.push_back(Entry{node, face, -1, pair_across(node, s)});
  };
  for (int kz = c0[2]; kz <= c1[2]; ++kz)
    for (int ky = c0[1]; ky <= c1[1]; ++ky)
      for (int kx = c0[0]; kx <= c1[0]; ++kx) {
        const std::size_t cell = (static_cast<std::size_t>(kz) * dims_[1] + ky) * dims_[0] + kx;
        for (std::int32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
          const std::int32_t k = cell_items_[q];
          const std::int32_t it = items_[k];
          // The copies of a corner of the face meet it through the corner lists (vertex_pairs).
          const std::int32_t v = it >= 0 ? it : node_vertex_[-1 - it];
          if (v == fv[0] || v == fv[1] || v == fv[2]) continue;
          const double* b = &item_box_[6 * static_cast<std::size_t>(k)];
          if (b[3] < lo[0] || b[0] > hi[0] || b[4] < lo[1] || b[1] > hi[1] || b[5] < lo[2] || b[2] > hi[2]) continue;
          if (it < 0) {
            take(-1 - it);
            continue;
          }
          for (std::int32_t c = vtx_start_[v]; c < vtx_start_[v + 1]; ++c) take(vtx_nodes_[c]);
        }
      }
}

std::int32_t BlockContact::pair_across(std::int32_t node, std::int32_t s) const {
  if (s < 0) return -1;
  for (int j = 0; j < 3; ++j) {
    const std::int32_t code = node_vs_[3 * node + j];
    if (code >= 0 && (code >> 2) == s) return 3 * s + (code & 3);
  }
  return -1;
}

BlockContact::Entry BlockContact::particle_entry(std::int32_t node, std::int32_t face) const {
  Entry en{node, face, -1, pair_across(node, face_vs_[face])};
  const std::int32_t* fn = &face_nodes_[3 * face];
  for (int k = 0; k < 3; ++k)
    if (node_vertex_[fn[k]] == node_vertex_[node]) en.corner = fn[k];
  return en;
}

void BlockContact::narrow(const Entry& en, const double* x0, const double* u, const std::uint8_t* br,
                          const std::uint8_t* alive, double rv2, double depth, std::vector<Hit>& out) const {
  if (!face_real(en.face, br, alive)) return;
  if (en.pair >= 0 && br[en.pair] <= 1) return;  // the pair's own law while it is paired
  double p[3];
  node_x(x0, u, en.node, p);
  if (en.corner >= 0) {  // at the node's own vertex: only from R_v away from the face's copy
    double c[3];
    node_x(x0, u, en.corner, c);
    if (dist2(p, c) < rv2) return;
  }
  // The node has crossed the face's plane (by less than the depth limit) with its projection,
  // the interpolation node, inside the face. It must also be behind the block's other real
  // faces, and the face must be the least deep of them: a node in front of another real face
  // of the block is outside the block on that side (across a crack, near an edge), not in it.
  // Its other faces that are bonded (intact virtual surfaces) do not count: behind the face
  // but in front of such a face, the node is inside the bonded neighbour, under the same real
  // surface.
  const std::int32_t blk = en.face / 4, qf = en.face % 4;
  double n[3], g = 0;
  if (!face_plane(x0, u, en.face, p, n, g) || !(g < 0) || g < -depth) return;
  const std::int32_t* fn = &face_nodes_[3 * en.face];
  double a[3], e0[3], e1[3], r[3];
  node_x(x0, u, fn[0], a);
  for (int i = 0; i < 3; ++i) {
    e0[i] = x0[3 * fn[1] + i] + u[3 * fn[1] + i] - a[i];
    e1[i] = x0[3 * fn[2] + i] + u[3 * fn[2] + i] - a[i];
    r[i] = p[i] - g * n[i] - a[i];
  }
  double w[3];
  if (!projection_weights(e0, e1, r, w) || w[0] < 0 || w[1] < 0 || w[2] < 0) return;
  for (int qq = 0; qq < 4; ++qq) {
    const std::int32_t fq = 4 * blk + qq;
    if (qq == qf || !face_real(fq, br, alive)) continue;
    double nq[3], gq;
    if (!face_plane(x0, u, fq, p, nq, gq)) continue;
    if (!(gq < 0) || gq > g || (gq == g && qq < qf)) return;
  }
  Hit h;
  h.en = en;
  h.h[0] = g;
  for (int i = 0; i < 3; ++i) h.h[1 + i] = n[i];
  for (int k = 0; k < 3; ++k) h.h[4 + k] = w[k];
  out.push_back(h);
}

double BlockContact::apply(const double* x0, const double* u, const double* v, const std::uint8_t* br,
                           const std::uint8_t* alive, double dt, double drift_live, double* f,
                           std::vector<std::int64_t>& keys, std::vector<double>& vals) {
  energy_ = damping_work_ = max_pen_ = 0;
  active_ = 0;
  if (face_nodes_.empty()) return 0.0;
  const double t0 = now_s();
  // Blocks eroded since the last step: their nodes are particles from now on.
  if (p_.particles)
    for (std::size_t e = 0; e < nce_; ++e)
      if (was_alive_[e] && !alive[e]) {
        was_alive_[e] = 0;
        for (int k = 0; k < 4; ++k) particles_.push_back(static_cast<std::int32_t>(4 * e + k));
      }
  // Faces that became real since the last step (a pair broke, a neighbour eroded). The flags are
  // compared with their copy of the last step 8 bytes at a time: most steps break no pair.
  new_real_.clear();
  const std::size_t nb = 3 * nvs_;
  for (std::size_t w0 = 0; w0 < nb; w0 += 8) {
    const std::size_t w1 = std::min(nb, w0 + 8);
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, br + w0, w1 - w0);
    std::memcpy(&b, &br_seen_[w0], w1 - w0);
    if (a == b) continue;
    std::memcpy(&br_seen_[w0], br + w0, w1 - w0);
    for (std::size_t s = w0 / 3; s < nvs_ && 3 * s < w1; ++s) {
      if (vs_real_[s] || !(br[3 * s] | br[3 * s + 1] | br[3 * s + 2])) continue;
      vs_real_[s] = 1;
      for (int side = 0; side < 2; ++side) {
        const std::int32_t fc = vs_faces_[2 * s + side];
        if (!alive[fc / 4]) continue;
        new_real_.push_back(fc);
        // For the particles' search: the face and its box now.
        extra_faces_.push_back(fc);
        store_face_box(fc, x0, u);
      }
    }
  }
  // The list holds every pair of a live node and a real face within reach while no live node can
  // have moved by M / (2 sqrt 3) along an axis since the build (a pair's distance then changes by
  // less than M).
  if (!valid_ || !(2.0 * kSqrt3 * (drift_live - build_drift_) < margin_)) {
    const double tb = now_s();
    build(x0, u, br, alive, drift_live);
    full_build_s_ += now_s() - tb;
  } else {
    // The new real faces against the items of the last build, which have moved by less than M / 2
    // since (hence the wider pad).
    for (const std::int32_t fc : new_real_) query_face(fc, x0, u, depth_ + 2.0 * margin_);
  }
  const double t1 = now_s();
  if (!particles_.empty() &&
      (!fgrid_valid_ || !(2.0 * kSqrt3 * (drift_live - fgrid_drift_) < fmargin_) ||
       extra_faces_.size() * particles_.size() > 65536))
    build_face_grid(x0, u, br, alive, drift_live);
  if (part_faces_.size() < particles_.size()) part_faces_.resize(particles_.size());
  part_anchor_.resize(3 * particles_.size(), 0.0);
  part_valid_.resize(particles_.size(), 0);
  const double rv2 = radius_ * radius_, depth = depth_;
  const double pad_p = depth_ + 0.5 * fmargin_ + pmargin_;
  const int nt = std::max(1, omp_get_max_threads());
  if (static_cast<int>(tl_.size()) < nt) tl_.resize(nt);
  const std::int64_t nl = static_cast<std::int64_t>(list_.size());
  const std::int64_t npart = static_cast<std::int64_t>(particles_.size());
  std::int64_t ncand = 0;
  // The narrow phase over the three lists; each thread keeps its hits (few), merged below.
#pragma omp parallel num_threads(nt) reduction(+ : ncand)
  {
    std::vector<Hit>& mine = tl_[omp_get_thread_num()];
    mine.clear();
    // (1) The Verlet list: live nodes against the real faces not at their vertex.
#pragma omp for schedule(static) nowait
    for (std::int64_t q = 0; q < nl; ++q) {
      const Entry& en = list_[q];
      if (alive[en.node / 4]) narrow(en, x0, u, br, alive, rv2, depth, mine);  // a particle now: (3)
    }
    // (2) The particles: against the real faces near them (their lists, from the face grid, kept
    // while the particle has moved by less than M_p along every axis since its list was made)
    // and those added since the grid was made; at their own vertex once R_v from its copy there.
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < npart; ++k) {
      const std::int32_t nd = particles_[k];
      double p[3];
      node_x(x0, u, nd, p);
      double* an = &part_anchor_[3 * k];
      auto near = [&](std::int32_t fc) {
        const double* b = &face_box_[6 * static_cast<std::size_t>(fc)];
        return !(p[0] < b[0] - pad_p || p[0] > b[3] + pad_p || p[1] < b[1] - pad_p || p[1] > b[4] + pad_p ||
                 p[2] < b[2] - pad_p || p[2] > b[5] + pad_p);
      };
      if (!part_valid_[k] || std::fabs(p[0] - an[0]) >= pmargin_ || std::fabs(p[1] - an[1]) >= pmargin_ ||
          std::fabs(p[2] - an[2]) >= pmargin_) {
        part_valid_[k] = 1;
        for (int i = 0; i < 3; ++i) an[i] = p[i];
        auto& lst = part_faces_[k];
        lst.clear();
        const std::int32_t cell = cell_of(p, p);
        for (std::int32_t q = fcell_start_[cell]; q < fcell_start_[cell + 1]; ++q) {
          const std::int32_t fc = fcell_faces_[q];
          if (near(fc) && fc / 4 != nd / 4) lst.push_back(fc);
        }
      }
      for (const std::int32_t fc : part_faces_[k]) {
        narrow(particle_entry(nd, fc), x0, u, br, alive, rv2, depth, mine);
        ++ncand;
      }
      for (const std::int32_t fc : extra_faces_)
        if (near(fc) && fc / 4 != nd / 4) {
          narrow(particle_entry(nd, fc), x0, u, br, alive, rv2, depth, mine);
          ++ncand;
        }
    }
  }
  hits_.clear();
  for (int t = 0; t < nt; ++t) hits_.insert(hits_.end(), tl_[t].begin(), tl_[t].end());
  verlet_sum_ += static_cast<double>(nl);
  particle_sum_ += static_cast<double>(ncand);
  const double t2 = now_s();
  // The active contacts, one per (node, block), in that order: forces, friction and energies
  // summed in an order that no thread count or list history changes.
  std::sort(hits_.begin(), hits_.end(), [](const Hit& a, const Hit& b) {
    return a.en.node != b.en.node ? a.en.node < b.en.node : a.en.face < b.en.face;
  });
  // Each contact's state carried from the last step (keys ascending): its offset (the
  // penetration it started with, as it has since shrunk) and its friction force.
  new_keys_.clear();
  new_vals_.clear();
  std::size_t old = 0;
  const std::size_t nold = keys.size();
  const double beta = p_.beta, tan_phi = p_.tan_phi;
  double friction_work = 0;
  for (const Hit& hit : hits_) {
    const Entry& en = hit.en;
    const double* h = hit.h;
    const double n[3] = {h[1], h[2], h[3]}, w[3] = {h[4], h[5], h[6]};
    const std::int32_t* fn = &face_nodes_[3 * en.face];
    const std::int32_t blk = en.face / 4;
    const std::int64_t key = static_cast<std::int64_t>(en.node) << 32 | blk;
    while (old < nold && keys[old] < key) ++old;
    double offset, fsi[3] = {0, 0, 0};
    const double pen = -h[0];
    if (old < nold && keys[old] == key) {
      offset = vals[4 * old];
      for (int i = 0; i < 3; ++i) fsi[i] = vals[4 * old + 1 + i];
    } else {
      // A contact found already penetrated (its node came within reach of a face's corner, or
      // the face became real) pushes only against further penetration: a force that starts at
      // zero, with no jump in energy (LS-DYNA's "ignore initial penetration"). A node that
      // arrives from outside starts within one step's travel of the face.
      offset = pen;
    }
    offset = std::min(offset, pen);
    const double pe = pen - offset, k = k_block_[blk], kt = k * shear_ratio_;
    double vr[3];
    for (int i = 0; i < 3; ++i)
      vr[i] = v[3 * en.node + i] - (w[0] * v[3 * fn[0] + i] + w[1] * v[3 * fn[1] + i] + w[2] * v[3 * fn[2] + i]);
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    // Damped as the semi-springs are (Eq. 18); the total never pulls (no tension).
    const double Fd = std::max(-k * pe, -beta * k * vn);
    const double Fn = k * pe + Fd;
    damping_work_ -= Fd * vn * dt;
    friction_work += coulomb_friction(fsi, n, vr, vn, kt, dt, tan_phi * Fn);
    double F[3];
    for (int i = 0; i < 3; ++i) {
      F[i] = Fn * n[i] + fsi[i];
      f[3 * en.node + i] += F[i];
    }
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 3; ++i) f[3 * fn[c] + i] -= w[c] * F[i];
    energy_ += 0.5 * k * pe * pe + 0.5 * (fsi[0] * fsi[0] + fsi[1] * fsi[1] + fsi[2] * fsi[2]) / kt;
    max_pen_ = std::max(max_pen_, pen);
    ++active_;
    new_keys_.push_back(key);
    new_vals_.insert(new_vals_.end(), {offset, fsi[0], fsi[1], fsi[2]});
  }
  keys.swap(new_keys_);
  vals.swap(new_vals_);
  const double t3 = now_s();
  build_s_ += t1 - t0;
  narrow_s_ += t2 - t1;
  forces_s_ += t3 - t2;
  ++steps_;
  max_active_run_ = std::max(max_active_run_, active_);
  max_pen_run_ = std::max(max_pen_run_, max_pen_);
  return friction_work;
}

}  // namespace cdem
