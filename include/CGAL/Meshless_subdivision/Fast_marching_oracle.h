// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The intrinsic geometry of a point cloud from the points alone (paper
// Sec. 4, 5.3 and 6.2): fast marching in an offset band of the points,
// natural neighbours from the discrete geodesic Voronoi diagram, geodesic
// distances from local distance maps and weighted geodesic centroids by
// descent (Algorithm 2) from the Alexa-Adamson projection of the Euclidean
// centroid (Algorithm 3).

#ifndef CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/tags.h>
#include <Eigen/Eigenvalues>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <iostream>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// The settings of `Fast_marching_oracle`.  A value 0 means "choose from the
/// data" (see `Fast_marching_oracle::reset()`); the chosen values are read
/// back with `grid_spacing()`, `band_radius()`, ...
struct Fast_marching_oracle_parameters {
  /// the grid spacing dx; 0: `grid_spacing_factor` times the mean
  /// nearest-neighbour distance of the points
  double grid_spacing = 0.;
  /// dx relative to the mean nearest-neighbour distance when `grid_spacing` is 0
  double grid_spacing_factor = 0.25;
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
};

namespace internal {

/// A distance map restricted to the vertices it reached, stored by blocks of
/// the grid: the sorted blocks touched, a bit mask of the vertices present
/// per block and their values packed in block order, quantised to 16 bits
/// over [0, `largest`] (the oracle gives the extent of the point's full map,
/// so that a shortened map has the same values): the step, 1.5e-5 of the
/// map's extent, is far below the error of the march (a fraction of dx), and
/// the maps, the bulk of the oracle's memory, take 2 bytes a value instead of 4.
template <int m>
struct Compact_distance_map {
  static constexpr std::uint32_t block_size = Sparse_band_grid<m>::block_size;
  static constexpr std::uint32_t words = block_size / 64;
  static_assert(block_size % 64 == 0, "blocks of at least 64 vertices");
  std::vector<std::uint32_t> blocks;
  std::vector<std::uint64_t> masks;
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint16_t> values;
  double step = 1.;  // the value of one unit of `values`

  /// builds the map from the blocks `blks` (increasing) that hold the
  /// `count` vertices for which `present(v)` holds, their values `value_of(v)`
  /// lying in [0, `largest`] (for a march, at most its `max_distance`).
  template <class Present, class ValueOf>
  void assign_blocks(const std::vector<std::uint32_t>& blks, std::size_t count, double largest,
                     const Present& present, const ValueOf& value_of) {
    blocks.assign(blks.begin(), blks.end());
    blocks.shrink_to_fit();
    std::vector<std::uint64_t>(blks.size() * words, 0).swap(masks);
    std::vector<std::uint32_t>(blks.size()).swap(offsets);
    std::vector<std::uint16_t>(count).swap(values);
    step = largest > 0. ? largest / 65535. : 1.;
    std::size_t k = 0;
    for (std::size_t j = 0; j < blks.size(); ++j) {
      offsets[j] = std::uint32_t(k);
      const std::uint32_t first = blks[j] * block_size;
      for (std::uint32_t l = 0; l < block_size; ++l)
        if (present(first + l)) {
          masks[j * words + l / 64] |= std::uint64_t(1) << (l % 64);
          values[k++] = quantise(value_of(first + l));
        }
    }
    values.resize(k);
  }

  /// returns the value at slot `v`, or NaN when the map did not reach it.
  double operator()(std::uint32_t v) const {
    const std::uint32_t b = v / block_size, l = v % block_size;
    auto it = std::lower_bound(blocks.begin(), blocks.end(), b);
    if (it == blocks.end() || *it != b) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t k = std::size_t(it - blocks.begin());
    const std::uint64_t* mk = &masks[k * words];
    const std::uint64_t bit = std::uint64_t(1) << (l % 64);
    if (!(mk[l / 64] & bit)) return std::numeric_limits<double>::quiet_NaN();
    std::size_t idx = offsets[k];
    for (std::uint32_t w = 0; w < l / 64; ++w) idx += std::size_t(__builtin_popcountll(mk[w]));
    idx += std::size_t(__builtin_popcountll(mk[l / 64] & (bit - 1)));
    return step * double(values[idx]);
  }

  /// returns the bytes the map uses.
  std::size_t bytes() const {
    return blocks.capacity() * 4 + masks.capacity() * 8 + offsets.capacity() * 4 + values.capacity() * 2 +
           sizeof(*this);
  }

 private:
  std::uint16_t quantise(double x) const {
    const double q = std::floor(x / step + 0.5);
    return std::uint16_t(std::min(65535., std::max(0., q)));
  }
};

/// A union-find over indices.
struct Union_find {
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionOracles
/// Model of `DistanceOracle` for a point cloud sampling a d-manifold of R^m,
/// from the points alone (no mesh, no normals): the method of the paper,
/// Sec. 4, 5.3 and 6.2.
///
/// - The offset band: the grid vertices within r_i of some point p_i (the
///   paper's union of balls), of which, by default, only those within
///   `surface_band_width` dx of the implicit surface of the points are kept
///   (Memoli and Sapiro's implicit-surface variant).  The distance to the
///   implicit surface is estimated as sqrt((x-a)^T P (x-a)), with a(x) the
///   Gaussian-weighted average of the points near x and P(x) the
///   Gaussian-weighted average of the normal-space projectors of the points,
///   each from a local PCA of its neighbours (orientation-free, any
///   codimension), or, where larger, as |N_j (x - p_j)|, the distance from x
///   to the tangent plane of its nearest point p_j (N_j its normal-space
///   projector).  Between the two faces of a part thinner than the Gaussian's
///   support, a(x) averages both faces and lies midway, so that the first
///   estimate vanishes inside the part; the second does not, and keeps the
///   band from joining the faces through the inside.
///   The thin band makes geodesics hug the surface: in a band of half-width r
///   around a surface of curvature radius R they come out shorter by about r/R.
/// - Natural neighbours: one multi-source fast march from all the points; two
///   points are natural neighbours where their labels meet across a grid
///   edge of the band (the discrete geodesic Voronoi diagram, Sec. 6.2.2).
///   Parts of the cloud whose bands do not touch never become neighbours.
/// - Geodesic distances: one local distance map per point, computed by
///   `reset()` (in parallel), reaching a little beyond the point's 2-ring;
///   `geodesic_distance(i, j)` is the mean of map i interpolated
///   (multilinearly) at p_j and map j at p_i.
/// - Weighted geodesic centroids (Algorithm 2): g_0 is the projection by
///   `Projector` of the weighted Euclidean centroid; then g descends along
///   -V(g), V = sum_k w_k d_k(g) grad d_k(g) (eq. 9) from the interpolated
///   maps, the step taken in the tangent space at g and re-projected.
///
/// All results are independent of the number of threads.
/// \tparam m the ambient dimension.
/// \tparam Projector a model of `Projector` onto the sampled manifold.
template <int m, class Projector = Alexa_adamson_projector<m>>
class Fast_marching_oracle {
 public:
  static constexpr int dimension = m;
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Eigen::Matrix<double, m, m> Matrix;
  typedef internal::Sparse_band_grid<m> Grid;
  typedef internal::Fast_marching<m> Marching;

