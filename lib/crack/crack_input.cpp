#include "crack/crack_input.hpp"

#include <string>

#include "core/error.hpp"
#include "io/schema.hpp"

namespace cdem::crack {

namespace {

void check_index(const std::vector<std::int32_t>& v, std::size_t n, const std::string& where,
                 const char* name) {
  for (auto i : v)
    require(i >= 0 && static_cast<std::size_t>(i) < n,
            where + ": " + name + " has an index out of range (" + std::to_string(i) + ")");
}

void check_rows(std::size_t got, std::size_t want, const std::string& where, const char* name,
                const char* against) {
  require(got == want, where + ": " + name + " has " + std::to_string(got) + " rows for " +
                           std::to_string(want) + " " + against);
}

}  // namespace

void check_crack_input(const CrackInput& in, const std::string& where) {
  const std::size_t nn = in.num_mesh_nodes(), nvs = in.num_vs(), nb = in.num_block_nodes();
  require(in.mesh_nodes.size() == 3 * nn, where + ": /mesh/nodes is not (n, 3)");
  check_rows(in.vs_orig_nodes.size() / 3, nvs, where, "/model/vs_orig_nodes", "virtual surfaces");
  if (!in.vs_normal.empty())
    check_rows(in.vs_normal.size() / 3, nvs, where, "/model/vs_normal", "virtual surfaces");
  check_rows(in.spring_dn.size() / 3, nvs, where, "/final/spring_dn", "virtual surfaces");
  check_rows(in.spring_ds.size() / 3, nvs, where, "/final/spring_ds", "virtual surfaces");
  check_rows(in.spring_broken.size() / 3, nvs, where, "/final/spring_broken", "virtual surfaces");
  check_rows(in.node_u.size() / 3, nb, where, "/final/node_u", "block nodes");
  if (!in.elem_alive.empty()) {
    check_rows(in.vs_elems.size() / 2, nvs, where, "/model/vs_elems", "virtual surfaces");
    for (auto e : in.vs_elems)
      require(e >= 0 && static_cast<std::size_t>(e) < in.elem_alive.size(),
              where + ": /model/vs_elems names an element beyond /final/elem_alive");
    if (!in.elem_nodes.empty())
      check_rows(in.elem_alive.size(), in.elem_nodes.size() / 4, where, "/final/elem_alive", "elements");
  }
  check_rows(in.face_tag.size(), in.mesh_faces.size() / 3, where, "/mesh/face_tag", "faces");
  if (!in.face_part.empty())
    check_rows(in.face_part.size(), in.mesh_faces.size() / 3, where, "/mesh/face_part", "faces");
  if (!in.elem_part.empty())
    check_rows(in.elem_part.size(), in.elem_nodes.size() / 4, where, "/model/elem_part",
               "elements");
  check_index(in.vs_orig_nodes, nn, where, "/model/vs_orig_nodes");
  check_index(in.node_orig, nn, where, "/model/node_orig");
  check_index(in.mesh_faces, nn, where, "/mesh/faces");
  check_index(in.elem_nodes, nb, where, "/model/elem_nodes");
  for (double a : in.vs_area)
    require(a >= 0.0, where + ": /model/vs_area has a negative area");
  // Symmetry faces (quarter model).
  const std::size_t nsym = in.num_sym();
  check_rows(in.sym_orig_nodes.size() / 3, nsym, where, "/model/sym_orig_nodes", "symmetry faces");
  require(in.sym_orig_nodes.size() == 3 * nsym, where + ": /model/sym_orig_nodes is not (nsym, 3)");
  check_rows(in.sym_axis.size(), nsym, where, "/model/sym_axis", "symmetry faces");
  check_rows(in.sym_dn.size() / 3, nsym, where, "/final/sym_dn", "symmetry faces");
  check_rows(in.sym_broken.size() / 3, nsym, where, "/final/sym_broken", "symmetry faces");
  check_index(in.sym_orig_nodes, nn, where, "/model/sym_orig_nodes");
  for (auto a : in.sym_axis)
    require(a == 0 || a == 1, where + ": /model/sym_axis has a plane other than 0 (x = 0) or 1 (y = 0) (" +
                                  std::to_string(a) + ")");
  for (double a : in.sym_area)
    require(a >= 0.0, where + ": /model/sym_area has a negative area");
}

CrackInput read_crack_input(const h5::File& f) {
  schema::require_kind(f, "run");
  CrackInput in;
  std::size_t r = 0;
  in.mesh_nodes = f.read_table<double>(schema::kMeshNodes, 3, &r);
  if (f.has(schema::kMeshFaces)) {
    in.mesh_faces = f.read_table<std::int32_t>(schema::kMeshFaces, 3, &r);
    in.face_tag = f.read_table<std::int32_t>(schema::kMeshFaceTag, 0, &r);
    if (f.has(schema::kMeshFacePart))
      in.face_part = f.read_table<std::int32_t>(schema::kMeshFacePart, 0, &r);
  }
  in.node_orig = f.read_table<std::int32_t>("/model/node_orig", 0, &r);
  if (f.has("/model/elem_nodes") && f.has("/model/elem_part")) {
    in.elem_nodes = f.read_table<std::int32_t>("/model/elem_nodes", 4, &r);
    in.elem_part = f.read_table<std::int32_t>("/model/elem_part", 0, &r);
  }
  in.vs_orig_nodes = f.read_table<std::int32_t>("/model/vs_orig_nodes", 3, &r);
  in.vs_area = f.read_table<double>("/model/vs_area", 0, &r);
  if (f.has("/model/vs_normal")) in.vs_normal = f.read_table<double>("/model/vs_normal", 3, &r);
  if (f.has("/model/vs_elems") && f.has("/final/elem_alive")) {
    in.vs_elems = f.read_table<std::int32_t>("/model/vs_elems", 2, &r);
    in.elem_alive = f.read_table<std::uint8_t>("/final/elem_alive", 0, &r);
  }
  // The final interface state: without it there is nothing to say about cracks.
  for (const char* name : {"/final/spring_dn", "/final/spring_ds", "/final/spring_broken",
                           "/final/node_u"})
    require(f.has(name), f.path() + ": missing dataset " + name +
                             " (a run without its final spring states; did cdem-run finish?)");
  in.spring_dn = f.read_table<double>("/final/spring_dn", 3, &r);
  in.spring_ds = f.read_table<double>("/final/spring_ds", 3, &r);
  in.spring_broken = f.read_table<std::uint8_t>("/final/spring_broken", 3, &r);
  in.node_u = f.read_table<double>("/final/node_u", 3, &r);
  // Symmetry faces: absent in files older than the symmetry springs, which then have none.
  if (f.has("/model/sym_orig_nodes") || f.has("/model/sym_area")) {
    in.sym_orig_nodes = f.read_table<std::int32_t>("/model/sym_orig_nodes", 3, &r);
    in.sym_axis = f.read_table<std::int32_t>("/model/sym_axis", 0, &r);
    in.sym_area = f.read_table<double>("/model/sym_area", 0, &r);
  }
  if (in.num_sym() > 0)
    for (const char* name : {"/final/sym_dn", "/final/sym_broken"})
      require(f.has(name), f.path() + ": missing dataset " + name +
                               " (the model has symmetry faces but the run not their final state)");
  if (f.has("/final/sym_dn")) in.sym_dn = f.read_table<double>("/final/sym_dn", 3, &r);
  if (f.has("/final/sym_broken"))
    in.sym_broken = f.read_table<std::uint8_t>("/final/sym_broken", 3, &r);
  check_crack_input(in, f.path());
  return in;
}

}  // namespace cdem::crack
