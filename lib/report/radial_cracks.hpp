#pragma once
// Radial cracks on the impacted face (Fig. 10, 12) counted from the crack traces that cdem-cracks
// finds on z = 0 (/cracks/segments, /cracks/segment_nodes; docs/cracks.md).
//
// The paper counts "three main cracks along 0, 45 and 90 deg" (plain) and "several radial
// cracks, not reaching the lateral boundary" (frc2-970) by eye. Our rule, one for every case:
// near the impact point the face is crushed and every trace joins every other, so only the traces
// whose midpoint lies beyond r_inner from the axis are kept; traces sharing a mesh node form one
// crack (union-find); a crack is radial if it spans at least min_span in distance from the axis.
// Its angle is the length-weighted mean of atan2(y, x) over its traces, 0..90 deg in the quarter
// model (0: along the symmetry plane y = 0, 90: along x = 0).
#include <cstdint>
#include <string>
#include <vector>

namespace cdem::report {

struct RadialCrackRule {
  double r_inner = 0;   ///< m: traces with their midpoint nearer the axis are left out
  double min_span = 0;  ///< m: the least r_max - r_min of a radial crack
  /// The lateral boundary of the face, to tell whether a crack reaches it: a box of half-width
  /// `half_width` (x or y = half_width) or a cylinder of radius `radius` (r = radius); the one
  /// that is > 0 is used. A crack reaches it if one of its nodes is within `boundary_tol`.
  double half_width = 0, radius = 0, boundary_tol = 0;
};

struct RadialCrack {
  double angle_deg = 0;  ///< length-weighted mean direction, deg
  double r_min = 0, r_max = 0;
  double length = 0;     ///< total trace length, m
  int segments = 0;
  bool reaches_boundary = false;
};

struct RadialCracks {
  std::vector<RadialCrack> cracks;  ///< sorted by angle
  int components = 0;               ///< connected traces beyond r_inner, radial or not
  double max_reach = 0;             ///< largest r_max of a radial crack, m
  bool any_reaches_boundary = false;
};

/// segments: ns x 4 (x0, y0, x1, y1), nodes: ns x 2 mesh nodes of their ends.
RadialCracks count_radial_cracks(const std::vector<double>& segments,
                                 const std::vector<std::int32_t>& nodes,
                                 const RadialCrackRule& rule);

}  // namespace cdem::report
