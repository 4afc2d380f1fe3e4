#include "contact/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cdem {

Overlaps deepest_overlaps(const Model& m, const double* u, const std::uint8_t* alive) {
  Overlaps r;
  const std::size_t nce = m.num_concrete_elems, ncn = m.num_concrete_nodes;
  if (nce == 0) return r;
  std::vector<double> x(3 * ncn);
  for (std::size_t i = 0; i < 3 * ncn; ++i) x[i] = m.x0[i] + u[i];
  // The live blocks' boxes; cells of the median box size.
  std::vector<double> box(6 * nce);
  std::vector<double> ext;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t e = 0; e < nce; ++e) {
    double* b = &box[6 * e];
    for (int i = 0; i < 3; ++i) {
      b[i] = 1e300;
      b[3 + i] = -1e300;
    }
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) {
        b[i] = std::min(b[i], x[3 * (4 * e + k) + i]);
        b[3 + i] = std::max(b[3 + i], x[3 * (4 * e + k) + i]);
      }
    if (!alive[e]) continue;
    ext.push_back(std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]}));
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], b[i]);
      hi[i] = std::max(hi[i], b[3 + i]);
    }
  }
  if (ext.empty()) return r;
  std::nth_element(ext.begin(), ext.begin() + static_cast<std::ptrdiff_t>(ext.size() / 2), ext.end());
  double cell = std::max(ext[ext.size() / 2], 1e-9);
  int dims[3];
  for (;;) {
    double n = 1;
    for (int i = 0; i < 3; ++i) {
      dims[i] = std::max(1, static_cast<int>((hi[i] - lo[i]) / cell) + 1);
      n *= dims[i];
    }
    if (n <= 4e6) break;
    cell *= 1.25;
  }
  auto index = [&](double c, int i) { return std::clamp(static_cast<int>(std::floor((c - lo[i]) / cell)), 0, dims[i] - 1); };
  const std::size_t nc = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<std::int32_t> start(nc + 1, 0), items;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::int32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < nc; ++c) start[c + 1] += start[c];
      items.resize(start[nc]);
      fill.assign(start.begin(), start.end() - 1);
    }
    for (std::size_t e = 0; e < nce; ++e) {
      if (!alive[e]) continue;
      const double* b = &box[6 * e];
      for (int kz = index(b[2], 2); kz <= index(b[5], 2); ++kz)
        for (int ky = index(b[1], 1); ky <= index(b[4], 1); ++ky)
          for (int kx = index(b[0], 0); kx <= index(b[3], 0); ++kx) {
            const std::size_t c = (static_cast<std::size_t>(kz) * dims[1] + ky) * dims[0] + kx;
            if (pass == 0)
              ++start[c + 1];
            else
              items[fill[c]++] = static_cast<std::int32_t>(e);
          }
    }
  }
  for (std::size_t i = 0; i < ncn; ++i) {
    const double* p = &x[3 * i];
    const std::size_t c = (static_cast<std::size_t>(index(p[2], 2)) * dims[1] + index(p[1], 1)) * dims[0] + index(p[0], 0);
    Overlap& o = alive[i / 4] ? r.live : r.particle;
    for (std::int32_t q = start[c]; q < start[c + 1]; ++q) {
      const std::int32_t e = items[q];
      if (static_cast<std::size_t>(e) == i / 4) continue;
      const double* b = &box[6 * static_cast<std::size_t>(e)];
      if (p[0] < b[0] || p[0] > b[3] || p[1] < b[1] || p[1] > b[4] || p[2] < b[2] || p[2] > b[5]) continue;
      // Behind all four faces, by how much (each face's plane, the opposite node behind it).
      double depth = 1e300;
      for (int k = 0; k < 4 && depth > 0; ++k) {
        const double* a = &x[3 * (4 * e + (k + 1) % 4)];
        const double* bb = &x[3 * (4 * e + (k + 2) % 4)];
        const double* cc = &x[3 * (4 * e + (k + 3) % 4)];
        const double* opp = &x[3 * (4 * e + k)];
        double e1[3], e2[3];
        for (int j = 0; j < 3; ++j) {
          e1[j] = bb[j] - a[j];
          e2[j] = cc[j] - a[j];
        }
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(nn > 0)) {
          depth = 0;
          break;
        }
        const double s = ((opp[0] - a[0]) * n[0] + (opp[1] - a[1]) * n[1] + (opp[2] - a[2]) * n[2]) > 0 ? 1.0 : -1.0;
        // Distance inside: positive on the opposite node's side of the plane.
        const double g = s * ((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) / nn;
        depth = std::min(depth, g);
      }
      if (depth > o.depth) {
        o.depth = depth;
        o.node = static_cast<std::int32_t>(i);
        o.block = e;
      }
      bool apart = alive[i / 4] != 0;
      for (int k = 0; k < 4 && apart; ++k) apart = m.node_orig[4 * e + k] != m.node_orig[i];
      if (apart && depth > r.live_apart.depth) {
        r.live_apart.depth = depth;
        r.live_apart.node = static_cast<std::int32_t>(i);
        r.live_apart.block = e;
      }
    }
  }
  return r;
}

}  // namespace cdem