  /// creates an oracle with the settings `parameters` and the projector `projector`.
  explicit Fast_marching_oracle(const Fast_marching_oracle_parameters& parameters = Fast_marching_oracle_parameters(),
                                const Projector& projector = Projector())
      : parameters_(parameters), projector_(projector) {
    if (parameters_.manifold_dimension < 1 || parameters_.manifold_dimension >= m)
      throw std::invalid_argument("the manifold dimension must be in [1, " + std::to_string(m - 1) + "]");
  }

  /// computes the band, the natural neighbours and the local distance maps
  /// of `points`.
  ///
  /// Defaults from the data (s = the mean distance from a point to its
  /// nearest neighbour): dx = s / 4; r = the largest distance from a point to
  /// its third nearest neighbour, plus 2 dx; the thin band keeps the
  /// vertices within 2 dx of the implicit surface.
  ///
  /// Throws `std::invalid_argument` for fewer than d+2 points, a NaN or
  /// infinite coordinate, two equal points, a point farther from the band
  /// than the source radius, or a band that does not connect the points
  /// (a point without natural neighbour, or several components when
  /// `expect_connected`): the message names a band radius that connects
  /// them.  Throws `std::length_error` before allocating when the memory
  /// estimate exceeds the budget.  Noise larger than the band is reported
  /// in `warnings()`.
  ///
  /// When `expect_connected` holds and the union of balls connects the
  /// points but the thin band around their implicit surface does not (the
  /// geodesic Voronoi graph has a part of more than 8 points apart from the
  /// rest: the implicit surface of an unevenly sampled thin part can leave
  /// the band), the band's grid is built again twice as thick, at most twice, then
  /// as the whole union of balls; a warning says so.
  ///
  /// `use` says which centroids will be asked: with `Centroid_use::averaging`
  /// (the averaging masks N_p or {p} ∪ N_p only) the local map of p_i
  /// reaches only `map_extent_factor` times the farthest of its neighbours
  /// and of their masks' Euclidean centroids, plus `map_margin` dx, instead
  /// of the midpoints of its neighbours' pairs: fewer map vertices, and the
  /// same values where the maps reach (a march finalises its vertices in
  /// increasing order, so a shorter one stops earlier on the same values).
  /// A centroid that still leaves a shortened map (a projection that moves
  /// g_0 far, distance-dependent weights, a mask beyond the one-ring) marches
  /// that point's map again to the full extent, for itself only, and comes
  /// out as with `Centroid_use::any`; `number_of_map_extensions()` counts
  /// these.
  void reset(const Point_vector<m>& points, Centroid_use use = Centroid_use::any) {
    std::vector<std::string> widened;
    double width = parameters_.surface_band_width;
    estimate_surface(points);
    for (int attempt = 0;; ++attempt) {
      build_grid(width);  // a retry keeps the surface estimate: only the grid changes
      compute_natural_neighbors();
      const std::size_t parts = parameters_.expect_connected && width > 0.
                                    ? graph_components().larger_than(attached_component_size)
                                    : 1;
      if (parts <= 1) break;
      // (the half-width may exceed surface_band_width dx: noisy points widen it)
      const double now = surface_band_half_width_ / dx_;
      width = attempt < 2 ? 2. * now : 0.;
      std::ostringstream os;
      os.precision(3);
      os << "the thin band (half-width " << surface_band_half_width_ << " = " << now
         << " dx around the implicit surface) splits the geodesic Voronoi graph into " << parts
         << " parts of more than " << attached_component_size << " points, though the balls of radius " << r_
         << " connect them: the band is built again ";
      if (width > 0.)
        os << width << " dx thick";
      else
        os << "as the whole union of balls (surface_band_width = 0)";
      widened.push_back(os.str());
    }
    warnings_.insert(warnings_.begin(), widened.begin(), widened.end());
    compute_local_maps(use);
  }

  /// the same as `reset(points)` with the natural neighbours given rather than
  /// computed: the pairs {a, b} of indices into `points` (each pair once, in
  /// any order).  `farthest_point_simplification()` gives these pairs for its
  /// base set, from the geodesic Voronoi diagram of the dense cloud's band;
  /// the first iteration of the engine then reuses them.
  void reset(const Point_vector<m>& points, const std::vector<std::array<std::size_t, 2>>& natural_neighbor_pairs) {
    build_band(points);
    for (const auto& e : natural_neighbor_pairs)
      if (e[0] >= points.size() || e[1] >= points.size() || e[0] == e[1])
        throw std::invalid_argument("a natural-neighbour pair {" + std::to_string(e[0]) + ", " +
                                    std::to_string(e[1]) + "} is not a pair of two of the " +
                                    std::to_string(points.size()) + " points");
    graph_.assign(points.size(), natural_neighbor_pairs);
    contacts_.clear();
    compute_local_maps(Centroid_use::any);
  }

  /// computes only the band of `points` (the first stage of `reset()`:
  /// the density, the defaults, the implicit surface, the noise estimate,
  /// the sparse grid), with the same checks and errors.  `grid()` then gives
  /// the band, on which `internal::Fast_marching` runs; the natural
  /// neighbours and the local maps are not computed (the oracle is not
  /// usable by the engine until `reset()`).
  void build_band(const Point_vector<m>& points) {
    estimate_surface(points);
    build_grid(parameters_.surface_band_width);
  }

