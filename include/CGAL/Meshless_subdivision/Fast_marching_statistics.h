// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the fast-marching oracle chose and measured.

#ifndef CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_STATISTICS_H
#define CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_STATISTICS_H

#include <cstddef>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// The figures of `Fast_marching_oracle::statistics()`: the values the last
/// `reset()` chose from the data, the sizes of the band and of the local
/// distance maps, and the counts of the queries since that reset.
struct Fast_marching_statistics {
  /// the grid spacing dx
  double grid_spacing = 0.;
  /// the largest ball radius r of the band
  double band_radius = 0.;
  /// the half-width of the thin band around the implicit surface (0: none)
  double surface_band_half_width = 0.;
  /// the mean distance from a point to its nearest neighbour
  double mean_nearest_neighbor_distance = 0.;
  /// the noise estimate: the larger of the largest distance from a point to
  /// the implicit surface and the mean RMS distance of the PCA
  /// neighbourhoods to their tangent planes
  double noise_level = 0.;
  /// the estimated amplitude of the noise (compared with the band radius:
  /// see `Fast_marching_oracle::warnings()`)
  double noise_amplitude = 0.;
  /// the number of grid vertices in the band
  std::size_t band_vertices = 0;
  /// the bytes per band vertex of the grid and one fast-marching workspace
  double bytes_per_band_vertex = 0.;
  /// the bytes of all the local distance maps
  std::size_t local_map_bytes = 0;
  /// the estimate of `local_map_bytes` checked against the memory budget
  /// before the maps were computed
  double local_map_bytes_estimate = 0.;
  /// the number of grid vertices stored in all the local maps
  std::size_t local_map_vertices = 0;
  /// the centroids left at g_0 because a distance map did not reach it
  std::size_t descent_failures = 0;
  /// the trial steps of the descents refused because a local map did not
  /// reach them (the descent then tries a shorter step)
  std::size_t map_misses = 0;
  /// the local maps shortened by `Centroid_use::averaging` that a centroid
  /// (or a distance) needed further, marched again to the full extent for
  /// that centroid only (0 after a reset for any use)
  std::size_t map_extensions = 0;
  /// the centroids that started from the point of their mask nearest to the
  /// Euclidean centroid, because that centroid lay beyond the projector's
  /// reach (a mask that wraps around a part thinner than its own width)
  std::size_t far_starts = 0;
  /// the centroids computed on the local chart (`Chart_centroids`)
  std::size_t chart_centroids = 0;
  /// the centroids the chart could not be trusted with, computed by the
  /// descent on the local distance maps instead (`Chart_centroids`; every
  /// centroid with `Geodesic_centroids`)
  std::size_t chart_fallbacks = 0;
  /// whether the natural neighbours came from the local charts
  /// (`Fast_marching_oracle_parameters::chart_neighbors`) rather than from
  /// the band's geodesic Voronoi diagram
  bool chart_natural_neighbors = false;
  /// the points whose chart star was not certified (then the neighbours of
  /// every point came from the band; 0 when the charts were not tried)
  std::size_t chart_untrusted_points = 0;
  /// whether the band was built: always when the neighbours came from it,
  /// else only when a query needed it
  bool band_built = false;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_STATISTICS_H
