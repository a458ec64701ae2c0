// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The subdivision engine: Algorithm 1 of the paper over any DistanceOracle.

#ifndef CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H
#define CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Masks.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>
#include <CGAL/Meshless_subdivision/internal/point_order.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionEngine
/// What the engine reports to a progress callback.
struct Progress {
  int iteration = 0;            ///< the iteration under way, from 1
  int iterations = 0;           ///< the iterations asked for
  const char* phase = "";       ///< "neighbours", "refinement" or "averaging"
  double fraction = 0.;         ///< the fraction of the phase done, in [0, 1]
};

/// \ingroup PkgMeshlessSubdivisionEngine
/// What `subdivide()` measured, level by level.
struct Subdivision_report {
  /// the number of points before the first iteration and after each one
  std::vector<std::size_t> sizes;
  /// per iteration, the number of natural-neighbour pairs (= inserted points)
  std::vector<std::size_t> pairs;
  /// per iteration, the refinement points that coincided exactly with an
  /// earlier one and were merged into it.  The paper's rule with uniform
  /// weights gives two pairs the same point when their joint neighbourhoods
  /// N_p ∪ N_q are the same set (it happens around adjacent points of valence 4).
  /// Points that the averaging moves to the same spot (the same averaging
  /// neighbourhood, seen on unevenly sampled real shapes) are merged too and
  /// counted here.
  std::vector<std::size_t> merged;
};

/// \ingroup PkgMeshlessSubdivisionEngine
/// The options of `subdivide()`.  (CGAL's named-parameter chain has a fixed
/// set of tags that a package outside CGAL cannot extend; these options are
/// the package's one mechanism for its own settings.)
struct Subdivision_options {
  /// the number of iterations of Algorithm 1
  int iterations = 1;
  /// how many times the averaging rule runs after each refinement (the paper
  /// runs it once; its Sec. 7 suggests more); each run recomputes the
  /// natural neighbours of the current positions first
  int averaging_steps = 1;
  /// set when `oracle.reset(points)` has already been called on exactly the
  /// input points (e.g. by farthest point simplification): the first
  /// iteration then reuses the oracle's natural neighbours
  bool oracle_is_reset = false;
  /// called between blocks of work; returning false cancels the subdivision
  std::function<bool(const Progress&)> callback;
  /// if not null, receives the sizes and counts of every level
  Subdivision_report* report = nullptr;
};

namespace internal {

/// removes from `points[first, end)` the points equal to an earlier point
/// of `points`, keeping the order of the rest; returns how many it removed.
template <int m>
std::size_t remove_coinciding_points(Point_vector<m>& points, std::size_t first) {
  const std::vector<std::size_t> order = lexicographic_order<m>(points);
  std::vector<char> drop(points.size(), 0);
  std::size_t removed = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (points[order[k]] == points[order[k - 1]] && order[k] >= first) {
      drop[order[k]] = 1;  // order[k-1] < order[k] holds within a run of equal points
      ++removed;
    }
  if (removed == 0) return 0;
  std::size_t out = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!drop[i]) points[out++] = points[i];
  points.resize(out);
  return removed;
}

// whether `Oracle` has reset(points, Centroid_use)
template <class Oracle, class = void>
struct has_reset_for_use : std::false_type {};
template <class Oracle>
struct has_reset_for_use<Oracle, decltype(void(std::declval<Oracle&>().reset(
                                     std::declval<const Point_vector<Oracle::dimension>&>(), Centroid_use::any)))>
    : std::true_type {};

// whether the averaging masks of `Masks` are one-ring masks (N_p or {p} ∪ N_p)
template <class Masks, class = void>
struct has_one_ring_averaging : std::false_type {};
template <class Masks>
struct has_one_ring_averaging<Masks, typename std::enable_if<Masks::one_ring_averaging>::type> : std::true_type {};

// resets `oracle` on `points` before the averaging: telling it so when it
// can use it and the masks are one-ring masks
template <class Oracle, class Masks>
void reset_for_averaging(Oracle& oracle, const Point_vector<Oracle::dimension>& points, const Masks&) {
  if constexpr (has_reset_for_use<Oracle>::value && has_one_ring_averaging<Masks>::value)
    oracle.reset(points, Centroid_use::averaging);
  else
    oracle.reset(points);
}

}  // namespace internal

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

