// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A centroid policy of the fast-marching oracle.

#ifndef CGAL_MESHLESS_SUBDIVISION_CHART_CENTROIDS_H
#define CGAL_MESHLESS_SUBDIVISION_CHART_CENTROIDS_H

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// The default centroid policy of `Fast_marching_oracle`: the weighted
/// geodesic centroid (Karcher mean, eq. 8) on the local chart of the
/// projector's surface where the chart can be trusted, and by the descent of
/// Algorithm 2 on the local distance maps elsewhere.
///
/// On the chart, from g_0 (the projection of the weighted Euclidean
/// centroid), g moves to the projection of g + sum_k w_k log_g(p_k), until
/// the step is below `chart_tolerance` dx (or the next step would be: the
/// iteration contracts by about the square of the mask's bend).  log_g(p) is taken from the chord
/// e = p - g and its part u in the tangent space at g (the tangent space of
/// the projector's quadric fit, `tangent_basis()`): the direction of u, the
/// length of the arc of the circle through p tangent to u at g.  That arc is
/// the geodesic distance on a sphere and agrees with it to second order on
/// any smooth surface; its curvature is kappa = 2 delta / c^2 (c = |e|, delta
/// the offset of p from the tangent space).
///
/// The criterion: the chart is trusted when every point of the mask bends
/// at most `chart_max_bend` (0.5) away from the tangent space at g, kappa c =
/// 2 delta / c <= 0.5, i.e. its chord leaves the tangent space at less than
/// 14.5 degrees, where the arc exceeds the chord by at most 1.1% (the
/// error of the circle's arc against the geodesic is not bounded here; the
/// tests hold the chart to the exact Karcher mean on a sphere and to the
/// descent on a torus) (a point nearer to
/// g than half the mean nearest-neighbour distance s is measured as if at
/// s / 2, its offset being the points' own distance to the surface rather
/// than curvature); and when the
/// iteration settles within 8 steps.  A mask that reaches across a sharp
/// feature, wraps around a part thinner than itself, reaches another sheet,
/// or is large against the curvature radius fails it, and its centroid is
/// the descent of Algorithm 2 (`Geodesic_centroids`) on the maps of its
/// points, each marched at its first read.  `Fast_marching_statistics`
/// counts the centroids of both kinds.
///
/// `reset()` therefore computes no local distance map.  A projector without
/// `tangent_basis()` gets the descent for every centroid.
struct Chart_centroids {
  /// whether `reset()` computes the local distance maps of every point
  static constexpr bool local_maps_on_reset = false;
  /// returns `g` when `chart(g)` computes the centroid on the chart, else
  /// `descend(start())`.
  template <class Start, class Descend, class Chart>
  static auto centroid(const Start& start, const Descend& descend, const Chart& chart) {
    decltype(start()) g;
    if (chart(g)) return g;
    return descend(start());
  }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_CHART_CENTROIDS_H
