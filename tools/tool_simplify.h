// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The tools' intrinsic farthest point simplification (meshless_simplify,
// meshless_subdivide --simplify): the run of the shared library
// Meshless_subdivision_runs (runs/meshless_runs.h) on a progress bar, its
// errors turned into the tools' errors.

#ifndef MESHLESS_SUBDIVISION_TOOL_SIMPLIFY_H
#define MESHLESS_SUBDIVISION_TOOL_SIMPLIFY_H

#include "tool_support.h"

#include "meshless_runs.h"

#include <new>
#include <stdexcept>
#include <string>

namespace tool {

/// runs the intrinsic farthest point simplification of the points of
/// `input` with `parameters` under the phase `phase` of `bar`, its errors
/// turned into Bad_input (bad input, a band beyond the memory budget) or
/// Failure (out of memory).
template <int m>
MS::Farthest_point_simplification_result simplify_points(const MS::Point_vector<m>& points,
                                                         MS::Farthest_point_simplification_parameters parameters,
                                                         const std::string& input, const Band_options& band,
                                                         Progress_bar& bar, const std::string& phase) {
  band.apply(parameters.band);
  parameters.progress = [&bar](double f) {
    bar.update(f);
    return true;
  };
  bar.start(phase);
  try {
    MS::Farthest_point_simplification_result r =
        meshless_runs::simplify_points<m>(points, parameters);
    bar.finish();
    return r;
  } catch (const std::length_error& e) {
    bar.finish();
    throw Bad_input("'" + input + "': " + e.what() + band.memory_hint(0., e.what()));
  } catch (const std::invalid_argument& e) {
    bar.finish();
    throw Bad_input("'" + input + "': " + e.what());
  } catch (const std::bad_alloc&) {
    bar.finish();
    throw Failure("ran out of memory simplifying the input; increase --grid-spacing, or lower --memory-budget "
                  "below the free memory");
  }
}

}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOL_SIMPLIFY_H
