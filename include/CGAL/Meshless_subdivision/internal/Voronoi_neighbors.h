// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The second stage of the fast-marching oracle: natural neighbours from the
// discrete geodesic Voronoi diagram of the offset band (paper Sec. 6.2.2),
// the repair of cells cut off by the grid and the checks of the graph.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_NEIGHBORS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_NEIGHBORS_H

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/internal/Voronoi_regions.h>
#include <CGAL/Meshless_subdivision/internal/band_connectivity.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The natural-neighbour graph of the points of an offset band (`Band`: an
/// `Offset_band`): two points are natural neighbours where their labels of
/// one multi-source fast march meet across a grid edge of the band.
template <int m>
class Voronoi_neighbors {
 public:
  /// components of the natural-neighbour graph of at most this many points
  /// join the cell of their nearest point (see `repair()`)
  static constexpr std::size_t attached_component_size = 8;

  /// the connected components of the natural-neighbour graph: each point's
  /// component (a representative point) and the number of points of each
  struct Components {
    std::vector<std::size_t> of;    // of[i]: the component of point i
    std::vector<std::size_t> size;  // size[c]: its points (0 for an index that is no representative)
    std::size_t larger_than(std::size_t small) const {
      return std::size_t(std::count_if(size.begin(), size.end(), [small](std::size_t c) { return c > small; }));
    }
  };

  /// empties the graph of `n` points.
  void clear(std::size_t n) { graph_.assign(n, std::vector<std::array<std::size_t, 2>>()); }

  /// the graph of `n` points with the natural-neighbour pairs given.
  void assign(std::size_t n, const std::vector<std::array<std::size_t, 2>>& pairs) { graph_.assign(n, pairs); }

  /// the graph given.
  void assign(Neighbor_graph graph) { graph_ = std::move(graph); }

  /// computes the natural neighbours from the discrete geodesic Voronoi
  /// diagram of the band (filtered by `min_contact_fraction` and
  /// `resolve_crossing_pairs`); throws `std::invalid_argument` for a point
  /// without a band vertex within the source radius.
  template <class Band>
  void compute(const Band& band, const Stage_progress& progress = Stage_progress()) {
    Phase_timer timer;
    progress(0.);
    const Fast_marching_oracle_parameters& parameters = band.parameters();
    const Point_vector<m>& points = band.points();
    // the discrete geodesic Voronoi diagram
    const double source_radius = parameters.source_radius * band.dx();
    const Voronoi_regions<m> regions = make_voronoi_regions<m>(band.grid(), points, band.radius(), source_radius);
    if (regions.size() > 1) {
      // (a large band: marched by regions, on the threads)
      const std::vector<std::size_t> missing = band.grid().points_off_band(points, source_radius);
      if (!missing.empty()) throw_missing(missing, source_radius);
      const auto contacts = voronoi_contacts_by_regions<m, typename Band::Concurrency_tag>(
          band.grid(), points, source_radius, regions, progress.sub(0., 0.85));
      progress(0.85);
      natural_neighbor_graph<m>(points, contacts, parameters.min_contact_fraction, parameters.resolve_crossing_pairs,
                                graph_);
    } else {
      Fast_marching<m> voronoi(band.grid(), true);
      voronoi.set_progress(progress.sub(0., 0.85), band.grid().number_of_band_vertices());
      std::vector<std::size_t> missing;
      voronoi.run(points, source_radius, std::numeric_limits<double>::infinity(), &missing);
      if (!missing.empty()) throw_missing(missing, source_radius);
      // (from each pair with the number of band edges across which its labels meet)
      progress(0.85);
      natural_neighbor_graph<m>(points, label_contacts<m, typename Band::Concurrency_tag>(voronoi), parameters.min_contact_fraction,
                                parameters.resolve_crossing_pairs, graph_);
    }
    timer("voronoi");
    progress(1.);
  }

  static void throw_missing(const std::vector<std::size_t>& missing, double source_radius) {
    std::ostringstream os;
    os << missing.size() << " point(s), the first point " << missing[0] << ", have no band vertex within "
       << source_radius
       << ": they are off the band (noise larger than the band?); increase band_radius or the surface band "
          "width, or decrease grid_spacing";
    throw std::invalid_argument(os.str());
  }

