// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The neighbour queries of the package: the k nearest neighbours of every
// point (a CGAL kd-tree) and fixed-radius queries on a uniform hash grid.
// The offset band, the Voronoi repair and the projector use them.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_SEARCH_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_SEARCH_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/Epick_d.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Search_traits_d.h>
#include <CGAL/property_map.h>
#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// A kd-tree over the indices of a point set (CGAL's `Kd_tree` with a
/// `Search_traits_adapter` over `Epick_d` points): the package's one
/// nearest-neighbour and ball search, for the oracle's band, the projector's
/// spacing and the comparison's metrics.  Const queries are thread-safe.
template <int m>
class Point_kd_tree {
  typedef CGAL::Epick_d<CGAL::Dimension_tag<m>> K;
  typedef typename K::Point_d Point;
  typedef CGAL::Search_traits_d<K, CGAL::Dimension_tag<m>> Base;
  typedef typename CGAL::Pointer_property_map<Point>::type Point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  typedef typename Knn::Tree Tree;
  typedef typename Knn::Distance Distance;
  typedef typename Tree::Splitter Splitter;

 public:
  /// builds the tree of `pts` (which must outlive the tree).
  explicit Point_kd_tree(const Point_vector<m>& pts)
      : pts_(pts),
        cpts_(make_points(pts)),
        map_(CGAL::make_property_map(cpts_)),
        tree_(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(cpts_.size()),
              Splitter(), Traits(map_)) {
    tree_.build();
  }
  Point_kd_tree(const Point_kd_tree&) = delete;
  Point_kd_tree& operator=(const Point_kd_tree&) = delete;

  /// returns the `k` nearest points of `q` as pairs (squared distance,
  /// index), nearest first (as the tree orders equally near points).
  std::vector<std::pair<double, std::size_t>> nearest_with_squared_distances(const Vector<m>& q,
                                                                            std::size_t k) const {
    std::vector<std::pair<double, std::size_t>> out;
    if (k == 0 || cpts_.empty()) return out;
    Knn search(tree_, Point(q.data(), q.data() + m), static_cast<unsigned int>(k), 0., true, Distance(map_));
    for (auto it = search.begin(); it != search.end(); ++it) out.push_back({CGAL::to_double(it->second), it->first});
    return out;
  }

  /// returns the `k` nearest points of `q` (indices), nearest first.
  std::vector<std::size_t> nearest(const Vector<m>& q, std::size_t k) const {
    std::vector<std::size_t> out;
    for (const auto& f : nearest_with_squared_distances(q, k)) out.push_back(f.second);
    return out;
  }

  /// returns the `k` nearest points of point `i` other than `i` itself,
  /// nearest first (exact duplicates of point `i` are included, at distance 0).
  std::vector<std::size_t> nearest_others(std::size_t i, std::size_t k) const {
    std::vector<std::size_t> out = nearest(pts_[i], k + 1);
    auto self = std::find(out.begin(), out.end(), i);
    if (self != out.end())
      out.erase(self);
    else if (out.size() > k)
      out.pop_back();  // more than k duplicates of i tie at distance 0
    return out;
  }

  /// returns the points within Euclidean distance `r` of `q` (closed ball), any order.
  std::vector<std::size_t> within(const Vector<m>& q, double r) const {
    std::vector<std::size_t> found, out;
    tree_.search(std::back_inserter(found),
                 CGAL::Fuzzy_sphere<Traits>(Point(q.data(), q.data() + m), r, 0., tree_.traits()));
    for (std::size_t j : found)
      if ((pts_[j] - q).norm() <= r) out.push_back(j);
    return out;
  }

 private:
  static std::vector<Point> make_points(const Point_vector<m>& pts) {
    std::vector<Point> out;
    out.reserve(pts.size());
    for (const auto& p : pts) out.emplace_back(p.data(), p.data() + m);
    return out;
  }
  const Point_vector<m>& pts_;
  std::vector<Point> cpts_;
  Point_map map_;
  Tree tree_;
};

/// The `k` nearest neighbours of every point of a set (itself excluded), by
/// `Point_kd_tree`: `index[i*k + j]` and `distance[i*k + j]` for the j-th
/// nearest neighbour of point i, in increasing distance.
template <int m>
struct K_nearest_neighbors {
  std::size_t k = 0;
  std::vector<std::size_t> index;
  std::vector<double> distance;

  /// computes the neighbours; `k` is clamped to the number of points minus
  /// one.  The searches run on TBB's threads for `CGAL::Parallel_tag` (each
  /// point's alone: the same result).
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  void compute(const Point_vector<m>& points, std::size_t kk) {
    const std::size_t n = points.size();
    k = std::min(kk, n > 0 ? n - 1 : 0);
    index.assign(n * k, 0);
    distance.assign(n * k, 0.);
    if (k == 0) return;
    const Point_kd_tree<m> tree(points);
    parallel_for<ConcurrencyTag>(0, n, [&](std::size_t i) {
      std::vector<std::pair<double, std::size_t>> found;
      for (const auto& f : tree.nearest_with_squared_distances(points[i], k + 1))
        if (f.second != i) found.push_back({std::sqrt(f.first), f.second});
      std::sort(found.begin(), found.end());
      found.resize(std::min(found.size(), k));
      for (std::size_t j = 0; j < found.size(); ++j) {
        index[i * k + j] = found[j].second;
        distance[i * k + j] = found[j].first;
      }
      for (std::size_t j = found.size(); j < k; ++j) {  // duplicates of i itself: report distance 0
        index[i * k + j] = i;
        distance[i * k + j] = 0.;
      }
    });
  }
};
// every point's local spacing: the mean distance to the nearest neighbour
// over the point and its knn.k nearest neighbours (about the mean spacing
// everywhere on an even sampling: within 0.89 to 1.16 times it on
// 2144 points of the sphere)
template <int m>
std::vector<double> local_spacings(const K_nearest_neighbors<m>& knn);

