#include "model/fiber_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/permute.hpp"
#include "core/planes.hpp"
#include "fiber/fiber_file.hpp"
#include "fiber/insertion.hpp"
#include "io/xdmf.hpp"
#include "model/model.hpp"

namespace cdem {

namespace {

using I64 = std::int64_t;
namespace fs = fiber_schema;

// The target the model was built for, as cdem-fibers would record it for a mesh with no
// declared shape: the bounding box of the concrete (target) tets.
fiber::FiberTarget model_target(const Model& m) {
  fiber::FiberTarget t;
  t.type = "mesh";
  t.domain = "mesh";
  t.lo = {1e300, 1e300, 1e300};
  t.hi = {-1e300, -1e300, -1e300};
  for (std::size_t e = 0; e < m.num_concrete_elems; ++e) {
    const std::int32_t tet = m.elem_tet[e];
    for (int k = 0; k < 4; ++k) {
      const std::int32_t n = m.mesh.tets[4 * tet + k];
      for (int i = 0; i < 3; ++i) {
        t.lo[i] = std::min(t.lo[i], m.mesh.nodes[3 * n + i]);
        t.hi[i] = std::max(t.hi[i], m.mesh.nodes[3 * n + i]);
      }
    }
    t.volume += tet_volume(m.mesh, tet);
  }
  return t;
}

std::string extent_text(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4g x %.4g x %.4g m", hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return buf;
}

// Fibres must be made for this target: require_same_target (inside its box, or the same declared
// shape), and the box Omega was drawn in must be this target's to 1 % of each extent (a curved
// face is meshed by a polyhedron, as cdem-fibers --mesh allows), so that fibres made for a larger
// or smaller target are refused even where every node happens to lie in a concrete element.
void require_fibres_fit(const fiber::FiberTarget& fib, const fiber::FiberTarget& exp,
                        const std::string& path) {
  fiber::require_same_target(fib, exp, path);
  for (int i = 0; i < 3; ++i) {
    const double ext = exp.hi[i] - exp.lo[i];
    const bool ok = std::abs(fib.lo[i] - exp.lo[i]) <= 0.01 * ext &&
                    std::abs(fib.hi[i] - exp.hi[i]) <= 0.01 * ext;
    require(ok, path + ": fibres made for a target of " + extent_text(fib.lo, fib.hi) +
                    " (quarter), this model's target is " + extent_text(exp.lo, exp.hi));
  }
}

void write_material(h5::File& f, const fiber::FiberMaterial& m) {
  f.make_group(fs::kMaterial);
  f.set_attr(fs::kMaterial, "E", m.E);
  f.set_attr(fs::kMaterial, "density", m.density);
  f.set_attr(fs::kMaterial, "nu", m.nu);
  f.set_attr(fs::kMaterial, "tensile_strength", m.tensile_strength);
  f.set_attr(fs::kMaterial, "bond_cohesion", m.bond_cohesion);
  f.set_attr(fs::kMaterial, "bond_stiffness", m.bond_stiffness);
  f.set_attr(fs::kMaterial, "lateral_stiffness", m.lateral_stiffness);
  f.set_attr(fs::kMaterial, "bond_friction", m.bond_friction);
}

fiber::FiberMaterial read_material(const h5::File& f) {
  fiber::FiberMaterial m;
  m.E = f.attr_double(fs::kMaterial, "E");
  m.density = f.attr_double(fs::kMaterial, "density");
  m.nu = f.attr_double(fs::kMaterial, "nu");
  m.tensile_strength = f.attr_double(fs::kMaterial, "tensile_strength");
  m.bond_cohesion = f.attr_double(fs::kMaterial, "bond_cohesion");
  m.bond_stiffness = f.attr_double(fs::kMaterial, "bond_stiffness");
  m.lateral_stiffness = f.attr_double(fs::kMaterial, "lateral_stiffness");
  m.bond_friction = f.attr_double(fs::kMaterial, "bond_friction");
  try {
    m.validate();
  } catch (const InputError& e) {
    throw InputError(f.path() + ": /fibers/material: " + e.what());
  }
  return m;
}

}  // namespace

FiberModel build_fiber_model(const Model& model, const std::string& path) {
  const h5::File f = h5::File::open(path);
  const fiber::FiberFile ff = fiber::read_fibers(f);
  require_fibres_fit(ff.target, model_target(model), path);
  const fiber::FiberSet& set = ff.fibers;
  const int n = set.segments_per_fiber;
  require(set.count() > 0, path + ": the file holds no fibres");

  fiber::Insertion ins;
  try {
    ins = fiber::locate_fiber_nodes(model.mesh, set.nodes, n);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  const fiber::FiberNodeGeometry g = fiber::fiber_node_geometry(set.nodes, n, set.diameter);

  // Mesh tet -> concrete element (build_model puts the concrete elements first).
  std::vector<std::int32_t> tet_elem(model.mesh.num_tets(), -1);
  for (std::size_t e = 0; e < model.num_concrete_elems; ++e)
    tet_elem[model.elem_tet[e]] = static_cast<std::int32_t>(e);

  FiberModel fm;
  fm.material = ff.material;
  fm.diameter = set.diameter;
  fm.length = set.length;
  fm.segments_per_fiber = n;
  fm.x0 = set.nodes;
  const std::size_t nf = ins.num_nodes();
  fm.mass.resize(nf);
  fm.elem.resize(nf);
  fm.w.resize(4 * nf);
  fm.axis = g.axis;
  fm.area = g.area;
  for (std::size_t k = 0; k < nf; ++k) {
    const std::int32_t tet = ins.elem[k];
    const std::int32_t e = tet_elem[tet];
    const std::size_t fibre = k / set.nodes_per_fiber();
    require(e >= 0, path + ": fibre " + std::to_string(fibre) + ": node " +
                        std::to_string(k % set.nodes_per_fiber()) + " lies in mesh tet " +
                        std::to_string(tet) + ", which is not a concrete element");
    fm.elem[k] = e;
    // The weights follow mesh.tets order; give them in the element's own node order, matched
    // through the mesh node each block node was split from (build_model keeps the order, but
    // nothing here relies on it).
    for (int i = 0; i < 4; ++i) {
      const std::int32_t orig = model.node_orig[model.elem_nodes[4 * e + i]];
      int q = 0;
      while (q < 4 && model.mesh.tets[4 * tet + q] != orig) ++q;
      require(q < 4, "model: element " + std::to_string(e) + " does not match its mesh tet");
      fm.w[4 * k + i] = ins.w[4 * k + q];
    }
    fm.mass[k] = ff.material.density * g.volume[k];
  }
  // Fibres in the order of their first node's insertion element: the elements are in Morton
  // order, so the fibre loop of every step then walks the element arrays nearly in order
  // instead of at random (the fibre coupling is memory-bound on those accesses).
  const std::size_t npf = set.nodes_per_fiber();
  {
    std::vector<std::size_t> perm(set.count());
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) {
      return fm.elem[a * npf] < fm.elem[b * npf];
    });
    // A row is a whole fibre: npf consecutive nodes.
    permute_rows(fm.x0, perm, 3 * npf);
    permute_rows(fm.mass, perm, npf);
    permute_rows(fm.elem, perm, npf);
    permute_rows(fm.w, perm, 4 * npf);
    permute_rows(fm.axis, perm, 3 * npf);
    permute_rows(fm.area, perm, npf);
  }
  // Segments: consecutive nodes of each fibre; the rest length is the initial distance computed
  // as rod_force computes the current one, so an unloaded fibre carries exactly zero force.
  for (std::size_t fi = 0; fi < set.count(); ++fi)
    for (int j = 0; j < n; ++j) {
      const std::int32_t a = static_cast<std::int32_t>(fi * npf + j), b = a + 1;
      const double d[3] = {fm.x0[3 * b] - fm.x0[3 * a], fm.x0[3 * b + 1] - fm.x0[3 * a + 1],
                           fm.x0[3 * b + 2] - fm.x0[3 * a + 2]};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      require(len > 0, path + ": fibre " + std::to_string(fi) + " has a segment of zero length");
      fm.seg_nodes.push_back(a);
      fm.seg_nodes.push_back(b);
      fm.seg_length.push_back(len);
    }
  // The solver's layout: 3 planes of the nodes.
  fm.x0 = rows_to_planes(fm.x0);
  fm.axis = rows_to_planes(fm.axis);
  return fm;
}

