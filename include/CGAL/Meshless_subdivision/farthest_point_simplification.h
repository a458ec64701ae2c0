// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Intrinsic farthest point simplification of a dense point cloud to a base
// point set (paper Sec. 5.2, after Moenning and Dodgson): farthest point
// sampling in the geodesic metric of the offset band, by incremental fast
// marching, with the geodesic Voronoi diagram of the base points as a
// by-product.

#ifndef CGAL_MESHLESS_SUBDIVISION_FARTHEST_POINT_SIMPLIFICATION_H
#define CGAL_MESHLESS_SUBDIVISION_FARTHEST_POINT_SIMPLIFICATION_H

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Progress.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/internal/Point_field_reader.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/point_range.h>
#include <CGAL/Meshless_subdivision/internal/separate_surfaces.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionSimplification
/// The settings of `farthest_point_simplification()`.  At least one of
/// `size` and `spacing` must be given; with both, the simplification stops
/// as soon as either is reached.
struct Farthest_point_simplification_parameters {
  /// the number of base points wanted (0: stop by `spacing` alone); at least
  /// `band.manifold_dimension + 2` and at most the number of input points
  std::size_t size = 0;
  /// stop as soon as every input point is within this geodesic distance of
  /// a chosen point, i.e. the covering radius is at most `spacing` (0: stop
  /// by `size` alone); at least `band.manifold_dimension + 2` points are
  /// chosen whatever the spacing
  double spacing = 0.;
  /// the index of the first chosen point
  std::size_t first = 0;
  /// the radius, in units of dx, of the ball around a chosen point whose
  /// band vertices get their exact Euclidean distance to it (the march
  /// starts from them); 0 (or less): `band.map_source_radius` (4 by default;
  /// measured for 2144 of 20000 points of the sphere, at a covering radius of
  /// 11 dx: 0.24% from the exact covering radius, against 1.1% with the
  /// oracle's `source_radius`, 2)
  double source_radius = 0.;
  /// the band of the dense cloud, as for `Fast_marching_oracle` (the
  /// defaults come from its density: dx = 1/4 of the mean nearest-neighbour
  /// distance, ...; `band.source_radius` widens the thin band around noisy
  /// points as in the oracle, the marches start from `source_radius` above);
  /// `min_contact_fraction` and `resolve_crossing_pairs` filter the natural
  /// neighbours as in the oracle.  One default differs from the oracle's:
  /// see `dense_cloud_band()`.
  Fast_marching_oracle_parameters band = dense_cloud_band();

