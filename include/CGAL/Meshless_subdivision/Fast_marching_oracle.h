// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The intrinsic geometry of a point cloud from the points alone (paper
// Sec. 4, 5.3 and 6.2): fast marching in an offset band of the points,
// natural neighbours from the discrete geodesic Voronoi diagram, geodesic
// distances from local distance maps and weighted geodesic centroids by
// descent (Algorithm 2) from the Alexa-Adamson projection of the Euclidean
// centroid (Algorithm 3).  The stages are in internal/: Offset_band.h,
// Voronoi_neighbors.h, Local_distance_maps.h, Map_descent.h.

#ifndef CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Chart_centroids.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Fast_marching_statistics.h>
#include <CGAL/Meshless_subdivision/Geodesic_centroids.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Separate_surfaces.h>
#include <CGAL/Meshless_subdivision/internal/Chart_centroid.h>
#include <CGAL/Meshless_subdivision/internal/Chart_neighbors.h>
#include <CGAL/Meshless_subdivision/internal/projector_members.h>
#include <CGAL/Meshless_subdivision/internal/Local_distance_maps.h>
#include <CGAL/Meshless_subdivision/internal/Map_descent.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/internal/Voronoi_neighbors.h>
#include <CGAL/Meshless_subdivision/internal/separate_surfaces.h>

#include <CGAL/tags.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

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
///   For a surface (`manifold_dimension` 2) they come by default from the
///   local charts of the points instead, where a criterion certifies every
///   point's chart (see `Fast_marching_oracle_parameters::chart_neighbors`):
///   each point's Delaunay star among its nearest neighbours laid out in its
///   tangent plane, the geodesic Delaunay graph to second order.  The band
///   is then built only if a query needs it.
/// - Geodesic distances: one local distance map per point, reaching a
///   little beyond the point's 2-ring, marched at its first read (by
///   `reset()` for every point, in parallel with `CGAL::Parallel_tag`, with
///   the policy `Geodesic_centroids`); `geodesic_distance(i, j)` is the mean
///   of map i interpolated (multilinearly) at p_j and map j at p_i.
/// - Weighted geodesic centroids: g_0 is the projection by `Projector` of
///   the weighted Euclidean centroid.  By default (`Chart_centroids`) the
///   Karcher mean is then computed on the local chart of the projector's
///   surface where a criterion shows the chart can be trusted, and by
///   Algorithm 2 elsewhere: g descends along -V(g),
///   V = sum_k w_k d_k(g) grad d_k(g) (eq. 9) from the interpolated maps, the
///   step taken in the tangent space at g and re-projected.
///
/// All results are independent of the number of threads.
/// \tparam m the ambient dimension.
/// \tparam Projector a model of `Projector` onto the sampled manifold.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or
/// `CGAL::Parallel_tag`: the loops of `reset()` (the band, the local maps)
/// run on TBB's threads with the latter when TBB is linked.
/// \tparam CentroidPolicy `Chart_centroids` (the default: on the local chart
/// where it can be trusted, else the descent of Algorithm 2),
/// `Geodesic_centroids` (the descent for every centroid) or
/// `Extrinsic_centroids` (g_0 alone, see `Extrinsic_oracle`): a class with a
/// `static constexpr bool local_maps_on_reset` (whether `reset()` computes
/// the local distance maps of every point, or a distance marches those it
/// reads) and a `static Vector centroid(const Start& start, const Descend&
/// descend, const Chart& chart)`, `start()` returning g_0, `descend(g)` the
/// descent from g, and `chart(g)` computing in g the centroid on the chart,
/// false when the chart cannot be trusted.
template <int m, class Projector = Alexa_adamson_projector<m>, class ConcurrencyTag = CGAL::Sequential_tag,
          class CentroidPolicy = Chart_centroids>
class Fast_marching_oracle {
 public:
  /// the ambient dimension m
  static constexpr int dimension = m;
  /// a point of R^m
  typedef Meshless_subdivision::Vector<m> Vector;


