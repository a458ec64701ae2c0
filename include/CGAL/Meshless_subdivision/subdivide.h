// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The subdivision engine: Algorithm 1 of the paper over any DistanceOracle,
// and its front door for user point ranges, `subdivide_point_set()`.

#ifndef CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H
#define CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Masks.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Progress.h>
#include <CGAL/Meshless_subdivision/Subdivision_parameters.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/internal/output_normals.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>
#include <CGAL/Meshless_subdivision/internal/point_range.h>
#include <CGAL/Meshless_subdivision/internal/subdivision_levels.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionEngine
/// returns the unordered natural-neighbour pairs {p, q} (p < q) of the
/// oracle's current point set, in increasing order.
template <class Oracle>
std::vector<std::array<std::size_t, 2>> neighbour_pairs(const Oracle& oracle) {
  std::vector<std::array<std::size_t, 2>> pairs;
  for (std::size_t p = 0; p < oracle.number_of_points(); ++p)
    for (std::size_t q : oracle.natural_neighbors(p))
      if (q > p) pairs.push_back({p, q});
  return pairs;
}

template <class ConcurrencyTag, class Oracle, class Masks, class ProgressFn>
bool refine_pairs(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks,
                  const std::vector<std::array<std::size_t, 2>>& pairs, const ProgressFn& progress,
                  const internal::Carried_rows& carried = internal::Carried_rows());

