// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The third stage of the fast-marching oracle: one local distance map per
// point (paper Sec. 6.2.3), its extent, the memory budget, the per-thread
// fast-marching workspaces, and the extension of a shortened map.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_DISTANCE_MAPS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_DISTANCE_MAPS_H

#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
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

/// A copyable atomic counter (a copy starts from the value copied).
struct Atomic_counter {
  std::atomic<std::size_t> value{0};
  Atomic_counter() = default;
  Atomic_counter(const Atomic_counter& o) : value(o.value.load()) {}
  Atomic_counter& operator=(const Atomic_counter& o) {
    value = o.value.load();
    return *this;
  }
  Atomic_counter& operator=(std::size_t v) {
    value = v;
    return *this;
  }
  void operator++() { ++value; }
  operator std::size_t() const { return value.load(); }
};

/// The local distance maps of the points of a band (`Band`: an
/// `Offset_band`), one per point, reaching a little beyond the point's
/// 2-ring of the natural-neighbour graph; the marches run on
/// `ConcurrencyTag`.  A map shortened by `Centroid_use::averaging` that a
/// read does not find complete is marched again to the full extent for that
/// read only (`read_map()`).
template <int m, class ConcurrencyTag = CGAL::Sequential_tag>
class Local_distance_maps {
 public:
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Compact_distance_map<m> Map;
  /// the maps extended for one centroid: (point, map of its full extent)
  typedef std::vector<std::pair<std::size_t, Map>> Extended_maps;
  typedef Fast_marching<m> Marching;

  /// drops the maps and the workspaces (before the grid changes: the
  /// workspaces hold its slots).
  void clear() {
    workspaces_.clear();
    maps_.clear();
    marched_.assign(0);
  }

