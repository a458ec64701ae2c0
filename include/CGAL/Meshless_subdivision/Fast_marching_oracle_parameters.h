// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The settings of the fast-marching oracle (and of the band of the farthest
// point simplification).

#ifndef CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_PARAMETERS_H
#define CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_PARAMETERS_H

#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// The settings of `Fast_marching_oracle`.  A value 0 means "choose from the
/// data" (see `Fast_marching_oracle::reset()`); the chosen values are read
/// back in `Fast_marching_oracle::statistics()`.
struct Fast_marching_oracle_parameters {
  /// the grid spacing dx; 0: `grid_spacing_factor` times the mean
  /// nearest-neighbour distance of the points
  double grid_spacing = 0.;
  /// dx relative to the mean nearest-neighbour distance when `grid_spacing` is 0
  double grid_spacing_factor = 0.25;
  /// dx relative to the mean nearest-neighbour distance, when `grid_spacing`
  /// is 0, of a reset for the averaging masks only (`Centroid_use::averaging`:
  /// the engine's reset of each refined level), whose one-rings a coarser
  /// grid finds as well, on a quarter of the band vertices in a surface's
  /// thin band; 0: `grid_spacing_factor`.  (Such a reset of a refined set
  /// keeps the refinement's grid when its spacing is within 1.25 times this
  /// choice, see `Fast_marching_oracle::reset()`.)
  double averaging_grid_spacing_factor = 0.5;
  /// the radius r of the balls whose union is the offset band; 0: the
  /// largest distance from a point to its third nearest neighbour, plus 2 dx
  /// (a ball of that radius around every point covers the sampled surface
  /// of a reasonably uniform sample, with room for the thin band)
  double band_radius = 0.;
  /// one ball radius per point (overrides `band_radius` when not empty)
  std::vector<double> point_radii;
  /// the half-width, in units of dx, of the thin band kept around the
  /// implicit surface of the points inside the union of balls; 0 keeps the
  /// whole union of balls (the paper's band, whose geodesics hug its inner
  /// side and come out shorter by about r/R on a surface of curvature radius R)
  double surface_band_width = 2.;
  /// the Gaussian width of the implicit surface estimate of the thin band,
  /// relative to the mean nearest-neighbour distance
  double surface_bandwidth_factor = 1.;
  /// where the points are sparse, the implicit surface's Gaussian widens
  /// with their spacing: at a point whose local spacing l (the mean
  /// nearest-neighbour distance over the point and its `pca_neighbors`
  /// nearest neighbours) exceeds `sparse_spacing_ratio` times the mean
  /// nearest-neighbour distance s, the point's width grows by the factor f
  /// of `Alexa_adamson_parameters::sparse_spacing_ratio` (l / s from
  /// 4/3 `sparse_spacing_ratio` s on), so that the support holds several
  /// rings of neighbours where the cloud is sparser (with one width, a
  /// sphere sampled 12 times more densely at one pole than at the other has
  /// holes in its thin band at the sparse pole).  On an even sampling l
  /// stays below 1.5 s; 0: one width everywhere
  double sparse_spacing_ratio = 1.5;
  /// the neighbours of a point (itself excluded) in the local PCA of its
  /// normal space (used by the thin band and the descent's tangent steps);
  /// more where the points lie in rows much closer along a row than the rows
  /// are apart (the default of a simplification's dense cloud is 20: see
  /// `Farthest_point_simplification_parameters::dense_cloud_band()`)
  int pca_neighbors = 8;
  /// the radius, in units of dx, within which the band vertices around a
  /// source get their exact Euclidean distance
  double source_radius = 2.;
  /// natural-neighbour pairs whose labels meet across fewer band edges than
  /// this fraction of the median pair's are dropped as discretisation
  /// artefacts (0 keeps every contact)
  double min_contact_fraction = 0.;
  /// where four cells meet nearly at one point, the discrete diagram can
  /// make both diagonals of the quadrilateral {p, a, q, b} neighbour pairs
  /// (all six pairs of the four points then touch); with this set, the
  /// diagonal whose cells touch across fewer band edges is dropped, as a
  /// Delaunay flip would, so that the refinement does not insert two points
  /// at the same spot
  bool resolve_crossing_pairs = true;
  /// the same for the per-point local distance maps behind the centroids
  /// (x dx): at the scale of a neighbourhood (4 to 8 dx) the error of fast
  /// marching from a small initial ball decides the centroid; a ball of 4 dx
  /// (the manifold is flat there to (4 dx)^2 / 24 R^2) brings the centroids
  /// on the 2144-point sphere from 3.8e-3 to 1.3e-3 of the Karcher mean.
  double map_source_radius = 4.;
  /// the budget for the grid, its workspaces and the local maps, in GiB
  double memory_budget_gib = 8.;
  /// the most band vertices per point: `reset()` refuses, before building
  /// it, a band whose estimated number of vertices exceeds this many times
  /// the points (and 2^22 = 4.2 M, a band of a few seconds).  The estimate
  /// (the vertices of the grid's blocks that meet the balls, times the
  /// share of them the thin band keeps) is 1.7 to 5 times the band's
  /// count: about 500 per point for a surface in R^3 at the default grid,
  /// 4000 for S^3 in R^4, 54000 for S^4 in R^5 (300 points: 3.3 M band
  /// vertices, 13 s); it grows as (spacing / dx)^m, and a 5-manifold in
  /// R^6 at the default grid passes the limit (300 points of S^5 hold
  /// 34 M band vertices and take 4 minutes; at `grid_spacing_factor` 0.5
  /// 1.65 M, a reset of 6 s, but the refinement's local maps in R^6 then
  /// take over 4 minutes).  0: no limit
  double max_band_vertices_per_point = 100000.;
  /// the dimension of the sampled manifold (2 for a surface)
  int manifold_dimension = 2;
  /// whether the points sample one connected manifold: `reset()` then
  /// refuses a band whose Voronoi graph falls apart
  bool expect_connected = true;
  /// a local distance map from point i reaches `map_extent_factor` times
  /// max over j in N_i of (|p_j - p_i| + half the longest edge from j), the
  /// farthest a centroid of a pair next to i lies, plus `map_margin` dx
  double map_extent_factor = 1.1;
  /// see `map_extent_factor`
  double map_margin = 3.;
  /// the most descent steps of a weighted centroid
  int max_descent_steps = 20;
  /// the descent of a weighted centroid stops when its step (the tangent
  /// part of V, about the distance to the minimiser) is below this many dx
  double descent_tolerance = 1e-3;
  /// the centroids on the local chart (`Chart_centroids`): the chart is
  /// trusted when every point of the mask bends at most this much away from
  /// the tangent space at the centroid (2 delta / c: twice its offset from
  /// the tangent space over its chord, the curvature times the chord of the
  /// circle through it tangent there)
  double chart_max_bend = 0.5;
  /// the iteration on the chart stops when its step is below this many dx
  double chart_tolerance = 1e-4;
  /// the natural neighbours of a surface (`manifold_dimension` 2) from the
  /// local charts of its points where a criterion certifies them, each the
  /// Delaunay star of a point among its `chart_neighbors` nearest neighbours
  /// in its tangent plane (3 and 8 times as many where the star needs more);
  /// when any point's star is not certified (a neighbour bends more than
  /// `chart_max_bend` away from the tangent plane: another sheet, a thin
  /// part, a crease, a curvature radius near the spacing, noise; or the star
  /// could change with farther points: a boundary, a gap), or when the
  /// certified stars split the points into parts, they come from the band's
  /// geodesic Voronoi diagram as for other dimensions.  0: always from the
  /// band.  The band is then built only for the queries that need it (a
  /// centroid the chart cannot be trusted with, a geodesic distance).
  int chart_neighbors = 12;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_PARAMETERS_H