 private:
  // the first part of the band: the checks of the points, the density, the
  // defaults, the implicit surface (the local PCA) and the noise estimate
  void estimate_surface(const Point_vector<m>& points) {
    Phase_timer timer;
    const int d = parameters_.manifold_dimension;
    const std::size_t n = points.size();
    warnings_.clear();
    if (n < std::size_t(d + 2))
      throw std::invalid_argument("the fast-marching oracle needs at least " + std::to_string(d + 2) +
                                  " points, got " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      if (!points[i].allFinite())
        throw std::invalid_argument("point " + std::to_string(i) + " has a NaN or infinite coordinate");
    points_ = points;

    // nearest neighbours: duplicates, the density, the local PCA
    internal::K_nearest_neighbors<m> knn;
    const std::size_t k = std::min<std::size_t>(std::max(parameters_.pca_neighbors, 3), n - 1);
    knn.compute(points_, k);
    double mean_nn = 0.;
    for (std::size_t i = 0; i < n; ++i) {
      if (knn.distance[i * k] == 0.) {
        std::size_t j = knn.index[i * k];
        std::ostringstream os;
        os << "points " << std::min(i, j) << " and " << std::max(i, j)
           << " are the same point; remove duplicate points from the input";
        throw std::invalid_argument(os.str());
      }
      mean_nn += knn.distance[i * k];
    }
    mean_nn /= double(n);
    mean_nn_ = mean_nn;
    dx_ = parameters_.grid_spacing > 0. ? parameters_.grid_spacing : parameters_.grid_spacing_factor * mean_nn;
    if (!(dx_ > 0.) || !std::isfinite(dx_)) throw std::invalid_argument("the grid spacing must be positive");
    if (!parameters_.point_radii.empty()) {
      if (parameters_.point_radii.size() != n)
        throw std::invalid_argument("point_radii has " + std::to_string(parameters_.point_radii.size()) +
                                    " radii for " + std::to_string(n) + " points");
      radii_ = parameters_.point_radii;
    } else {
      double r = parameters_.band_radius;
      if (!(r > 0.)) {
        r = 0.;
        for (std::size_t i = 0; i < n; ++i) r = std::max(r, knn.distance[i * k + std::min<std::size_t>(2, k - 1)]);
        r += 2. * dx_;
      }
      radii_.assign(n, r);
    }
    r_ = *std::max_element(radii_.begin(), radii_.end());

    // a band that cannot connect the points: the union of balls is connected
    // iff every edge of the Euclidean minimum spanning tree is shorter than
    // the sum of the radii of its ends
    const double mst = longest_mst_edge(knn);
    connecting_radius_ = 0.5 * mst * 1.1 + 2. * dx_;
    if (parameters_.expect_connected) {
      internal::Union_find uf(n);
      std::size_t comps = n;
      std::vector<std::array<std::size_t, 2>> candidates;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < k; ++j) {
          const std::size_t q = knn.index[i * k + j];
          if (knn.distance[i * k + j] < radii_[i] + radii_[q] && uf.unite(i, q)) --comps;
        }
      if (comps > 1 && !balls_connected(uf, comps)) throw_disconnected("the balls of the band", connecting_radius_);
    }

    timer("knn");
    // per-point normal-space projectors by local PCA
    normal_projectors_.assign(n, Matrix::Zero());
    std::vector<double> pca_residuals(n, 0.);
    internal::parallel_for<CGAL::Parallel_tag>(0, n, [&](std::size_t i) {
      Vector c = points_[i];
      for (std::size_t j = 0; j < k; ++j) c += points_[knn.index[i * k + j]];
      c /= double(k + 1);
      Matrix cov = (points_[i] - c) * (points_[i] - c).transpose();
      for (std::size_t j = 0; j < k; ++j) {
        const Vector e = points_[knn.index[i * k + j]] - c;
        cov.noalias() += e * e.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Matrix> es(cov);
      const auto nrm = es.eigenvectors().leftCols(m - d);
      normal_projectors_[i] = nrm * nrm.transpose();
      // the RMS distance of the neighbourhood to its tangent plane: noise (and curvature)
      pca_residuals[i] = std::sqrt(std::max(0., es.eigenvalues().head(m - d).sum()) / double(k + 1));
    });
    h_surface_ = parameters_.surface_bandwidth_factor * mean_nn;
    surface_grid_.build(points_, 3. * h_surface_);

    // the noise: how far the points are from their implicit surface
    double noise = 0.;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = surface_distance(points_[i]);
      if (s > noise) {
        noise = s;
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
         << r_ << ": the noise is larger than the band and the distances lose their meaning; increase --band-radius";
      warnings_.push_back(os.str());
    }
    timer("surface");
  }

  // the second part of the band: the sparse grid of the union of balls,
  // with a thin band of half-width `surface_band_width` dx (0: none)
  void build_grid(double surface_band_width) {
    Phase_timer timer;
    // The thin band keeps the vertices within w of the implicit surface; it
    // must hold every point with room for its source vertices, so noisy
    // points widen it (the bias of the distances grows with it).
    const bool thin = surface_band_width > 0.;
    const double w = std::max(surface_band_width * dx_, noise_ + parameters_.source_radius * dx_);
    surface_band_half_width_ = thin ? w : 0.;
    const double budget = parameters_.memory_budget_gib * 1073741824.;
    const double fraction = thin ? std::min(1., 1.5 * w / r_) : 1.;
    workspaces_.clear();  // (they hold the slots of the previous grid)
    grid_ = Grid();
    if (thin)
      grid_.template build<CGAL::Parallel_tag>(
          points_, radii_, dx_, budget, fraction,
          [&](const Vector& centre, double reach) {
            // the points that can matter anywhere within reach of the centre
            std::vector<std::size_t> near;
            surface_grid_.for_each_in_ball(centre, 3. * h_surface_ + reach,
                                           [&](std::size_t j, double) { near.push_back(j); });
            // (the block test takes the smooth estimate alone: the distance to
            // the nearest point's plane jumps where the nearest point changes)
            return [this, near](const Vector& x, bool lipschitz_part = false) {
              return surface_distance(x, near, lipschitz_part);
            };
          },
          w);
    else
      grid_.template build<CGAL::Parallel_tag>(
          points_, radii_, dx_, budget, fraction,
          [](const Vector&, double) { return [](const Vector&, bool = false) { return 0.; }; }, 0.);

    timer("band");
    graph_.assign(points_.size(), std::vector<std::array<std::size_t, 2>>());
    maps_.clear();
  }

  // the natural neighbours from the discrete geodesic Voronoi diagram of the band
  void compute_natural_neighbors() {
    Phase_timer timer;
    const std::size_t n = points_.size();
    // the discrete geodesic Voronoi diagram
    const double source_radius = parameters_.source_radius * dx_;
    {
      Marching voronoi(grid_, true);
      std::vector<std::size_t> missing;
      voronoi.run(points_, source_radius, std::numeric_limits<double>::infinity(), &missing);
      if (!missing.empty()) {
        std::ostringstream os;
        os << missing.size() << " point(s), the first point " << missing[0] << ", have no band vertex within "
           << source_radius
           << ": they are off the band (noise larger than the band?); increase --band-radius or the surface band "
              "width, or decrease --grid-spacing";
        throw std::invalid_argument(os.str());
      }
      // each pair with the number of band edges across which its labels meet
      contacts_ = internal::label_contacts(voronoi);
      internal::natural_neighbor_graph<m>(points_, contacts_, parameters_.min_contact_fraction,
                                          parameters_.resolve_crossing_pairs, graph_);
    }
    timer("voronoi");
  }

  // the checks of the natural-neighbour graph, then the local distance maps
  void compute_local_maps(Centroid_use use) {
    Phase_timer timer;
    const std::size_t n = points_.size();
    const int d = parameters_.manifold_dimension;
    const double budget = parameters_.memory_budget_gib * 1073741824.;
    const double mean_nn = mean_nn_;
    const double connecting_radius = connecting_radius_;
    // A point whose cell is empty on the grid (another point lies so close
    // that it claimed all the band vertices around it), or a few points cut
    // off from the rest because their cells are thinner than dx, lie between
    // a nearby point and its neighbours: each such point gets that point and
    // its natural neighbours as natural neighbours, with a warning.
    // Subdivision can make such points where a level is very unevenly
    // sampled; the averaging then moves them apart.
    {
      const Components parts = graph_components();
      const std::vector<std::size_t>& size = parts.size;
      const std::size_t largest = std::size_t(std::max_element(size.begin(), size.end()) - size.begin());
      const std::size_t small = attached_component_size;  // at most this many points in a component so attached
      std::vector<std::array<std::size_t, 2>> extra;
      // (on one connected manifold, a few points cut off by the thin band,
      // e.g. where it breaks up around a thin part, are attached within the
      // band radius; otherwise only within 4 dx, so that separate parts stay
      // apart)
      const double reach = parameters_.expect_connected ? std::max(2. * parameters_.source_radius * dx_, r_)
                                                        : 2. * parameters_.source_radius * dx_;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t ci = parts.of[i];
        if (ci == largest || size[ci] > small) continue;
        std::size_t nearest = i;
        double best = std::numeric_limits<double>::infinity();
        surface_grid_.for_each_in_ball(points_[i], reach, [&](std::size_t j, double d2) {
          if (parts.of[j] != ci && size[parts.of[j]] > small && (d2 < best || (d2 == best && j < nearest))) {
            best = d2;
            nearest = j;
          }
        });
        if (nearest == i) continue;
        extra.push_back({std::min(i, nearest), std::max(i, nearest)});
        for (std::size_t q : graph_.neighbors(nearest)) extra.push_back({std::min(i, q), std::max(i, q)});
        std::ostringstream os;
        os << "point " << i << " lies " << std::sqrt(best) << " from point " << nearest << " (grid spacing " << dx_
           << ") and its Voronoi cell " << (size[ci] == 1 ? "has no neighbour on the grid" : "is cut off from the others")
           << ": it takes point " << nearest << " and its natural neighbours as its own";
        warnings_.push_back(os.str());
      }
      if (!extra.empty()) {
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j : graph_.neighbors(i))
            if (j > i) extra.push_back({i, j});
        graph_.assign(n, extra);
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      if (graph_.neighbors(i).empty()) {
        std::ostringstream os;
        os << "point " << i << " has no natural neighbour: the band (radius " << r_ << ", grid spacing " << dx_
           << ") does not connect it to the other points; a band radius of about " << connecting_radius
           << " (half the longest edge of the Euclidean minimum spanning tree, plus a margin) would connect "
              "them: increase --band-radius";
        throw std::invalid_argument(os.str());
      }
    if (parameters_.expect_connected) {
      const std::size_t comps = graph_components().larger_than(0);
      if (comps > 1) throw_disconnected("the geodesic Voronoi graph of the band", connecting_radius, comps);
    }

    // the local distance maps
    // The memory estimate: the map of i holds the band vertices within
    // geodesic distance e_i of p_i.  In the thin band (half-width w) they
    // fill a slab over a d-ball of radius e_i: ball_d(e_i) ball_{m-d}(w) / dx^m
    // vertices, at about 2.5 bytes each (2 for the value, the rest for the
    // blocks' masks and offsets).  On camel's 19,653-point first level this
    // predicts 4,900 vertices a map on average against 5,181 stored, and 2.52
    // bytes a vertex were stored; 3 bytes are counted.  (The earlier
    // estimate, Voronoi cells of the mean nearest-neighbour distance times
    // 4.5 bytes, came out 3.5 times the memory used there, and refused
    // levels that fit.)  Without the thin band: per_point vertices per
    // Voronoi cell over ball_d(e_i) / cell cells, 4.5 bytes each.
    extents_.assign(n, 0.);
    full_extents_.assign(n, 0.);
    workspaces_.clear();
    double estimate = 0.;
    const double per_point = double(grid_.number_of_band_vertices()) / double(n);
    const double cell = std::pow(mean_nn, d) * (d == 2 ? 0.866 : 1.);
    const auto unit_ball = [](int k) { return std::pow(3.14159265358979, 0.5 * k) / std::tgamma(0.5 * k + 1.); };
    const double ball = unit_ball(d);
    const double w = surface_band_half_width_;
    const double slab = w > 0. ? unit_ball(m - d) * std::pow(w / dx_, m - d) / std::pow(dx_, d) : 0.;
    // (averaging: the Euclidean centroid of every point's mask N_j, to
    // which the map of every i in N_j must reach)
    Point_vector<m> mask_centroid;
    if (use == Centroid_use::averaging) {
      mask_centroid.assign(n, Vector::Zero());
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t q : graph_.neighbors(j)) mask_centroid[j] += points_[q];
        mask_centroid[j] /= double(std::max<std::size_t>(1, graph_.neighbors(j).size()));
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      // the map of i serves the centroids of the pairs {j, q} with j = i or
      // j in N_i, which lie about the midpoints of j and q; averaging only:
      // the centroids of the masks N_j with j in N_i, and the distances to
      // the neighbours (for weights that need them)
      double e = 0., a = use == Centroid_use::averaging ? (mask_centroid[i] - points_[i]).norm() : 0.;
      for (std::size_t j : graph_.neighbors(i)) {
        if (use == Centroid_use::averaging)
          a = std::max(a, std::max((points_[j] - points_[i]).norm(), (mask_centroid[j] - points_[i]).norm()));
        double half = 0.;
        for (std::size_t q : graph_.neighbors(j)) half = std::max(half, 0.5 * (points_[q] - points_[j]).norm());
        e = std::max(e, (points_[j] - points_[i]).norm() + half);
      }
      full_extents_[i] = parameters_.map_extent_factor * e + parameters_.map_margin * dx_;
      extents_[i] = use == Centroid_use::averaging
                        ? std::min(full_extents_[i], parameters_.map_extent_factor * a + parameters_.map_margin * dx_)
                        : full_extents_[i];
      const double area = ball * std::pow(extents_[i], d);
      estimate += w > 0. ? 3. * std::max(per_point, slab * area) : 4.5 * per_point * std::max(1., area / cell);
    }
    const double grid_bytes = grid_.bytes_per_band_vertex() * double(grid_.number_of_band_vertices());
    map_bytes_estimate_ = estimate;
    if (estimate + grid_bytes > budget) {
      std::ostringstream os;
      os.precision(3);
      os << "the local distance maps of grid spacing " << dx_ << " need about " << estimate / 1073741824.
         << " GiB besides the grid's " << grid_bytes / 1073741824. << " GiB, more than the budget "
         << budget / 1073741824. << " GiB; increase --grid-spacing";
      throw std::length_error(os.str());
    }
    maps_.assign(n, Map());
    {
      std::unique_ptr<Marching> sequential;  // (without TBB the loop runs on this thread)
      internal::parallel_for<CGAL::Parallel_tag>(
          0, n, [&](std::size_t i) { march_map(workspace(sequential), i, extents_[i], maps_[i]); });
    }
    workspaces_.clear();  // (freed before the centroids: an extended map allocates its thread's again)
    timer("maps");
    map_bytes_ = 0;
    for (const auto& mp : maps_) map_bytes_ += mp.bytes();
    projector_.reset(points_);
    descent_failures_ = 0;
    far_starts_ = 0;
    map_misses_ = 0;
    map_extensions_ = 0;
  }

