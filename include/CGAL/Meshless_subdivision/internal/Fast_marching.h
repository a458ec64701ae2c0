// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Fast marching restricted to the vertices of a sparse band grid (paper
// Sec. 4 and 6.2: Memoli and Sapiro's distance maps in the offset band of a
// point cloud, and the discrete geodesic Voronoi diagram by multi-source
// propagation).

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// returns the upwind solution T of sum_i c_i max(T - a_i, 0)^2 = h2 for
/// the per-axis values `a[0..n)` and coefficients `c[0..n)` (sorted in place
/// by a): the largest values are dropped while the solution is not above
/// them.  c_i = 1 and a_i the smaller finalised neighbour value is the
/// first-order Godunov scheme; c_i = 9/4 and a_i = (4 T_1 - T_2) / 3 is the
/// second-order one-sided difference (3T - 4T_1 + T_2) / (2 dx) of an axis
/// whose two upwind neighbours are finalised.
template <int m>
inline double godunov_update(double* a, double* c, const double* key, int n, double h2) {
  int order[m];
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = 1; i < n; ++i)  // insertion sort by the first-order neighbour value: n <= m
    for (int j = i; j > 0 && key[order[j]] < key[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
  double sc = 0., s = 0., q = 0., t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    sc += c[i];
    s += c[i] * a[i];
    q += c[i] * a[i] * a[i];
    const double disc = s * s - sc * (q - h2);
    if (disc < 0.) break;  // keep the solution with fewer axes
    t = (s + std::sqrt(disc)) / sc;
    if (k + 1 == n || t <= key[order[k + 1]]) break;
  }
  return t;
}

/// Fast marching on the band vertices of a `Sparse_band_grid`: Godunov
/// upwind updates from finalised neighbours only (second order along the
/// axes with two finalised upwind neighbours, else first order), a 4-ary
/// min-heap with lazy deletion (a vertex is pushed again when its value
/// decreases; stale entries are skipped when popped; an indexed heap with
/// decrease-key would cost a 4-byte position per slot and a random write per
/// swap).
///
/// Sources need not be grid vertices: every band vertex within
/// `source_radius` of a source gets its exact Euclidean distance to the
/// source (the nearest source when several) and is frozen; the march starts
/// from these values.  A radius of about 2 dx makes the first-order error of
/// the point source's strongly curved front small (the front is already
/// nearly flat at the scale of the grid when the march takes over).
///
/// The workspace (distance, state and label per slot) is allocated once per
/// object and reset in time proportional to the vertices touched, so that
/// many small local maps cost only their own size.
template <int m>
class Fast_marching {
 public:
  typedef Sparse_band_grid<m> Grid;
  static constexpr std::uint32_t invalid = Grid::invalid;

  /// creates a solver for `grid`; `with_labels` keeps the label of the
  /// source that reached every vertex (the Voronoi mode); `second_order`
  /// uses the second-order one-sided difference along the axes whose two
  /// upwind neighbours are finalised.
  explicit Fast_marching(const Grid& grid, bool with_labels = false, bool second_order = true)
      : grid_(&grid), with_labels_(with_labels), second_order_(second_order) {
    value_.assign(grid.number_of_allocated_slots(), std::numeric_limits<double>::infinity());
    known_.assign(grid.number_of_allocated_slots(), std::numeric_limits<double>::infinity());
    state_.assign(grid.number_of_allocated_slots(), far);
    if (with_labels_) label_.assign(grid.number_of_allocated_slots(), invalid);
  }

  /// runs the march from the sources `sources` (a source's label is its
  /// index) and stops once the smallest tentative value exceeds
  /// `max_distance`.  Returns the number of sources without any band vertex
  /// within `source_radius` (which then do not take part); `missing`
  /// receives their indices if given.
  std::size_t run(const Point_vector<m>& sources, double source_radius,
                  double max_distance = std::numeric_limits<double>::infinity(),
                  std::vector<std::size_t>* missing = nullptr) {
    clear();
    std::size_t lost = 0;
    for (std::size_t s = 0; s < sources.size(); ++s) {
      bool any = false;
      grid_->for_each_band_vertex_in_ball(sources[s], source_radius, [&](std::uint32_t v, double d2) {
        any = true;
        const double d = std::sqrt(d2);
        if (state_[v] == far) touched_.push_back(v);
        if (d < value_[v]) {
          value_[v] = d;
          state_[v] = frozen;
          if (with_labels_) label_[v] = std::uint32_t(s);
        }
      });
      if (!any) {
        ++lost;
        if (missing) missing->push_back(s);
      }
    }
    for (std::uint32_t v : touched_) heap_.push({value_[v], v});
    march(max_distance);
    return lost;
  }