/// \ingroup PkgMeshlessSubdivisionEngine
/// applies the refinement rule to the oracle's current point set: appends to
/// `points` one point per unordered natural-neighbour pair {p, q}, in the
/// order of `neighbour_pairs()`: the weighted geodesic centroid of the
/// masks' refinement neighbourhood (for the paper's masks N_p ∪ N_q, which
/// holds p and q).  Returns false if `progress` cancelled (then `points` is
/// unchanged).
/// \pre `oracle.reset(points)` was called.
/// \tparam Masks a model of `SubdivisionMasks` or of `SubdivisionWeights`
/// (then the paper's masks with those weights).
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks, class ProgressFn>
bool refine(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks_or_weights,
            const ProgressFn& progress) {
  const auto& masks = internal::as_masks(masks_or_weights);
  const auto pairs = neighbour_pairs(oracle);
  Point_vector<Oracle::dimension> inserted(pairs.size());
  auto body = [&](std::size_t e) {
    std::vector<std::size_t> indices;
    std::vector<double> w;
    masks.refinement_mask(oracle, pairs[e][0], pairs[e][1], indices, w);
    inserted[e] = oracle.weighted_centroid(indices, w);
  };
  if (!internal::parallel_for_with_progress<ConcurrencyTag>(pairs.size(), body, progress)) return false;
  points.insert(points.end(), inserted.begin(), inserted.end());
  return true;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// applies the averaging rule: every point p moves to the weighted geodesic
/// centroid of the masks' averaging neighbourhood (for the paper's masks N_p,
/// p excluded), all computed from the positions before the step.  Returns
/// false if `progress` cancelled (then `points` is unchanged).
/// \pre `oracle.reset(points)` was called.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Masks, class ProgressFn>
bool average(Point_vector<Oracle::dimension>& points, const Oracle& oracle, const Masks& masks_or_weights,
             const ProgressFn& progress) {
  const auto& masks = internal::as_masks(masks_or_weights);
  Point_vector<Oracle::dimension> moved(points.size());
  auto body = [&](std::size_t p) {
    if (oracle.natural_neighbors(p).empty()) {
      moved[p] = oracle.points()[p];  // an isolated point has nothing to average with
      return;
    }
    std::vector<std::size_t> indices;
    std::vector<double> w;
    masks.averaging_mask(oracle, p, indices, w);
    moved[p] = oracle.weighted_centroid(indices, w);
  };
  if (!internal::parallel_for_with_progress<ConcurrencyTag>(points.size(), body, progress)) return false;
  points.swap(moved);
  return true;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// runs `options.iterations` iterations of meshless subdivision (Algorithm 1)
/// on `points`: refinement over the natural neighbours of the current set,
/// then `options.averaging_steps` times the natural neighbours of the refined
/// set and the averaging rule.  On a closed genus-0 surface with exact
/// natural neighbours, each iteration maps n points to 4n - 6 (less the
/// coinciding refinement points it merges, see `Subdivision_report`).
///
/// Returns false if the callback cancelled; `points` is then unchanged.
/// The result does not depend on the number of threads.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
/// \tparam Oracle a model of `DistanceOracle`.
/// \tparam Weights a model of `SubdivisionWeights` (the paper's masks with
/// these weights) or of `SubdivisionMasks`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Oracle, class Weights = Uniform_weights>
bool subdivide(Point_vector<Oracle::dimension>& points, Oracle& oracle, const Weights& weights = Weights(),
               const Subdivision_options& options = Subdivision_options()) {
  if (options.iterations < 0) throw std::invalid_argument("the number of iterations must be >= 0");
  if (options.averaging_steps < 0) throw std::invalid_argument("the number of averaging steps must be >= 0");
  Point_vector<Oracle::dimension> current = points;
  Progress info;
  info.iterations = options.iterations;
  auto report = [&](const char* phase) {
    return [&, phase](double f) {
      info.phase = phase;
      info.fraction = f;
      return !options.callback || options.callback(info);
    };
  };
  Subdivision_report levels;
  levels.sizes.push_back(current.size());
  for (int it = 1; it <= options.iterations; ++it) {
    info.iteration = it;
    if (!report("neighbours")(0.)) return false;
    if (it > 1 || !options.oracle_is_reset) oracle.reset(current);
    const std::size_t before = current.size();
    if (!refine<ConcurrencyTag>(current, oracle, weights, report("refinement"))) return false;
    levels.pairs.push_back(current.size() - before);
    levels.merged.push_back(internal::remove_coinciding_points<Oracle::dimension>(current, before));
    for (int s = 0; s < options.averaging_steps; ++s) {
      if (!report("neighbours")(0.)) return false;
      internal::reset_for_averaging(oracle, current, internal::as_masks(weights));
      if (!average<ConcurrencyTag>(current, oracle, weights, report("averaging"))) return false;
      // two points with the same averaging neighbourhood move to the same spot
      levels.merged.back() += internal::remove_coinciding_points<Oracle::dimension>(current, 0);
    }
    levels.sizes.push_back(current.size());
  }
  points.swap(current);
  if (options.report) *options.report = levels;
  return true;
}

/// \ingroup PkgMeshlessSubdivisionEngine
/// subdivides a range of user points (any point type with a
/// `MeshlessSubdivisionTraits` model; CGAL 3D points and `std::array<double,m>`
/// need none): returns the subdivided points, or an empty vector if cancelled.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Oracle,
          class Weights = Uniform_weights,
          class Traits = typename Default_point_traits<typename PointRange::value_type>::type>
std::vector<typename Traits::Point> subdivide_point_set(const PointRange& input, Oracle& oracle,
                                                        const Weights& weights = Weights(),
                                                        const Subdivision_options& options = Subdivision_options()) {
  static_assert(Traits::dimension == Oracle::dimension, "the oracle's dimension is not the points'");
  auto v = to_vectors<Traits>(input);
  if (!subdivide<ConcurrencyTag>(v, oracle, weights, options)) return {};
  return from_vectors<Traits>(v);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_H
