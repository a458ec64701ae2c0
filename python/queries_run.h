// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The Python module's intrinsic farthest point simplification and geodesic
// distances (see bindings.h), included by the translation units that
// instantiate them, one per ambient dimension.

#ifndef MESHLESS_SUBDIVISION_PYTHON_QUERIES_RUN_H
#define MESHLESS_SUBDIVISION_PYTHON_QUERIES_RUN_H

#include "bindings.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>

#include <CGAL/tags.h>

#include <string>
#include <vector>

namespace meshless_python {

template <int m>
Simplification simplify(const MS::Point_vector<m>& points, std::size_t size, double spacing, std::size_t first,
                        const Band_settings& band) {
  MS::Farthest_point_simplification_parameters parameters;
  parameters.size = size;
  parameters.spacing = spacing;
  parameters.first = first;
  band.apply(parameters.band);
  MS::Farthest_point_simplification_result r =
      MS::farthest_point_simplification<m, CGAL::Parallel_tag>(points, parameters);
  Simplification s;
  s.indices = std::move(r.indices);
  s.natural_neighbor_pairs = std::move(r.natural_neighbor_pairs);
  s.warnings = std::move(r.warnings);
  return s;
}

template <int m>
std::vector<double> geodesic_distances(const MS::Point_vector<m>& points, std::size_t source,
                                       const Band_settings& band, std::vector<std::string>& warnings) {
  MS::Fast_marching_oracle_parameters parameters;
  band.apply(parameters);
  // distances_from() marches afresh over the whole band: the per-point local
  // distance maps of reset() (which serve the subdivision) are not used, so
  // they are kept to a dx around each point, as meshless_geodesics does
  parameters.map_extent_factor = 0.;
  parameters.map_margin = 1.;
  MS::Alexa_adamson_parameters projection;
  projection.manifold_dimension = band.manifold_dimension;
  MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> oracle(
      parameters, MS::Alexa_adamson_projector<m>(projection));
  oracle.reset(points);
  warnings = oracle.warnings();
  return oracle.distances_from(source);
}

}  // namespace meshless_python

#endif  // MESHLESS_SUBDIVISION_PYTHON_QUERIES_RUN_H
