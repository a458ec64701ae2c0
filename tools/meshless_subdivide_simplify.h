// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_subdivide --simplify: the intrinsic farthest point simplification
// of the input (see meshless_subdivide.h), by the shared library's run
// (tool_simplify.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_SIMPLIFY_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_SIMPLIFY_H

#include "meshless_subdivide.h"
#include "tool_simplify.h"

#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace tool {
namespace subdivide_tool {

/// with --simplify N: replaces `points` by N of them chosen by intrinsic
/// farthest point simplification and returns the natural-neighbour pairs of
/// its geodesic Voronoi diagram (empty without --simplify).
template <int m>
std::vector<std::array<std::size_t, 2>> simplify_input(const Options& o, Reporter& report, MS::Point_vector<m>& points) {
  if (o.simplify == 0) return {};
  if (o.simplify > points.size())
    throw Bad_input("--simplify " + std::to_string(o.simplify) + " asks for more points than the " +
                    std::to_string(points.size()) + " of '" + o.input + "': give N below " +
                    std::to_string(points.size()) + ", or drop --simplify");
  MS::Farthest_point_simplification_parameters sp;
  sp.size = o.simplify;
  const MS::Farthest_point_simplification_result r =
      simplify_points<m>(points, sp, o.input, o.band, report.bar(),
                         "simplifying " + std::to_string(points.size()) + " -> " + std::to_string(o.simplify) +
                             " points");
  std::ostringstream os;
  os.precision(4);
  os << "  band of the input: grid spacing dx = " << r.grid_spacing << ", band radius r = " << r.band_radius << ", "
     << r.band_vertices << " band vertices; covering radius " << r.covering_radius << ", "
     << r.natural_neighbor_pairs.size() << " natural-neighbour pairs";
  report.say(os.str());
  meshless_runs::throw_if_separate_surfaces(r);  // (each surface is then simplified on its own: subdivide_surfaces())
  MS::Point_vector<m> base;
  base.reserve(r.indices.size());
  for (std::size_t i : r.indices) base.push_back(points[i]);
  if (o.oracle != "sphere") {  // (the exact sphere is its own surface)
    const std::string coarse = meshless_runs::coarse_base_set_warning<m>(points, base, o.band.projection(),
                                                                         "'" + o.input + "'", "--simplify ");
    if (!coarse.empty()) report.warn(coarse);
  }
  points.swap(base);
  return r.natural_neighbor_pairs;
}

}  // namespace subdivide_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_SIMPLIFY_H