  /// creates an oracle with the settings `parameters` and the projector `projector`.
  explicit Fast_marching_oracle(const Fast_marching_oracle_parameters& parameters = Fast_marching_oracle_parameters(),
                                const Projector& projector = Projector())
      : band_(parameters), projector_(projector) {}

  /// computes the band, the natural neighbours and the local distance maps
  /// of `points`.
  ///
  /// Defaults from the data (s = the mean distance from a point to its
  /// nearest neighbour): dx = s / 4 (s / 2 for `Centroid_use::averaging`); r = the largest distance from a point to
  /// its third nearest neighbour, plus 2 dx; the thin band keeps the
  /// vertices within 2 dx of the implicit surface.  A reset for
  /// `Centroid_use::averaging` of points that extend those of the last reset
  /// (the same points first, then more: a refinement of them) keeps the last
  /// reset's grid when its spacing is within 1.25 times the one it would
  /// choose, its thin band holds the new points' noise and every point has a
  /// band vertex within the source radius, and keeps of its thin band the
  /// vertices near the new points' own implicit surface;
  /// `statistics().grid_spacing` is then the kept grid's.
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
  /// out as with `Centroid_use::any`; `Fast_marching_statistics::map_extensions`
  /// counts these.
  void reset(const Point_vector<m>& points, Centroid_use use = Centroid_use::any) {
    warnings_.clear();
    const internal::Stage_progress progress(&progress_);
    std::vector<std::string> widened;
    double width = band_.parameters().surface_band_width;
    // (the averaging's set extends the refinement's: its band is the same
    // surface, and the refinement's grid can serve it)
    const bool refined = use == Centroid_use::averaging && band_.extends_points(points);
    // (the implicit surface only if the band is built: see chart_neighbors_reset())
    band_.estimate_surface(points, use == Centroid_use::averaging, progress.sub(0., 0.05), tries_charts());
    use_ = use;
    if (chart_neighbors_reset(progress.sub(0.05, 0.9))) {
      finish_reset(use, progress.sub(0.9, 1.));
      return;
    }
    band_.fit_surface();
    for (int attempt = 0;; ++attempt) {
      maps_.clear();  // (their workspaces hold the slots of the previous grid)
      // (a retry keeps the surface estimate: only the grid changes)
      if (attempt > 0 || !refined || !band_.reuse_grid()) band_.build_grid(width, progress.sub(0.05, 0.55));
      neighbors_.clear(points.size());
      neighbors_.compute(band_, progress.sub(0.55, 0.9));
      const std::size_t small = Neighbors::attached_component_size;
      const std::size_t parts =
          band_.parameters().expect_connected && width > 0. ? neighbors_.components().larger_than(small) : 1;
      if (parts <= 1) break;
      if (attempt == 0) throw_if_separate_surfaces();
      // (the half-width may exceed surface_band_width dx: noisy points widen it)
      const double half_width = band_.surface_band_half_width(), now = half_width / band_.dx();
      width = attempt < 2 ? 2. * now : 0.;
      std::ostringstream os;
      os.precision(3);
      os << "the thin band (half-width " << half_width << " = " << now
         << " dx around the implicit surface) splits the geodesic Voronoi graph into " << parts
         << " parts of more than " << small << " points, though the balls of radius " << band_.radius()
         << " connect them: the band is built again ";
      if (width > 0.)
        os << width << " dx thick";
      else
        os << "as the whole union of balls (surface_band_width = 0)";
      widened.push_back(os.str());
    }
    warnings_ = widened;
    finish_reset(use, progress.sub(0.9, 1.));
  }

