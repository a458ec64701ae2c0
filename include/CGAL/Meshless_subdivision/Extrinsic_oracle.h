// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The extrinsic-centroid variant of the fast-marching oracle: the same
// natural neighbours and geodesic distances, but the weighted centroids are
// the projected weighted Euclidean centroids, without the descent of
// Algorithm 2 (the paper's Isis run, Sec. 6.1 and Fig. 12).

#ifndef CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Extrinsic_centroids.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>

#include <CGAL/tags.h>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// Model of `DistanceOracle` for a point cloud sampling a d-manifold of R^m:
/// `Fast_marching_oracle` with the policy `Extrinsic_centroids`, i.e. its
/// natural neighbours and geodesic distances, but the weighted centroid of a
/// neighbourhood is the projection by `Projector` of its weighted Euclidean
/// centroid, g_0 of Algorithm 2, with no descent towards the geodesic
/// centroid.
///
/// This is what the paper did for the Isis data set (Sec. 6.1, Fig. 12):
/// on a dense sample the projected Euclidean centroid of a natural
/// neighbourhood was found to be indistinguishable from the geodesic one,
/// and the extrinsic means were used throughout.  It is a fast mode and a
/// baseline, never the default: the projected Euclidean centroid is not the
/// geodesic centroid, and the two part as the neighbourhood grows relative
/// to the curvature radius (paper Fig. 3), i.e. on sparse samples, near
/// sharp bends, and with the large neighbourhoods N_p ∪ N_q of the
/// refinement rule.  Use `Fast_marching_oracle` for the method of the paper.
///
/// `reset()` computes the band and the natural neighbours, not the local
/// distance maps: `geodesic_distance(i, j)` (which reciprocal weights and
/// the midpoint masks need) marches the map of a point at its first read and
/// keeps it until the next reset, with the values the maps of
/// `Fast_marching_oracle` have.
/// \tparam m the ambient dimension.
/// \tparam Projector a model of `Projector` onto the sampled manifold.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or
/// `CGAL::Parallel_tag`, as for `Fast_marching_oracle`.
template <int m, class Projector = Alexa_adamson_projector<m>, class ConcurrencyTag = CGAL::Sequential_tag>
using Extrinsic_oracle = Fast_marching_oracle<m, Projector, ConcurrencyTag, Extrinsic_centroids>;

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H
