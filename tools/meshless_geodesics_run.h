// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_geodesics: the run in one ambient dimension (see meshless_geodesics.h); the
// band and the march are those of the shared library Meshless_subdivision_runs
// (runs/meshless_runs.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_RUN_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_RUN_H

#include "meshless_geodesics.h"

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/IO.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tool {
namespace geodesics_tool {

namespace MS = CGAL::Meshless_subdivision;

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Progress_bar report(o.quiet);

  // the output first, so that no work is done for a result that cannot be written
  check_output_file(o.output);
  check_not_input(o.input, o.output);

  auto t = Clock::now();
  MS::Point_vector<m> points = read_input<m>(o.input);
  report.say("read " + std::to_string(points.size()) + " points of R^" + std::to_string(m) + " from '" + o.input +
             "' (" + format_seconds(seconds_since(t)) + ")");
  if (o.source >= static_cast<long long>(points.size()))
    throw Bad_input("--source " + std::to_string(o.source) + " is out of range: '" + o.input + "' holds " +
                    std::to_string(points.size()) + " points, numbered 0 to " + std::to_string(points.size() - 1));
  if (const auto d = MS::find_duplicate_points<m>(points))
    throw Bad_input("points " + std::to_string((*d)[0]) + " and " + std::to_string((*d)[1]) +
                    " (counting from 0) of '" + o.input +
                    "' are the same point; remove the duplicate points (the distances are written in input order, "
                    "one per point)");

  // (distances_from() marches afresh over the whole band: the per-point local
  // distance maps of reset(), which serve the subdivision, are kept to a dx
  // around each point)
  t = Clock::now();
  std::unique_ptr<meshless_runs::Geodesic_distances<m>> oracle;
  try {
    oracle = std::make_unique<meshless_runs::Geodesic_distances<m>>(o.band.parameters(), o.band.projection());
    oracle->reset(points);
  } catch (const std::invalid_argument& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what());
  } catch (const std::length_error& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what() +
                    o.band.memory_hint(oracle ? oracle->statistics().grid_spacing : 0., e.what()));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, or lower "
                  "--memory-budget below the free memory");
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the band of the input failed: ") + e.what());
  }
  {
    report.say("band (manifold dimension " + std::to_string(o.band.manifold_dimension) + " in R^" +
               std::to_string(m) + "): " + describe_band(oracle->statistics()) + " (" + format_seconds(seconds_since(t)) + ")");
  }
  for (const std::string& w : oracle->warnings()) report.warn(w);

  t = Clock::now();
  std::vector<double> distances;
  try {
    distances = oracle->distances_from(static_cast<std::size_t>(o.source));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory marching from point " + std::to_string(o.source) +
                  "; increase --grid-spacing");
  } catch (const std::exception& e) {
    throw Failure("marching from point " + std::to_string(o.source) + " failed: " + e.what());
  }
  std::size_t unreached = 0;
  double farthest = 0.;
  for (double x : distances) {
    if (std::isfinite(x))
      farthest = std::max(farthest, x);
    else
      ++unreached;
  }
  {
    std::ostringstream os;
    os.precision(6);
    os << "distances from point " << o.source << ": the farthest point at " << farthest << " ("
       << format_seconds(seconds_since(t)) << ")";
    report.say(os.str());
  }
  if (unreached > 0)
    report.warn(std::to_string(unreached) + " point(s) were not reached from point " + std::to_string(o.source) +
                ": their lines are 'inf'; try a larger --band-radius or a smaller --grid-spacing");

  t = Clock::now();
  try {
    MS::write_values(o.output, distances);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'; nothing was written");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  report.say("wrote " + std::to_string(distances.size()) + " distances to '" + o.output + "' (" +
             format_seconds(seconds_since(t)) + ")");
  report.say("done in " + format_seconds(seconds_since(start)));
  return exit_success;
}

}  // namespace geodesics_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_RUN_H
