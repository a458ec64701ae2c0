// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Whether the balls of an offset band connect the points: a union-find, the
// longest edge of the Euclidean minimum spanning tree (the radius that
// connects them) and the exact test of the union of balls.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_CONNECTIVITY_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_CONNECTIVITY_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// A union-find over indices.
struct Union_find {
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

/// returns the longest edge of the Euclidean minimum spanning tree of
/// `points`, from their k-nearest-neighbour pairs `knn` (by all pairs when
/// those do not connect the points).
template <int m>
double longest_mst_edge(const Point_vector<m>& points, const K_nearest_neighbors<m>& knn) {
  const std::size_t n = points.size(), k = knn.k;
  std::vector<std::pair<double, std::array<std::size_t, 2>>> edges;
  edges.reserve(n * k);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < k; ++j) edges.push_back({knn.distance[i * k + j], {i, knn.index[i * k + j]}});
  std::sort(edges.begin(), edges.end());
  Union_find uf(n);
  std::size_t comps = n;
  double longest = 0.;
  for (const auto& e : edges)
    if (uf.unite(e.second[0], e.second[1])) {
      longest = std::max(longest, e.first);
      --comps;
    }
  if (comps == 1) return longest;
  // the k-nearest-neighbour graph falls apart: Prim's algorithm on all pairs
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<bool> in(n, false);
  best[0] = 0.;
  longest = 0.;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!in[i] && (u == n || best[i] < best[u])) u = i;
    in[u] = true;
    longest = std::max(longest, best[u]);
    for (std::size_t i = 0; i < n; ++i)
      if (!in[i]) best[i] = std::min(best[i], (points[i] - points[u]).norm());
  }
  return longest;
}

/// returns whether the union of the balls of radii `radii` around `points`
/// is connected, given `uf` and `comps`, the components of the
/// k-nearest-neighbour pairs whose balls meet (exact, by all pairs between components).
template <int m>
bool balls_connected(const Point_vector<m>& points, const std::vector<double>& radii, Union_find& uf,
                     std::size_t comps) {
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n && comps > 1; ++i)
    for (std::size_t j = i + 1; j < n && comps > 1; ++j)
      if (uf.find(i) != uf.find(j) && (points[i] - points[j]).norm() < radii[i] + radii[j] && uf.unite(i, j))
        --comps;
  return comps == 1;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_CONNECTIVITY_H