void write_fiber_model(h5::File& f, const FiberModel& fm) {
  if (fm.empty()) return;
  f.write(fs::kNodeX, planes_to_rows(fm.x0), 3);
  f.write(fs::kNodeMass, fm.mass);
  f.write(fs::kNodeElem, fm.elem);
  f.write(fs::kNodeW, fm.w, 4);
  f.write(fs::kNodeAxis, planes_to_rows(fm.axis), 3);
  f.write(fs::kNodeArea, fm.area);
  f.write(fs::kSegNodes, fm.seg_nodes, 2);
  f.write(fs::kSegLength, fm.seg_length);
  f.set_attr(fs::kGroup, "count", static_cast<I64>(fm.num_fibers()));
  f.set_attr(fs::kGroup, "segments_per_fiber", static_cast<I64>(fm.segments_per_fiber));
  f.set_attr(fs::kGroup, "nodes_per_fiber", static_cast<I64>(fm.nodes_per_fiber()));
  f.set_attr(fs::kGroup, "diameter", fm.diameter);
  f.set_attr(fs::kGroup, "length", fm.length);
  write_material(f, fm.material);
}

FiberModel read_fiber_model(const h5::File& f, std::size_t num_elems) {
  FiberModel fm;
  if (!f.has(fs::kNodeX)) return fm;
  const std::string p = f.path() + ": ";
  const I64 n = f.attr_int(fs::kGroup, "segments_per_fiber");
  require(n >= 1 && n <= 1000, p + "bad /fibers segments_per_fiber");
  fm.segments_per_fiber = static_cast<int>(n);
  fm.diameter = f.attr_double(fs::kGroup, "diameter");
  fm.length = f.attr_double(fs::kGroup, "length");
  require(fm.diameter > 0 && fm.length > 0, p + "non-positive fibre diameter or length");
  fm.material = read_material(f);
  std::size_t nf = 0, r = 0, ns = 0;
  fm.x0 = rows_to_planes(f.read_table<double>(fs::kNodeX, 3, &nf));
  require(nf > 0 && nf % fm.nodes_per_fiber() == 0, p + "/fibers/node_x is not whole fibres");
  auto same = [&](const char* name) {
    require(r == nf, p + name + " does not match " + fs::kNodeX);
  };
  fm.mass = f.read_table<double>(fs::kNodeMass, 0, &r);
  same(fs::kNodeMass);
  fm.elem = f.read_table<std::int32_t>(fs::kNodeElem, 0, &r);
  same(fs::kNodeElem);
  fm.w = f.read_table<double>(fs::kNodeW, 4, &r);
  same(fs::kNodeW);
  fm.axis = rows_to_planes(f.read_table<double>(fs::kNodeAxis, 3, &r));
  same(fs::kNodeAxis);
  fm.area = f.read_table<double>(fs::kNodeArea, 0, &r);
  same(fs::kNodeArea);
  fm.seg_nodes = f.read_table<std::int32_t>(fs::kSegNodes, 2, &ns);
  fm.seg_length = f.read_table<double>(fs::kSegLength, 0, &r);
  require(r == ns && ns == fm.num_fibers() * static_cast<std::size_t>(n),
          p + "/fibers/seg_nodes and seg_length do not match the fibres");
  for (std::size_t k = 0; k < nf; ++k) {
    require(fm.mass[k] > 0 && fm.area[k] > 0, p + "a fibre node has non-positive mass or area");
    require(fm.elem[k] >= 0 && (num_elems == 0 || static_cast<std::size_t>(fm.elem[k]) < num_elems),
            p + "fibre node " + std::to_string(k) + ": insertion element out of range");
  }
  for (std::size_t s = 0; s < ns; ++s) {
    require(fm.seg_length[s] > 0, p + "a fibre segment has non-positive rest length");
    for (int q = 0; q < 2; ++q)
      require(fm.seg_nodes[2 * s + q] >= 0 && static_cast<std::size_t>(fm.seg_nodes[2 * s + q]) < nf,
              p + "a fibre segment names a node that does not exist");
  }
  return fm;
}

