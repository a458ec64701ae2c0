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
#include <CGAL/Meshless_subdivision/internal/band_connectivity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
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

/// returns whether the input `points` of a farthest point simplification
/// are separate surfaces, and if so labels them in `found`: when the
/// natural-neighbour `pairs` of its `k` chosen points fall into parts of
/// more than 8 points, each input point goes to the part of the chosen
/// point whose cell holds it (its attached band vertex, in `reader`, of
/// smallest distance of the labelled march `fm` plus offset), and
/// `separate_surfaces()` tests those parts on the input points with the
/// band's neighbours, within twice the band radius.
template <int m, class Band, class Marching, class Reader>
bool cell_surfaces(const Point_vector<m>& points, const Band& band, const Marching& fm, const Reader& reader,
                   const std::vector<std::array<std::size_t, 2>>& pairs, std::size_t k, Surface_parts& found) {
  const std::size_t n = points.size();
  Union_find uf(k);
  for (const auto& e : pairs) uf.unite(e[0], e[1]);
  std::vector<std::size_t> base_part(k), base_size(k, 0);
  for (std::size_t p = 0; p < k; ++p) ++base_size[base_part[p] = uf.find(p)];
  constexpr std::size_t small = 8;  // (parts of at most this many points go with a neighbour, as in the oracle)
  if (std::count_if(base_size.begin(), base_size.end(), [](std::size_t c) { return c > small; }) < 2)
    return false;
  const auto& grid = band.grid();
  std::vector<std::size_t> of(n, 0), size(k, 0);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  for (std::uint32_t v = 0; v < grid.number_of_slots(); ++v) {
    if (!grid.in_band(v) || !fm.is_finalised(v)) continue;
    const Vector<m> x = grid.position(v);
    reader.for_each_point_of(v, [&](std::size_t p) {
      const double t = double(fm.value(v)) + (points[p] - x).norm();
      if (t < best[p]) {
        best[p] = t;
        of[p] = base_part[fm.label(v)];
      }
    });
  }
  for (std::size_t p = 0; p < n; ++p) ++size[of[p]];
  return separate_surfaces<m>(points, band.nearest_neighbors(), of, size, small, band.point_grid(), 2. * band.radius(),
                              band.parameters().manifold_dimension, found);
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_SEPARATE_SURFACES_H
