// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the subdivision engine (subdivide.h) does on each level around the
// rules: the resets of the oracle (on the input, before the averaging), the
// coinciding points it merges, and the pairs of a partial refinement.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_SUBDIVISION_LEVELS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_SUBDIVISION_LEVELS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Progress.h>
#include <CGAL/Meshless_subdivision/internal/point_order.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// Values carried along with the points (see `subdivide_carrying()`):
/// `channels` numbers per point, point after point, in `values`.
struct Carried_rows {
  std::vector<double>* values = nullptr;
  std::size_t channels = 0;
  explicit operator bool() const { return values != nullptr && channels > 0; }
  /// writes to `out` (channels numbers) the sum of the rows `indices` with weights `w`
  void weighted_row(const std::vector<std::size_t>& indices, const std::vector<double>& w, double* out) const {
    std::fill(out, out + channels, 0.);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const double* row = values->data() + indices[k] * channels;
      for (std::size_t c = 0; c < channels; ++c) out[c] += w[k] * row[c];
    }
  }
};

/// removes from `points[first, end)` the points equal to an earlier point
/// of `points`, keeping the order of the rest, and their rows from
/// `carried` when it holds any; returns how many it removed.
template <int m>
std::size_t remove_coinciding_points(Point_vector<m>& points, std::size_t first,
                                     const Carried_rows& carried = Carried_rows()) {
  return remove_points_if_not<m>(
      points, [first](std::size_t i, std::size_t f) { return i < first || f == i; },
      carried ? carried.values : nullptr, carried.channels);
}

// whether `Oracle` has reset(points, Centroid_use)
template <class Oracle, class = void>
struct has_reset_for_use : std::false_type {};
template <class Oracle>
struct has_reset_for_use<Oracle, decltype(void(std::declval<Oracle&>().reset(
                                     std::declval<const Point_vector<Oracle::dimension>&>(), Centroid_use::any)))>
    : std::true_type {};

// whether `Oracle` has reset(points, natural_neighbor_pairs)
// whether the oracle has the optional `set_progress(std::function<bool(double)>)`
template <class Oracle, class = void>
struct has_set_progress : std::false_type {};
template <class Oracle>
struct has_set_progress<Oracle, decltype(void(std::declval<Oracle&>().set_progress(
                                    std::function<bool(double)>())))> : std::true_type {};

// runs `how()`, the reset of `oracle`, with its progress reported to
// `progress` when the oracle takes a progress function; returns false when
// `progress` cancelled it
template <class Oracle, class How>
bool reset_reporting(Oracle& oracle, const std::function<bool(double)>& progress, const How& how) {
  if constexpr (has_set_progress<Oracle>::value) {
    struct Clear {  // (the function refers to the caller's state: never left set)
      Oracle& o;
      ~Clear() { o.set_progress(std::function<bool(double)>()); }
    } clear{oracle};
    oracle.set_progress(progress);
    try {
      how();
    } catch (const Cancelled&) {
      return false;
    }
  } else {
    how();
  }
  return true;
}

template <class Oracle, class = void>
struct has_reset_with_pairs : std::false_type {};
template <class Oracle>
struct has_reset_with_pairs<Oracle, decltype(void(std::declval<Oracle&>().reset(
                                        std::declval<const Point_vector<Oracle::dimension>&>(),
                                        std::declval<const std::vector<std::array<std::size_t, 2>>&>())))>
    : std::true_type {};

// the object a named parameter given by value or by std::ref() refers to
template <class T>
T& unwrap_reference(T& t) {
  return t;
}
template <class T>
T& unwrap_reference(std::reference_wrapper<T>& t) {
  return t.get();
}

// whether the averaging masks of `Masks` are one-ring masks (N_p or {p} ∪ N_p):
// the optional `one_ring_averaging` of `SubdivisionMasks`, false when absent
template <class Masks, class = void>
struct has_one_ring_averaging : std::false_type {};
template <class Masks>
struct has_one_ring_averaging<Masks, typename std::enable_if<Masks::one_ring_averaging>::type> : std::true_type {};

// resets `oracle` on `points` before the averaging: telling it so when it
// can use it and the masks' averaging masks are one-ring masks
template <class Oracle, class Masks>
void reset_for_averaging(Oracle& oracle, const Point_vector<Oracle::dimension>& points, const Masks&) {
  if constexpr (has_reset_for_use<Oracle>::value && has_one_ring_averaging<Masks>::value)
    oracle.reset(points, Centroid_use::averaging);
  else
    oracle.reset(points);
}

// resets `oracle` on the input points, with their natural-neighbour pairs when given
template <class Oracle>
void reset_on_input(Oracle& oracle, const Point_vector<Oracle::dimension>& points,
                    const std::vector<std::array<std::size_t, 2>>& pairs) {
  if (pairs.empty()) {
    oracle.reset(points);
    return;
  }
  if constexpr (has_reset_with_pairs<Oracle>::value)
    oracle.reset(points, pairs);
  else
    throw std::invalid_argument(
        "natural_neighbor_pairs were given, but this oracle computes its own natural neighbours "
        "(it has no reset(points, pairs)): leave natural_neighbor_pairs empty");
}

// chooses `count` of the natural-neighbour pairs `pairs` of the oracle's
// points, spread evenly over the surface: by decreasing geodesic length
// (ties: the order of `pairs`), in passes that each take a pair only when
// neither of its points is in a pair taken before in the pass; returns the
// chosen pairs in the order of `pairs`.
template <class Oracle>
std::vector<std::array<std::size_t, 2>> longest_spread_pairs(const Oracle& oracle,
                                                             const std::vector<std::array<std::size_t, 2>>& pairs,
                                                             std::size_t count) {
  std::vector<double> length(pairs.size());
  for (std::size_t e = 0; e < pairs.size(); ++e) length[e] = oracle.geodesic_distance(pairs[e][0], pairs[e][1]);
  std::vector<std::size_t> order(pairs.size());
  for (std::size_t e = 0; e < order.size(); ++e) order[e] = e;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  std::vector<char> taken(pairs.size(), 0);
  std::vector<std::size_t> pass(oracle.number_of_points(), 0);
  std::size_t chosen = 0;
  for (std::size_t round = 1; chosen < count; ++round) {
    for (std::size_t e : order) {
      if (chosen == count) break;
      if (taken[e] || pass[pairs[e][0]] == round || pass[pairs[e][1]] == round) continue;
      taken[e] = 1;
      pass[pairs[e][0]] = pass[pairs[e][1]] = round;
      ++chosen;
    }
  }
  std::vector<std::array<std::size_t, 2>> out;
  out.reserve(count);
  for (std::size_t e = 0; e < pairs.size(); ++e)
    if (taken[e]) out.push_back(pairs[e]);
  return out;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_SUBDIVISION_LEVELS_H
