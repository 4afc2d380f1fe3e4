#include "core/morton.hpp"
#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "core/permute.hpp"
#include "interface/semi_spring.hpp"
#include "model/model.hpp"

namespace cdem {

void MaterialParams::validate(const std::string& name, bool plastic) const {
  require(density > 0, name + ": density must be positive (got " + std::to_string(density) + ")");
  require(E > 0, name + ": Young's modulus E must be positive (got " + std::to_string(E) + ")");
  require(nu > -1.0 && nu < 0.5, name + ": Poisson's ratio must lie in (-1, 0.5) (got " +
                                     std::to_string(nu) + ")");
  if (plastic) {
    require(cohesion >= 0, name + ": cohesion must not be negative");
    require(tension >= 0, name + ": tensile strength must not be negative");
    require(friction_deg >= 0 && friction_deg < 90, name + ": friction angle must lie in [0, 90) deg");
    require(dilation_deg >= 0 && dilation_deg <= friction_deg,
            name + ": dilation angle must lie in [0, friction angle]");
  }
}

namespace {

using Vec3 = std::array<double, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Local faces of a tetrahedron (node 0..3); the node opposite face k is k.
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

struct FaceKey {
  std::array<std::int32_t, 3> nodes;  // sorted mesh node ids
  std::int32_t elem;                  // model element
  std::int32_t local;                 // local face 0..3
  bool operator<(const FaceKey& o) const {
    return nodes != o.nodes ? nodes < o.nodes : elem < o.elem;
  }
};


// Virtual surfaces in the order of their first block, for locality in the spring loop.
void reorder_virtual_surfaces(Model& m) {
  const std::size_t n = m.num_vs();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return m.vs_elems[2 * a] < m.vs_elems[2 * b];
  });
  permute_rows(m.vs_nodes, order, 6);
  permute_rows(m.vs_orig_nodes, order, 3);
  permute_rows(m.vs_elems, order, 2);
  permute_rows(m.vs_area, order, 1);
  permute_rows(m.vs_normal, order, 3);
  permute_rows(m.vs_kn, order, 1);
  permute_rows(m.vs_ks, order, 1);
}

void morton_sort(const TetMesh& mesh, std::vector<std::int32_t>& tets) {
  if (tets.empty()) return;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  std::vector<std::array<double, 3>> c(tets.size());
  for (std::size_t i = 0; i < tets.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += mesh.nodes[3 * mesh.tets[4 * tets[i] + k] + d];
      c[i][d] = s / 4;
      lo[d] = std::min(lo[d], c[i][d]);
      hi[d] = std::max(hi[d], c[i][d]);
    }
  }
  std::vector<std::pair<std::uint64_t, std::int32_t>> key(tets.size());
  for (std::size_t i = 0; i < tets.size(); ++i) {
    std::uint64_t code = 0;
    for (int d = 0; d < 3; ++d) {
      double t = hi[d] > lo[d] ? (c[i][d] - lo[d]) / (hi[d] - lo[d]) : 0.0;
      code |= spread3(static_cast<std::uint64_t>(t * 2097151.0)) << d;
    }
    key[i] = {code, tets[i]};
  }
  std::sort(key.begin(), key.end());
  for (std::size_t i = 0; i < tets.size(); ++i) tets[i] = key[i].second;
}

}  // namespace

