#include "io/schema.hpp"

#include "core/cli.hpp"
#include "core/error.hpp"

namespace cdem::schema {

void write_provenance(h5::File& f, const std::string& kind, const std::string& tool) {
  f.set_attr("/", kKindAttr, kind);
  f.set_attr("/", kVersionAttr, kVersion);
  f.set_attr("/", kToolAttr, tool);
  f.set_attr("/", kCommandAttr, command_line());
  f.set_attr("/", "cdem_version", std::string("0.1.0"));
}

std::string read_kind(const h5::File& f) {
  if (!f.has_attr("/", kKindAttr))
    throw InputError(f.path() + ": not a cdem file (no " + std::string(kKindAttr) + " attribute)");
  std::int64_t v = f.has_attr("/", kVersionAttr) ? f.attr_int("/", kVersionAttr) : 0;
  if (v < 1 || v > kVersion)
    throw InputError(f.path() + ": unsupported cdem schema version " + std::to_string(v));
  return f.attr_string("/", kKindAttr);
}

void require_kind(const h5::File& f, const std::string& kind) {
  std::string k = read_kind(f);
  if (k != kind) throw InputError(f.path() + ": is a " + k + " file, expected a " + kind + " file");
}

void write_mesh(h5::File& f, const TetMesh& m) {
  f.write(kMeshNodes, m.nodes, 3);
  f.write(kMeshTets, m.tets, 4);
  f.write(kMeshTetPart, m.tet_part);
  f.write(kMeshFaces, m.faces, 3);
  f.write(kMeshFaceTag, m.face_tag);
  f.write(kMeshFacePart, m.face_part);
  f.set_attr("/mesh", "units", std::string("m"));
  f.set_attr("/mesh", "part_names", std::string("target,projectile"));
  if (m.shape.ogive) {
    f.set_attr("/mesh", "proj_shape", std::string("ogive"));
    f.set_attr("/mesh", "proj_crh", m.shape.geometry.crh);
    f.set_attr("/mesh", "proj_diameter", m.shape.geometry.diameter);
    f.set_attr("/mesh", "proj_length", m.shape.geometry.length);
    f.set_attr("/mesh", "proj_tip_z", m.shape.tip_z);
  }
}

TetMesh read_mesh(const h5::File& f) {
  TetMesh m;
  std::size_t nn = 0, nt = 0, nf = 0, r = 0;
  m.nodes = f.read_table<double>(kMeshNodes, 3, &nn);
  m.tets = f.read_table<std::int32_t>(kMeshTets, 4, &nt);
  m.tet_part = f.read_table<std::int32_t>(kMeshTetPart, 0, &r);
  require(r == nt, f.path() + ": /mesh/tet_part has " + std::to_string(r) + " entries for " +
                       std::to_string(nt) + " tets");
  if (f.has(kMeshFaces)) {
    m.faces = f.read_table<std::int32_t>(kMeshFaces, 3, &nf);
    m.face_tag = f.read_table<std::int32_t>(kMeshFaceTag, 0, &r);
    require(r == nf, f.path() + ": /mesh/face_tag does not match /mesh/faces");
    if (f.has(kMeshFacePart)) {
      m.face_part = f.read_table<std::int32_t>(kMeshFacePart, 0, &r);
      require(r == nf, f.path() + ": /mesh/face_part does not match /mesh/faces");
    } else {
      m.face_part.assign(nf, 0);
    }
  }
  for (auto i : m.tets)
    require(i >= 0 && static_cast<std::size_t>(i) < nn, f.path() + ": tet node index out of range");
  for (auto i : m.faces)
    require(i >= 0 && static_cast<std::size_t>(i) < nn, f.path() + ": face node index out of range");
  for (auto p : m.tet_part) require(p == 0 || p == 1, f.path() + ": unknown part id in /mesh/tet_part");
  for (auto t : m.face_tag) require(t >= 1 && t <= 5, f.path() + ": unknown face tag in /mesh/face_tag");
  if (f.has_attr("/mesh", "proj_shape") && f.attr_string("/mesh", "proj_shape") == "ogive") {
    m.shape.ogive = true;
    m.shape.geometry.crh = f.attr_double("/mesh", "proj_crh");
    m.shape.geometry.diameter = f.attr_double("/mesh", "proj_diameter");
    m.shape.geometry.length = f.attr_double("/mesh", "proj_length");
    m.shape.tip_z = f.attr_double("/mesh", "proj_tip_z");
    require(m.shape.geometry.crh >= 0.5 && m.shape.geometry.diameter > 0 &&
                m.shape.geometry.length > m.shape.geometry.nose_length(),
            f.path() + ": /mesh has a projectile shape that is not a tangent ogive");
  }
  return m;
}

}  // namespace cdem::schema
