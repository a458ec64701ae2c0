// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The checks of an offset band's input and the choice of its grid spacing
// (the first steps of `Offset_band::estimate_surface()`): enough points,
// finite and within the range of a double; distinct nearest neighbours and
// their mean distance; the grid spacing from the settings; a given band
// radius no wider than the cloud.  Each error says what is wrong and what
// to change.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_INPUT_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_INPUT_H

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// throws `std::invalid_argument` unless `points` can carry a band of a
/// `d`-manifold whose tangent spaces are fitted to `pca_neighbors` nearest
/// neighbours: at least d + 2 points and twice a neighbourhood, every
/// coordinate finite and below 1e150 in magnitude.
template <int m>
void check_band_points(const Point_vector<m>& points, int d, int pca_neighbors) {
  const std::size_t n = points.size();
  if (n < std::size_t(d + 2))
    throw std::invalid_argument("the fast-marching oracle needs at least " + std::to_string(d + 2) +
                                " points, got " + std::to_string(n));
  {
    // The tangent space of a point is fitted to its pca_neighbors nearest
    // neighbours, which must be a small part of the cloud: with fewer points
    // they span it, and the refined points collapse toward its centre (the
    // 4 vertices of a regular tetrahedron came out as the origin; 5 to 12
    // points of the unit sphere as points 0.9 to 1 inside it).
    const std::size_t neighbourhood = std::size_t(std::max(pca_neighbors, 3)) + 1;
    if (n < 2 * neighbourhood)
      throw std::invalid_argument(
          "too few points for a neighbourhood: the tangent space of a point is fitted to its " +
          std::to_string(neighbourhood - 1) +
          " nearest neighbours (pca_neighbors), which must be a small part of the cloud, so the oracle needs "
          "at least " +
          std::to_string(2 * neighbourhood) + " points, got " + std::to_string(n) + "; give more points");
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("point " + std::to_string(i) + " has a NaN or infinite coordinate");
  {
    // coordinates whose squared differences overflow a double
    double largest = 0.;
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (points[i].cwiseAbs().maxCoeff() > largest) {
        largest = points[i].cwiseAbs().maxCoeff();
        at = i;
      }
    if (largest > 1e150) {
      std::ostringstream os;
      os.precision(3);
      os << "point " << at << " has a coordinate of magnitude " << largest
         << ": the squared distances between such points overflow a double (beyond 1.8e308); scale the points "
            "down, within about 1e150 of the origin (the result scales with them)";
      throw std::invalid_argument(os.str());
    }
  }
}

/// returns the mean distance from a point to its nearest neighbour, of the
/// neighbours `knn` of `points`; throws `std::invalid_argument` for a
/// duplicate point (or two whose squared distance underflows) and for a
/// mean that underflows.
template <int m>
double mean_distinct_spacing(const Point_vector<m>& points, const K_nearest_neighbors<m>& knn) {
  const std::size_t n = points.size(), k = knn.k;
  double mean_nn = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    if (knn.distance[i * k] == 0.) {
      std::size_t j = knn.index[i * k];
      std::ostringstream os;
      os << "points " << std::min(i, j) << " and " << std::max(i, j);
      if (points[i] == points[j])
        os << " are the same point; remove duplicate points from the input";
      else
        os << " are distinct, but so close that their squared distance underflows to 0 in a double "
              "(coordinates that differ by less than about 1e-154); scale the points up";
      throw std::invalid_argument(os.str());
    }
    mean_nn += knn.distance[i * k];
  }
  mean_nn /= double(n);
  if (!(mean_nn > 1e-150)) {
    std::ostringstream os;
    os.precision(3);
    os << "the points are too close together for a double: the mean distance from a point to its nearest "
          "neighbour is "
       << mean_nn << ", and the squares of the grid's distances underflow; scale the points up";
    throw std::invalid_argument(os.str());
  }
  return mean_nn;
}

/// returns the grid spacing dx of the settings `p` for points of mean
/// nearest-neighbour distance `mean_nn` (`averaging`: from
/// `averaging_grid_spacing_factor`); throws `std::invalid_argument` for a
/// spacing that is not positive or is above `mean_nn`.
inline double band_grid_spacing(const Fast_marching_oracle_parameters& p, double mean_nn, bool averaging) {
  const bool coarse = averaging && p.averaging_grid_spacing_factor > 0.;
  const double factor = coarse ? p.averaging_grid_spacing_factor : p.grid_spacing_factor;
  const char* factor_name = coarse ? "averaging_grid_spacing_factor" : "grid_spacing_factor";
  const double dx = p.grid_spacing > 0. ? p.grid_spacing : factor * mean_nn;
  if (!(dx > 0.) || !std::isfinite(dx)) throw std::invalid_argument("the grid spacing must be positive");
  if (dx > mean_nn) {
    // A grid coarser than the points loses their Voronoi cells (on 400
    // points of the sphere, 147 cells have no grid vertex at 2 times the
    // mean spacing, 373 at 4 times), and the queries of the implicit
    // surface around a block visit (dx / spacing)^m cells of the points'
    // hash grid: dx = 100 on the unit sphere runs for hours.
    std::ostringstream os;
    os.precision(4);
    if (p.grid_spacing > 0.)
      os << "grid_spacing " << dx;
    else
      os << "the grid spacing " << dx << " (" << factor_name << " " << factor
         << " times the mean nearest-neighbour distance)";
    os << " is larger than the mean distance " << mean_nn
       << " from a point to its nearest neighbour: the grid cannot resolve the points (their Voronoi cells "
          "fall between its vertices); give a grid spacing of at most that distance ("
       << factor_name << " at most 1; the default factor is "
       << (coarse ? Fast_marching_oracle_parameters().averaging_grid_spacing_factor
                  : Fast_marching_oracle_parameters().grid_spacing_factor)
       << ")";
    throw std::invalid_argument(os.str());
  }
  return dx;
}

/// throws `std::invalid_argument` when the band radius `r` given by the
/// user is larger than the diameter of `points` (`r_default`: the default
/// radius, named in the message).
template <int m>
void check_band_radius(const Point_vector<m>& points, double r, double r_default) {
  // a band of balls wider than the cloud fills its hull: refused before the grid is sized
  Vector<m> lo = points[0], hi = points[0];
  for (const Vector<m>& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diameter = (hi - lo).norm();
  if (r > diameter) {
    std::ostringstream os;
    os.precision(4);
    os << "band_radius " << r << " is larger than the diameter " << diameter
       << " of the points (the diagonal of their bounding box): the band would fill their hull, and its "
          "distances would be straight lines; give a band radius of a few point spacings (the default here "
          "is "
       << r_default << ": the largest distance from a point to its third nearest neighbour plus 2 grid "
                       "spacings)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_INPUT_H