 public:

  /// returns the number of points of the current set.
  std::size_t number_of_points() const { return points_.size(); }
  /// returns the current points.
  const Point_vector<m>& points() const { return points_; }
  /// returns the natural neighbours of point `i`, sorted, without `i`.
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return graph_.neighbors(i); }

  /// returns the geodesic distance between points `i` and `j`: the mean of
  /// the local map of i at p_j and that of j at p_i (either alone when the
  /// other does not reach; through their closest common natural neighbour
  /// when neither does).  Throws `std::out_of_range` when neither map
  /// reaches, i.e. j is far beyond the 2-ring of i.
  double geodesic_distance(std::size_t i, std::size_t j) const {
    if (i == j) return 0.;
    double a, b;
    Extended_maps extended;  // (empty unless a shortened map is extended)
    const bool ha = map_value(i, points_[j], a, extended);
    const bool hb = map_value(j, points_[i], b, extended);
    if (ha && hb) return 0.5 * (a + b);
    if (ha) return a;
    if (hb) return b;
    // neither map reaches (j in the 2-ring of i): the shortest path through a
    // common natural neighbour, an upper bound of the geodesic distance
    const auto& ni = graph_.neighbors(i);
    const auto& nj = graph_.neighbors(j);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c : ni)
      if (std::binary_search(nj.begin(), nj.end(), c)) {
        double dic, dcj;
        if (map_value(i, points_[c], dic, extended) && map_value(c, points_[j], dcj, extended))
          best = std::min(best, dic + dcj);
      }
    if (best < std::numeric_limits<double>::infinity()) return best;
    throw std::out_of_range("points " + std::to_string(i) + " and " + std::to_string(j) +
                            " are beyond each other's local distance map (farther than the 2-ring)");
  }