  /// the same as `reset(points)` with the natural neighbours given rather than
  /// computed: the pairs {a, b} of indices into `points` (each pair once, in
  /// any order).  `farthest_point_simplification()` gives these pairs for its
  /// base set, from the geodesic Voronoi diagram of the dense cloud's band;
  /// the first iteration of the engine then reuses them.
  void reset(const Point_vector<m>& points, const std::vector<std::array<std::size_t, 2>>& natural_neighbor_pairs) {
    warnings_.clear();
    maps_.clear();
    const internal::Stage_progress progress(&progress_);
    band_.estimate_surface(points, false, progress.sub(0., 0.9), true);
    // (the neighbours are given: the band and its implicit surface wait for a query that needs them)
    band_.clear_grid();
    use_ = Centroid_use::any;
    chart_neighbors_used_ = false;
    chart_untrusted_ = 0;
    pending_.reset(true);
    for (const auto& e : natural_neighbor_pairs)
      if (e[0] >= points.size() || e[1] >= points.size() || e[0] == e[1])
        throw std::invalid_argument("a natural-neighbour pair {" + std::to_string(e[0]) + ", " +
                                    std::to_string(e[1]) + "} is not a pair of two of the " +
                                    std::to_string(points.size()) + " points");
    neighbors_.assign(points.size(), natural_neighbor_pairs);
    if (neighbors_.components().larger_than(0) > 1) band_.fit_surface();  // (the repair's ball queries)
    finish_reset(Centroid_use::any, progress.sub(0.9, 1.));
  }

  /// sets the function that the resets call with the fraction of the reset
  /// done, in [0, 1], on the calling thread: at the start and the end of each
  /// stage, between chunks of its parallel loops and every 65536 vertices of
  /// the Voronoi march (on the 2144-point sphere, 65 to 72 times a reset).
  /// The fraction goes back when the band is built again thicker.  When
  /// `progress` returns false, the reset stops and throws `Cancelled`; the
  /// oracle must then be reset again before any query.  An empty function
  /// (the default) reports nothing.  The engine sets it for each reset to
  /// its own callback (phase "neighbours").
  void set_progress(std::function<bool(double)> progress) { progress_ = std::move(progress); }

