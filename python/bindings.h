// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The Python module meshless_subdivision: its runs of the library (an
// oracle's subdivision, the simplification and the geodesic distances), on
// the shared library Meshless_subdivision_runs (runs/meshless_runs.h),
// compiled once for the module and the command-line tools, each run
// instantiated for each ambient dimension in a unit of its own.  The NumPy
// glue (module.cpp) includes only this light header.  Not part of the
// library's interface.

#ifndef MESHLESS_SUBDIVISION_PYTHON_BINDINGS_H
#define MESHLESS_SUBDIVISION_PYTHON_BINDINGS_H

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace meshless_python {

namespace MS = CGAL::Meshless_subdivision;

/// natural-neighbour pairs {a, b} of positions in a point vector
typedef std::vector<std::array<std::size_t, 2>> Pairs;

/// The settings of the fast-marching band that the module exposes (0: the
/// library's default, chosen from the data).
struct Band_settings {
  int manifold_dimension = 2;
  double grid_spacing = 0.;
  double grid_spacing_factor = 0.;
  double band_radius = 0.;
  double memory_budget_gib = 0.;

  /// sets these settings in `p`, leaving the others (and those left at 0)
  /// as they are: a simplification's band keeps its own defaults.
  void apply(MS::Fast_marching_oracle_parameters& p) const {
    p.manifold_dimension = manifold_dimension;
    p.grid_spacing = grid_spacing;
    if (grid_spacing_factor > 0.) p.grid_spacing_factor = grid_spacing_factor;
    p.band_radius = band_radius;
    if (memory_budget_gib > 0.) p.memory_budget_gib = memory_budget_gib;
  }
};

/// The settings of `subdivide()`.
struct Subdivide_settings {
  int iterations = 1;
  std::string rule = "paper";       // "paper" or "midpoint"
  std::string weights = "uniform";  // "uniform" or "reciprocal" (rule "paper")
  int averaging_steps = 1;
  Band_settings band;  // the fast-marching and extrinsic oracles
  std::size_t output_size = 0;  // the number of output points (0: `iterations` whole iterations)
  bool normals = false;         // whether to compute the oriented unit normals of the output
};

/// What the simplification returns to the glue.
struct Simplification {
  std::vector<std::size_t> indices;  // into the input, in the order chosen
  Pairs natural_neighbor_pairs;      // of positions in `indices`
  std::vector<std::string> warnings;
  MS::Farthest_point_simplification_result result;  // the whole result (its surfaces), indices and pairs moved out
};

/// subdivides `points` with the oracle `oracle` and the settings `s`; the
/// first iteration takes the natural neighbours `pairs` of `points` when not
/// empty.  Adds the warnings of the oracle after each of its resets to `warnings`.
template <int m>
void subdivide_points(MS::Point_vector<m>& points, meshless_runs::Oracle_kind oracle, const Subdivide_settings& s,
                      const Pairs& pairs, std::vector<std::string>& warnings, MS::Point_vector<m>& normals) {
  meshless_runs::Subdivision_settings settings;
  settings.oracle = oracle;
  settings.masks = s.rule == "midpoint"          ? meshless_runs::Masks_kind::midpoint
                   : s.weights == "reciprocal" ? meshless_runs::Masks_kind::paper_reciprocal
                                               : meshless_runs::Masks_kind::paper_uniform;
  s.band.apply(settings.band);
  settings.projection.manifold_dimension = s.band.manifold_dimension;
  // (output_size: at most as many iterations as the target needs, as the tools do)
  settings.iterations = s.output_size ? 1000000 : s.iterations;
  settings.output_points = s.output_size;
  settings.normals = s.normals;
  settings.averaging_steps = s.averaging_steps;
  settings.natural_neighbor_pairs = pairs;
  meshless_runs::Subdivision_hooks hooks;
  hooks.after_reset = [&warnings](const meshless_runs::Reset_summary& r, const MS::Progress&) {
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  };
  meshless_runs::subdivide_points<m>(points, settings, hooks, normals);
}

/// subdivides `points` (on the unit sphere S^{m-1}) with the exact sphere oracle.
template <int m>
void subdivide_sphere(MS::Point_vector<m>& points, const Subdivide_settings& settings,
                      std::vector<std::string>& warnings, MS::Point_vector<m>& normals) {
  subdivide_points<m>(points, meshless_runs::Oracle_kind::sphere, settings, Pairs(), warnings, normals);
}
/// subdivides `points` with the fast-marching oracle; the first iteration
/// takes the natural neighbours `pairs` of `points` when not empty.
template <int m>
void subdivide_fast_marching(MS::Point_vector<m>& points, const Subdivide_settings& settings, const Pairs& pairs,
                             std::vector<std::string>& warnings, MS::Point_vector<m>& normals) {
  subdivide_points<m>(points, meshless_runs::Oracle_kind::fast_marching, settings, pairs, warnings, normals);
}
/// the same with the extrinsic oracle.
template <int m>
void subdivide_extrinsic(MS::Point_vector<m>& points, const Subdivide_settings& settings, const Pairs& pairs,
                         std::vector<std::string>& warnings, MS::Point_vector<m>& normals) {
  subdivide_points<m>(points, meshless_runs::Oracle_kind::extrinsic, settings, pairs, warnings, normals);
}

/// intrinsic farthest point simplification of `points` to `size` points or
/// the covering radius `spacing`, from point `first`.
template <int m>
Simplification simplify(const MS::Point_vector<m>& points, std::size_t size, double spacing, std::size_t first,
                        const Band_settings& band) {
  MS::Farthest_point_simplification_parameters parameters;
  parameters.size = size;
  parameters.spacing = spacing;
  parameters.first = first;
  band.apply(parameters.band);
  MS::Farthest_point_simplification_result r = meshless_runs::simplify_points<m>(points, parameters);
  Simplification s;
  s.indices = std::move(r.indices);
  s.natural_neighbor_pairs = std::move(r.natural_neighbor_pairs);
  s.warnings = std::move(r.warnings);
  s.result = std::move(r);
  return s;
}

/// the fast-marching distances from point `source` to every point of
/// `points`, infinity where the march does not reach (the local distance
/// maps kept to a dx around each point, as meshless_geodesics does).
template <int m>
std::vector<double> geodesic_distances(const MS::Point_vector<m>& points, std::size_t source,
                                       const Band_settings& band, std::vector<std::string>& warnings) {
  MS::Fast_marching_oracle_parameters parameters;
  band.apply(parameters);
  MS::Alexa_adamson_parameters projection;
  projection.manifold_dimension = band.manifold_dimension;
  meshless_runs::Geodesic_distances<m> oracle(parameters, projection);
  oracle.reset(points);
  warnings = oracle.warnings();
  return oracle.distances_from(source);
}

}  // namespace meshless_python

#endif  // MESHLESS_SUBDIVISION_PYTHON_BINDINGS_H
