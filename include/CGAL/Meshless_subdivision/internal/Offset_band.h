// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The first stage of the fast-marching oracle: the offset band of a point
// cloud (paper Sec. 4 and 6.2.1): the checks of the points, the density and
// the defaults, the implicit surface from local PCA, the noise estimate and
// the sparse grid of the band.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_OFFSET_BAND_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_OFFSET_BAND_H

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Implicit_surface.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/band_input.h>
#include <CGAL/Meshless_subdivision/internal/band_connectivity.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/tags.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// prints the time of each phase of the oracle's reset when
/// CGAL_MESHLESS_SUBDIVISION_VERBOSE is defined.
struct Phase_timer {
  std::chrono::steady_clock::time_point t = std::chrono::steady_clock::now();
  void operator()(const char* what) {
#ifdef CGAL_MESHLESS_SUBDIVISION_VERBOSE
    const auto now = std::chrono::steady_clock::now();
    std::cerr << "[Fast_marching_oracle] " << what << ": " << std::chrono::duration<double>(now - t).count()
              << " s\n";
    t = now;
#else
    (void)what;
#endif
  }
};

/// The offset band of a point cloud sampling a d-manifold of R^m: the grid
/// vertices within r_i of some point p_i (the union of balls), of which, with
/// a thin band, only those near the implicit surface of the points (see
/// `Fast_marching_oracle`).  `build()` is `estimate_surface()` then
/// `build_grid()`; a retry with another thin band width calls `build_grid()`
/// alone.  The parallel loops run on `ConcurrencyTag`.
template <int m, class ConcurrencyTag = CGAL::Sequential_tag>
class Offset_band {
 public:
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Eigen::Matrix<double, m, m> Matrix;
  typedef Sparse_band_grid<m> Grid;
  /// the concurrency tag of its loops (and of the Voronoi neighbours' on it)
  typedef ConcurrencyTag Concurrency_tag;

  /// a band with the settings `parameters`; throws `std::invalid_argument`
  /// for a manifold dimension outside [1, m - 1].
  explicit Offset_band(const Fast_marching_oracle_parameters& parameters) : parameters_(parameters) {
    if (parameters_.manifold_dimension < 1 || parameters_.manifold_dimension >= m)
      throw std::invalid_argument("the manifold dimension must be in [1, " + std::to_string(m - 1) + "]");
  }

  /// computes the band of `points` with the thin band of the settings.
  void build(const Point_vector<m>& points, const Stage_progress& progress = Stage_progress()) {
    estimate_surface(points, false, progress.sub(0., 0.1));
    build_grid(parameters_.surface_band_width, progress.sub(0.1, 1.));
  }

  /// the first part of the band: the checks of the points, the density, the
  /// defaults, then (unless `defer_fit`: `fit_surface()` does it when asked)
  /// the implicit surface (the local PCA) and the noise estimate; clears the
  /// warnings.  `averaging`: dx from `averaging_grid_spacing_factor`.
  void estimate_surface(const Point_vector<m>& points, bool averaging = false,
                        const Stage_progress& progress = Stage_progress(), bool defer_fit = false) {
    Phase_timer timer;
    progress(0.);
    const int d = parameters_.manifold_dimension;
    const std::size_t n = points.size();
    warnings_.clear();
    check_band_points<m>(points, d, parameters_.pca_neighbors);
    points_ = points;

    // nearest neighbours: duplicates, the density, the local PCA
    K_nearest_neighbors<m> knn;
    const std::size_t k = std::min<std::size_t>(std::max(parameters_.pca_neighbors, 3), n - 1);
    knn.template compute<ConcurrencyTag>(points_, k);
    const double mean_nn = mean_distinct_spacing<m>(points, knn);
    mean_nn_ = mean_nn;
    local_spacings_ = internal::local_spacings(knn);
    dx_ = band_grid_spacing(parameters_, mean_nn, averaging);
    if (!parameters_.point_radii.empty()) {
      if (parameters_.point_radii.size() != n)
        throw std::invalid_argument("point_radii has " + std::to_string(parameters_.point_radii.size()) +
                                    " radii for " + std::to_string(n) + " points");
      radii_ = parameters_.point_radii;
    } else {
      double r_default = 0.;
      for (std::size_t i = 0; i < n; ++i)
        r_default = std::max(r_default, knn.distance[i * k + std::min<std::size_t>(2, k - 1)]);
      r_default += 2. * dx_;
      double r = parameters_.band_radius;
      if (r > 0.)
        check_band_radius<m>(points_, r, r_default);
      else
        r = r_default;
      radii_.assign(n, r);
    }
    r_ = *std::max_element(radii_.begin(), radii_.end());

    // a band that cannot connect the points: the union of balls is connected
    // iff every edge of the Euclidean minimum spanning tree is shorter than
    // the sum of the radii of its ends
    const double mst = longest_mst_edge<m>(points_, knn);
    connecting_radius_ = 0.5 * mst * 1.1 + 2. * dx_;
    if (parameters_.expect_connected) {
      Union_find uf(n);
      std::size_t comps = n;
      std::vector<std::array<std::size_t, 2>> candidates;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < k; ++j) {
          const std::size_t q = knn.index[i * k + j];
          if (knn.distance[i * k + j] < radii_[i] + radii_[q] && uf.unite(i, q)) --comps;
        }
      if (comps > 1 && !balls_connected<m>(points_, radii_, uf, comps))
        throw_disconnected("the balls of the band", connecting_radius_);
    }

