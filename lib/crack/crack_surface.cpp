#include "crack/crack_surface.hpp"

#include <cmath>

namespace cdem::crack {

namespace {

void push_centroid(const CrackInput& in, const std::int32_t* nodes, CrackSurfaces& c,
                   double p[3][3]) {
  for (int k = 0; k < 3; ++k) {
    const std::int32_t m = nodes[k];
    c.nodes.push_back(m);
    for (int j = 0; j < 3; ++j) p[k][j] = in.mesh_nodes[3 * m + j];
  }
  for (int j = 0; j < 3; ++j) c.centroid.push_back((p[0][j] + p[1][j] + p[2][j]) / 3.0);
}

bool all_broken(const std::uint8_t* b) { return b[0] && b[1] && b[2]; }

// A face next to an eroded element is the tunnel's wall, not a crack (CrackInput::elem_alive).
bool next_to_eroded(const CrackInput& in, std::size_t f) {
  if (in.elem_alive.empty()) return false;
  return !in.elem_alive[in.vs_elems[2 * f]] || !in.elem_alive[in.vs_elems[2 * f + 1]];
}

}  // namespace

std::size_t CrackSurfaces::num_symmetry() const {
  std::size_t n = 0;
  for (auto s : sym) n += s >= 0;
  return n;
}

CrackSurfaces find_crack_surfaces(const CrackInput& in) {
  CrackSurfaces c;
  const std::size_t nvs = in.num_vs(), nsym = in.num_sym();
  std::size_t nc = 0;
  for (std::size_t f = 0; f < nvs; ++f) nc += all_broken(&in.spring_broken[3 * f]) && !next_to_eroded(in, f);
  for (std::size_t f = 0; f < nsym; ++f) nc += all_broken(&in.sym_broken[3 * f]);
  c.vs.reserve(nc);
  c.sym.reserve(nc);
  c.sym_axis.reserve(nc);
  c.nodes.reserve(3 * nc);
  c.area.reserve(nc);
  c.width.reserve(nc);
  c.opening.reserve(nc);
  c.centroid.reserve(3 * nc);
  c.normal.reserve(3 * nc);
  for (std::size_t f = 0; f < nvs; ++f) {
    // A face with a spring still holding is intact.
    if (!all_broken(&in.spring_broken[3 * f]) || next_to_eroded(in, f)) continue;
    const double* dn = &in.spring_dn[3 * f];
    const double* ds = &in.spring_ds[3 * f];
    c.vs.push_back(static_cast<std::int32_t>(f));
    c.sym.push_back(-1);
    c.sym_axis.push_back(-1);
    c.area.push_back(in.vs_area[f]);
    c.width.push_back(crack_width(dn, ds));
    c.opening.push_back((dn[0] + dn[1] + dn[2]) / 3.0);
    double p[3][3];
    push_centroid(in, &in.vs_orig_nodes[3 * f], c, p);
    if (!in.vs_normal.empty()) {
      for (int j = 0; j < 3; ++j) c.normal.push_back(in.vs_normal[3 * f + j]);
    } else {
      // No stored normal: the right-hand normal of the mesh face (its sign is arbitrary).
      double e1[3], e2[3];
      for (int j = 0; j < 3; ++j) e1[j] = p[1][j] - p[0][j], e2[j] = p[2][j] - p[0][j];
      double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                     e1[0] * e2[1] - e1[1] * e2[0]};
      double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int j = 0; j < 3; ++j) c.normal.push_back(l > 0 ? n[j] / l : 0.0);
    }
  }
  // Symmetry faces: the pair is (node, its mirror image), which opens normal to the plane only.
  for (std::size_t f = 0; f < nsym; ++f) {
    if (!all_broken(&in.sym_broken[3 * f])) continue;
    const double* dn = &in.sym_dn[3 * f];
    const std::int32_t axis = in.sym_axis[f];
    c.vs.push_back(-1);
    c.sym.push_back(static_cast<std::int32_t>(f));
    c.sym_axis.push_back(axis);
    c.area.push_back(in.sym_area[f]);
    c.width.push_back(symmetry_crack_width(dn));
    c.opening.push_back((dn[0] + dn[1] + dn[2]) / 3.0);
    double p[3][3];
    push_centroid(in, &in.sym_orig_nodes[3 * f], c, p);
    // The plane's normal, pointing the way a positive opening moves the quarter's node.
    for (int j = 0; j < 3; ++j) c.normal.push_back(j == axis ? 1.0 : 0.0);
  }
  return c;
}

}  // namespace cdem::crack
