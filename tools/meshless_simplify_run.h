// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_simplify: the run in one ambient dimension (see meshless_simplify.h); the
// simplification is that of the shared library Meshless_subdivision_runs (tool_simplify.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_RUN_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_RUN_H

#include "meshless_simplify.h"
#include "tool_simplify.h"

#include <CGAL/Meshless_subdivision/IO.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tool {
namespace simplify_tool {

namespace MS = CGAL::Meshless_subdivision;

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Progress_bar report(o.quiet);
  try {
    MS::check_output_path<m>(o.output);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
  if (!o.indices.empty()) check_output_file(o.indices);
  check_not_input(o.input, o.output);
  if (!o.indices.empty()) {
    check_not_input(o.input, o.indices);
    if (same_file(o.output, o.indices))
      throw Bad_input("--indices '" + o.indices + "' is the same file as OUTPUT: choose another path");
  }

  auto t = Clock::now();
  const MS::Point_vector<m> points = read_input<m>(o.input);
  report.say("read " + std::to_string(points.size()) + " points of R^" + std::to_string(m) + " from '" + o.input +
             "' (" + format_seconds(seconds_since(t)) + ")");
  if (o.size > points.size())
    throw Bad_input("--size " + std::to_string(o.size) + " asks for more points than the " +
                    std::to_string(points.size()) + " of '" + o.input + "': give N <= " +
                    std::to_string(points.size()));
  if (o.first >= static_cast<long long>(points.size()))
    throw Bad_input("--first " + std::to_string(o.first) + " is out of range: '" + o.input + "' holds " +
                    std::to_string(points.size()) + " points, numbered 0 to " + std::to_string(points.size() - 1));
  if (const auto d = MS::find_duplicate_points<m>(points))
    throw Bad_input("points " + std::to_string((*d)[0]) + " and " + std::to_string((*d)[1]) +
                    " (counting from 0) of '" + o.input + "' are the same point " + describe<m>(points[(*d)[0]]) +
                    "; remove the duplicate points");

  MS::Farthest_point_simplification_parameters sp;
  sp.size = o.size;
  sp.spacing = o.spacing;
  sp.first = static_cast<std::size_t>(o.first);
  const MS::Farthest_point_simplification_result r = simplify_points<m>(
      points, sp, o.input, o.band, report,
      "simplifying " + std::to_string(points.size()) + " points" +
          (o.size ? " to " + std::to_string(o.size) : " to spacing " + format_number(o.spacing)));
  {
    std::ostringstream os;
    os.precision(4);
    os << "band (manifold dimension " << o.band.manifold_dimension << " in R^" << m
       << "): grid spacing dx = " << r.grid_spacing << ", band radius r = " << r.band_radius << ", "
       << r.band_vertices << " band vertices";
    report.say(os.str());
    std::ostringstream cs;
    cs.precision(6);
    cs << "chose " << r.indices.size() << " of " << points.size() << " points: covering radius " << r.covering_radius
       << " (every input point within that geodesic distance of a chosen one), "
       << r.natural_neighbor_pairs.size() << " natural-neighbour pairs (" << format_seconds(r.seconds) << ")";
    report.say(cs.str());
  }

  MS::Point_vector<m> chosen;
  chosen.reserve(r.indices.size());
  for (std::size_t i : r.indices) chosen.push_back(points[i]);
  t = Clock::now();
  try {
    // the points and their indices, both whole or neither
    const std::vector<double> values(r.indices.begin(), r.indices.end());
    std::vector<MS::internal::Output_file> files{MS::internal::points_file<m>(o.output, chosen, o.ascii)};
    if (!o.indices.empty()) files.push_back(MS::internal::values_file(o.indices, values));
    MS::internal::write_all_atomically(files);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  report.say("wrote " + std::to_string(chosen.size()) + " points to '" + o.output + "'" +
             (o.indices.empty() ? std::string() : " and their indices to '" + o.indices + "'") + " (" +
             format_seconds(seconds_since(t)) + ")");
  report.say("done in " + format_seconds(seconds_since(start)));
  return exit_success;
}

}  // namespace simplify_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_RUN_H
