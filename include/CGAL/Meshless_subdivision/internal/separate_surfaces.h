// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Whether the parts of a natural-neighbour graph that the thin band cut
// apart are separate surfaces (close sheets) or one surface cut by a band
// too thin.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_SEPARATE_SURFACES_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_SEPARATE_SURFACES_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Chart_neighbors.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The surfaces found by `separate_surfaces()`.
struct Surface_parts {
  std::vector<std::size_t> part;  // each point's surface, numbered in the order of their first points
  std::vector<std::size_t> size;  // the points of each
  std::size_t surfaces = 0;
  double gap = 0.;  // the shortest distance between points of two of them
};

/// returns whether the parts of more than `small` points of a graph of the
/// `points` (`of[i]`: the part of point i, `size[c]`: the points of part c;
/// smaller parts are attached by the repair) are separate surfaces of
/// dimension `d`, and if so labels them in `found`:
/// - each is sampled on its own: most of each point's nearest neighbours
///   (`knn`) lie in its part (else the cut runs through the sampling: a band
///   too thin);
/// - they face each other: wherever a point has a point of another part
///   within `reach` (`grid`: the points' hash grid), the nearest such point
///   lies more than 45 degrees off its tangent plane (the local PCA of its
///   neighbours in its own part), at 19 of 20 such points at least (a gap
///   that cuts one surface lies along it).
/// A small part goes with the surface of its nearest neighbour in one.
template <int m>
bool separate_surfaces(const Point_vector<m>& points, const K_nearest_neighbors<m>& knn,
                       const std::vector<std::size_t>& of, const std::vector<std::size_t>& size, std::size_t small,
                       const Point_hash_grid<m>& grid, double reach, int d, Surface_parts& found) {
  const std::size_t n = points.size(), k = knn.k;
  const auto large = [&](std::size_t i) { return size[of[i]] > small; };
  for (std::size_t i = 0; i < n; ++i) {
    if (!large(i)) continue;
    std::size_t own = 0;
    for (std::size_t j = 0; j < k; ++j) own += of[knn.index[i * k + j]] == of[i];
    if (2 * own < k) return false;
  }
  double gap = std::numeric_limits<double>::infinity();
  std::size_t facing = 0, along = 0;
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < n; ++i) {
    if (!large(i)) continue;
    std::size_t across = n;
    double best = std::numeric_limits<double>::infinity();
    grid.for_each_in_ball(points[i], reach, [&](std::size_t q, double d2) {
      if (large(q) && of[q] != of[i] && (d2 < best || (d2 == best && q < across))) {
        best = d2;
        across = q;
      }
    });
    if (across == n) continue;
    gap = std::min(gap, std::sqrt(best));
    own.clear();
    for (std::size_t j = 0; j < k; ++j)
      if (of[knn.index[i * k + j]] == of[i]) own.push_back(knn.index[i * k + j]);
    const Vector<m> e = points[across] - points[i];
    const double normal = (local_pca_basis<m>(points, i, own).leftCols(m - d).transpose() * e).norm();
    ++facing;
    if (!(normal > std::sqrt(0.5) * e.norm())) ++along;
  }
  if (facing == 0 || 20 * along > facing) return false;
  found = Surface_parts();
  found.gap = gap;
  std::vector<std::size_t> number(n, n);
  found.part.assign(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!large(i)) continue;
    std::size_t& s = number[of[i]];
    if (s == n) s = found.surfaces++;
    found.part[i] = s;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (found.part[i] != n) continue;
    for (std::size_t j = 0; j < k && found.part[i] == n; ++j)
      if (large(knn.index[i * k + j])) found.part[i] = number[of[knn.index[i * k + j]]];
    if (found.part[i] == n) found.part[i] = 0;
  }
  found.size.assign(found.surfaces, 0);
  for (std::size_t i = 0; i < n; ++i) ++found.size[found.part[i]];
  return true;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_SEPARATE_SURFACES_H