  /// returns the components of the graph.
  Components components() const {
    const std::size_t n = graph_.size();
    Union_find uf(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j : graph_.neighbors(i)) uf.unite(i, j);
    Components c;
    c.of.resize(n);
    c.size.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) ++c.size[c.of[i] = uf.find(i)];
    return c;
  }

  /// attaches the small components of the graph to their nearest point and
  /// its natural neighbours (with one warning for them all, in `warnings`), then
  /// throws `std::invalid_argument` for a point without natural neighbour,
  /// or several components when `expect_connected`.
  template <class Band>
  void repair(const Band& band, std::vector<std::string>& warnings) {
    const Fast_marching_oracle_parameters& parameters = band.parameters();
    const Point_vector<m>& points = band.points();
    const std::size_t n = points.size();
    const double dx = band.dx(), r = band.radius();
    const double connecting_radius = band.connecting_radius();
    // A point whose cell is empty on the grid (another point lies so close
    // that it claimed all the band vertices around it), or a few points cut
    // off from the rest because their cells are thinner than dx, lie between
    // a nearby point and its neighbours: each such point gets that point and
    // its natural neighbours as natural neighbours, with a warning.
    // Subdivision can make such points where a level is very unevenly
    // sampled; the averaging then moves them apart.
    {
      const Components parts = components();
      const std::vector<std::size_t>& size = parts.size;
      const std::size_t largest = std::size_t(std::max_element(size.begin(), size.end()) - size.begin());
      const std::size_t small = attached_component_size;  // at most this many points in a component so attached
      std::vector<std::array<std::size_t, 2>> extra;
      std::size_t attached = 0;
      std::string first;
      // (on one connected manifold, a few points cut off by the thin band,
      // e.g. where it breaks up around a thin part, are attached within the
      // band radius; otherwise only within 4 dx, so that separate parts stay
      // apart)
      const double reach = parameters.expect_connected ? std::max(2. * parameters.source_radius * dx, r)
                                                       : 2. * parameters.source_radius * dx;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t ci = parts.of[i];
        if (ci == largest || size[ci] > small) continue;
        std::size_t nearest = i;
        double best = std::numeric_limits<double>::infinity();
        band.point_grid().for_each_in_ball(points[i], reach, [&](std::size_t j, double d2) {
          if (parts.of[j] != ci && size[parts.of[j]] > small && (d2 < best || (d2 == best && j < nearest))) {
            best = d2;
            nearest = j;
          }
        });
        if (nearest == i) continue;
        extra.push_back({std::min(i, nearest), std::max(i, nearest)});
        for (std::size_t q : graph_.neighbors(nearest)) extra.push_back({std::min(i, q), std::max(i, q)});
        if (attached++ == 0) {
          std::ostringstream os;
          os << "point " << i << " lies " << std::sqrt(best) << " from point " << nearest << " (grid spacing " << dx
             << ") and its Voronoi cell "
             << (size[ci] == 1 ? "has no neighbour on the grid" : "is cut off from the others") << ": it takes point "
             << nearest << " and its natural neighbours as its own";
          first = os.str();
        }
      }
      // (one warning for them all: an unevenly sampled level can have hundreds)
      if (attached == 1) warnings.push_back(first);
      if (attached > 1)
        warnings.push_back(std::to_string(attached) +
                           " points lie so close to another point that their Voronoi cells have no neighbour on "
                           "the grid or are cut off from the others; each takes its nearest point and that "
                           "point's natural neighbours as its own (the first: " +
                           first + ")");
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
        os << "point " << i << " has no natural neighbour: the band (radius " << r << ", grid spacing " << dx
           << ") does not connect it to the other points; a band radius of about " << connecting_radius
           << " (half the longest edge of the Euclidean minimum spanning tree, plus a margin) would connect "
              "them: increase band_radius";
        throw std::invalid_argument(os.str());
      }
    if (parameters.expect_connected) {
      const std::size_t comps = components().larger_than(0);
      if (comps > 1) band.throw_disconnected("the geodesic Voronoi graph of the band", connecting_radius, comps);
    }
  }

  /// returns the natural neighbours of point `i`, sorted, without `i`.
  const std::vector<std::size_t>& neighbors(std::size_t i) const { return graph_.neighbors(i); }
  /// returns the graph.
  const Neighbor_graph& graph() const { return graph_; }

 private:
  Neighbor_graph graph_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_NEIGHBORS_H
