// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The intrinsic farthest point simplification and the outlier search of
// meshless_runs.h, included by the translation units that instantiate them,
// one per ambient dimension
// (runs/simplify_instance.cpp.in).

#ifndef MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
#define MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/isolated_points.h>

#include <CGAL/tags.h>

namespace meshless_runs {

template <int m>
MS::Farthest_point_simplification_result simplify_points(const MS::Point_vector<m>& points,
                                                         const MS::Farthest_point_simplification_parameters& parameters) {
  return MS::farthest_point_simplification<m, CGAL::Parallel_tag>(points, parameters);
}

template <int m>
std::vector<std::size_t> point_parts(const MS::Point_vector<m>& points) {
  return MS::find_point_parts<m>(points).part;
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
