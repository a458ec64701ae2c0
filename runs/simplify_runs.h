// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The intrinsic farthest point simplification of meshless_runs.h, included
// by the translation units that instantiate it, one per ambient dimension
// (runs/simplify_instance.cpp.in).

#ifndef MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
#define MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>

#include <CGAL/tags.h>

namespace meshless_runs {

template <int m>
MS::Farthest_point_simplification_result simplify_points(const MS::Point_vector<m>& points,
                                                         const MS::Farthest_point_simplification_parameters& parameters) {
  return MS::farthest_point_simplification<m, CGAL::Parallel_tag>(points, parameters);
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
