#include "report/patches.hpp"

#include <cstdio>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "io/schema.hpp"

namespace cdem::report {

PatchCount write_patches(const h5::File& f, std::ostream& out, int min_faces) {
  schema::require_kind(f, "cracks");
  PatchCount n;
  out << "# x y z width_m main_id: crack faces of the main cracks with >= " << min_faces
      << " faces (pm3d blocks, one per triangle)\n";
  auto rows = [&](const char* name) {
    const auto s = f.shape(name);
    return s.empty() ? std::size_t{0} : static_cast<std::size_t>(s[0]);
  };
  const std::size_t nc = f.has("/cracks/triangles") ? rows("/cracks/triangles") : 0;
  if (nc == 0) return n;
  std::size_t r = 0;
  const auto tri = f.read_table<std::int32_t>("/cracks/triangles", 3, &r);
  const auto xyz = f.read_table<double>("/cracks/vertices", 3, &r);
  const std::size_t nv = r;
  const auto width = f.read_table<double>("/cracks/width", 0, &r);
  const auto area = f.read_table<double>("/cracks/area", 0, &r);
  const auto main = f.read_table<std::int32_t>("/cracks/main_id", 0, &r);
  const auto main_faces = f.read_table<std::int32_t>("/cracks/main_faces", 0, &r);
  require(width.size() == nc && area.size() == nc && main.size() == nc,
          f.path() + ": /cracks/width, area, main_id must have one row per triangle");
  std::set<int> mains;
  char b[160];
  for (std::size_t i = 0; i < nc; ++i) {
    const int m = main[i];
    require(m >= 0 && static_cast<std::size_t>(m) < main_faces.size(),
            f.path() + ": /cracks/main_id out of range");
    if (main_faces[m] < min_faces) continue;
    const std::int32_t* t = &tri[3 * i];
    for (int k = 0; k < 3; ++k)
      require(t[k] >= 0 && static_cast<std::size_t>(t[k]) < nv, f.path() + ": /cracks/triangles out of range");
    // Scan 1: vertices 0, 1; scan 2: vertex 2 twice. Blank line between scans, two after a block.
    const int order[2][2] = {{t[0], t[1]}, {t[2], t[2]}};
    for (int scan = 0; scan < 2; ++scan) {
      for (int p = 0; p < 2; ++p) {
        const double* v = &xyz[3 * order[scan][p]];
        std::snprintf(b, sizeof b, "%.9g %.9g %.9g %.6g %d\n", v[0], v[1], v[2], width[i], m);
        out << b;
      }
      out << "\n";
    }
    out << "\n";
    ++n.faces;
    n.area += area[i];
    mains.insert(m);
  }
  n.main_cracks = mains.size();
  return n;
}

}  // namespace cdem::report