Model build_model(const TetMesh& mesh, const MaterialParams& concrete,
                  const MaterialParams& projectile, const ModelParams& params) {
  concrete.validate("concrete", true);
  projectile.validate("projectile", false);
  require(params.spring_factor > 0, "spring factor must be positive");
  require(params.velocity >= 0, "impact velocity must not be negative (it is along -z)");
  require(mesh.num_tets() > 0, "the mesh has no tetrahedra");

  Model m;
  m.mesh = mesh;
  m.concrete = concrete;
  m.projectile = projectile;
  m.params = params;

  const std::size_t nt = mesh.num_tets();
  std::vector<std::int32_t> conc, proj;
  for (std::size_t t = 0; t < nt; ++t)
    (mesh.tet_part[t] == static_cast<int>(Part::Projectile) ? proj : conc).push_back(static_cast<std::int32_t>(t));
  require(!conc.empty(), "the mesh has no target (concrete) tetrahedra");
  // Blocks in Morton (Z-curve) order of their centroids: neighbours in space are neighbours in
  // memory, so the element, spring and gather loops stream through the node arrays.
  morton_sort(mesh, conc);
  morton_sort(mesh, proj);

  // Bounding box, for a tolerance on the symmetry planes.
  double extent = 0;
  for (double c : mesh.nodes) extent = std::max(extent, std::abs(c));
  const double eps = 1e-9 * std::max(extent, 1e-12);

  auto add_node = [&](std::int32_t orig, bool concrete_node) {
    for (int i = 0; i < 3; ++i) m.x0.push_back(mesh.nodes[3 * orig + i]);
    m.node_orig.push_back(orig);
    m.mass.push_back(0.0);
    std::uint8_t f = 0;
    // Rollers hold the continuous projectile on the symmetry planes; the concrete's block nodes
    // there get symmetry semi-springs instead (see Model::sym_nodes).
    if (params.quarter && !concrete_node && std::abs(mesh.nodes[3 * orig + 0]) <= eps) f |= kFixX;
    if (params.quarter && !concrete_node && std::abs(mesh.nodes[3 * orig + 1]) <= eps) f |= kFixY;
    m.fix.push_back(f);
    return static_cast<std::int32_t>(m.mass.size() - 1);
  };
  auto node_pos = [&](std::int32_t orig) {
    return Vec3{mesh.nodes[3 * orig], mesh.nodes[3 * orig + 1], mesh.nodes[3 * orig + 2]};
  };

  // Concrete: every tetrahedron a block with its own four nodes (Sec. 3.1).
  for (auto t : conc) {
    double vol = tet_volume(mesh, t);
    require(vol > 0, "mesh tet " + std::to_string(t) + " has non-positive volume");
    for (int k = 0; k < 4; ++k) {
      std::int32_t id = add_node(mesh.tets[4 * t + k], true);
      m.mass[id] += concrete.density * vol / 4.0;
      m.elem_nodes.push_back(id);
    }
    m.elem_part.push_back(static_cast<std::int32_t>(Part::Target));
    m.elem_tet.push_back(t);
  }
  m.num_concrete_elems = conc.size();
  m.num_concrete_nodes = m.mass.size();

  // Projectile: one continuous block, nodes shared between its tetrahedra.
  std::vector<std::int32_t> proj_node(mesh.num_nodes(), -1);
  for (auto t : proj) {
    double vol = tet_volume(mesh, t);
    require(vol > 0, "mesh tet " + std::to_string(t) + " has non-positive volume");
    for (int k = 0; k < 4; ++k) {
      std::int32_t orig = mesh.tets[4 * t + k];
      if (proj_node[orig] < 0) proj_node[orig] = add_node(orig, false);
      m.mass[proj_node[orig]] += projectile.density * vol / 4.0;
      m.elem_nodes.push_back(proj_node[orig]);
    }
    m.elem_part.push_back(static_cast<std::int32_t>(Part::Projectile));
    m.elem_tet.push_back(t);
  }
  m.v0.assign(3 * m.num_nodes(), 0.0);
  for (std::size_t i = m.num_concrete_nodes; i < m.num_nodes(); ++i) m.v0[3 * i + 2] = -params.velocity;

  // Faces of every element, sorted by their mesh nodes: a face met twice in the concrete is a
  // virtual surface; a face met once in the projectile is one of its real surfaces.
  std::vector<FaceKey> faces;
  faces.reserve(4 * m.num_elems());
  for (std::size_t e = 0; e < m.num_elems(); ++e) {
    std::int32_t t = m.elem_tet[e];
    for (int f = 0; f < 4; ++f) {
      FaceKey k;
      for (int i = 0; i < 3; ++i) k.nodes[i] = mesh.tets[4 * t + kFace[f][i]];
      std::sort(k.nodes.begin(), k.nodes.end());
      k.elem = static_cast<std::int32_t>(e);
      k.local = f;
      faces.push_back(k);
    }
  }
  std::sort(faces.begin(), faces.end());

  const double K = concrete.bulk(), G = concrete.shear();
  auto elem_vol = [&](std::int32_t e) { return tet_volume(mesh, m.elem_tet[e]); };
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].nodes == faces[i].nodes) ++j;
    const FaceKey& fa = faces[i];
    bool a_conc = m.elem_part[fa.elem] == static_cast<int>(Part::Target);
    if (j - i == 2 && a_conc && m.elem_part[faces[i + 1].elem] == static_cast<int>(Part::Target)) {
      const FaceKey& fb = faces[i + 1];
      // Face nodes in a's local order, normal pointing out of a (towards b).
      std::int32_t ta = m.elem_tet[fa.elem], tb = m.elem_tet[fb.elem];
      std::array<std::int32_t, 3> orig;
      for (int k = 0; k < 3; ++k) orig[k] = mesh.tets[4 * ta + kFace[fa.local][k]];
      Vec3 p0 = node_pos(orig[0]), p1 = node_pos(orig[1]), p2 = node_pos(orig[2]);
      Vec3 n = cross(sub(p1, p0), sub(p2, p0));
      double area = 0.5 * norm(n);
      Vec3 opp = node_pos(mesh.tets[4 * ta + fa.local]);
      if (dot(n, sub(opp, p0)) > 0) n = {-n[0], -n[1], -n[2]};
      double nn = norm(n);
      for (int k = 0; k < 3; ++k) {
        // Block node of mesh node orig[k] in element a and in element b.
        std::int32_t na = -1, nb = -1;
        for (int q = 0; q < 4; ++q) {
          if (mesh.tets[4 * ta + q] == orig[k]) na = m.elem_nodes[4 * fa.elem + q];
          if (mesh.tets[4 * tb + q] == orig[k]) nb = m.elem_nodes[4 * fb.elem + q];
        }
        m.vs_nodes.push_back(na);
        m.vs_nodes.push_back(nb);
        m.vs_orig_nodes.push_back(orig[k]);
      }
      m.vs_elems.push_back(fa.elem);
      m.vs_elems.push_back(fb.elem);
      m.vs_area.push_back(area);
      for (int k = 0; k < 3; ++k) m.vs_normal.push_back(n[k] / nn);
      // Stiffness inherited from the concrete (Sec. 3.1): per unit area f (K + 4G/3) / h and
      // f G / h, h the smaller height of the two blocks across the face (Itasca's rule, see
      // docs/model.md); each node pair carries a third of the face.
      const SpringStiffness k =
          spring_stiffness(K, G, area, tet_height(elem_vol(fa.elem), area),
                           tet_height(elem_vol(fb.elem), area), params.spring_factor);
      m.vs_kn.push_back(k.kn);
      m.vs_ks.push_back(k.ks);
    } else if (j - i == 1 && a_conc && params.quarter) {
      // A concrete face on a symmetry plane: bonded to its mirror image.
      std::int32_t t = m.elem_tet[fa.elem];
      std::array<std::int32_t, 3> orig;
      for (int k = 0; k < 3; ++k) orig[k] = mesh.tets[4 * t + kFace[fa.local][k]];
      for (int axis = 0; axis < 2; ++axis) {
        bool on = true;
        for (auto o : orig) on = on && std::abs(mesh.nodes[3 * o + axis]) <= eps;
        if (!on) continue;
        Vec3 p0 = node_pos(orig[0]), p1 = node_pos(orig[1]), p2 = node_pos(orig[2]);
        double area = 0.5 * norm(cross(sub(p1, p0), sub(p2, p0)));
        for (int k = 0; k < 3; ++k) {
          for (int q = 0; q < 4; ++q)
            if (mesh.tets[4 * t + q] == orig[k]) m.sym_nodes.push_back(m.elem_nodes[4 * fa.elem + q]);
          m.sym_orig_nodes.push_back(orig[k]);
        }
        m.sym_axis.push_back(axis);
        m.sym_area.push_back(area);
        // The mirror block has the same height, so h is this block's.
        const double h = tet_height(elem_vol(fa.elem), area);
        m.sym_kn.push_back(spring_stiffness(K, G, area, h, h, params.spring_factor).kn);
        break;
      }
    } else if (j - i == 1 && !a_conc) {
      // A real surface of the projectile; those on the symmetry planes take no contact.
      std::int32_t t = m.elem_tet[fa.elem];
      std::array<std::int32_t, 3> orig;
      for (int k = 0; k < 3; ++k) orig[k] = mesh.tets[4 * t + kFace[fa.local][k]];
      bool on_x = true, on_y = true;
      for (auto o : orig) {
        on_x = on_x && std::abs(mesh.nodes[3 * o]) <= eps;
        on_y = on_y && std::abs(mesh.nodes[3 * o + 1]) <= eps;
      }
      if (!params.quarter || (!on_x && !on_y)) {
        Vec3 p0 = node_pos(orig[0]), p1 = node_pos(orig[1]), p2 = node_pos(orig[2]);
        Vec3 n = cross(sub(p1, p0), sub(p2, p0));
        Vec3 opp = node_pos(mesh.tets[4 * t + fa.local]);
        if (dot(n, sub(opp, p0)) > 0) std::swap(orig[1], orig[2]);
        for (auto o : orig) m.proj_faces.push_back(proj_node[o]);
      }
    }
    i = j;
  }
  reorder_virtual_surfaces(m);
  return m;
}

}  // namespace cdem
