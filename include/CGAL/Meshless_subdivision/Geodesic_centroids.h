// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A centroid policy of the fast-marching oracle.

#ifndef CGAL_MESHLESS_SUBDIVISION_GEODESIC_CENTROIDS_H
#define CGAL_MESHLESS_SUBDIVISION_GEODESIC_CENTROIDS_H

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// The centroid policy of `Fast_marching_oracle` for the method of the paper
/// as written, for every centroid (the default, `Chart_centroids`, keeps it
/// for the neighbourhoods its chart cannot be trusted with):
/// the weighted geodesic centroid (Karcher mean, eq. 8) by descent along
/// -V (Algorithm 2) from g_0, the projection of the weighted Euclidean
/// centroid.  `reset()` computes the local distance map of every point, which
/// the descent reads.
struct Geodesic_centroids {
  /// whether `reset()` computes the local distance maps of every point
  static constexpr bool local_maps_on_reset = true;
  /// returns `descend(start())`: the descent of Algorithm 2 from g_0 `start()`.
  template <class Start, class Descend, class Chart>
  static auto centroid(const Start& start, const Descend& descend, const Chart& chart) {
    (void)chart;
    return descend(start());
  }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_GEODESIC_CENTROIDS_H
