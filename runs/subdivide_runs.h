// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The subdivision runs of meshless_runs.h with each oracle, included by the
// translation units that instantiate them, one per oracle and ambient
// dimension (runs/subdivide_instance.cpp.in).

#ifndef MESHLESS_SUBDIVISION_RUNS_SUBDIVIDE_RUNS_H
#define MESHLESS_SUBDIVISION_RUNS_SUBDIVIDE_RUNS_H

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/internal/output_normals.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>

#include <functional>
#include <type_traits>

namespace meshless_runs {
namespace detail {

// The engine runs on TBB's threads when TBB is linked (the front ends limit
// them with tbb::global_control): one instantiation serves every number of
// threads, the result being the same.
#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency;
#else
typedef CGAL::Sequential_tag Concurrency;
#endif

template <int m>
using Fast_marching = MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag>;
template <int m>
using Extrinsic = MS::Extrinsic_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag>;

/// what the hooks learn of `oracle`
template <class Oracle>
Reset_summary summary_of(const Oracle& oracle, bool input) {
  Reset_summary s;
  s.input = input;
  if constexpr (!std::is_same<Oracle, MS::Exact_sphere_oracle<Oracle::dimension>>::value) {
    s.band = true;
    s.points = oracle.number_of_points();
    s.statistics = oracle.statistics();
    s.warnings = oracle.warnings();
  }
  return s;
}

/// The `SubdivisionVisitor` that calls the hooks.
template <class Oracle>
struct Hooks_visitor {
  Subdivision_hooks* hooks;