  /// returns the number of points of the current set.
  std::size_t number_of_points() const { return band_.points().size(); }
  /// returns the current points.
  const Point_vector<m>& points() const { return band_.points(); }
  /// returns the natural neighbours of point `i`, sorted, without `i`.
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return neighbors_.neighbors(i); }

  /// returns the geodesic distance between points `i` and `j`: the mean of
  /// the local map of i at p_j and that of j at p_i (either alone when the
  /// other does not reach; through their closest common natural neighbour
  /// when neither does).  Throws `std::out_of_range` when neither map
  /// reaches, i.e. j is far beyond the 2-ring of i.
  double geodesic_distance(std::size_t i, std::size_t j) const {
    ensure_band();
    return descent_.geodesic_distance(band_, maps_, neighbors_.graph(), i, j);
  }

  /// returns the weighted geodesic centroid of the points `indices` with
  /// weights `weights` (summing to 1), by `CentroidPolicy` (by default on
  /// the local chart where it can be trusted, else by Algorithm 2 from g_0,
  /// the projection of the weighted Euclidean centroid).
  /// Thread-safe.
  Vector weighted_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights) const {
    return CentroidPolicy::centroid(
        [&]() -> Vector { return descent_.start(band_, projector_, indices, weights); },
        [&](const Vector& g) {
          ensure_band();
          return descent_.descend(band_, maps_, projector_, indices, weights, g);
        },
        [&](Vector& g) { return chart_centroid(indices, weights, g); });
  }

  /// returns the geodesic distances from point `i` to every point (infinity
  /// beyond `max_distance`), by a fresh march over the whole band.
  std::vector<double> distances_from(std::size_t i,
                                     double max_distance = std::numeric_limits<double>::infinity()) const {
    ensure_band();
    return Descent::distances_from(band_, i, max_distance);
  }

  /// returns the warnings of the last `reset()`.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// returns the values chosen by the last `reset()`, the sizes of its band
  /// and local maps, and the counts of the queries since.
  Fast_marching_statistics statistics() const {
    Fast_marching_statistics s;
    s.grid_spacing = band_.dx();
    s.band_radius = band_.radius();
    s.surface_band_half_width = band_.surface_band_half_width();
    s.mean_nearest_neighbor_distance = band_.mean_nearest_neighbor_distance();
    s.noise_level = band_.noise_level();
    s.noise_amplitude = band_.noise_amplitude();
    s.band_vertices = band_.grid().number_of_band_vertices();
    s.bytes_per_band_vertex = band_.grid().bytes_per_band_vertex();
    s.local_map_bytes = maps_.bytes();
    s.local_map_bytes_estimate = maps_.bytes_estimate();
    s.local_map_vertices = maps_.number_of_vertices();
    s.descent_failures = descent_.number_of_descent_failures();
    s.map_misses = descent_.number_of_map_misses();
    s.map_extensions = maps_.number_of_extensions();
    s.far_starts = descent_.number_of_far_starts();
    s.chart_centroids = chart_centroids_;
    s.chart_fallbacks = chart_fallbacks_;
    s.chart_natural_neighbors = chart_neighbors_used_;
    s.chart_untrusted_points = chart_untrusted_;
    s.band_built = band_.grid().number_of_band_vertices() > 0;
    return s;
  }

  /// returns the projector.
  const Projector& projector() const { return projector_; }

 private:
  typedef internal::Offset_band<m, ConcurrencyTag> Band;
  typedef internal::Voronoi_neighbors<m> Neighbors;
  typedef internal::Local_distance_maps<m, ConcurrencyTag> Maps;
  typedef internal::Map_descent<m> Descent;

  // the rest of both resets: the band's warnings, the repair and the checks
  // of the natural-neighbour graph, the local distance maps, the projector
  void finish_reset(Centroid_use use, const internal::Stage_progress& progress) {
    warnings_.insert(warnings_.end(), band_.warnings().begin(), band_.warnings().end());
    progress(0.);
    if (band_.parameters().expect_connected) throw_if_separate_surfaces();
    neighbors_.repair(band_, warnings_);
    // (a band whose grid or balls are given is built at once, its settings
    // checked before any work, whatever the neighbours' path)
    const Fast_marching_oracle_parameters& p = band_.parameters();
    const bool given = p.grid_spacing > 0. || p.band_radius > 0. || !p.point_radii.empty();
    if (pending_.waiting() && (CentroidPolicy::local_maps_on_reset || given)) build_pending_band(progress.sub(0.1, 0.9));
    if (!pending_.waiting())
      maps_.compute(band_, neighbors_.graph(), use, !CentroidPolicy::local_maps_on_reset, progress.sub(0.1, 0.9));
    // the band has measured the points' mean nearest-neighbour distance:
    // a projector that takes it runs no neighbour search of its own
    if constexpr (internal::Takes_local_spacings<Projector, m>::value)
      projector_.reset(band_.points(), band_.mean_nearest_neighbor_distance(), &band_.local_spacings());
    else if constexpr (internal::Takes_mean_spacing<Projector, m>::value)
      projector_.reset(band_.points(), band_.mean_nearest_neighbor_distance());
    else
      projector_.reset(band_.points());
    descent_.clear_counts();
    chart_centroids_ = 0;
    chart_fallbacks_ = 0;
    progress(1.);
  }

  // the natural neighbours from the local charts, if enabled and certified
  // for every point and (when expect_connected) connected; the band is then
  // left to the first query that needs it
  bool chart_neighbors_reset(const internal::Stage_progress& progress) {
    const Fast_marching_oracle_parameters& p = band_.parameters();
    chart_neighbors_used_ = false;
    chart_untrusted_ = 0;
    pending_.reset(false);
    if (!tries_charts()) return false;
    internal::Phase_timer timer;
    internal::Neighbor_graph graph;
    internal::Chart_neighbor_report report;
    const bool certified = internal::chart_natural_neighbors<m, ConcurrencyTag>(
        band_.points(), p.chart_neighbors, p.chart_max_bend, 0.5 * band_.mean_nearest_neighbor_distance(),
        p.resolve_crossing_pairs, graph, report, progress);
    timer("chart neighbours");
    if (!certified) {
      chart_untrusted_ = report.untrusted;
      return false;
    }
    neighbors_.assign(std::move(graph));
    const typename Neighbors::Components parts = neighbors_.components();
    if (p.expect_connected && parts.larger_than(Neighbors::attached_component_size) > 1)
      return false;  // (the band decides: it may join them, or refuse)
    if (parts.larger_than(0) > 1) band_.fit_surface();  // (the repair's ball queries)
    maps_.clear();
    band_.clear_grid();
    chart_neighbors_used_ = true;
    pending_.reset(true);
    return true;
  }

  // throws Separate_surfaces when the parts of the natural-neighbour graph
  // are separate surfaces (see internal::separate_surfaces())
  void throw_if_separate_surfaces() const {
    const typename Neighbors::Components parts = neighbors_.components();
    if (parts.larger_than(Neighbors::attached_component_size) <= 1) return;
    internal::Surface_parts found;
    if (!internal::separate_surfaces<m>(band_.points(), band_.nearest_neighbors(), parts.of, parts.size,
                                        Neighbors::attached_component_size, band_.point_grid(), 2. * band_.radius(),
                                        band_.parameters().manifold_dimension, found))
      return;
    std::ostringstream os;
    os.precision(3);
    os << "the thin band (half-width " << band_.surface_band_half_width() << ") separates the points into "
       << found.surfaces << " surfaces (";
    for (std::size_t s = 0; s < found.surfaces && s < 8; ++s) os << (s ? ", " : "") << found.size[s];
    os << (found.surfaces > 8 ? ", ..." : "") << " points), each sampled on its own (most of each point's "
       << band_.nearest_neighbors().k << " nearest neighbours on its surface) and facing each other across a gap of at least "
       << found.gap
       << " (the nearest points across lie off each other's tangent planes): they are separate surfaces, such "
          "as close sheets, which the balls of radius "
       << band_.radius() << " join but no natural neighbour crosses; subdivide each surface on its own";
    throw Separate_surfaces(os.str(), std::move(found.part), found.surfaces);
  }

  // whether the resets try the charts' natural neighbours first
  bool tries_charts() const {
    return band_.parameters().chart_neighbors > 0 && band_.parameters().manifold_dimension == 2;
  }

  // builds the band (and sizes the maps) for the first query that needs it
  // after a reset whose neighbours came from the charts; once, whichever
  // thread asks first, the others helping with its loops (see internal::Pending)
  void ensure_band() const {
    if (!pending_.waiting()) return;
    pending_.run_once([this] { build_pending_band(internal::Stage_progress()); });
  }

  void build_pending_band(const internal::Stage_progress& progress) const {
    band_.build_grid(band_.parameters().surface_band_width, progress.sub(0., 0.8));
    maps_.compute(band_, neighbors_.graph(), use_, !CentroidPolicy::local_maps_on_reset, progress.sub(0.8, 1.));
    pending_.done();
  }

  // the centroid on the local chart from g (see Chart_centroids), counted
  bool chart_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights,
                      Vector& g) const {
    if constexpr (internal::Has_tangent_basis<Projector, m>::value) {
      internal::Chart_settings settings;
      settings.max_bend = band_.parameters().chart_max_bend;
      settings.tolerance = band_.parameters().chart_tolerance * band_.dx();
      settings.min_chord = 0.5 * band_.mean_nearest_neighbor_distance();
      if (internal::chart_centroid<m>(projector_, band_.points(), indices, weights, settings, g)) {
        ++chart_centroids_;
        return true;
      }
    }
    ++chart_fallbacks_;
    return false;
  }

  mutable Band band_;  // (built by the first query that needs it after a chart reset)
  Projector projector_;
  Neighbors neighbors_;
  mutable Maps maps_;
  mutable internal::Pending pending_;  // (whether the band waits for a query: see ensure_band())
  Centroid_use use_ = Centroid_use::any;
  bool chart_neighbors_used_ = false;
  std::size_t chart_untrusted_ = 0;
  Descent descent_;
  std::vector<std::string> warnings_;
  std::function<bool(double)> progress_;
  mutable internal::Atomic_counter chart_centroids_, chart_fallbacks_;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_FAST_MARCHING_ORACLE_H