// the factor by which a Gaussian width chosen for the mean spacing s grows
// at a point of local spacing l, given the ratio `ratio` beyond which the
// points count as sparse: 1 up to l = ratio s, l / s from l = 4 ratio s / 3
// on (the same width relative to the local spacing as elsewhere relative to
// s), linear between (continuous in l)
inline double sparse_width_factor(double l, double s, double ratio) {
  const double lo = ratio * s, hi = 4. * ratio * s / 3.;
  if (!(l > lo)) return 1.;
  if (l >= hi) return l / s;
  return 1. + (l - lo) / (hi - lo) * (hi / s - 1.);
}

template <int m>
std::vector<double> local_spacings(const K_nearest_neighbors<m>& knn) {
  const std::size_t k = knn.k, n = k > 0 ? knn.index.size() / k : 0;
  std::vector<double> spacing(n, 0.);
  for (std::size_t i = 0; i < n; ++i) {
    double s = knn.distance[i * k];
    for (std::size_t j = 0; j < k; ++j) s += knn.distance[knn.index[i * k + j] * k];
    spacing[i] = s / double(k + 1);
  }
  return spacing;
}

/// A uniform hash grid of points for fixed-radius queries; thread-safe const queries.
template <int m>
class Point_hash_grid {
 public:
  /// buckets (a copy of) `points` in cells of side `cell`.
  void build(const Point_vector<m>& points, double cell) {
    points_ = points;
    cell_ = cell;
    const std::size_t n = points.size();
    // the points sorted by cell (lexicographically by coordinates), in
    // increasing index within a cell, stored contiguously
    std::vector<std::pair<std::array<std::int64_t, m>, std::size_t>> keyed(n);
    for (std::size_t i = 0; i < n; ++i) keyed[i] = {coords(points[i]), i};
    std::sort(keyed.begin(), keyed.end());
    sorted_points_.resize(n);
    sorted_index_.resize(n);
    cells_.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first) cells_.push_back({keyed[k].first, k, k});
      ++cells_.back().end;
      sorted_points_[k] = points[keyed[k].second];
      sorted_index_[k] = keyed[k].second;
    }
    // open addressing, at most half full: the slot holds a cell's index + 1
    std::size_t capacity = 16;
    while (capacity < 2 * cells_.size()) capacity *= 2;
    mask_ = capacity - 1;
    table_.assign(capacity, 0);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      std::size_t h = hash(cells_[c].coords) & mask_;
      while (table_[h] != 0) h = (h + 1) & mask_;
      table_[h] = std::uint32_t(c + 1);
    }
  }
  /// returns the cell side.
  double cell() const { return cell_; }
  /// returns the points.
  const Point_vector<m>& points() const { return points_; }
  /// calls `f(index, squared_distance)` for every point within `radius` of `x`.
  template <class F>
  void for_each_in_ball(const Vector<m>& x, double radius, const F& f) const {
    if (cells_.empty()) return;
    // the cells that meet the ball's bounding box, in lexicographic order
    // (axis 0 fastest: the order of the points given to f, on which sums
    // over them depend, is that of the cells, then of the indices)
    // (with a margin against rounding at the box's faces)
    std::array<std::int64_t, m> lo, hi, q;
    const double box = radius * (1. + 1e-9) + 1e-12 * cell_;
    for (int i = 0; i < m; ++i) {
      lo[i] = std::int64_t(std::floor((x[i] - box) / cell_));
      hi[i] = std::int64_t(std::floor((x[i] + box) / cell_));
    }
    q = lo;
    const double r2 = radius * radius;
    for (;;) {
      for (std::size_t h = hash(q) & mask_; table_[h] != 0; h = (h + 1) & mask_) {
        const Cell& c = cells_[table_[h] - 1];
        if (c.coords != q) continue;
        for (std::size_t k = c.begin; k < c.end; ++k) {
          const double d2 = (sorted_points_[k] - x).squaredNorm();
          if (d2 <= r2) f(sorted_index_[k], d2);
        }
        break;
      }
      int i = 0;
      for (; i < m; ++i) {
        if (++q[i] <= hi[i]) break;
        q[i] = lo[i];
      }
      if (i == m) return;
    }
  }

 private:
  std::array<std::int64_t, m> coords(const Vector<m>& x) const {
    std::array<std::int64_t, m> c;
    for (int i = 0; i < m; ++i) c[i] = std::int64_t(std::floor(x[i] / cell_));
    return c;
  }
  // The cells are keyed by their coordinates, compared in full: two cells
  // whose hashes collide keep lists of their own (with a hash as the key, a
  // query that visited both would report their points twice).
  static std::size_t hash(const std::array<std::int64_t, m>& c) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int i = 0; i < m; ++i) {
      h ^= std::uint64_t(c[i]) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 33;
    }
    return std::size_t(h);
  }
  struct Cell {
    std::array<std::int64_t, m> coords;
    std::size_t begin, end;  // its points in sorted_points_
  };
  Point_vector<m> points_;
  double cell_ = 1.;
  Point_vector<m> sorted_points_;
  std::vector<std::size_t> sorted_index_;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> table_;
  std::size_t mask_ = 0;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_SEARCH_H