    timer("knn");
    knn_ = std::move(knn);
    fitted_ = false;
    noise_ = noise_amplitude_ = 0.;
    if (!defer_fit) fit_surface();
    progress(1.);
  }

  /// the implicit surface of the points of the last `estimate_surface()`
  /// (the local PCA) and the noise estimate, with their warnings, if not
  /// done yet: the band's grid, its surface distances and `point_grid()`
  /// need them.
  void fit_surface() {
    if (fitted_) return;
    Phase_timer timer;
    const int d = parameters_.manifold_dimension;
    const std::size_t n = points_.size();
    const K_nearest_neighbors<m>& knn = knn_;
    const std::size_t k = knn.k;
    const double mean_nn = mean_nn_;
    // per-point normal-space projectors by local PCA, and the implicit surface
    // (wider where the points are sparse: see sparse_spacing_ratio)
    const double h = parameters_.surface_bandwidth_factor * mean_nn;
    std::vector<double> widths;
    const double sparse = parameters_.sparse_spacing_ratio * mean_nn;
    if (sparse > 0. && *std::max_element(local_spacings_.begin(), local_spacings_.end()) > sparse) {
      widths.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        widths[i] = h * sparse_width_factor(local_spacings_[i], mean_nn, parameters_.sparse_spacing_ratio);
    }
    const std::vector<double> pca_residuals = surface_.template build<ConcurrencyTag>(points_, knn, d, h, widths);

    // the noise: how far the points are from their implicit surface
    double noise = 0.;
    std::size_t worst = 0;
    {
      std::vector<double> distance(n);
      parallel_for<ConcurrencyTag>(0, n, [&](std::size_t i) { distance[i] = surface_distance(points_[i]); });
      for (std::size_t i = 0; i < n; ++i)
        if (distance[i] > noise) {
          noise = distance[i];
          worst = i;
        }
    }
    const double pca_noise =
        std::accumulate(pca_residuals.begin(), pca_residuals.end(), 0.) / double(n);  // the mean over the points
    if (pca_noise > noise) {
      noise = pca_noise;
      worst = std::size_t(std::max_element(pca_residuals.begin(), pca_residuals.end()) - pca_residuals.begin());
    }
    noise_ = noise;
    // The amplitude of the noise: the residual of a plane fitted to k + 1
    // noisy points is about 0.8 sigma, and the points spread to about
    // 3 sigma; the paper needs the noise bounded by the band radius (Sec. 4).
    noise_amplitude_ = std::max(noise, 3. * pca_noise);
    if (noise_amplitude_ > r_) {
      std::ostringstream os;
      os << "the noise of the points (around point " << worst << ") reaches about " << noise_amplitude_
         << " from their implicit surface (3 x the mean RMS residual of the local tangent planes), more than the "
            "band radius "
         << r_ << ": the noise is larger than the band and the distances lose their meaning; increase band_radius";
      warnings_.push_back(os.str());
    }
    // Neighbourhoods far from flat: the RMS distance of a point's k + 1
    // neighbourhood to its fitted tangent space, over the distance to its
    // k-th neighbour, is about 0.02 on 2144 points of the unit sphere and 0.05
    // on 400, but reaches 0.27 on the rim of an ellipsoid of axes (1, 1, 0.1)
    // sampled as the 2144 points (682 points above 0.15), whose radius of
    // curvature there (0.01) is below the spacing, and 0.21 to 0.28 on 20 or
    // fewer points of the sphere: the result there is not reliable.
    std::size_t curved = 0, first_curved = n;
    double most = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      const double ratio = pca_residuals[i] / knn.distance[i * k + k - 1];
      if (ratio > flatness_limit) {
        ++curved;
        first_curved = std::min(first_curved, i);
      }
      most = std::max(most, ratio);
    }
    if (curved > 0) {
      std::ostringstream os;
      os.precision(3);
      os << "at " << curved << " of the " << n << " points (" << 100. * double(curved) / double(n)
         << "%; the first: point " << first_curved << ") the " << k
         << " nearest neighbours lie far from a common tangent " << (d == 1 ? "line" : "plane")
         << " (RMS distance up to " << most << " times the distance to the farthest of them, above "
         << flatness_limit
         << "): the surface there is thinner, or more curved, than the spacing of the points (a thickness or a "
            "radius of curvature near the spacing), or it is noisy; the result there is not reliable";
      warnings_.push_back(os.str() + ": sample that part more densely");
    }
    fitted_ = true;
    timer("surface");
  }

  /// returns whether the implicit surface is fitted (see `fit_surface()`).
  bool fitted() const { return fitted_; }
  /// returns the `pca_neighbors` nearest neighbours of every point (see `estimate_surface()`).
  const K_nearest_neighbors<m>& nearest_neighbors() const { return knn_; }

  /// the second part of the band: the sparse grid of the union of balls,
  /// with a thin band of half-width `surface_band_width` dx (0: none)
  void build_grid(double surface_band_width, const Stage_progress& progress = Stage_progress()) {
    fit_surface();
    Phase_timer timer;
    // The thin band keeps the vertices within w of the implicit surface.
    const bool thin = surface_band_width > 0.;
    const double w = thin_band_half_width(surface_band_width, dx_);
    surface_band_half_width_ = thin ? w : 0.;
    const double budget = parameters_.memory_budget_gib * 1073741824.;
    const double fraction = thin ? std::min(1., 1.5 * w / r_) : 1.;
    grid_ = Grid();
    // (the thin band keeps of the candidate blocks' vertices about
    // (1.5 w / r)^(m - d); the estimate counts 1.7, 2.4, 3.1 and 4.9 times
    // the band's vertices on 2144 random points of S^2 in R^3, 1000 of S^3
    // in R^4 and of S^2 in R^4, 300 of S^4 in R^5)
    const double limit = vertex_limit();
    grid_.set_vertex_limit(limit, std::pow(fraction, double(m - parameters_.manifold_dimension)));
    try {
      if (thin)
        grid_.template build<ConcurrencyTag>(points_, radii_, dx_, budget, fraction, surface_distance_near(), w,
                                             progress);
      else
        grid_.template build<ConcurrencyTag>(
            points_, radii_, dx_, budget, fraction,
            [](const Vector&, double) { return [](const Vector&, bool = false) { return 0.; }; }, 0., progress);
    } catch (const Band_vertex_limit_exceeded& e) {
      const std::size_t n = points_.size();
      std::ostringstream os;
      os.precision(3);
      os << "the band of grid spacing " << dx_ << " would hold more than " << e.limit
         << " grid vertices, the limit (max_band_vertices_per_point " << parameters_.max_band_vertices_per_point
         << " times the " << n << " points, and never below " << min_band_vertex_limit
         << "): the estimate passed it with the balls of " << e.points_counted << " of the points (a surface "
            "in R^3 takes a few hundred vertices per point), and such a band takes many minutes to march.  The "
            "grid is fine against the spacing of the points in all "
         << m << " dimensions of the space: ";
      if (parameters_.grid_spacing > 0.)
        os << "coarsen it (grid_spacing " << parameters_.grid_spacing << " now";
      else
        os << "coarsen it (grid_spacing_factor " << parameters_.grid_spacing_factor << " now";
      os << "; twice as coarse divides the vertices by about 2^" << m << " = " << (1 << m)
         << "), or raise max_band_vertices_per_point (0: no limit) to build it anyway";
      throw std::length_error(os.str());
    }
#ifdef CGAL_MESHLESS_SUBDIVISION_VERBOSE
    std::cerr << "[Fast_marching_oracle] band vertices: " << grid_.number_of_band_vertices() << ", estimated "
              << grid_.estimated_band_vertices() << ", per point " << double(grid_.number_of_band_vertices()) / double(points_.size()) << "\n";
#endif

    timer("band");
  }

  /// drops the grid (after `estimate_surface()`, when the natural
  /// neighbours come without it; `build_grid()` may follow later).
  void clear_grid() {
    grid_ = Grid();
    surface_band_half_width_ = 0.;
  }

  /// returns whether `points` extend the points of the last build: more
  /// points, of which the first are those points, unchanged (the set that
  /// a refinement of them makes), with a thin band built for them.
  bool extends_points(const Point_vector<m>& points) const {
    return surface_band_half_width_ > 0. && grid_.number_of_band_vertices() > 0 && points.size() > points_.size() &&
           std::equal(points_.begin(), points_.end(), points.begin());
  }

  /// instead of `build_grid()`, after `estimate_surface()` of points that
  /// extend those of the grid (see `extends_points()`): keeps the grid when
  /// it can serve the new points as well as their own, and returns whether
  /// it did.  It does when its spacing is within `max_grid_coarsening` of
  /// the spacing chosen for the new points (either way), its thin band holds
  /// the new points' noise with the room of their source vertices, and every
  /// new point has a band vertex within the source radius.  The band then
  /// keeps, of the grid's vertices, those within the thin band of the new
  /// points' own implicit surface (the band kept was centred on the old
  /// points' surface: the refined points' Voronoi cells on it came out less
  /// regular), and the spacing becomes the grid's.  Returns false when a
  /// test fails; the grid, perhaps restricted, must then be built again.
  bool reuse_grid() {
    fit_surface();
    Phase_timer timer;
    const double grid_dx = grid_.spacing();
    if (!(grid_dx <= max_grid_coarsening * dx_ && grid_dx * max_grid_coarsening >= dx_)) return false;
    const double w = thin_band_half_width(parameters_.surface_band_width, grid_dx);
    if (w > surface_band_half_width_) return false;
    // the thin band around the new points' own implicit surface, within the kept one
    grid_.template restrict_band<ConcurrencyTag>(surface_distance_near(), w);
    surface_band_half_width_ = w;
    const double source_radius = parameters_.source_radius * grid_dx;
    if (!grid_.points_off_band(points_, source_radius).empty()) return false;
    dx_ = grid_dx;
    timer("band kept");
    return true;
  }

  /// how much coarser or finer than its own choice a grid can be for
  /// `reuse_grid()` to keep it: on the 2144-point sphere the refinement's
  /// grid is 1.17 times as coarse as the averaging's choice (0.5 times the
  /// refined set's mean spacing, 0.426 times the base set's).
  static constexpr double max_grid_coarsening = 1.25;

  // the half-width of a thin band of `width` grid spacings `dx`: it must
  // hold every point with room for its source vertices, so noisy points
  // widen it (the bias of the distances grows with it)
  /// the most band vertices a build may estimate: `max_band_vertices_per_point`
  /// times the points, at least `min_band_vertex_limit` (0: no limit)
  double vertex_limit() const {
    if (!(parameters_.max_band_vertices_per_point > 0.)) return 0.;
    return std::max(min_band_vertex_limit, parameters_.max_band_vertices_per_point * double(points_.size()));
  }

  double thin_band_half_width(double width, double dx) const {
    return std::max(width * dx, noise_ + parameters_.source_radius * dx);
  }

  // the estimator of the distance to the implicit surface for the grid's
  // filter: for a block's centre and reach, a callable on the points near it
  auto surface_distance_near() const {
    return [this](const Vector& centre, double reach) {
      // the points that can matter anywhere within reach of the centre
      std::vector<std::size_t> near;
      if (surface_.max_bandwidth() > surface_.bandwidth()) {
        surface_.grid().for_each_in_ball(centre, 3. * surface_.max_bandwidth() + reach, [&](std::size_t j, double d2) {
          const double r = surface_.support(j) + reach;
          if (d2 <= r * r) near.push_back(j);
        });
      } else {
        surface_.grid().for_each_in_ball(centre, 3. * surface_.bandwidth() + reach,
                                          [&](std::size_t j, double) { near.push_back(j); });
      }
      // (the block test takes the smooth estimate alone: the distance to
      // the nearest point's plane jumps where the nearest point changes)
      return [this, near](const Vector& x, bool lipschitz_part = false) {
        return surface_.surface_distance(x, near, lipschitz_part);
      };
    };
  }

  /// the flatness of a neighbourhood beyond which `estimate_surface()` warns
  /// (see there)
  static constexpr double flatness_limit = 0.15;
  /// the vertex limit of a band is never below this many vertices (2^22):
  /// such a band takes seconds (see `Fast_marching_oracle_parameters::max_band_vertices_per_point`)
  static constexpr double min_band_vertex_limit = 4194304.;

  /// returns the settings.
  const Fast_marching_oracle_parameters& parameters() const { return parameters_; }
  /// returns the points of the last build.
  const Point_vector<m>& points() const { return points_; }
  /// returns the sparse grid of the band.
  const Grid& grid() const { return grid_; }
  /// returns the grid spacing dx.
  double dx() const { return dx_; }
  /// returns the largest ball radius r.
  double radius() const { return r_; }
  /// returns the half-width of the thin band (0: none).
  double surface_band_half_width() const { return surface_band_half_width_; }
  /// returns the mean nearest-neighbour distance of the points.
  double mean_nearest_neighbor_distance() const { return mean_nn_; }
  /// returns every point's local spacing (see internal::local_spacings(), over its `pca_neighbors` nearest neighbours).
  const std::vector<double>& local_spacings() const { return local_spacings_; }
  /// returns the noise estimate (see `Fast_marching_statistics::noise_level`).
  double noise_level() const { return noise_; }
  /// returns the estimated amplitude of the noise.
  double noise_amplitude() const { return noise_amplitude_; }
  /// returns a band radius that would connect the points (from the Euclidean
  /// minimum spanning tree).
  double connecting_radius() const { return connecting_radius_; }
  /// returns the hash grid of the points, of cell 3 h.
  const Point_hash_grid<m>& point_grid() const { return surface_.grid(); }
  /// returns the warnings of the last `estimate_surface()`.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// returns the estimated distance from `x` to the implicit surface of the
  /// points (see `Fast_marching_oracle`; infinity far from the points).
  double surface_distance(const Vector& x) const { return surface_.surface_distance(x); }

  // the component of v in the tangent space at g (see Implicit_surface)
  Vector tangent(const Vector& g, const Vector& v) const { return surface_.tangent(g, v); }


  /// throws `std::invalid_argument`: the band of `what` does not connect
  /// the points (into `comps` components, when not 0), `radius` would.
  [[noreturn]] void throw_disconnected(const char* what, double radius, std::size_t comps = 0) const {
    std::ostringstream os;
    os << what << " (radius " << r_ << ", grid spacing " << dx_ << ") does not connect the points";
    if (comps) os << ": it has " << comps << " components";
    os << "; a band radius of about " << radius
       << " (half the longest edge of the Euclidean minimum spanning tree, plus a margin) would connect them: "
          "increase band_radius, or set expect_connected to false if the points sample several separate parts";
    throw std::invalid_argument(os.str());
  }

 private:
  Fast_marching_oracle_parameters parameters_;
  Point_vector<m> points_;
  std::vector<double> radii_;
  std::vector<double> local_spacings_;
  Implicit_surface<m> surface_;
  K_nearest_neighbors<m> knn_;  // (the PCA's neighbours, kept for fit_surface())
  bool fitted_ = false;
  double surface_band_half_width_ = 0.;
  double noise_amplitude_ = 0.;
  double mean_nn_ = 0.;
  double dx_ = 0.;
  double r_ = 0.;
  double connecting_radius_ = 0.;
  double noise_ = 0.;
  Grid grid_;
  std::vector<std::string> warnings_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_OFFSET_BAND_H
