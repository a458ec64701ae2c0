// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_ORDER_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_ORDER_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// orders points lexicographically by their coordinates.
template <int m>
struct Lexicographic_less {
  const Point_vector<m>* points;
  bool operator()(std::size_t a, std::size_t b) const {
    const Vector<m>& p = (*points)[a];
    const Vector<m>& q = (*points)[b];
    for (int i = 0; i < m; ++i) {
      if (p[i] < q[i]) return true;
      if (q[i] < p[i]) return false;
    }
    return false;
  }
};

/// returns the indices of `points` in lexicographic order, equal points in
/// increasing index order.
template <int m>
std::vector<std::size_t> lexicographic_order(const Point_vector<m>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("point " + std::to_string(i) +
                                  " has a NaN or infinite coordinate: duplicates cannot be decided");
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), Lexicographic_less<m>{&points});
  return order;
}

/// returns, for each point, the index of the first point equal to it (its
/// own index when no earlier point equals it): the one duplicate finder of
/// the package, by one lexicographic sort.  O(n log n).  (0. and -0. are the
/// same coordinate.)  Throws `std::invalid_argument` if a coordinate is NaN
/// or infinite.
template <int m>
std::vector<std::size_t> first_occurrences(const Point_vector<m>& points) {
  const std::vector<std::size_t> order = lexicographic_order<m>(points);
  std::vector<std::size_t> first(points.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    // (equal points are in increasing index order: a run starts at its first occurrence)
    first[order[k]] = k > 0 && points[order[k]] == points[order[k - 1]] ? first[order[k - 1]] : order[k];
  return first;
}

/// keeps the points i of `points` for which `keep(i, first)` holds, `first`
/// being `first_occurrences(points)`, in their order; returns how many it
/// removed.  `rows`, when given, holds `channels` values per point, and
/// keeps those of the points kept.
template <int m, class Keep>
std::size_t remove_points_if_not(Point_vector<m>& points, const Keep& keep, std::vector<double>* rows = nullptr,
                                 std::size_t channels = 0) {
  const std::vector<std::size_t> first = first_occurrences<m>(points);
  std::size_t out = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep(i, first[i])) {
      if (rows)
        std::copy(rows->begin() + std::ptrdiff_t(i * channels), rows->begin() + std::ptrdiff_t((i + 1) * channels),
                  rows->begin() + std::ptrdiff_t(out * channels));
      points[out++] = points[i];
    }
  const std::size_t removed = points.size() - out;
  points.resize(out);
  if (rows) rows->resize(out * channels);
  return removed;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_ORDER_H