  /// returns the value at slot `v` (infinity when not finalised).
  double value(std::uint32_t v) const {
    return state_[v] == finalised ? value_[v] : std::numeric_limits<double>::infinity();
  }
  /// returns whether slot `v` was finalised by the last run.
  bool is_finalised(std::uint32_t v) const { return state_[v] == finalised; }
  /// returns the label of slot `v` (the index of the source whose front reached it).
  std::uint32_t label(std::uint32_t v) const { return label_[v]; }
  /// returns the vertices finalised by the last run, in the order of finalisation.
  const std::vector<std::uint32_t>& finalised_vertices() const { return accepted_; }
  /// returns the grid.
  const Grid& grid() const { return *grid_; }

 private:
  enum : std::uint8_t { far = 0, trial = 1, frozen = 2, finalised = 3 };
  struct Entry {
    double key;
    std::uint32_t id;
    bool operator<(const Entry& o) const { return key < o.key || (key == o.key && id < o.id); }
  };
  // a 4-ary min-heap (shallower than a binary heap: fewer cache misses per pop)
  struct Heap {
    std::vector<Entry> e;
    bool empty() const { return e.empty(); }
    void clear() { e.clear(); }
    void push(const Entry& x) {
      std::size_t i = e.size();
      e.push_back(x);
      while (i > 0) {
        const std::size_t p = (i - 1) >> 2;
        if (!(x < e[p])) break;
        e[i] = e[p];
        i = p;
      }
      e[i] = x;
    }
    Entry pop() {
      const Entry top = e[0];
      const Entry x = e.back();
      e.pop_back();
      const std::size_t n = e.size();
      if (n == 0) return top;
      std::size_t i = 0;
      for (;;) {
        const std::size_t c = 4 * i + 1;
        if (c >= n) break;
        std::size_t b = c;
        const std::size_t end = std::min(c + 4, n);
        for (std::size_t j = c + 1; j < end; ++j)
          if (e[j] < e[b]) b = j;
        if (!(e[b] < x)) break;
        e[i] = e[b];
        i = b;
      }
      e[i] = x;
      return top;
    }
  };

  void clear() {
    for (std::uint32_t v : touched_) {
      value_[v] = std::numeric_limits<double>::infinity();
      known_[v] = std::numeric_limits<double>::infinity();
      state_[v] = far;
      if (with_labels_) label_[v] = invalid;
    }
    touched_.clear();
    accepted_.clear();
    heap_.clear();
  }

  void march(double max_distance) {
    const Grid& g = *grid_;
    const double h2 = g.spacing() * g.spacing();
    while (!heap_.empty()) {
      const Entry top = heap_.pop();
      const std::uint32_t v = top.id;
      if (state_[v] == finalised || top.key != value_[v]) continue;  // stale
      if (top.key > max_distance) break;
      state_[v] = finalised;
      known_[v] = top.key;
      accepted_.push_back(v);
      for (int axis = 0; axis < m; ++axis)
        for (int dir = -1; dir <= 1; dir += 2) {
          const std::uint32_t u = g.neighbor(v, axis, dir);
          if (state_[u] >= frozen || !g.in_band(u)) continue;
          update(u, h2);
        }
    }
  }

  void update(std::uint32_t u, double h2) {
    const Grid& g = *grid_;
    double a[m], c[m], key[m];
    int n = 0;
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t best_v = invalid;
    for (int axis = 0; axis < m; ++axis) {
      const std::uint32_t w0 = g.neighbor(u, axis, -1), w1 = g.neighbor(u, axis, +1);
      const double t0 = known_[w0], t1 = known_[w1];  // infinity unless finalised (and on the ghost block)
      const bool first = t0 <= t1;
      const double am = first ? t0 : t1;
      if (!(am < std::numeric_limits<double>::infinity())) continue;
      const std::uint32_t wm = first ? w0 : w1;
      if (am < best) {
        best = am;
        best_v = wm;
      }
      key[n] = am;
      a[n] = am;
      c[n] = 1.;
      if (second_order_) {
        const double t2 = known_[g.neighbor(wm, axis, first ? -1 : +1)];
        if (t2 <= am) {
          a[n] = (4. * am - t2) / 3.;
          c[n] = 9. / 4.;
        }
      }
      ++n;
    }
    double t = godunov_update<m>(a, c, key, n, h2);
    if (second_order_ && !(t >= best)) {  // the second-order terms failed: first order
      for (int i = 0; i < n; ++i) {
        a[i] = key[i];
        c[i] = 1.;
      }
      t = godunov_update<m>(a, c, key, n, h2);
    }
    if (t < value_[u]) {
      if (state_[u] == far) touched_.push_back(u);
      value_[u] = t;
      state_[u] = trial;
      if (with_labels_) label_[u] = label_[best_v];  // the front that arrived first
      heap_.push({t, u});
    }
  }

  const Grid* grid_;
  bool with_labels_;
  bool second_order_;
  std::vector<double> value_;
  std::vector<double> known_;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint32_t> label_;
  std::vector<std::uint32_t> touched_;
  std::vector<std::uint32_t> accepted_;
  Heap heap_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H