  /// returns the default band of a dense input cloud: the oracle's defaults
  /// with `pca_neighbors` = 20 instead of 8.  A dense cloud is often the
  /// vertex set of a mesh, whose vertices can lie in rows much closer along
  /// a row than the rows are apart (long thin triangles: on camel's legs the
  /// vertices are 0.004 apart around a leg and 0.027 along it).  The 8
  /// nearest neighbours of such a vertex lie on its own row, and the plane
  /// fitted to them stands across the surface, so the thin band's distance
  /// to the nearest point's tangent plane no longer keeps the band out of
  /// the gaps between thin parts, and base points across a gap (two legs
  /// side by side) become natural neighbours.  20 neighbours reach the next
  /// rows: on a cylinder sampled along 24 lines, 0.05 apart on a line, the
  /// distance to the implicit surface of points 0.05 off it comes out 0.05
  /// within 0.0063 with 20 neighbours and within 0.065 with 8
  /// (`test_simplification`); on camel, 10 pairs across the legs' gaps
  /// become 2.  The base sets and the levels of the engine, sampled about
  /// evenly, keep the oracle's 8.
  static Fast_marching_oracle_parameters dense_cloud_band() {
    Fast_marching_oracle_parameters p;
    p.pca_neighbors = 20;
    return p;
  }
  /// the grid of the band, relative to the spacing of the base points
  /// wanted.  When `size` is given and `band.grid_spacing` is 0, the band's
  /// `grid_spacing_factor` f (times the mean nearest-neighbour distance of
  /// the input) becomes max(f, min(2 f, `base_grid_spacing_factor` (n /
  /// size)^(1/d))), n the input points and d the manifold dimension: the
  /// base points are expected about (n / size)^(1/d) input spacings apart,
  /// so the default 1/8 makes dx about half the grid spacing that the oracle
  /// chooses for the base set (1/4 of its spacing), and no finer than the
  /// input needs.  A grid coarser by a factor c has about c^-3 as many
  /// vertices in R^3.  Measured on armadillo's 26002 vertices to 2000
  /// points (f = 0.45): 1.19 M band vertices instead of 6.14 M, the
  /// simplification 4.0 s instead of 21.5 s, covering radius 3.192 instead
  /// of 3.160.  0 keeps `band.grid_spacing_factor`; with `spacing` alone
  /// (no `size`) the factor is kept too.
  double base_grid_spacing_factor = 0.125;
  /// optional: called after each choice (the first one included, at most
  /// about a thousand times in all) with the `Progress` of the phase
  /// "simplification" (one iteration, one step), whose fraction is the
  /// larger of chosen / size and, for the spacing, (spacing / current
  /// covering radius)^d, the expected fraction of the points needed; the
  /// engine's callbacks take the same type, and a callable taking a
  /// `double` works too.  Returning false cancels: the result then holds the
  /// points chosen so far (at least the first), with their natural
  /// neighbours and covering radius, and `cancelled` set (no exception)
  std::function<bool(const Progress&)> progress;
};

/// \ingroup PkgMeshlessSubdivisionSimplification
/// The result of `farthest_point_simplification()`.
struct Farthest_point_simplification_result {
  /// the chosen points, indices into the input, in the order chosen
  /// (`indices[0]` is `parameters.first`)
  std::vector<std::size_t> indices;
  /// the natural neighbours of the chosen points: pairs {a, b}, a < b, of
  /// positions in `indices` whose discrete geodesic Voronoi cells meet across
  /// an edge of the band, each pair once, sorted (the same construction as
  /// `Fast_marching_oracle::reset()`, on the dense cloud's finer band); ready
  /// for `Fast_marching_oracle::reset(points, pairs)` with `points[k]` the
  /// input point `indices[k]`
  std::vector<std::array<std::size_t, 2>> natural_neighbor_pairs;
  /// `covering_radii[k]`: the covering radius of the first k + 1 chosen
  /// points (non-increasing; `covering_radii[k]` is also the distance of the
  /// point chosen next, when there is one, to the first k + 1)
  std::vector<double> covering_radii;
  /// the largest geodesic distance from an input point to its nearest chosen
  /// point (the last of `covering_radii`; infinity while a part of the band
  /// has no chosen point)
  double covering_radius = 0.;
  /// the grid spacing dx of the band
  double grid_spacing = 0.;
  /// the (largest) ball radius r of the band
  double band_radius = 0.;
  /// the number of grid vertices in the band
  std::size_t band_vertices = 0;
  /// the number of band vertices finalised by all the marches (the first
  /// march's full band included): the work of the simplification
  std::size_t vertex_updates = 0;
  /// the warnings of the band (see `Fast_marching_oracle::warnings()`)
  std::vector<std::string> warnings;
  /// when the band holds the input apart in surfaces that are each sampled
  /// on their own and face each other across a gap (close sheets: nested
  /// spheres, parallel planes a few spacings apart; see
  /// `Separate_surfaces`): the surface of each input point, numbered from 0
  /// in the order of their first points.  No natural-neighbour pair joins
  /// two of them, but the base points' own spacing may: subdivide each
  /// surface on its own.  Empty otherwise (one surface, or parts far apart)
  std::vector<std::size_t> surfaces;
  /// the number of those surfaces (0 when `surfaces` is empty)
  std::size_t number_of_surfaces = 0;
  /// the shortest distance between input points of two of the surfaces
  double surface_gap = 0.;
  /// whether `progress` cancelled the simplification
  bool cancelled = false;
  /// the wall-clock time of the whole simplification, in seconds
  double seconds = 0.;
  /// the part of `seconds` spent building the band
  double band_seconds = 0.;
};

