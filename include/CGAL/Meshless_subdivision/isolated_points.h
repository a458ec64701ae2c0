// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The parts of a point cloud, and its isolated points (outliers): the
// points of the small parts, found from the cloud's own spacing, so that a
// front end can set them aside before the band is built and subdivide each
// part on its own.

#ifndef CGAL_MESHLESS_SUBDIVISION_ISOLATED_POINTS_H
#define CGAL_MESHLESS_SUBDIVISION_ISOLATED_POINTS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>
#include <CGAL/Meshless_subdivision/internal/band_connectivity.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionIO
/// The criterion of `find_isolated_points()`.
struct Isolated_points_parameters {
  /// the typical spacing of the cloud is this quantile of the distances of
  /// the points to their nearest neighbours (0.9: a sampling whose density
  /// varies across the cloud is measured at its sparse end, and up to 10% of
  /// the points may be outliers without moving it)
  double spacing_quantile = 0.9;
  /// two points are linked when they are within this many typical spacings
  double link_factor = 4.;
  /// a group of linked points with fewer points than this is isolated: 18 is
  /// the fewest points the fast-marching oracle can fit its tangent spaces to
  /// with its default `pca_neighbors` 8 (2 (pca_neighbors + 1))
  std::size_t minimum_part_size = 18;
};

/// \ingroup PkgMeshlessSubdivisionIO
/// The parts of a point cloud (`find_point_parts()`).
struct Point_parts {
  /// the part of each point, parts numbered from 0 in the order of their first points
  std::vector<std::size_t> part;
  /// the number of points of each part
  std::vector<std::size_t> size;
  /// the typical spacing of the cloud (0 when the parts were not computed)
  double spacing = 0.;
  /// the length of the links (0 when the parts were not computed)
  double link = 0.;
};

/// \ingroup PkgMeshlessSubdivisionIO
/// returns the parts of `points`: the groups of points joined by chains of
/// links, two points being linked when they are within `link_factor` times
/// the cloud's typical spacing (the `spacing_quantile` of the
/// nearest-neighbour distances).  Relative to the cloud's spacing: moving or
/// scaling the cloud changes nothing.  One part (every point in it) when
/// the spacing is 0 or the squared distances overflow (the oracle refuses
/// such clouds with its own message).  O(n log n) for a cloud sampling a
/// manifold.  Throws `std::invalid_argument` if a coordinate is NaN or
/// infinite, or a parameter is out of range.
template <int m>
Point_parts find_point_parts(const Point_vector<m>& points, const Isolated_points_parameters& parameters = {}) {
  if (!(parameters.spacing_quantile > 0. && parameters.spacing_quantile <= 1.))
    throw std::invalid_argument("spacing_quantile must be in (0, 1], got " +
                                std::to_string(parameters.spacing_quantile));
  if (!(parameters.link_factor >= 1. && std::isfinite(parameters.link_factor)))
    throw std::invalid_argument("link_factor must be at least 1, got " + std::to_string(parameters.link_factor));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("point " + std::to_string(i) + " has a NaN or infinite coordinate");
  const std::size_t n = points.size();
  Point_parts parts;
  parts.part.assign(n, 0);
  if (n < 2) {
    if (n == 1) parts.size.push_back(1);
    return parts;
  }
  internal::K_nearest_neighbors<m> nearest;
  nearest.compute(points, 1);
  std::vector<double> d = nearest.distance;
  const std::size_t q = std::min(n - 1, std::size_t(std::floor(parameters.spacing_quantile * double(n - 1))));
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(q), d.end());
  const double spacing = d[q];
  const double link = parameters.link_factor * spacing;
  if (!(spacing > 0.) || !std::isfinite(link * link)) {
    parts.size.push_back(n);
    return parts;
  }
  parts.spacing = spacing;
  parts.link = link;
  // the links, each pair once, by a hash grid of cells the link's length
  internal::Point_hash_grid<m> grid;
  grid.build(points, link);
  internal::Union_find linked(n);
  for (std::size_t i = 0; i < n; ++i)
    grid.for_each_in_ball(points[i], link, [&](std::size_t j, double) {
      if (j > i) linked.unite(i, j);
    });
  std::vector<std::size_t> number(n, n);  // the part of each root
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = linked.find(i);
    if (number[r] == n) {
      number[r] = parts.size.size();
      parts.size.push_back(0);
    }
    parts.part[i] = number[r];
    ++parts.size[number[r]];
  }
  return parts;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// returns the indices (increasing) of the points whose part, in `part`
/// (the part of each point, numbered from 0) of sizes `size`, has fewer
/// than `minimum_part_size` points: none when fewer than 2
/// `minimum_part_size` points are given (too few to tell a group from the
/// rest), or when no part is that large (nothing to set them apart from).
/// The rule of `find_isolated_points()`, for parts found before.
inline std::vector<std::size_t> isolated_points_of_parts(const std::vector<std::size_t>& part,
                                                         const std::vector<std::size_t>& size,
                                                         std::size_t minimum_part_size) {
  const std::size_t n = part.size();
  if (minimum_part_size < 2 || n < 2 * minimum_part_size) return {};
  std::vector<std::size_t> isolated;
  for (std::size_t i = 0; i < n; ++i)
    if (size[part[i]] < minimum_part_size) isolated.push_back(i);
  if (isolated.size() == n) return {};
  return isolated;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// returns the indices (increasing) of the isolated points of `points`: the
/// points of the parts (`find_point_parts()`) of fewer than
/// `minimum_part_size` points.  Scans have such outliers; left in, they
/// force a band wide enough to reach them.  Relative to the cloud's
/// spacing: moving or scaling the cloud changes nothing.  Returns nothing
/// when every part is large enough, when none is, or when the cloud has
/// fewer than `2 minimum_part_size` points.  Throws what
/// `find_point_parts()` throws.
template <int m>
std::vector<std::size_t> find_isolated_points(const Point_vector<m>& points,
                                              const Isolated_points_parameters& parameters = {}) {
  const Point_parts parts = find_point_parts<m>(points, parameters);
  return isolated_points_of_parts(parts.part, parts.size, parameters.minimum_part_size);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_ISOLATED_POINTS_H
