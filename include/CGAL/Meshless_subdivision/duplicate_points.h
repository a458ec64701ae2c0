// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Exact duplicates in a point set: found or merged, by the package's one
// duplicate finder (`internal::first_occurrences()`).

#ifndef CGAL_MESHLESS_SUBDIVISION_DUPLICATE_POINTS_H
#define CGAL_MESHLESS_SUBDIVISION_DUPLICATE_POINTS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/point_order.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionIO
/// returns the first repeated point of `points`: {i, j} with i < j and
/// points[i] == points[j] exactly, j as small as possible and i its first
/// occurrence; or nothing if all points are distinct.  O(n log n).
/// Throws `std::invalid_argument` if a coordinate is NaN or infinite.
template <int m>
std::optional<std::array<std::size_t, 2>> find_duplicate_points(const Point_vector<m>& points) {
  const std::vector<std::size_t> first = internal::first_occurrences<m>(points);
  for (std::size_t j = 0; j < first.size(); ++j)
    if (first[j] != j) return std::array<std::size_t, 2>{first[j], j};
  return std::nullopt;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// removes the exact duplicates from `points`, keeping the first occurrence of
/// each point and the order of the input; returns how many were removed.
/// O(n log n).  (0. and -0. are the same coordinate.)
/// Throws `std::invalid_argument` if a coordinate is NaN or infinite.
template <int m>
std::size_t merge_duplicate_points(Point_vector<m>& points) {
  return internal::remove_points_if_not<m>(points, [](std::size_t i, std::size_t first) { return i == first; });
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_DUPLICATE_POINTS_H