std::string fibers_xdmf_path(const std::string& xdmf_path) {
  std::filesystem::path p(xdmf_path);
  std::filesystem::path name = p.stem().string() + "-fibers" + p.extension().string();
  return (p.parent_path() / name).string();
}

std::vector<std::string> write_fibers_xdmf(const std::string& h5_path, const std::string& xdmf_path) {
  using xdmf::Center;
  const h5::File f = h5::File::open(h5_path);
  if (!f.has(fs::kNodeX)) return {};
  const std::string name = xdmf::relative_name(h5_path, xdmf_path);
  const xdmf::H5Ref x = xdmf::ref(f, name, fs::kNodeX, 3);
  const xdmf::H5Ref seg = xdmf::ref(f, name, fs::kSegNodes, 2);
  for (auto n : f.read<std::int32_t>(fs::kSegNodes))
    require(n >= 0 && static_cast<std::size_t>(n) < x.rows(),
            h5_path + ": " + fs::kSegNodes + " names a node that does not exist");
  xdmf::Document d;
  d.open_grid("fibres");
  d.topology("Polyline", seg, 2);
  d.geometry(x);
  d.attribute("mass", Center::Node, xdmf::ref(f, name, fs::kNodeMass, 0, x.rows()));
  d.attribute("bond_area", Center::Node, xdmf::ref(f, name, fs::kNodeArea, 0, x.rows()));
  if (f.has(fs::kFinalU)) {
    d.attribute("displacement", Center::Node, xdmf::ref(f, name, fs::kFinalU, 3, x.rows()));
    d.attribute("pulled_out", Center::Node, xdmf::ref(f, name, fs::kFinalPulled, 0, x.rows()));
    if (f.has(fs::kFinalReleased))
      d.attribute("released", Center::Node, xdmf::ref(f, name, fs::kFinalReleased, 0, x.rows()));
    d.attribute("bond_fn", Center::Node, xdmf::ref(f, name, fs::kFinalFn, 0, x.rows()));
    d.attribute("broken", Center::Cell, xdmf::ref(f, name, fs::kFinalBroken, 0, seg.rows()));
    d.attribute("axial_force", Center::Cell, xdmf::ref(f, name, fs::kFinalSegN, 0, seg.rows()));
  }
  d.close_grid();
  d.save(xdmf_path);
  return {xdmf_path};
}

}  // namespace cdem