namespace internal {
/// the band of `farthest_point_simplification()` on `n` points: `band` with
/// its grid spacing factor raised after `base_grid_spacing_factor`
inline Fast_marching_oracle_parameters simplification_band(const Farthest_point_simplification_parameters& p,
                                                          std::size_t n) {
  Fast_marching_oracle_parameters band = p.band;
  const int d = band.manifold_dimension;
  if (p.size > 0 && band.grid_spacing <= 0. && p.base_grid_spacing_factor > 0. && d > 0 && n > p.size) {
    const double f = band.grid_spacing_factor;
    const double wanted = p.base_grid_spacing_factor * std::pow(double(n) / double(p.size), 1. / double(d));
    band.grid_spacing_factor = std::max(f, std::min(2. * f, wanted));
  }
  return band;
}
}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionSimplification
/// Intrinsic farthest point simplification (Moenning and Dodgson; paper
/// Sec. 5.2): chooses base points among `points`, one at a time, each at the
/// input point farthest in geodesic distance from those already chosen,
/// until `parameters.size` points are chosen or the covering radius is at
/// most `parameters.spacing`.  Only selects input points, never moves them.
///
/// Algorithm.  The offset band of `points` is built as the first stage of
/// `Fast_marching_oracle::reset()` (the same defaults, checks and errors).  One fast march from `points[first]` gives the geodesic distance
/// D(x) on the whole band; then, for every new point s, `add_source()` of
/// `internal::Fast_marching` computes the distance to s alone, only where
/// it lowers D, i.e. over the new geodesic Voronoi cell of s (the front
/// stops by itself at its boundary), relabelling those vertices with s.  The
/// distance of input point i to the chosen set is read from the 2^m corners
/// of its grid cell: the smallest over the labels L of the corners of the
/// multilinear interpolation of the ratio D / |x - s_L| over the corners of
/// label L, times |p_i - s_L| (plain multilinear interpolation of D would cut
/// the peaks of D, which are where the farthest points are, by up to about
/// dx / 2); after a march, only the points attached to a vertex that the
/// march changed are read again.  A max-heap with lazy updates (a popped
/// entry larger than the point's current distance is pushed back with it)
/// gives the farthest point; ties go to the larger index.  A point that no
/// march reached (a part of the band not connected to the chosen points,
/// with `band.expect_connected` false) is at infinite distance, hence chosen
/// next: every part gets a point before any part gets a second one.  The
/// discrete geodesic Voronoi diagram of the chosen points is what the
/// marches leave in the labels: natural neighbours are the labels that meet
/// across a band edge, filtered as in `Fast_marching_oracle`
/// (`min_contact_fraction`, `resolve_crossing_pairs`).  When those pairs
/// fall into parts that hold each input point of their cells, each part
/// sampled on its own and facing the others (the oracle's test of close
/// sheets, see `Separate_surfaces`), the result names each input point's
/// surface (`surfaces`).
///
/// Cost.  With N band vertices and n input points: the band, O(N) (as the
/// oracle); the first march, O(N log N); the k-th new cell covers about 1/k
/// of the manifold for a farthest point sequence, so all the marches
/// together finalise about N (1 + ln size) vertices (reported in
/// `vertex_updates`; measured 6.7 N for 2144 points, 1 + ln 2144 = 8.7),
/// each at the cost of a heap operation on a front of the
/// size of one cell: about O(N log(size) log(N / size)) in all, independent
/// of the number of input points beyond the band; reading the points and
/// the max-heap add O(n log(size) log n).  Memory: the band's grid and one
/// labelled march (22 bytes per vertex slot), plus 4 bytes per slot and
/// 12 2^m bytes per input point for the point-vertex attachments.  On 20000
/// points of the unit sphere, 2144 points took 2.3 to 2.6 s on a shared
/// 2-core machine, of which 0.8 s built the band (0.87 million vertices, on
/// the grid coarsened by `base_grid_spacing_factor`; 5.5 s and 2.06 million
/// on the dense cloud's grid).
/// Sequential except for building the band (on `ConcurrencyTag`); the result
/// does not depend on the number of threads.
///
/// Guarantee.  In an exact metric, the chosen set S of covering radius r is
/// an r-net: every input point is within r of S, and any two chosen points
/// are at least r apart (each was the farthest point, at distance at least
/// r, when it was chosen); hence r is at most twice the smallest covering
/// radius that any set of |S| input points can reach (Gonzalez's
/// 2-approximation of the k-centre problem).  Here the metric is the fast
/// marching distance in the band, within the band's error of the geodesic
/// distance (up to about 1% on a clean, reasonably uniform sample with the
/// defaults): the separation of the chosen points, measured exactly, stays
/// within about that error of r (measured: 0.994 r, with the reported r
/// 0.24% below the exact covering radius, for 2144 of 20000 points of the
/// unit sphere).
///
/// Throws `std::invalid_argument` when both `size` and `spacing` are 0, when
/// `size` exceeds the number of points or is below d + 2, when `first` is
/// not an index of `points`, when `spacing` is negative, NaN or infinite,
/// when a chosen point has no band vertex within the source radius, and for
/// the errors of the band of `Fast_marching_oracle::reset()` (fewer than
/// d + 2 points, NaN coordinates, duplicates, a band that does not connect
/// the points); `std::length_error` when the band exceeds the memory budget.
///
/// \tparam m the ambient dimension.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or
/// `CGAL::Parallel_tag` (the band's loops on TBB's threads, when TBB is linked).
template <int m, class ConcurrencyTag = CGAL::Sequential_tag>
Farthest_point_simplification_result farthest_point_simplification(
    const Point_vector<m>& points,
    const Farthest_point_simplification_parameters& parameters = Farthest_point_simplification_parameters()) {
  typedef std::chrono::steady_clock Clock;
  const Clock::time_point start = Clock::now();
  const std::size_t n = points.size();
  internal::Offset_band<m, ConcurrencyTag> band(internal::simplification_band(parameters, n));  // checks the manifold dimension
  const int d = parameters.band.manifold_dimension;
  const std::size_t min_size = std::size_t(d + 2);
  const char* what = "farthest point simplification: ";
  if (parameters.size == 0 && parameters.spacing == 0.)
    throw std::invalid_argument(std::string(what) +
                                "give the number of points wanted (size) or the spacing wanted (the covering "
                                "radius), or both; both are 0");
  if (!(parameters.spacing >= 0.) || !std::isfinite(parameters.spacing)) {
    std::ostringstream os;
    os << what << "the spacing must be a finite distance >= 0 (0: stop by size), got " << parameters.spacing;
    throw std::invalid_argument(os.str());
  }
  if (parameters.size > n)
    throw std::invalid_argument(std::string(what) + "asked for " + std::to_string(parameters.size) +
                                " points out of " + std::to_string(n));
  if (parameters.size != 0 && parameters.size < min_size)
    throw std::invalid_argument(std::string(what) + "asked for " + std::to_string(parameters.size) +
                                " points; a base set of a " + std::to_string(d) + "-manifold needs at least " +
                                std::to_string(min_size));
  if (parameters.first >= n)
    throw std::invalid_argument(std::string(what) + "the first point " + std::to_string(parameters.first) +
                                " is not an index of the " + std::to_string(n) + " points");

  Farthest_point_simplification_result result;
  band.build(points);
  const internal::Sparse_band_grid<m>& grid = band.grid();
  result.grid_spacing = band.dx();
  result.band_radius = band.radius();
  result.band_vertices = grid.number_of_band_vertices();
  result.warnings = band.warnings();
  result.band_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const double source_radius =
      (parameters.source_radius > 0. ? parameters.source_radius : parameters.band.map_source_radius) *
      band.dx();
  const internal::Point_field_reader<m> reader(grid, points);
  internal::Fast_marching<m> fm(grid, true);
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> chosen(n, 0);
  std::vector<std::uint32_t> stamp(n, 0);
  std::uint32_t round = 0;
  // the farthest point: (distance, index), an entry larger than the point's
  // current distance is stale (distances only decrease)
  std::priority_queue<std::pair<double, std::size_t>> heap;

  auto source = [&](std::uint32_t label) -> const Vector<m>& { return points[result.indices[label]]; };
  auto choose = [&](std::size_t i) {
    const std::uint32_t label = std::uint32_t(result.indices.size());
    if (fm.add_source(points[i], source_radius, label) == 0) {
      std::ostringstream os;
      os << what << "point " << i << " has no band vertex within " << source_radius
         << ": it is off the band (noise larger than the band?); increase band_radius or the surface band "
            "width, or decrease grid_spacing";
      throw std::invalid_argument(os.str());
    }
    result.indices.push_back(i);
    chosen[i] = 1;
    distance[i] = 0.;
    ++round;
    result.vertex_updates += fm.finalised_vertices().size();
    for (std::uint32_t v : fm.finalised_vertices())
      reader.for_each_point_of(v, [&](std::size_t p) {
        if (stamp[p] == round) return;
        stamp[p] = round;
        if (!chosen[p]) distance[p] = std::min(distance[p], reader.value(fm, p, source));
      });
  };
  auto farthest = [&]() -> std::pair<double, std::size_t> {
    while (!heap.empty()) {
      const std::pair<double, std::size_t> top = heap.top();
      if (chosen[top.second]) {
        heap.pop();
        continue;
      }
      if (top.first > distance[top.second]) {
        heap.pop();
        heap.push({distance[top.second], top.second});
        continue;
      }
      return top;
    }
    return {0., n};
  };

  double reported = -1.;
  auto report = [&](double fraction) {
    if (!parameters.progress) return true;
    fraction = std::min(1., std::max(0., fraction));
    if (fraction < 1. && reported >= 0. && fraction < reported + 1e-3) return true;
    reported = fraction;
    Progress at;
    at.iteration = at.iterations = 1;
    at.phase = "simplification";
    at.fraction = fraction;
    return parameters.progress(at);
  };

  choose(parameters.first);
  {
    std::vector<std::pair<double, std::size_t>> all;
    all.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!chosen[i]) all.push_back({distance[i], i});
    heap = std::priority_queue<std::pair<double, std::size_t>>(std::less<std::pair<double, std::size_t>>(),
                                                               std::move(all));
  }
  for (;;) {
    const std::pair<double, std::size_t> next = farthest();
    const double r = next.second == n ? 0. : next.first;
    result.covering_radii.push_back(r);
    const std::size_t k = result.indices.size();
    const bool by_size = parameters.size != 0 && k >= parameters.size;
    const bool by_spacing = parameters.spacing > 0. && r <= parameters.spacing && k >= min_size;
    if (by_size || by_spacing || next.second == n) break;
    double fraction = parameters.size != 0 ? double(k) / double(parameters.size) : 0.;
    if (parameters.spacing > 0.) fraction = std::max(fraction, std::pow(parameters.spacing / r, double(d)));
    if (!report(fraction)) {
      result.cancelled = true;
      break;
    }
    heap.pop();
    choose(next.second);
  }
  result.covering_radius = result.covering_radii.back();

  // the natural neighbours: labels that meet across a band edge
  const std::size_t k = result.indices.size();
  if (k > 1) {
    Point_vector<m> base;
    base.reserve(k);
    for (std::size_t i : result.indices) base.push_back(points[i]);
    internal::Neighbor_graph graph;
    internal::natural_neighbor_graph<m>(base, internal::label_contacts<m, ConcurrencyTag>(fm), parameters.band.min_contact_fraction,
                                        parameters.band.resolve_crossing_pairs, graph);
    for (std::size_t p = 0; p < k; ++p)
      for (std::size_t q : graph.neighbors(p))
        if (q > p) result.natural_neighbor_pairs.push_back({p, q});

    // close sheets: the base points' graph in parts that the band holds apart
    internal::Surface_parts found;
    if (internal::cell_surfaces<m>(points, band, fm, reader, result.natural_neighbor_pairs, k, found)) {
      result.surfaces = std::move(found.part);
      result.number_of_surfaces = found.surfaces;
      result.surface_gap = found.gap;
    }
  }
  if (!result.cancelled && parameters.progress) {
    Progress done;
    done.iteration = done.iterations = 1;
    done.phase = "simplification";
    done.fraction = 1.;
    parameters.progress(done);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

/// \ingroup PkgMeshlessSubdivisionSimplification
/// the same as `farthest_point_simplification(points, parameters)` on a
/// range of user points read through CGAL's named parameters, as
/// `subdivide_point_set()` reads them: a range of points, of records with
/// `point_map` (`std::pair<Point_3, Vector_3>` with
/// `CGAL::First_of_pair_property_map`, tuples, ...), a `CGAL::Point_set_3`
/// (its own point map by default) or its `points()`.  The indices of the
/// result are the places of the chosen records in the range's order (for a
/// `Point_set_3`, `*(ps.begin() + i)` is the record of index `i`).
/// \tparam ConcurrencyTag as for `farthest_point_simplification()`.
/// \tparam PointRange a range of points, or of records read by `point_map`.
/// \param points the points (or records holding them).
/// \param np CGAL named parameters: `point_map` (default: the identity, or
///   the point map of a `Point_set_3`) and `geom_traits` (a model of
///   `MeshlessSubdivisionTraits` for the point type; default
///   `Default_point_traits`).
/// \param parameters the settings of the simplification.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class NamedParameters>
typename std::enable_if<internal::is_named_parameters<NamedParameters>::value,
                        Farthest_point_simplification_result>::type
farthest_point_simplification(
    const PointRange& points, const NamedParameters& np,
    const Farthest_point_simplification_parameters& parameters = Farthest_point_simplification_parameters()) {
  typedef internal::Point_range_access<PointRange, NamedParameters> Access;
  return farthest_point_simplification<Access::dimension, ConcurrencyTag>(Access::points(points, np), parameters);
}

/// \ingroup PkgMeshlessSubdivisionSimplification
/// returns the points chosen by `farthest_point_simplification(points,
/// parameters)`, in the order chosen (copies of input points, bitwise);
/// `result`, if given, receives the whole result (the natural-neighbour
/// pairs index the returned points).
/// \tparam m the ambient dimension.
/// \tparam ConcurrencyTag as for `farthest_point_simplification()`.
template <int m, class ConcurrencyTag = CGAL::Sequential_tag>
Point_vector<m> farthest_point_simplified(
    const Point_vector<m>& points,
    const Farthest_point_simplification_parameters& parameters = Farthest_point_simplification_parameters(),
    Farthest_point_simplification_result* result = nullptr) {
  Farthest_point_simplification_result r = farthest_point_simplification<m, ConcurrencyTag>(points, parameters);
  Point_vector<m> out;
  out.reserve(r.indices.size());
  for (std::size_t i : r.indices) out.push_back(points[i]);
  if (result) *result = std::move(r);
  return out;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_FARTHEST_POINT_SIMPLIFICATION_H
