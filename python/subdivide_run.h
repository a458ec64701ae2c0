// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The Python module's subdivision with each oracle (see bindings.h),
// included by the translation units that instantiate it, one per oracle and
// ambient dimension.

#ifndef MESHLESS_SUBDIVISION_PYTHON_SUBDIVIDE_RUN_H
#define MESHLESS_SUBDIVISION_PYTHON_SUBDIVIDE_RUN_H

#include "bindings.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace meshless_python {

// The engine runs on TBB's threads when TBB is linked (the module limits
// them with tbb::global_control): one instantiation serves every number of
// threads, the result being the same.
#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency;
#else
typedef CGAL::Sequential_tag Concurrency;
#endif

/// The `SubdivisionVisitor` of the module: gathers the warnings of a band
/// oracle after each of its resets.
template <class Oracle>
struct Warning_visitor {
  std::vector<std::string>* warnings;

  void before_reset(const Oracle&, const MS::Progress&) {}
  void after_reset(const Oracle& oracle, const MS::Progress&) {
    if constexpr (!std::is_same<Oracle, MS::Exact_sphere_oracle<Oracle::dimension>>::value)
      for (const std::string& w : oracle.warnings()) warnings->push_back(w);
  }
};

/// subdivides `points` with `oracle` and `masks`.
template <int m, class Oracle, class Masks>
void subdivide_points(MS::Point_vector<m>& points, Oracle& oracle, const Masks& masks, const Subdivide_settings& s,
                      const Pairs& pairs, std::vector<std::string>& warnings) {
  MS::Subdivision_parameters sp;
  sp.averaging_steps = s.averaging_steps;
  sp.natural_neighbor_pairs = pairs;
  Warning_visitor<Oracle> visitor{&warnings};
  MS::subdivide<Concurrency>(points, oracle, masks,
                             CGAL::parameters::number_of_iterations(s.iterations).visitor(std::ref(visitor)), sp);
}

/// subdivides `points` with `oracle` and the masks of the rule and weights of `s`.
template <int m, class Oracle>
void subdivide_with_masks(MS::Point_vector<m>& points, Oracle& oracle, const Subdivide_settings& s,
                          const Pairs& pairs, std::vector<std::string>& warnings) {
  if (s.rule == "midpoint")
    subdivide_points<m>(points, oracle, MS::Midpoint_masks(), s, pairs, warnings);
  else if (s.weights == "reciprocal")
    subdivide_points<m>(points, oracle, MS::Natural_neighbour_masks<MS::Reciprocal_distance_weights>(), s, pairs,
                        warnings);
  else
    subdivide_points<m>(points, oracle, MS::Natural_neighbour_masks<MS::Uniform_weights>(), s, pairs, warnings);
}

/// the fast-marching and extrinsic oracles (`Oracle`) on the band settings of `s`.
template <int m, class Oracle>
void subdivide_point_cloud(MS::Point_vector<m>& points, const Subdivide_settings& s, const Pairs& pairs,
                           std::vector<std::string>& warnings) {
  MS::Fast_marching_oracle_parameters parameters;
  s.band.apply(parameters);
  MS::Alexa_adamson_parameters projection;
  projection.manifold_dimension = s.band.manifold_dimension;
  Oracle oracle(parameters, MS::Alexa_adamson_projector<m>(projection));
  subdivide_with_masks<m>(points, oracle, s, pairs, warnings);
}

template <int m>
void subdivide_sphere(MS::Point_vector<m>& points, const Subdivide_settings& settings,
                      std::vector<std::string>& warnings) {
  MS::Exact_sphere_oracle<m> oracle(MS::Off_sphere_policy::refuse);
  subdivide_with_masks<m>(points, oracle, settings, Pairs(), warnings);
}

template <int m>
void subdivide_fast_marching(MS::Point_vector<m>& points, const Subdivide_settings& settings, const Pairs& pairs,
                             std::vector<std::string>& warnings) {
  typedef MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> Oracle;
  subdivide_point_cloud<m, Oracle>(points, settings, pairs, warnings);
}

template <int m>
void subdivide_extrinsic(MS::Point_vector<m>& points, const Subdivide_settings& settings, const Pairs& pairs,
                         std::vector<std::string>& warnings) {
  typedef MS::Extrinsic_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> Oracle;
  subdivide_point_cloud<m, Oracle>(points, settings, pairs, warnings);
}

}  // namespace meshless_python

#endif  // MESHLESS_SUBDIVISION_PYTHON_SUBDIVIDE_RUN_H
