#pragma once
// The main-crack surfaces of Fig. 14 as gnuplot data: every crack face (a triangle of
// /cracks/triangles into /cracks/vertices) of the main cracks with at least `min_faces` faces,
// coloured by its width d (Eq. 21). One pm3d block per triangle (two scans of two points, the
// third vertex doubled), so `splot FILE using 1:2:3:4 with pm3d` draws the patches without a
// display (scripts/plots/main_crack_surfaces.gp).
#include <cstddef>
#include <ostream>

#include "io/h5.hpp"

namespace cdem::report {

struct PatchCount {
  std::size_t faces = 0;        ///< faces written
  std::size_t main_cracks = 0;  ///< main cracks they belong to
  double area = 0;              ///< their area, m2
};

/// Reads a cracks file (kind cracks) and writes `x y z width main_id` lines (m, m, m, m, id),
/// undeformed coordinates. InputError if the file is not a cracks file.
PatchCount write_patches(const h5::File& cracks, std::ostream& out, int min_faces);

}  // namespace cdem::report
