// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The extrinsic-centroid variant of the fast-marching oracle: the same
// natural neighbours and geodesic distances, but the weighted centroids are
// the projected weighted Euclidean centroids, without the descent of
// Algorithm 2 (the paper's Isis run, Sec. 6.1 and Fig. 12).

#ifndef CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <CGAL/tags.h>

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// Model of `DistanceOracle` for a point cloud sampling a d-manifold of R^m:
/// the natural neighbours and geodesic distances of `Fast_marching_oracle`
/// (it holds one and delegates to it), but the weighted centroid of a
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
/// The saving is the descent only: `reset()` is the fast-marching oracle's,
/// band, Voronoi diagram and local distance maps included (the maps serve
/// `geodesic_distance()`, which reciprocal weights and the midpoint masks
/// need).
/// \tparam m the ambient dimension.
/// \tparam Projector a model of `Projector` onto the sampled manifold.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or
/// `CGAL::Parallel_tag`, as for `Fast_marching_oracle`.
template <int m, class Projector = Alexa_adamson_projector<m>, class ConcurrencyTag = CGAL::Sequential_tag>
class Extrinsic_oracle {
 public:
  static constexpr int dimension = m;
  typedef Meshless_subdivision::Vector<m> Vector;

  /// creates an oracle with the fast-marching settings `parameters` and the
  /// projector `projector`.
  explicit Extrinsic_oracle(const Fast_marching_oracle_parameters& parameters = Fast_marching_oracle_parameters(),
                            const Projector& projector = Projector())
      : oracle_(parameters, projector) {}

  /// computes the band, the natural neighbours and the local distance maps
  /// of `points` (see `Fast_marching_oracle::reset()`, whose exceptions it
  /// lets through).
  // The local distance maps are the bulk of the fast-marching oracle's
  // reset; this oracle's centroids do not use them, but geodesic_distance()
  // does (reciprocal weights, the midpoint masks), so they are kept.
  void reset(const Point_vector<m>& points, Centroid_use use = Centroid_use::any) { oracle_.reset(points, use); }
  /// the same with the natural neighbours given (see `Fast_marching_oracle::reset()`).
  void reset(const Point_vector<m>& points, const std::vector<std::array<std::size_t, 2>>& natural_neighbor_pairs) {
    oracle_.reset(points, natural_neighbor_pairs);
  }

  /// returns the number of points of the current set.
  std::size_t number_of_points() const { return oracle_.number_of_points(); }
  /// returns the current points.
  const Point_vector<m>& points() const { return oracle_.points(); }
  /// returns the natural neighbours of point `i`, sorted, without `i`.
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return oracle_.natural_neighbors(i); }
  /// returns the geodesic distance between points `i` and `j` (see
  /// `Fast_marching_oracle::geodesic_distance()`).
  double geodesic_distance(std::size_t i, std::size_t j) const { return oracle_.geodesic_distance(i, j); }

  /// returns the projection by the projector of the weighted Euclidean
  /// centroid of the points `indices` with weights `weights` (summing to 1).
  /// Throws `std::runtime_error` when the projector cannot project it.
  /// Thread-safe.
  Vector weighted_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights) const {
    const Point_vector<m>& p = oracle_.points();
    Vector e = Vector::Zero();
    for (std::size_t k = 0; k < indices.size(); ++k) e += weights[k] * p[indices[k]];
    // (beyond the projector's reach, a mask that wraps around a part thinner
    // than its own width starts from its nearest point to e that projects)
    return internal::project_or_nearest_of(oracle_.projector(), p, indices, e);
  }

  /// returns the geodesic distances from point `i` to every point (see
  /// `Fast_marching_oracle::distances_from()`).
  std::vector<double> distances_from(std::size_t i,
                                     double max_distance = std::numeric_limits<double>::infinity()) const {
    return oracle_.distances_from(i, max_distance);
  }

  /// returns the warnings of the last `reset()`.
  const std::vector<std::string>& warnings() const { return oracle_.warnings(); }
  /// returns the figures of the last `reset()` (see `Fast_marching_oracle::statistics()`).
  Fast_marching_statistics statistics() const { return oracle_.statistics(); }
  /// returns the projector.
  const Projector& projector() const { return oracle_.projector(); }

 private:
  Fast_marching_oracle<m, Projector, ConcurrencyTag> oracle_;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_EXTRINSIC_ORACLE_H
