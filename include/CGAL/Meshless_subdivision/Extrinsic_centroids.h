// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A centroid policy of the fast-marching oracle.

#ifndef CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_CENTROIDS_H
#define CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_CENTROIDS_H

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// The centroid policy of `Fast_marching_oracle` without the descent: the
/// weighted centroid of a neighbourhood is g_0, the projection of its
/// weighted Euclidean centroid (the paper's Isis run, Sec. 6.1 and Fig. 12;
/// see `Extrinsic_oracle`).  `reset()` computes no local distance map: a
/// geodesic distance marches a point's map at its first read.
struct Extrinsic_centroids {
  /// whether `reset()` computes the local distance maps of every point
  static constexpr bool local_maps_on_reset = false;
  /// returns g_0 `start()` as it is (`descend` is not called).
  template <class Start, class Descend, class Chart>
  static auto centroid(const Start& start, const Descend& descend, const Chart& chart) {
    (void)descend;
    (void)chart;
    return start();
  }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_CENTROIDS_H
