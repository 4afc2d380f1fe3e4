#include "report/radial_cracks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "core/error.hpp"

namespace cdem::report {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

RadialCracks count_radial_cracks(const std::vector<double>& seg,
                                 const std::vector<std::int32_t>& nodes,
                                 const RadialCrackRule& rule) {
  require(seg.size() % 4 == 0 && nodes.size() * 2 == seg.size(),
          "radial cracks: segments must be ns x 4 and their nodes ns x 2");
  const std::size_t ns = seg.size() / 4;
  auto r_of = [](double x, double y) { return std::hypot(x, y); };

  // The kept traces, and their end nodes numbered locally for the union-find.
  std::vector<std::size_t> kept;
  std::unordered_map<std::int32_t, int> local;
  for (std::size_t i = 0; i < ns; ++i) {
    const double* s = &seg[4 * i];
    if (r_of(0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3])) < rule.r_inner) continue;
    kept.push_back(i);
    for (int e = 0; e < 2; ++e) local.emplace(nodes[2 * i + e], static_cast<int>(local.size()));
  }
  UnionFind uf(static_cast<int>(local.size()));
  for (std::size_t i : kept) uf.join(local.at(nodes[2 * i]), local.at(nodes[2 * i + 1]));

  auto on_boundary = [&](double x, double y) {
    if (rule.half_width > 0) return std::max(x, y) >= rule.half_width - rule.boundary_tol;
    if (rule.radius > 0) return r_of(x, y) >= rule.radius - rule.boundary_tol;
    return false;
  };

  struct Acc {
    double r_min = INFINITY, r_max = 0, length = 0, angle_sum = 0;
    int segments = 0;
    bool boundary = false;
  };
  std::unordered_map<int, Acc> comp;
  for (std::size_t i : kept) {
    const double* s = &seg[4 * i];
    Acc& a = comp[uf.find(local.at(nodes[2 * i]))];
    const double len = std::hypot(s[2] - s[0], s[3] - s[1]);
    const double ang = std::atan2(0.5 * (s[1] + s[3]), 0.5 * (s[0] + s[2])) * 180 / M_PI;
    for (int e = 0; e < 2; ++e) {
      const double r = r_of(s[2 * e], s[2 * e + 1]);
      a.r_min = std::min(a.r_min, r);
      a.r_max = std::max(a.r_max, r);
      a.boundary = a.boundary || on_boundary(s[2 * e], s[2 * e + 1]);
    }
    a.length += len;
    a.angle_sum += len * ang;
    ++a.segments;
  }

  RadialCracks out;
  out.components = static_cast<int>(comp.size());
  for (const auto& [root, a] : comp) {
    (void)root;
    if (a.r_max - a.r_min < rule.min_span) continue;
    RadialCrack c;
    c.angle_deg = a.length > 0 ? a.angle_sum / a.length : 0;
    c.r_min = a.r_min;
    c.r_max = a.r_max;
    c.length = a.length;
    c.segments = a.segments;
    c.reaches_boundary = a.boundary;
    out.max_reach = std::max(out.max_reach, c.r_max);
    out.any_reaches_boundary = out.any_reaches_boundary || c.reaches_boundary;
    out.cracks.push_back(c);
  }
  std::sort(out.cracks.begin(), out.cracks.end(),
            [](const RadialCrack& a, const RadialCrack& b) { return a.angle_deg < b.angle_deg; });
  return out;
}

}  // namespace cdem::report
