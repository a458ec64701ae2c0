// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial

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

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_ORDER_H