  /// computes the extents, checks the memory estimate against the budget
  /// (`std::length_error` beyond it, before marching) and marches the maps
  /// of the points of `band` with natural neighbours `graph`; with `on_demand`,
  /// only the extents: `read_map()` then marches the map of a point (to its
  /// full extent) for each read that needs it, and no budget is checked.
  template <class Band>
  void compute(const Band& band, const Neighbor_graph& graph, Centroid_use use, bool on_demand = false,
               const Stage_progress& progress = Stage_progress()) {
    Phase_timer timer;
    const Fast_marching_oracle_parameters& parameters_ = band.parameters();
    const Point_vector<m>& points_ = band.points();
    const Sparse_band_grid<m>& grid_ = band.grid();
    const std::size_t n = points_.size();
    const int d = parameters_.manifold_dimension;
    const double budget = parameters_.memory_budget_gib * 1073741824.;
    const double mean_nn = band.mean_nearest_neighbor_distance();
    const double dx_ = band.dx();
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
    const double w = band.surface_band_half_width();
    const double slab = w > 0. ? unit_ball(m - d) * std::pow(w / dx_, m - d) / std::pow(dx_, d) : 0.;
    // (averaging: the Euclidean centroid of every point's mask N_j, to
    // which the map of every i in N_j must reach)
    Point_vector<m> mask_centroid;
    if (use == Centroid_use::averaging) {
      mask_centroid.assign(n, Vector::Zero());
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t q : graph.neighbors(j)) mask_centroid[j] += points_[q];
        mask_centroid[j] /= double(std::max<std::size_t>(1, graph.neighbors(j).size()));
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      // the map of i serves the centroids of the pairs {j, q} with j = i or
      // j in N_i, which lie about the midpoints of j and q; averaging only:
      // the centroids of the masks N_j with j in N_i, and the distances to
      // the neighbours (for weights that need them)
      double e = 0., a = use == Centroid_use::averaging ? (mask_centroid[i] - points_[i]).norm() : 0.;
      for (std::size_t j : graph.neighbors(i)) {
        if (use == Centroid_use::averaging)
          a = std::max(a, std::max((points_[j] - points_[i]).norm(), (mask_centroid[j] - points_[i]).norm()));
        double half = 0.;
        for (std::size_t q : graph.neighbors(j)) half = std::max(half, 0.5 * (points_[q] - points_[j]).norm());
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
    map_bytes_estimate_ = on_demand ? 0. : estimate;
    on_demand_ = on_demand;
    map_extensions_ = 0;
    map_bytes_ = 0;
    if (on_demand) {
      extents_ = full_extents_;
      maps_.clear();
      marched_.assign(n);
      return;
    }
    if (estimate + grid_bytes > budget) {
      std::ostringstream os;
      os.precision(3);
      os << "the local distance maps of grid spacing " << dx_ << " need about " << estimate / 1073741824.
         << " GiB besides the grid's " << grid_bytes / 1073741824. << " GiB, more than the budget "
         << budget / 1073741824. << " GiB; increase grid_spacing";
      throw std::length_error(os.str());
    }
    maps_.assign(n, Map());
    {
      std::unique_ptr<Marching> sequential;  // (without TBB the loop runs on this thread)
      parallel_for_reporting<ConcurrencyTag>(
          n, [&](std::size_t i) { march_map(band, workspace(band, sequential), i, extents_[i], maps_[i]); },
          progress);
    }
    workspaces_.clear();  // (freed before the centroids: an extended map allocates its thread's again)
    timer("maps");
    for (const auto& mp : maps_) map_bytes_ += mp.bytes();
  }

  /// returns `read(map, strict)` on the map of point i: its map in `extended`
  /// if there is one, else its own map, read strictly when shortened (false
  /// unless every band vertex the read needs is reached), and, when that
  /// fails, the map of i's full extent, appended to `extended` (at once when
  /// the maps are computed on demand: the map marched at its first read,
  /// kept until the next `compute()`).
  template <class Band, class Read>
  bool read_map(const Band& band, std::size_t i, Extended_maps& extended, const Read& read) const {
    for (const auto& e : extended)
      if (e.first == i) return read(e.second, false);
    if (on_demand_) return read(marched_map(band, i), false);
    if (!(extents_[i] < full_extents_[i])) return read(maps_[i], false);
    return read(maps_[i], true) || read(extended_map(band, i, extended), false);
  }

  /// returns the map of point `i`.
  const Map& map(std::size_t i) const { return maps_[i]; }
  /// returns the bytes of all the maps.
  std::size_t bytes() const { return map_bytes_; }
  /// returns the estimate of `bytes()` checked against the budget.
  double bytes_estimate() const { return map_bytes_estimate_; }
  /// returns the number of grid vertices stored in all the maps.
  std::size_t number_of_vertices() const {
    std::size_t s = 0;
    for (const auto& mp : maps_) s += mp.values.size();
    return s;
  }
  /// returns how many shortened maps were extended since `compute()`.
  std::size_t number_of_extensions() const { return map_extensions_; }

 private:
  // the local map of point i up to `extent`, by the workspace `fm`
  // (its values, at most `extent`, are quantised over [0, the full extent],
  // so that a shortened map has exactly the values of the full one where it
  // reaches: a march finalises its vertices in increasing order)
  template <class Band>
  void march_map(const Band& band, Marching& fm, std::size_t i, double extent, Map& map) const {
    fm.run(Point_vector<m>(1, band.points()[i]), band.parameters().map_source_radius * band.dx(), extent);
    map.assign_blocks(
        fm.finalised_blocks(), fm.finalised_vertices().size(), full_extents_[i],
        [&](std::uint32_t v) { return fm.is_finalised(v); }, [&](std::uint32_t v) { return fm.value(v); });
  }

  // this thread's fast-marching workspace on the grid, allocated at its
  // first use after workspaces_.clear(); without TBB (no per-thread store)
  // the one in `fallback`
  template <class Band>
  Marching& workspace(const Band& band, std::unique_ptr<Marching>& fallback) const {
#ifdef CGAL_LINKED_WITH_TBB
    std::unique_ptr<Marching>& fm = workspaces_.local.local();
    (void)fallback;
#else
    std::unique_ptr<Marching>& fm = fallback;
#endif
    if (!fm) fm.reset(new Marching(band.grid(), false));
    return *fm;
  }

  // appends to `extended` the map of point i up to its full extent, on this
  // thread's workspace
  template <class Band>
  const Map& extended_map(const Band& band, std::size_t i, Extended_maps& extended) const {
    ++map_extensions_;
    extended.emplace_back(i, Map());
    std::unique_ptr<Marching> own;  // (without TBB callers may be on several threads: one per extension)
    march_map(band, workspace(band, own), i, full_extents_[i], extended.back().second);
    return extended.back().second;
  }

  // the map of point i to its full extent, marched at its first read when
  // the maps are computed on demand (two threads may march it at once: the
  // first stored is kept, the same values)
  template <class Band>
  const Map& marched_map(const Band& band, std::size_t i) const {
    if (const Map* map = marched_.slots[i].load(std::memory_order_acquire)) return *map;
    std::unique_ptr<Map> map(new Map());
    std::unique_ptr<Marching> own;  // (without TBB callers may be on several threads: one per march)
    march_map(band, workspace(band, own), i, full_extents_[i], *map);
    const Map* expected = nullptr;
    if (marched_.slots[i].compare_exchange_strong(expected, map.get(), std::memory_order_acq_rel))
      return *map.release();
    return *expected;
  }

  // the maps marched on demand, one slot per point (a copy starts empty)
  struct Marched_maps {
    std::unique_ptr<std::atomic<const Map*>[]> slots;
    std::size_t size = 0;
    Marched_maps() = default;
    Marched_maps(const Marched_maps& other) { assign(other.size); }
    Marched_maps& operator=(const Marched_maps& other) {
      if (this != &other) assign(other.size);
      return *this;
    }
    ~Marched_maps() { assign(0); }
    // n empty slots
    void assign(std::size_t n) {
      for (std::size_t i = 0; i < size; ++i) delete slots[i].load();
      slots.reset(n ? new std::atomic<const Map*>[n] : nullptr);
      for (std::size_t i = 0; i < n; ++i) slots[i].store(nullptr);
      size = n;
    }
  };

  std::vector<Map> maps_;
  mutable Marched_maps marched_;
  std::vector<double> extents_;
  std::vector<double> full_extents_;  // the extents of Centroid_use::any (= extents_ unless averaging)
  std::size_t map_bytes_ = 0;
  double map_bytes_estimate_ = 0.;
  bool on_demand_ = false;
  mutable Atomic_counter map_extensions_;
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
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_DISTANCE_MAPS_H