  /// returns the weighted geodesic centroid of the points `indices` with
  /// weights `weights` (summing to 1), by Algorithm 2.  Thread-safe.
  Vector weighted_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights) const {
    Vector e = Vector::Zero();
    for (std::size_t k = 0; k < indices.size(); ++k) e += weights[k] * points_[indices[k]];
    Vector g = projected_start(e, indices);
    double j0;
    Vector v;
    Extended_maps extended;  // (empty unless a shortened map is extended)
    if (!energy(indices, weights, g, j0, v, extended)) {
      ++descent_failures_;
      return g;
    }
    const double stop = parameters_.descent_tolerance * dx_;
    for (int it = 0; it < parameters_.max_descent_steps; ++it) {
      const Vector step = tangent(g, v);
      if (step.norm() < stop) break;
      bool moved = false;
      for (double t = 1.; t > 1. / 64.; t *= 0.5) {
        Vector g1;
        try {
          g1 = projector_.project(g - t * step);
        } catch (const std::runtime_error&) {
          continue;
        }
        double j1;
        Vector v1;
        if (!energy(indices, weights, g1, j1, v1, extended)) {
          ++map_misses_;
          continue;
        }
        if (j1 < j0) {
          g = g1;
          j0 = j1;
          v = v1;
          moved = true;
          break;
        }
      }
      if (!moved) break;
    }
    return g;
  }

  /// returns the geodesic distances from point `i` to every point (infinity
  /// beyond `max_distance`), by a fresh march: for tests and diagnostics.
  std::vector<double> distances_from(std::size_t i,
                                     double max_distance = std::numeric_limits<double>::infinity()) const {
    Marching fm(grid_, false);
    fm.run(Point_vector<m>(1, points_[i]), parameters_.source_radius * dx_, max_distance);
    std::vector<double> out(points_.size(), std::numeric_limits<double>::infinity());
    auto value = [&](std::uint32_t v) {
      return fm.is_finalised(v) ? fm.value(v) : std::numeric_limits<double>::quiet_NaN();
    };
    for (std::size_t j = 0; j < points_.size(); ++j) {
      double d;
      if (evaluate(value, points_[j], d, nullptr)) out[j] = d;
    }
    out[i] = 0.;
    return out;
  }

  /// returns the value of the local distance map of point `i` at `x` and, if
  /// `gradient` is given, its gradient; false when the map does not reach x.
  bool local_distance(std::size_t i, const Vector& x, double& value, Vector* gradient = nullptr) const {
    return evaluate(maps_[i], x, value, gradient);
  }

  /// returns the estimated distance from `x` to the implicit surface of the
  /// points: the larger of sqrt((x-a)^T P (x-a)) and the distance from `x`
  /// to the tangent plane of the point nearest to it (infinity far from the
  /// points; see the class description).
  double surface_distance(const Vector& x) const {
    thread_local std::vector<std::size_t> near;
    near.clear();
    surface_grid_.for_each_in_ball(x, 3. * h_surface_, [&](std::size_t j, double) { near.push_back(j); });
    return surface_distance(x, near);
  }

  /// returns, for every pair of labels that meet in the band, the key
  /// (min << 32 | max) and the number of band edges across which they meet.
  const std::vector<std::pair<std::uint64_t, std::size_t>>& voronoi_contacts() const { return contacts_; }

  /// returns the estimated amplitude of the noise (see `warnings()`).
  double noise_amplitude() const { return noise_amplitude_; }

  /// returns the grid spacing dx of the last `reset()`.
  double grid_spacing() const { return dx_; }
  /// returns the largest ball radius r of the band of the last `reset()`.
  double band_radius() const { return r_; }
  /// returns the half-width of the thin band around the implicit surface (0: none).
  double surface_band_half_width() const { return surface_band_half_width_; }
  /// returns the mean nearest-neighbour distance of the points.
  double mean_nearest_neighbor_distance() const { return mean_nn_; }
  /// returns the noise estimate: the larger of the largest distance from a
  /// point to the implicit surface and the mean RMS distance of the PCA
  /// neighbourhoods to their tangent planes.
  double noise_level() const { return noise_; }
  /// returns the number of grid vertices in the band.
  std::size_t number_of_band_vertices() const { return grid_.number_of_band_vertices(); }
  /// returns the bytes per band vertex of the grid and one fast-marching workspace.
  double bytes_per_band_vertex() const { return grid_.bytes_per_band_vertex(); }
  /// returns the bytes of all the local distance maps.
  std::size_t local_map_bytes() const { return map_bytes_; }
  /// returns the estimate of `local_map_bytes()` that was checked against
  /// the memory budget before the maps were computed.
  double local_map_bytes_estimate() const { return map_bytes_estimate_; }
  /// returns the number of grid vertices stored in all the local maps.
  std::size_t number_of_local_map_vertices() const {
    std::size_t s = 0;
    for (const auto& mp : maps_) s += mp.values.size();
    return s;
  }
  /// returns the extent (maximal distance) of the local map of point `i`.
  double local_map_extent(std::size_t i) const { return extents_[i]; }
  /// returns the warnings of the last `reset()`.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// returns how many centroids since `reset()` were left at g_0 because a
  /// distance map did not reach it.
  std::size_t number_of_descent_failures() const { return descent_failures_; }
  /// returns how many trial steps of the descents since `reset()` were
  /// refused because a local map did not reach them (the descent then tries
  /// a shorter step): 0 when the maps reach as far as the centroids need.
  std::size_t number_of_map_misses() const { return map_misses_; }
  /// returns how many times since `reset()` a local map shortened by
  /// `Centroid_use::averaging` did not reach a point of a descent (or of
  /// `geodesic_distance()`) and was marched again to the extent of
  /// `Centroid_use::any`, for that centroid (or distance) only (0 after a
  /// reset for any use).
  std::size_t number_of_map_extensions() const { return map_extensions_; }
  /// returns how many centroids since `reset()` started from the point of
  /// their mask nearest to the Euclidean centroid, because that centroid lay
  /// beyond the projector's reach (a mask that wraps around a part thinner
  /// than its own width).
  std::size_t number_of_far_starts() const { return far_starts_; }
  /// returns the projector.
  const Projector& projector() const { return projector_; }
  /// returns the grid.
  const Grid& grid() const { return grid_; }

 private:
  typedef internal::Compact_distance_map<m> Map;
  // the maps extended for one centroid: (point, map of its full extent)
  typedef std::vector<std::pair<std::size_t, Map>> Extended_maps;

  // prints the time of each phase of reset() when CGAL_MESHLESS_SUBDIVISION_VERBOSE is defined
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

  // J = 1/2 sum w d^2 and V = sum w d grad d at g
  // J(g) = 1/2 sum_k w_k d_k(g)^2 and V(g) = grad J = 1/2 sum_k w_k grad(d_k^2)
  // (eq. 9), from quadratic fits of the squared distance maps around g: the
  // squared distance is smooth at its source, where the distance has a cone,
  // and a least-squares quadratic over the 3^m stencil differentiates it
  // without the grid-scale noise of a multilinear interpolant's gradient.
  //
  // A map shortened by `Centroid_use::averaging` that does not reach every
  // band vertex of the stencil around g is replaced, for the rest of this
  // centroid only, by the map of the point's full extent (`extended`).  The
  // maps of both uses have the same values where they reach (quantised over
  // the full extent in both), so that the centroid is exactly the one the
  // full maps give, whatever its weights; the extensions depend on the
  // centroid alone (not on the threads), and are rare
  // (`number_of_map_extensions()`).
  bool energy(const std::vector<std::size_t>& indices, const std::vector<double>& weights, const Vector& g,
              double& j, Vector& v, Extended_maps& extended) const {
    j = 0.;
    v.setZero();
    for (std::size_t k = 0; k < indices.size(); ++k) {
      double q;
      Vector grad;
      if (!read_map(indices[k], extended, [&](const Map& map, bool strict) {
            return squared_distance_fit(map, g, q, grad, strict);
          }))
        return false;
      j += 0.5 * weights[k] * q;
      v += 0.5 * weights[k] * grad;
    }
    return true;
  }

  // The monomials 1, y_i, y_i y_j (i <= j) of a quadratic in m variables.
  static constexpr int quadratic_terms = 1 + m + m * (m + 1) / 2;
  typedef Eigen::Matrix<double, quadratic_terms, 1> Quadratic;
  static Quadratic monomials(const Vector& y) {
    Quadratic r;
    r[0] = 1.;
    int t = 1;
    for (int i = 0; i < m; ++i) r[t++] = y[i];
    for (int i = 0; i < m; ++i)
      for (int l = i; l < m; ++l) r[t++] = y[i] * y[l];
    return r;
  }
  static constexpr int power_of_three() {
    int n = 1;
    for (int i = 0; i < m; ++i) n *= 3;
    return n;
  }
  // offset of stencil vertex s (0 <= s < 3^m) from its centre, in cells
  static Vector stencil_offset(int s) {
    Vector o;
    for (int i = 0; i < m; ++i) {
      o[i] = double(s % 3 - 1);
      s /= 3;
    }
    return o;
  }
  // the least-squares operator of the full 3^m stencil: coefficients = P t
  static const Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic>& full_stencil_operator() {
    static const Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic> op = [] {
      const int n = power_of_three();
      Eigen::Matrix<double, Eigen::Dynamic, quadratic_terms> a(n, quadratic_terms);
      for (int s = 0; s < n; ++s) a.row(s) = monomials(stencil_offset(s)).transpose();
      const Eigen::Matrix<double, quadratic_terms, quadratic_terms> ata = a.transpose() * a;
      return Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic>(ata.ldlt().solve(a.transpose()));
    }();
    return op;
  }

  // fits q(y) to the squared map values on the 3^m stencil around the grid
  // vertex nearest to x; returns q(x) and its gradient, false when fewer
  // than twice the unknowns are in the band and reached by the map.
  // `strict`: false as well when a band vertex of the stencil is not reached
  // (the map may be shorter than the one the centroid needs).
  bool squared_distance_fit(const Map& map, const Vector& x, double& value, Vector& gradient,
                            bool strict = false) const {
    Vector f;
    typename Grid::Coordinates c = grid_.cell(x, f);
    for (int i = 0; i < m; ++i)
      if (f[i] > 0.5) {
        ++c[i];
        f[i] -= 1.;
      }
    const int n = power_of_three();
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, power_of_three(), 1> t(n);  // (on the stack)
    int known = 0;
    for (int s = 0; s < n; ++s) {
      typename Grid::Coordinates cc = c;
      int r = s;
      for (int i = 0; i < m; ++i) {
        cc[i] += r % 3 - 1;
        r /= 3;
      }
      const std::uint32_t v = grid_.vertex(cc);
      const bool band = v != Grid::invalid && grid_.in_band(v);
      const double d = band ? map(v) : std::numeric_limits<double>::quiet_NaN();
      if (std::isnan(d)) {
        if (band && strict) return false;
      } else {
        ++known;
      }
      t[s] = d * d;
    }
    Quadratic coef;
    if (known == n) {
      coef = full_stencil_operator() * t;
    } else {
      if (known < 2 * quadratic_terms) return false;
      Eigen::Matrix<double, quadratic_terms, quadratic_terms> ata =
          Eigen::Matrix<double, quadratic_terms, quadratic_terms>::Zero();
      Quadratic atb = Quadratic::Zero();
      for (int s = 0; s < n; ++s) {
        if (std::isnan(t[s])) continue;
        const Quadratic row = monomials(stencil_offset(s));
        ata.noalias() += row * row.transpose();
        atb += t[s] * row;
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, quadratic_terms, quadratic_terms>> es(ata);
      if (!(es.eigenvalues()[0] > 1e-6 * es.eigenvalues()[quadratic_terms - 1])) return false;
      coef = es.eigenvectors() * (es.eigenvalues().cwiseInverse().asDiagonal() * (es.eigenvectors().transpose() * atb));
    }
    // q(y) = c0 + b.y + sum_{i<=l} c_il y_i y_l, y = f (in cells)
    value = coef[0];
    Vector grad_cells;
    for (int i = 0; i < m; ++i) {
      value += coef[1 + i] * f[i];
      grad_cells[i] = coef[1 + i];
    }
    int tt = 1 + m;
    for (int i = 0; i < m; ++i)
      for (int l = i; l < m; ++l, ++tt) {
        value += coef[tt] * f[i] * f[l];
        grad_cells[i] += coef[tt] * f[l];
        grad_cells[l] += coef[tt] * f[i];
      }
    gradient = grad_cells / dx_;
    value = std::max(0., value);
    return true;
  }

  // the component of v in the tangent space at g (the m-d largest
  // eigenvectors of the averaged normal projector span the normal space)
  Vector tangent(const Vector& g, const Vector& v) const {
    Vector a;
    Matrix p;
    if (!surface_frame(g, a, p)) return v;
    Eigen::SelfAdjointEigenSolver<Matrix> es(p);
    const auto nrm = es.eigenvectors().rightCols(m - parameters_.manifold_dimension);
    return v - nrm * (nrm.transpose() * v);
  }

  // The sums behind the implicit surface at x: over the points p_j within
  // the support 3 h of x, the Gaussian weights w_j = exp(-|p_j - x|^2 / h^2),
  // their sums of w_j p_j and of w_j P_j (the normal-space projectors), and
  // the nearest point (the smallest index among equally near ones).
  struct Surface_sums {
    double weight = 0.;
    Vector a = Vector::Zero();
    Matrix p = Matrix::Zero();
    std::size_t nearest = std::numeric_limits<std::size_t>::max();
    double nearest_d2 = std::numeric_limits<double>::infinity();
  };

  // adds point j, at squared distance d2 from x, to the sums (nothing beyond the support)
  void add_to_surface_sums(Surface_sums& s, std::size_t j, double d2) const {
    if (d2 > 9. * h_surface_ * h_surface_) return;
    const double inv_h2 = 1. / (h_surface_ * h_surface_);
    const double w = std::exp(-d2 * inv_h2);
    s.weight += w;
    s.a += w * points_[j];
    s.p += w * normal_projectors_[j];
    if (d2 < s.nearest_d2 || (d2 == s.nearest_d2 && j < s.nearest)) {
      s.nearest_d2 = d2;
      s.nearest = j;
    }
  }

  // a(x) and the averaged normal projector P(x); false far from the points
  bool surface_frame(const Vector& x, Vector& a, Matrix& p) const {
    Surface_sums s;
    surface_grid_.for_each_in_ball(x, 3. * h_surface_,
                                   [&](std::size_t j, double d2) { add_to_surface_sums(s, j, d2); });
    if (!(s.weight > 0.)) return false;
    a = s.a / s.weight;
    p = s.p / s.weight;
    return true;
  }

  // surface_distance(x) over the candidate points `near` (a superset of
  // the points within the support of x); with `smooth_only`, the first
  // estimate alone, sqrt((x-a)^T P (x-a)), a lower bound that varies
  // continuously with x
  double surface_distance(const Vector& x, const std::vector<std::size_t>& near, bool smooth_only = false) const {
    Surface_sums s;
    for (std::size_t j : near) add_to_surface_sums(s, j, (points_[j] - x).squaredNorm());
    if (!(s.weight > 0.)) return std::numeric_limits<double>::infinity();
    const Vector e = x - s.a * (1. / s.weight);
    const double smooth = std::max(0., e.dot(s.p * e) / s.weight);
    if (smooth_only) return std::sqrt(smooth);
    const Vector f = x - points_[s.nearest];
    return std::sqrt(std::max(smooth, f.dot(normal_projectors_[s.nearest] * f)));
  }

  // the value (and gradient) at x of a map given as slot -> value (NaN when
  // absent): multilinear in the cell of x when its 2^m corners are known,
  // else a weighted least-squares affine fit to the known vertices of the
  // 4^m vertices around the cell
  // `strict`: false unless the 2^m corners are known (the map may be shorter
  // than the one the distance needs).
  template <class ValueOf>
  bool evaluate(const ValueOf& value_of, const Vector& x, double& value, Vector* gradient,
                bool strict = false) const {
    Vector f;
    const typename Grid::Coordinates c = grid_.cell(x, f);
    constexpr int corners = 1 << m;
    double t[corners];
    bool complete = true;
    for (int q = 0; q < corners; ++q) {
      typename Grid::Coordinates cc = c;
      for (int i = 0; i < m; ++i) cc[i] += (q >> i) & 1;
      const std::uint32_t v = grid_.vertex(cc);
      t[q] = (v == Grid::invalid || !grid_.in_band(v)) ? std::numeric_limits<double>::quiet_NaN() : value_of(v);
      if (std::isnan(t[q])) complete = false;
    }
    if (complete) {
      value = 0.;
      if (gradient) gradient->setZero();
      for (int q = 0; q < corners; ++q) {
        double wq = 1.;
        for (int i = 0; i < m; ++i) wq *= ((q >> i) & 1) ? f[i] : 1. - f[i];
        value += wq * t[q];
        if (gradient)
          for (int i = 0; i < m; ++i) {
            double gi = ((q >> i) & 1) ? 1. : -1.;
            for (int l = 0; l < m; ++l)
              if (l != i) gi *= ((q >> l) & 1) ? f[l] : 1. - f[l];
            (*gradient)[i] += gi * t[q] / dx_;
          }
      }
      return true;
    }
    if (strict) return false;
    // the fallback fit: unknowns (c0, grad) of T(y) = c0 + grad . (y - x)
    Eigen::Matrix<double, m + 1, m + 1> ata = Eigen::Matrix<double, m + 1, m + 1>::Zero();
    Eigen::Matrix<double, m + 1, 1> atb = Eigen::Matrix<double, m + 1, 1>::Zero();
    int count = 0;
    std::array<int, m> o;
    o.fill(-1);
    const double inv = 1. / (dx_ * dx_);
    for (;;) {
      typename Grid::Coordinates cc = c;
      for (int i = 0; i < m; ++i) cc[i] += o[i];
      const std::uint32_t v = grid_.vertex(cc);
      if (v != Grid::invalid && grid_.in_band(v)) {
        const double tv = value_of(v);
        if (!std::isnan(tv)) {
          Eigen::Matrix<double, m + 1, 1> row;
          row[0] = 1.;
          for (int i = 0; i < m; ++i) row[i + 1] = (double(o[i]) - f[i]) * dx_;
          const double wv = std::exp(-row.template tail<m>().squaredNorm() * inv);
          ata.noalias() += wv * row * row.transpose();
          atb += wv * tv * row;
          ++count;
        }
      }
      int i = 0;
      for (; i < m; ++i) {
        if (++o[i] <= 2) break;
        o[i] = -1;
      }
      if (i == m) break;
    }
    if (count < m + 1) return false;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m + 1, m + 1>> es(ata);
    if (!(es.eigenvalues()[0] > 1e-9 * es.eigenvalues()[m])) {
      // degenerate: the known vertices lie in a hyperplane; no gradient
      if (gradient) return false;
      double s = 0., ws = 0.;
      // the weighted mean of the known values, from the normal equations' first row
      s = atb[0];
      ws = ata(0, 0);
      value = s / ws;
      return ws > 0.;
    }
    const Eigen::Matrix<double, m + 1, 1> sol = ata.ldlt().solve(atb);
    value = sol[0];
    if (gradient) *gradient = sol.template tail<m>();
    return true;
  }

  double longest_mst_edge(const internal::K_nearest_neighbors<m>& knn) const {
    const std::size_t n = points_.size(), k = knn.k;
    std::vector<std::pair<double, std::array<std::size_t, 2>>> edges;
    edges.reserve(n * k);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < k; ++j) edges.push_back({knn.distance[i * k + j], {i, knn.index[i * k + j]}});
    std::sort(edges.begin(), edges.end());
    internal::Union_find uf(n);
    std::size_t comps = n;
    double longest = 0.;
    for (const auto& e : edges)
      if (uf.unite(e.second[0], e.second[1])) {
        longest = std::max(longest, e.first);
        --comps;
      }
    if (comps == 1) return longest;
    // the k-nearest-neighbour graph falls apart: Prim's algorithm on all pairs
    std::vector<double> best(n, std::numeric_limits<double>::infinity());
    std::vector<bool> in(n, false);
    best[0] = 0.;
    longest = 0.;
    for (std::size_t it = 0; it < n; ++it) {
      std::size_t u = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!in[i] && (u == n || best[i] < best[u])) u = i;
      in[u] = true;
      longest = std::max(longest, best[u]);
      for (std::size_t i = 0; i < n; ++i)
        if (!in[i]) best[i] = std::min(best[i], (points_[i] - points_[u]).norm());
    }
    return longest;
  }

  // whether the union of balls is connected, given the components of the
  // k-nearest-neighbour pairs whose balls meet (exact, by all pairs between components)
  bool balls_connected(internal::Union_find& uf, std::size_t comps) const {
    const std::size_t n = points_.size();
    for (std::size_t i = 0; i < n && comps > 1; ++i)
      for (std::size_t j = i + 1; j < n && comps > 1; ++j)
        if (uf.find(i) != uf.find(j) && (points_[i] - points_[j]).norm() < radii_[i] + radii_[j] && uf.unite(i, j))
          --comps;
    return comps == 1;
  }

  // the connected components of the natural-neighbour graph: each point's
  // component (a representative point) and the number of points of each
  struct Components {
    std::vector<std::size_t> of;    // of[i]: the component of point i
    std::vector<std::size_t> size;  // size[c]: its points (0 for an index that is no representative)
    std::size_t larger_than(std::size_t small) const {
      return std::size_t(std::count_if(size.begin(), size.end(), [small](std::size_t c) { return c > small; }));
    }
  };
  Components graph_components() const {
    const std::size_t n = points_.size();
    internal::Union_find uf(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j : graph_.neighbors(i)) uf.unite(i, j);
    Components c;
    c.of.resize(n);
    c.size.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) ++c.size[c.of[i] = uf.find(i)];
    return c;
  }

  // components of the natural-neighbour graph of at most this many points
  // join the cell of their nearest point (see compute_local_maps())
  static constexpr std::size_t attached_component_size = 8;

  [[noreturn]] void throw_disconnected(const char* what, double radius, std::size_t comps = 0) const {
    std::ostringstream os;
    os << what << " (radius " << r_ << ", grid spacing " << dx_ << ") does not connect the points";
    if (comps) os << ": it has " << comps << " components";
    os << "; a band radius of about " << radius
       << " (half the longest edge of the Euclidean minimum spanning tree, plus a margin) would connect them: "
          "increase --band-radius, or set expect_connected to false if the points sample several separate parts";
    throw std::invalid_argument(os.str());
  }

  Fast_marching_oracle_parameters parameters_;
  Projector projector_;
  Point_vector<m> points_;
  std::vector<double> radii_;
  std::vector<Matrix, Eigen::aligned_allocator<Matrix>> normal_projectors_;
  internal::Point_hash_grid<m> surface_grid_;
  double h_surface_ = 0.;
  double surface_band_half_width_ = 0.;
  double noise_amplitude_ = 0.;
  std::vector<std::pair<std::uint64_t, std::size_t>> contacts_;
  double mean_nn_ = 0.;
  double dx_ = 0.;
  double r_ = 0.;
  double connecting_radius_ = 0.;
  double noise_ = 0.;
  Grid grid_;
  internal::Neighbor_graph graph_;
  std::vector<Map> maps_;
  std::vector<double> extents_;
  std::size_t map_bytes_ = 0;
  double map_bytes_estimate_ = 0.;
  std::vector<std::string> warnings_;
  // a copyable atomic counter
  struct Counter {
    std::atomic<std::size_t> value{0};
    Counter() = default;
    Counter(const Counter& o) : value(o.value.load()) {}
    Counter& operator=(const Counter& o) {
      value = o.value.load();
      return *this;
    }
    Counter& operator=(std::size_t v) {
      value = v;
      return *this;
    }
    void operator++() { ++value; }
    operator std::size_t() const { return value.load(); }
  };
  mutable Counter descent_failures_, far_starts_, map_misses_, map_extensions_;
  std::vector<double> full_extents_;  // the extents of Centroid_use::any (= extents_ unless averaging)
  // the fast-marching workspaces of the local maps and of the extended
  // ones, one per thread (see workspace()): a copy of the oracle starts
  // without any
  struct Workspaces {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::enumerable_thread_specific<std::unique_ptr<Marching>> local;
#endif
    Workspaces() = default;
    Workspaces(const Workspaces&) {}
    Workspaces& operator=(const Workspaces&) {
      clear();
      return *this;
    }
    void clear() {
#ifdef CGAL_LINKED_WITH_TBB
      local.clear();
#endif
    }
  };
  mutable Workspaces workspaces_;

  // the local map of point i up to `extent`, by the workspace `fm`
  // (its values, at most `extent`, are quantised over [0, the full extent],
  // so that a shortened map has exactly the values of the full one where it
  // reaches: a march finalises its vertices in increasing order)
  void march_map(Marching& fm, std::size_t i, double extent, Map& map) const {
    fm.run(Point_vector<m>(1, points_[i]), parameters_.map_source_radius * dx_, extent);
    map.assign_blocks(
        fm.finalised_blocks(), fm.finalised_vertices().size(), full_extents_[i],
        [&](std::uint32_t v) { return fm.is_finalised(v); }, [&](std::uint32_t v) { return fm.value(v); });
  }

  // returns `read(map, strict)` on the map of point i: its map in `extended`
  // if there is one, else its own map, read strictly when shortened (false
  // unless every band vertex the read needs is reached), and, when that
  // fails, the map of i's full extent, appended to `extended`
  template <class Read>
  bool read_map(std::size_t i, Extended_maps& extended, const Read& read) const {
    for (const auto& e : extended)
      if (e.first == i) return read(e.second, false);
    if (!(extents_[i] < full_extents_[i])) return read(maps_[i], false);
    return read(maps_[i], true) || read(extended_map(i, extended), false);
  }

  // the value of the map of point i at x (see evaluate() and read_map())
  bool map_value(std::size_t i, const Vector& x, double& value, Extended_maps& extended) const {
    return read_map(i, extended, [&](const Map& map, bool strict) { return evaluate(map, x, value, nullptr, strict); });
  }

  // this thread's fast-marching workspace on the grid, allocated at its
  // first use after workspaces_.clear(); without TBB (no per-thread store)
  // the one in `fallback`
  Marching& workspace(std::unique_ptr<Marching>& fallback) const {
#ifdef CGAL_LINKED_WITH_TBB
    std::unique_ptr<Marching>& fm = workspaces_.local.local();
    (void)fallback;
#else
    std::unique_ptr<Marching>& fm = fallback;
#endif
    if (!fm) fm.reset(new Marching(grid_, false));
    return *fm;
  }

  // appends to `extended` the map of point i up to its full extent, on this
  // thread's workspace
  const Map& extended_map(std::size_t i, Extended_maps& extended) const {
    ++map_extensions_;
    extended.emplace_back(i, Map());
    std::unique_ptr<Marching> own;  // (without TBB callers may be on several threads: one per extension)
    march_map(workspace(own), i, full_extents_[i], extended.back().second);
    return extended.back().second;
  }

  // g_0 of Algorithm 2 (see internal::project_or_nearest_of()), far starts counted
  Vector projected_start(const Vector& e, const std::vector<std::size_t>& indices) const {
    return internal::project_or_nearest_of(projector_, points_, indices, e, &far_starts_);
  }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H
