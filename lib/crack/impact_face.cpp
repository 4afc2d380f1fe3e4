#include "crack/impact_face.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "mesh/tet_mesh.hpp"

namespace cdem::crack {

double default_z_tolerance(const CrackInput& in) {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  const std::size_t n = in.num_mesh_nodes();
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) {
      double x = in.mesh_nodes[3 * i + j];
      if (i == 0 || x < lo[j]) lo[j] = x;
      if (i == 0 || x > hi[j]) hi[j] = x;
    }
  double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  return 1e-9 * (ext > 0 ? ext : 1.0);
}

ImpactSegments impact_segments(const CrackInput& in, const CrackSurfaces& c, const MainCracks& m,
                               double z_tol) {
  auto on_face = [&](std::int32_t node) { return std::abs(in.mesh_nodes[3 * node + 2]) <= z_tol; };
  // (node a, node b, crack index) for every crack-surface edge on z = 0; sorted, duplicates
  // (an edge shared by several crack surfaces) merged.
  std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> e;
  for (std::size_t f = 0; f < c.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      std::int32_t a = c.nodes[3 * f + k], b = c.nodes[3 * f + (k + 1) % 3];
      if (!on_face(a) || !on_face(b)) continue;
      if (a > b) std::swap(a, b);
      e.emplace_back(a, b, static_cast<std::int32_t>(f));
    }
  std::sort(e.begin(), e.end());
  ImpactSegments s;
  for (std::size_t i = 0; i < e.size(); ++i) {
    auto [a, b, f] = e[i];
    if (i > 0 && std::get<0>(e[i - 1]) == a && std::get<1>(e[i - 1]) == b) {
      s.width.back() = std::max(s.width.back(), c.width[f]);
      if (c.sym_axis[f] >= 0) s.sym_axis.back() = c.sym_axis[f];
      continue;
    }
    s.xy.insert(s.xy.end(), {in.mesh_nodes[3 * a], in.mesh_nodes[3 * a + 1], in.mesh_nodes[3 * b],
                             in.mesh_nodes[3 * b + 1]});
    s.nodes.insert(s.nodes.end(), {a, b});
    s.width.push_back(c.width[f]);
    s.main_id.push_back(m.face_main[f]);
    s.sym_axis.push_back(c.sym_axis[f]);
  }
  return s;
}

namespace {

// Which block nodes belong to the target: those of target elements, when the model says so.
std::vector<std::uint8_t> target_block_nodes(const CrackInput& in) {
  std::vector<std::uint8_t> target(in.num_block_nodes(), 1);
  if (in.elem_part.empty()) return target;
  std::fill(target.begin(), target.end(), 0);
  // Nodes of eroded elements fly off as free particles: not part of the target's surface.
  for (std::size_t e = 0; e < in.elem_part.size(); ++e)
    if (in.elem_part[e] == static_cast<std::int32_t>(Part::Target) &&
        (in.elem_alive.empty() || in.elem_alive[e]))
      for (int k = 0; k < 4; ++k) target[in.elem_nodes[4 * e + k]] = 1;
  return target;
}

}  // namespace

std::vector<double> mesh_node_displacement(const CrackInput& in, std::vector<std::int32_t>* count_out) {
  const std::size_t nn = in.num_mesh_nodes(), nb = in.num_block_nodes();
  const std::vector<std::uint8_t> target = target_block_nodes(in);
  std::vector<double> u(3 * nn, 0.0);
  std::vector<std::int32_t> count(nn, 0);
  for (std::size_t b = 0; b < nb; ++b) {
    if (!target[b]) continue;
    std::int32_t m = in.node_orig[b];
    for (int j = 0; j < 3; ++j) u[3 * m + j] += in.node_u[3 * b + j];
    count[m] += 1;
  }
  for (std::size_t m = 0; m < nn; ++m)
    if (count[m] > 0)
      for (int j = 0; j < 3; ++j) u[3 * m + j] /= count[m];
  if (count_out) *count_out = std::move(count);
  return u;
}

Crater crater(const CrackInput& in) {
  const std::size_t nn = in.num_mesh_nodes(), nf = in.face_tag.size();
  std::vector<std::uint8_t> impacted(nn, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    bool target = in.face_part.empty() || in.face_part[f] == static_cast<std::int32_t>(Part::Target);
    if (in.face_tag[f] == static_cast<std::int32_t>(FaceTag::ImpactFace) && target)
      for (int k = 0; k < 3; ++k) impacted[in.mesh_faces[3 * f + k]] = 1;
  }
  std::vector<std::int32_t> count;
  const std::vector<double> u = mesh_node_displacement(in, &count);
  Crater c;
  for (std::size_t m = 0; m < nn; ++m) {
    if (!impacted[m] || count[m] == 0) continue;  // no target block node split from it
    c.node.push_back(static_cast<std::int32_t>(m));
    // Penetration is along -z: depth into the target is -u_z.
    c.xyd.insert(c.xyd.end(), {in.mesh_nodes[3 * m], in.mesh_nodes[3 * m + 1], -u[3 * m + 2]});
  }
  return c;
}

}  // namespace cdem::crack