  void before_reset(const Oracle&, const MS::Progress& at) {
    if (hooks->before_reset) hooks->before_reset(at);
  }
  void after_reset(const Oracle& oracle, const MS::Progress& at) {
    if (hooks->after_reset) hooks->after_reset(summary_of(oracle, at.iteration == 1 && at.step == 0), at);
  }
};

/// subdivides `points` with `oracle` and `masks`, then computes the normals.
template <int m, class Oracle, class Masks>
bool subdivide_with(MS::Point_vector<m>& points, Oracle& oracle, const Masks& masks, const Subdivision_settings& s,
                    Subdivision_hooks& hooks, MS::Point_vector<m>& normals) {
  MS::Subdivision_parameters sp;
  sp.averaging_steps = s.averaging_steps;
  sp.natural_neighbor_pairs = s.natural_neighbor_pairs;
  Hooks_visitor<Oracle> visitor{&hooks};
  const auto np = CGAL::parameters::number_of_iterations(s.iterations)
                      .number_of_output_points(s.output_points)
                      .callback([&hooks](const MS::Progress& p) { return hooks.progress ? hooks.progress(p) : true; })
                      .visitor(std::ref(visitor));
  bool cancelled = false;
  try {
    cancelled = s.values && s.channels > 0
                    ? MS::subdivide_carrying<Concurrency>(points, *s.values, s.channels, oracle, masks, np, sp)
                          .cancelled
                    : MS::subdivide<Concurrency>(points, oracle, masks, np, sp).cancelled;
  } catch (...) {
    if (hooks.failed) hooks.failed(summary_of(oracle, false));
    throw;
  }
  if (hooks.subdivided) hooks.subdivided();
  if (s.normals && !cancelled) {
    MS::Alexa_adamson_parameters own_frame;  // (where the oracle has no normal: the frame of the output points)
    own_frame.manifold_dimension = m - 1;
    normals = MS::internal::output_normals(oracle, points, MS::Point_vector<m>(), MS::Point_vector<m>(),
                                           MS::Alexa_adamson_projector<m>(own_frame));
  }
  return !cancelled;
}

/// subdivides `points` with `oracle` and the masks of `s`.
template <int m, class Oracle>
bool subdivide_with_masks(MS::Point_vector<m>& points, Oracle& oracle, const Subdivision_settings& s,
                          Subdivision_hooks& hooks, MS::Point_vector<m>& normals) {
  switch (s.masks) {
    case Masks_kind::midpoint:
      return subdivide_with<m>(points, oracle, MS::Midpoint_masks(), s, hooks, normals);
    case Masks_kind::paper_reciprocal:
      return subdivide_with<m>(points, oracle, MS::Natural_neighbour_masks<MS::Reciprocal_distance_weights>(), s,
                               hooks, normals);
    default:
      return subdivide_with<m>(points, oracle, MS::Natural_neighbour_masks<MS::Uniform_weights>(), s, hooks,
                               normals);
  }
}

template <int m, class Oracle>
bool subdivide_point_cloud(MS::Point_vector<m>& points, const Subdivision_settings& s, Subdivision_hooks& hooks,
                           MS::Point_vector<m>& normals) {
  Oracle oracle(s.band, MS::Alexa_adamson_projector<m>(s.projection));
  return subdivide_with_masks<m>(points, oracle, s, hooks, normals);
}

template <int m>
bool subdivide_sphere(MS::Point_vector<m>& points, const Subdivision_settings& s, Subdivision_hooks& hooks,
                      MS::Point_vector<m>& normals) {
  MS::Exact_sphere_oracle<m> oracle(MS::Off_sphere_policy::refuse);
  return subdivide_with_masks<m>(points, oracle, s, hooks, normals);
}

template <int m>
bool subdivide_fast_marching(MS::Point_vector<m>& points, const Subdivision_settings& s, Subdivision_hooks& hooks,
                             MS::Point_vector<m>& normals) {
  return subdivide_point_cloud<m, Fast_marching<m>>(points, s, hooks, normals);
}

template <int m>
bool subdivide_extrinsic(MS::Point_vector<m>& points, const Subdivision_settings& s, Subdivision_hooks& hooks,
                         MS::Point_vector<m>& normals) {
  return subdivide_point_cloud<m, Extrinsic<m>>(points, s, hooks, normals);
}

template <int m>
void check_fast_marching(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection) {
  Fast_marching<m> oracle(band, MS::Alexa_adamson_projector<m>(projection));
}

template <int m>
void check_extrinsic(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection) {
  Extrinsic<m> oracle(band, MS::Alexa_adamson_projector<m>(projection));
}

}  // namespace detail

// ---------------------------------------------------------------------------
// Geodesic_distances (instantiated with the fast-marching oracle's runs, whose
// reset it shares)

template <int m>
struct Geodesic_distances<m>::Oracle {
  Oracle(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection)
      : oracle(band, MS::Alexa_adamson_projector<m>(projection)) {}
  detail::Fast_marching<m> oracle;
};

template <int m>
Geodesic_distances<m>::Geodesic_distances(const MS::Fast_marching_oracle_parameters& band,
                                          const MS::Alexa_adamson_parameters& projection) {
  MS::Fast_marching_oracle_parameters parameters = band;
  parameters.map_extent_factor = 0.;
  parameters.map_margin = 1.;
  parameters.chart_neighbors = 0;  // (the distances need the band: its Voronoi diagram comes with it)
  oracle_ = std::make_unique<Oracle>(parameters, projection);
}

template <int m>
Geodesic_distances<m>::~Geodesic_distances() = default;

template <int m>
void Geodesic_distances<m>::reset(const MS::Point_vector<m>& points) {
  oracle_->oracle.reset(points);
}

template <int m>
MS::Fast_marching_statistics Geodesic_distances<m>::statistics() const {
  return oracle_->oracle.statistics();
}

template <int m>
std::vector<std::string> Geodesic_distances<m>::warnings() const {
  return oracle_->oracle.warnings();
}

template <int m>
std::vector<double> Geodesic_distances<m>::distances_from(std::size_t source) const {
  return oracle_->oracle.distances_from(source);
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_SUBDIVIDE_RUNS_H
