// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The start of a weighted centroid's descent (g_0 of the paper's Algorithm 2)
// for any model of Projector: the projected Euclidean centroid, or, beyond
// the projector's reach, the projection of the nearest mask point.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTED_START_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTED_START_H

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// returns g_0 of Algorithm 2 for a mask `points[indices]` of Euclidean
/// centroid `e`: the projection of `e` by `projector`; when `e` lies beyond
/// the projector's reach (a mask wrapped around a part thinner than its own
/// width), the projection of the mask point nearest to `e` among those that
/// project (tried in increasing distance to e), or, when none does (they are
/// all stray points, beyond the projector's support from the others), the
/// nearest point itself.  `*far_starts` (when given) counts the starts that
/// are not the projection of `e`.
template <class Projector, class Points, class Counter = std::size_t>
typename Points::value_type project_or_nearest_of(const Projector& projector, const Points& points,
                                                  const std::vector<std::size_t>& indices,
                                                  const typename Points::value_type& e,
                                                  Counter* far_starts = nullptr) {
  try {
    return projector.project(e);
  } catch (const std::runtime_error&) {
    if (indices.empty()) throw;
  }
  if (far_starts) ++*far_starts;
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(indices.size());
  for (std::size_t i : indices) order.push_back({(points[i] - e).squaredNorm(), i});
  std::sort(order.begin(), order.end());
  for (const auto& c : order) {
    try {
      return projector.project(points[c.second]);
    } catch (const std::runtime_error&) {
    }
  }
  return points[order.front().second];
}

}  // namespace internal

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTED_START_H