/// \ingroup PkgMeshlessSubdivisionEngine
/// applies the refinement rule to the oracle's current point set: appends to
/// `points` one point per unordered natural-neighbour pair {p, q}, in the
/// order of `neighbour_pairs()`: the weighted geodesic centroid of the
/// masks' refinement neighbourhood (for the paper's masks N_p ∪ N_q, which
/// holds p and q).  `progress(fraction)` is called between blocks of pairs;
/// returns false if it cancelled (then `points` is unchanged).
/// \pre `oracle.reset(points)` was called.
/// \tparam Masks a model of `SubdivisionMasks`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks, class ProgressFn>
bool refine(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks,
            const ProgressFn& progress) {
  return refine_pairs<ConcurrencyTag>(points, oracle, masks, neighbour_pairs(oracle), progress);
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// the same as `refine()` for the natural-neighbour pairs `pairs` only
/// (pairs of `neighbour_pairs(oracle)`): appends one point per pair, in their order.
/// (`carried`: rows of values appended alike, see `subdivide_carrying()`.)
/// \pre `oracle.reset(points)` was called.
/// \tparam Masks a model of `SubdivisionMasks`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks, class ProgressFn>
bool refine_pairs(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks,
                  const std::vector<std::array<std::size_t, 2>>& pairs, const ProgressFn& progress,
                  const internal::Carried_rows& carried) {
  Point_vector<Oracle::dimension> inserted(pairs.size());
  std::vector<double> rows(carried ? pairs.size() * carried.channels : 0);
  auto body = [&](std::size_t e) {
    std::vector<std::size_t> indices;
    std::vector<double> w;
    masks.refinement_mask(oracle, pairs[e][0], pairs[e][1], indices, w);
    inserted[e] = oracle.weighted_centroid(indices, w);
    if (carried) carried.weighted_row(indices, w, rows.data() + e * carried.channels);
  };
  if (!internal::parallel_for_with_progress<ConcurrencyTag>(pairs.size(), body, progress)) return false;
  points.insert(points.end(), inserted.begin(), inserted.end());
  if (carried) carried.values->insert(carried.values->end(), rows.begin(), rows.end());
  return true;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// applies the averaging rule: every point p moves to the weighted geodesic
/// centroid of the masks' averaging neighbourhood (for the paper's masks N_p,
/// p excluded), all computed from the positions before the step.  Returns
/// false if `progress` cancelled (then `points` is unchanged).  (`carried`:
/// rows of values averaged alike, see `subdivide_carrying()`.)
/// \pre `oracle.reset(points)` was called.
/// \tparam Masks a model of `SubdivisionMasks`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks, class ProgressFn>
bool average(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks,
             const ProgressFn& progress, const internal::Carried_rows& carried = internal::Carried_rows()) {
  Point_vector<Oracle::dimension> moved(points.size());
  std::vector<double> rows(carried ? carried.values->size() : 0);
  auto body = [&](std::size_t p) {
    std::vector<std::size_t> indices;
    std::vector<double> w;
    if (oracle.natural_neighbors(p).empty()) {
      moved[p] = oracle.points()[p];  // an isolated point has nothing to average with
      indices.assign(1, p);
      w.assign(1, 1.);
    } else {
      masks.averaging_mask(oracle, p, indices, w);
      moved[p] = oracle.weighted_centroid(indices, w);
    }
    if (carried) carried.weighted_row(indices, w, rows.data() + p * carried.channels);
  };
  if (!internal::parallel_for_with_progress<ConcurrencyTag>(points.size(), body, progress)) return false;
  points.swap(moved);
  if (carried) carried.values->swap(rows);
  return true;
}

namespace internal {

// subdivide() (see there), carrying the rows of `values` along when given
template <class ConcurrencyTag, class Oracle, class Masks, class NamedParameters>
Subdivision_report run_subdivision(Point_vector<Oracle::dimension>& points, Oracle& oracle, const Masks& masks,
                                   const NamedParameters& np, const Subdivision_parameters& parameters,
                                   const Carried_rows* values) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  static_assert(is_named_parameters<NamedParameters>::value,
                "the fourth argument of subdivide() must be CGAL named parameters (CGAL::parameters::...)");
  constexpr bool has_iterations =
      has_named_parameter<NamedParameters, internal_np::number_of_iterations_t>::value;
  const std::size_t target =
      std::size_t(choose_parameter(get_parameter(np, internal_np::number_of_output_points), std::size_t(0)));
  const bool has_target = target > 0;
  int iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 1);
  if (has_target) {
    if (target < points.size())
      throw std::invalid_argument("asked for " + std::to_string(target) + " output points, fewer than the " +
                                  std::to_string(points.size()) +
                                  " input points: the subdivision only adds points; ask for at least " +
                                  std::to_string(points.size()));
    // the iterations of about 4n points each that reach the target, for the
    // progress, at most number_of_iterations when given
    int needed = 0;
    for (double n = double(points.size()); n < double(target); n = 4. * n - 6.) ++needed;
    iterations = has_iterations ? std::min(iterations, needed) : needed;
  }
  const auto callback = choose_parameter(get_parameter(np, internal_np::callback), [](const Progress&) { return true; });
  typedef typename internal_np::Lookup_named_param_def<internal_np::visitor_t, NamedParameters,
                                                       Default_subdivision_visitor>::type Visitor;
  Visitor visitor_copy = choose_parameter<Visitor>(get_parameter(np, internal_np::visitor));
  auto& visitor = unwrap_reference(visitor_copy);  // (std::ref(v) visits v itself)
  if (iterations < 0) throw std::invalid_argument("the number of iterations must be >= 0");
  if (parameters.averaging_steps < 0) throw std::invalid_argument("the number of averaging steps must be >= 0");

  Subdivision_report levels;
  Point_vector<Oracle::dimension> current = points;
  std::vector<double> current_values;  // (the caller's values are changed only at the end)
  if (values) current_values = *values->values;
  const Carried_rows carried{values ? &current_values : nullptr, values ? values->channels : 0};
  Progress info;
  info.iterations = iterations;
  info.steps = 2 * (1 + parameters.averaging_steps);  // each reset and each rule
  auto report = [&](const char* phase, int step) {
    return [&, phase, step](double f) {
      info.phase = phase;
      info.step = step;
      info.fraction = f;
      return bool(callback(static_cast<const Progress&>(info)));
    };
  };
  auto reset = [&](int step, auto&& how) {
    if (!report("neighbours", step)(0.)) return false;
    visitor.before_reset(oracle, info);
    if (!reset_reporting(oracle, report("neighbours", step), how)) return false;
    visitor.after_reset(oracle, info);
    return report("neighbours", step)(1.);
  };
  levels.sizes.push_back(current.size());
  const int most = has_target && !has_iterations ? std::numeric_limits<int>::max() : iterations;
  for (int it = 1; it <= most && (!has_target || current.size() < target); ++it) {
    info.iteration = it;
    info.iterations = std::max(info.iterations, it);
    const bool input = it == 1;
    if (!reset(0, [&] {
          if (input)
            reset_on_input(oracle, current, parameters.natural_neighbor_pairs);
          else
            oracle.reset(current);
        }))
      return Subdivision_report{true, {}, {}, {}};
    const std::size_t before = current.size();
    std::vector<std::array<std::size_t, 2>> pairs = neighbour_pairs(oracle);
    const bool last = has_target && before + pairs.size() > target;  // a partial refinement, the last
    if (last) pairs = longest_spread_pairs(oracle, pairs, target - before);
    if (has_target && pairs.empty()) break;  // (no natural neighbours: nothing to insert)
    if (!Meshless_subdivision::refine_pairs<ConcurrencyTag>(current, oracle, masks, pairs, report("refinement", 1), carried))
      return Subdivision_report{true, {}, {}, {}};
    levels.pairs.push_back(current.size() - before);
    levels.merged.push_back(remove_coinciding_points<Oracle::dimension>(current, before, carried));
    for (int s = 0; s < parameters.averaging_steps; ++s) {
      if (!reset(2 + 2 * s, [&] { reset_for_averaging(oracle, current, masks); }))
        return Subdivision_report{true, {}, {}, {}};
      if (!Meshless_subdivision::average<ConcurrencyTag>(current, oracle, masks, report("averaging", 3 + 2 * s), carried))
        return Subdivision_report{true, {}, {}, {}};
      // two points with the same averaging neighbourhood move to the same spot
      levels.merged.back() += remove_coinciding_points<Oracle::dimension>(current, 0, carried);
    }
    levels.sizes.push_back(current.size());
    if (last) break;
  }
  points.swap(current);
  if (values) values->values->swap(current_values);
  return levels;
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionEngine
/// runs meshless subdivision (Algorithm 1) on `points`, in the engine's own
/// coordinates: each iteration refines over the natural neighbours of the
/// current set, then `parameters.averaging_steps` times resets the oracle on
/// the refined set and applies the averaging rule.  On a closed genus-0
/// surface with exact natural neighbours, each iteration maps n points to
/// 4n - 6 (less the coinciding refinement points it merges, see
/// `Subdivision_report`).  The result does not depend on the number of threads.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
/// \tparam Oracle a model of `DistanceOracle`.
/// \tparam Masks a model of `SubdivisionMasks`; the default is the paper's
///   rules with uniform weights.
/// \param points the points, replaced by the subdivided points.
/// \param oracle the oracle, reset on every level.
/// \param masks the rules' masks.
/// \param np CGAL named parameters: `number_of_iterations` (default 1);
///   `number_of_output_points` N (default 0: none): whole iterations while
///   they keep the points at most N, then a last refinement that inserts
///   only the N - n points needed (n the points before it), at the
///   natural-neighbour pairs of greatest geodesic length, taken in passes
///   in which no point is in two chosen pairs (so spread over the surface),
///   then the averaging; the output has N points less those the averaging
///   merges (see `Subdivision_report`); N must be at least the number of
///   input points; with N, `number_of_iterations`, when given, is the most
///   iterations run (the partial one included);
///   `callback`, a callable taking a `Progress` (or a `double`, the fraction
///   done) and returning false to cancel; `visitor`, a model of
///   `SubdivisionVisitor`.
/// \param parameters the package's own settings.
/// \returns the report of the levels; when cancelled, `cancelled` is set
///   and `points` is unchanged.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks = Natural_neighbour_masks<>,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
typename std::enable_if<internal::is_masks<Masks>::value, Subdivision_report>::type subdivide(
    Point_vector<Oracle::dimension>& points, Oracle& oracle, const Masks& masks = Masks(),
    const NamedParameters& np = CGAL::parameters::default_values(),
    const Subdivision_parameters& parameters = Subdivision_parameters()) {
  static_assert(internal::is_named_parameters<NamedParameters>::value,
                "the fourth argument of subdivide() must be CGAL named parameters (CGAL::parameters::...)");
  return internal::run_subdivision<ConcurrencyTag>(points, oracle, masks, np, parameters, nullptr);
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// the same as `subdivide(points, oracle, masks, np, parameters)`, carrying
/// per-point values (colours, intensities, any scalar per point) along:
/// `values` holds `channels` numbers per point, point after point
/// (`values.size() == channels * points.size()`).  Each inserted point takes
/// the weighted average of the values of its refinement mask with the
/// centroid's weights, each averaged point that of its averaging mask, and a
/// merged point keeps the values of the point it merges into.  On return
/// `values` holds `channels` numbers per output point, in the order of
/// `points`; when cancelled, both are unchanged.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks = Natural_neighbour_masks<>,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Subdivision_report subdivide_carrying(Point_vector<Oracle::dimension>& points, std::vector<double>& values,
                                      std::size_t channels, Oracle& oracle, const Masks& masks = Masks(),
                                      const NamedParameters& np = CGAL::parameters::default_values(),
                                      const Subdivision_parameters& parameters = Subdivision_parameters()) {
  static_assert(internal::is_masks<Masks>::value, "the fifth argument of subdivide_carrying() must be masks");
  if (channels == 0 ? !values.empty() : values.size() != channels * points.size())
    throw std::invalid_argument("subdivide_carrying(): " + std::to_string(values.size()) + " values for " +
                                std::to_string(points.size()) + " points of " + std::to_string(channels) +
                                " values each; give channels values per point");
  const internal::Carried_rows carried{&values, channels};
  return internal::run_subdivision<ConcurrencyTag>(points, oracle, masks, np, parameters, &carried);
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// the same as `subdivide(points, oracle, masks, np, parameters)` with the
/// paper's masks and uniform weights.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class NamedParameters>
typename std::enable_if<!internal::is_masks<NamedParameters>::value, Subdivision_report>::type subdivide(
    Point_vector<Oracle::dimension>& points, Oracle& oracle, const NamedParameters& np,
    const Subdivision_parameters& parameters = Subdivision_parameters()) {
  static_assert(internal::is_named_parameters<NamedParameters>::value,
                "the third argument of subdivide() must be a model of SubdivisionMasks (for weights w: "
                "Natural_neighbour_masks<W>(w)) or CGAL named parameters");
  return subdivide<ConcurrencyTag>(points, oracle, Natural_neighbour_masks<>(), np, parameters);
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// subdivides a range of user points (Algorithm 1, see `subdivide()`) and
/// writes the subdivided points to `output`.
///
/// The range is read as CGAL's point set processing functions read it: a
/// range of points; a range of records (`std::pair<Point_3, Vector_3>`,
/// tuples, structs) with the named parameter `point_map`
/// (`CGAL::First_of_pair_property_map`, `CGAL::Nth_of_tuple_property_map`,
/// ...); a `CGAL::Point_set_3`, whose own point map is the default; its
/// `points()` range.
///
/// \tparam PointRange a range of points, or of records holding a point read
///   by the named parameter `point_map`.
/// \tparam Oracle a model of `DistanceOracle` of the points' dimension.
/// \tparam OutputIterator an output iterator of the point type.
/// \tparam Masks a model of `SubdivisionMasks`.
/// \param input the points (or records holding them).
/// \param oracle the oracle, reset on every level.
/// \param output where the subdivided points go.
/// \param masks the rules' masks.
/// \param np CGAL named parameters: `point_map` (default: the identity, or
///   the point map of a `Point_set_3`), `geom_traits` (a model of
///   `MeshlessSubdivisionTraits` for the point type; default
///   `Default_point_traits`), and those of `subdivide()`:
///   `number_of_iterations`, `callback`, `visitor`.
/// \param parameters the package's own settings.
/// \returns the report of the levels; when cancelled, `cancelled` is set and
///   nothing is written to `output`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Oracle, class OutputIterator,
          class Masks = Natural_neighbour_masks<>, class NamedParameters = CGAL::parameters::Default_named_parameters>
typename std::enable_if<internal::is_masks<Masks>::value, Subdivision_report>::type subdivide_point_set(
    const PointRange& input, Oracle& oracle, OutputIterator output, const Masks& masks = Masks(),
    const NamedParameters& np = CGAL::parameters::default_values(),
    const Subdivision_parameters& parameters = Subdivision_parameters()) {
  typedef internal::Point_range_access<PointRange, NamedParameters> Access;
  typedef typename Access::Traits Traits;
  static_assert(Traits::dimension == Oracle::dimension, "the oracle's dimension is not the points'");
  Point_vector<Traits::dimension> v = Access::points(input, np);
  Subdivision_report report = subdivide<ConcurrencyTag>(v, oracle, masks, np, parameters);
  if (report.cancelled) return report;
  for (const auto& x : v) *output++ = Traits::construct(x);
  return report;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// the same as `subdivide_point_set(input, oracle, output, masks, np,
/// parameters)` with the paper's masks and uniform weights.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Oracle, class OutputIterator,
          class NamedParameters>
typename std::enable_if<!internal::is_masks<NamedParameters>::value, Subdivision_report>::type
subdivide_point_set(const PointRange& input, Oracle& oracle, OutputIterator output, const NamedParameters& np,
                    const Subdivision_parameters& parameters = Subdivision_parameters()) {
  static_assert(internal::is_named_parameters<NamedParameters>::value,
                "the fourth argument of subdivide_point_set() must be a model of SubdivisionMasks (for weights "
                "w: Natural_neighbour_masks<W>(w)) or CGAL named parameters");
  return subdivide_point_set<ConcurrencyTag>(input, oracle, output, Natural_neighbour_masks<>(), np, parameters);
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// subdivides a range of user points as `subdivide_point_set()` does and
/// writes to `output` each subdivided point with the unit normal of the
/// surface there, as a `std::pair<Point, Normal>` (the pairs that CGAL's
/// `edge_aware_upsample_point_set()` writes, and that
/// `CGAL::First_of_pair_property_map` and `CGAL::Second_of_pair_property_map`
/// read back).
///
/// The normal at a point is the normal of the oracle's frame of the surface
/// there: the oracle's `normal()` when it has one (the exact sphere oracle:
/// x / |x|), else its projector's `normal()` (the fast-marching and the
/// extrinsic oracles: the normal of the quadric that the Alexa-Adamson
/// projection fits to the points of the oracle's last level near x; within
/// 0.19 degrees of x / |x| on the 1592 points of one iteration from 400 of the
/// unit sphere), else that of an `Alexa_adamson_projector` on the output
/// points.  The orientation follows the input's normals when
/// it has them (the named parameter `normal_map`, or the normals of a
/// `Point_set_3` that has them): each output normal agrees with that of the
/// nearest input point.  Without input normals the normals are oriented
/// consistently over the graph of the 10 nearest neighbours of the output
/// points (from the best agreeing neighbours on, as Hoppe et al.), then each
/// connected part is turned outward: sum (x - c) . n > 0 over the part, c its
/// centroid, which on a closed surface is the outward orientation.  Normals
/// exist on hypersurfaces (manifold dimension m - 1) only.
///
/// \tparam PointRange as for `subdivide_point_set()`.
/// \tparam Oracle a model of `DistanceOracle` of the points' dimension.
/// \tparam PointNormalOutputIterator an output iterator of
///   `std::pair<Point, Normal>`, where `Normal` is the traits' `Normal`
///   (`K::Vector_3` for the points of a CGAL kernel `K`), or `Vector<m>`
///   when the traits have none.
/// \tparam Masks a model of `SubdivisionMasks`.
/// \param input the points (or records holding them, and their normals).
/// \param oracle the oracle, reset on every level.
/// \param output where the subdivided points and their normals go.
/// \param masks the rules' masks.
/// \param np CGAL named parameters: those of `subdivide_point_set()` and
///   `normal_map` (the input's normals, default: none, or those of a
///   `Point_set_3` that has them), which only orients the output normals.
/// \param parameters the package's own settings.
/// \returns the report of the levels; when cancelled, `cancelled` is set and
///   nothing is written to `output`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Oracle,
          class PointNormalOutputIterator, class Masks = Natural_neighbour_masks<>,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
typename std::enable_if<internal::is_masks<Masks>::value, Subdivision_report>::type
subdivide_point_set_with_normals(const PointRange& input, Oracle& oracle, PointNormalOutputIterator output,
                                 const Masks& masks = Masks(),
                                 const NamedParameters& np = CGAL::parameters::default_values(),
                                 const Subdivision_parameters& parameters = Subdivision_parameters()) {
  typedef internal::Point_range_access<PointRange, NamedParameters> Access;
  typedef typename Access::Traits Traits;
  typedef internal::Normal_of<Traits> Normal_of;
  static_assert(Traits::dimension == Oracle::dimension, "the oracle's dimension is not the points'");
  const Point_vector<Traits::dimension> in = Access::points(input, np);
  const Point_vector<Traits::dimension> in_normals = Access::normals(input, np);
  Point_vector<Traits::dimension> v = in;
  Subdivision_report report = subdivide<ConcurrencyTag>(v, oracle, masks, np, parameters);
  if (report.cancelled) return report;
  Alexa_adamson_parameters own_frame;  // (where the oracle has no normal: the frame of the output points)
  own_frame.manifold_dimension = Traits::dimension - 1;
  const Point_vector<Traits::dimension> normals =
      internal::output_normals(oracle, v, in, in_normals, Alexa_adamson_projector<Traits::dimension>(own_frame));
  for (std::size_t i = 0; i < v.size(); ++i)
    *output++ = std::make_pair(Traits::construct(v[i]), Normal_of::construct(normals[i]));
  return report;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// the same as `subdivide_point_set_with_normals(input, oracle, output,
/// masks, np, parameters)` with the paper's masks and uniform weights.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Oracle,
          class PointNormalOutputIterator, class NamedParameters>
typename std::enable_if<!internal::is_masks<NamedParameters>::value, Subdivision_report>::type
subdivide_point_set_with_normals(const PointRange& input, Oracle& oracle, PointNormalOutputIterator output,
                                 const NamedParameters& np,
                                 const Subdivision_parameters& parameters = Subdivision_parameters()) {
  static_assert(internal::is_named_parameters<NamedParameters>::value,
                "the fourth argument of subdivide_point_set_with_normals() must be a model of SubdivisionMasks "
                "or CGAL named parameters");
  return subdivide_point_set_with_normals<ConcurrencyTag>(input, oracle, output, Natural_neighbour_masks<>(), np,
                                                          parameters);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H
