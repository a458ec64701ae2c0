// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Fast marching restricted to the vertices of a sparse band grid (paper
// Sec. 4 and 6.2: Memoli and Sapiro's distance maps in the offset band of a
// point cloud, and the discrete geodesic Voronoi diagram by multi-source
// propagation).

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Marching_queue.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// Fast marching on the band vertices of a `Sparse_band_grid`: Godunov
/// upwind updates from finalised neighbours only (second order along the
/// axes with two finalised upwind neighbours, else first order), a
/// priority queue with lazy deletion (a vertex is pushed again when its
/// value decreases, unless its pending entry's bucket, not yet reached, is
/// the new value's too: that entry is rekeyed when its bucket is loaded;
/// the older entries pop after the vertex and are skipped;
/// an indexed heap with decrease-key would cost a 4-byte position per slot
/// and a random write per swap).  The queue (`Monotone_bucket_queue`, with
/// buckets of dx / 16) orders by (value, slot) exactly as a heap would: the
/// finalisation order, hence the result, does not depend on its layout.
/// A vertex updated for the first time has exactly one finalised
/// neighbour, the vertex just finalised: its one-axis value is computed
/// from that neighbour and the one behind it, without the 2m-neighbour
/// lookup of the general update (the same operations, the same value; about
/// 40% of the updates).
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
/// many small local maps cost only their own size.  Tentative values beyond
/// `max_distance` are not stored (they could never be finalised).
///
/// The incremental mode (`add_source()`, for farthest point sampling) adds
/// one source at a time to the current field without clearing it: the new
/// source's front marches only where it lowers the current value, so it
/// stops by itself at the boundary of the new source's Voronoi cell, and
/// costs the size of that cell times the logarithm of its front.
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
    const std::size_t n = grid.number_of_allocated_slots();
    value_.assign(n, std::numeric_limits<float>::infinity());
    known_.assign(n, std::numeric_limits<float>::infinity());
    state_.resize(n);
    for (std::size_t v = 0; v < n; ++v) state_[v] = grid.in_band(std::uint32_t(v)) ? far : outside;
    if (with_labels_) label_.assign(n, invalid);
    block_mark_.assign(grid.number_of_blocks() + 1, 0);
    heap_.set_width(grid.spacing() / 16.);
    heap_.rekey_from(value_.data());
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
        if (state_[v] == outside) return;  // (a block closed by close_blocks())
        any = true;
        const float d = float(std::sqrt(d2));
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
    // the frozen vertices, sorted, are merged with the heap of the trial
    // ones (in the Voronoi mode they are a quarter of the band: a heap that
    // held them all would be that much larger)
    frozen_.clear();
    for (std::uint32_t v : touched_) frozen_.push_back({value_[v], v});
    std::sort(frozen_.begin(), frozen_.end());
    march<false>(max_distance);
    return lost;
  }

  /// closes the blocks `blocks` to the marches (`closed`: their vertices are
  /// neither sources nor updated, as if outside the band) or opens them
  /// again; between marches only, after `reset()`.
  void close_blocks(const std::vector<std::uint32_t>& blocks, bool closed) {
    constexpr std::uint32_t size = Grid::block_size;
    for (std::uint32_t b : blocks)
      for (std::uint32_t v = b * size; v < (b + 1) * size; ++v)
        state_[v] = closed || !grid_->in_band(v) ? outside : far;
  }

  /// forgets every source (the state of a new object), in time proportional
  /// to the vertices touched.
  void reset() {
    clear();
    frozen_.clear();
  }

  /// adds the source `source` of label `label` to the current field (the
  /// field of the sources given since the construction, the last `reset()`
  /// or the last `run()`, whose march must have gone to the end, i.e. without
  /// a finite `max_distance`), without clearing it: the band vertices within
  /// `source_radius` of `source` whose value exceeds their exact Euclidean
  /// distance to it take that distance and are frozen, and the march from
  /// them computes the distance to the new source alone (Godunov updates
  /// from the neighbours finalised by this march only) and keeps it only
  /// where it lowers the current value (a vertex frozen by an earlier source
  /// changes only by a closer source's exact value, as in `run()`).  The
  /// front therefore stops by itself at the boundary of the new Voronoi
  /// cell; `finalised_vertices()` then gives exactly the vertices whose
  /// value (and label) changed, in the order of finalisation, and `value()`,
  /// `label()`, `is_finalised()` describe the whole field.  Returns the
  /// number of band vertices within `source_radius` (0: the source is off
  /// the band and changes nothing).
  ///
  /// On a fresh object the result equals `run()` with the one source.  With
  /// several sources the field is, at every vertex, the smallest of the
  /// sources' own distances (up to the cell boundaries, where a vertex
  /// upwind of the new source's front but left to an older source is not
  /// used, which errs on the large side); `run()` with all of them differs
  /// only near the Voronoi boundaries, where its Godunov updates mix two
  /// fronts and come out smaller, by up to about 0.3 dx.
  std::size_t add_source(const Vector<m>& source, double source_radius, std::uint32_t label) {
    // the vertices of the previous march stay finalised, but may be lowered
    for (std::uint32_t v : accepted_) state_[v] = settled;
    for (const Entry& e : frozen_)
      if (state_[e.id()] == settled) state_[e.id()] = settled_source;
    accepted_.clear();
    heap_.clear();
    frozen_.clear();
    std::size_t within = 0;
    grid_->for_each_band_vertex_in_ball(source, source_radius, [&](std::uint32_t v, double d2) {
      ++within;
      const float d = float(std::sqrt(d2));
      if (!(d < value_[v])) return;
      if (state_[v] == far) touched_.push_back(v);
      value_[v] = d;
      state_[v] = frozen;
      if (with_labels_) label_[v] = label;
      frozen_.push_back({d, v});
    });
    std::sort(frozen_.begin(), frozen_.end());
    march<true>(std::numeric_limits<double>::infinity());
    return within;
  }

  /// returns the value at slot `v` (infinity when not finalised).
  double value(std::uint32_t v) const { return known_[v]; }
  /// returns whether slot `v` was finalised by the last run (or, in the
  /// incremental mode, by any march since the last `reset()` or `run()`).
  bool is_finalised(std::uint32_t v) const { return state_[v] == finalised || state_[v] >= settled; }
  /// returns the label of slot `v` (the index of the source whose front reached it).
  std::uint32_t label(std::uint32_t v) const { return label_[v]; }
  /// returns the vertices finalised by the last run (or the last
  /// `add_source()`: the vertices it changed), in the order of finalisation.
  const std::vector<std::uint32_t>& finalised_vertices() const { return accepted_; }
  /// returns the blocks that hold a vertex finalised by the last run, in
  /// increasing order.
  const std::vector<std::uint32_t>& finalised_blocks() {
    blocks_.clear();
    for (std::uint32_t v : accepted_) {
      const std::uint32_t b = v >> (2 * m);
      if (!block_mark_[b]) {
        block_mark_[b] = 1;
        blocks_.push_back(b);
      }
    }
    for (std::uint32_t b : blocks_) block_mark_[b] = 0;
    std::sort(blocks_.begin(), blocks_.end());
    return blocks_;
  }
  /// returns the grid.
  const Grid& grid() const { return *grid_; }

  /// turns the one-axis shortcut of a vertex's first update on (the
  /// default) or off (every update then looks up all 2m neighbours): the
  /// values, labels and order are the same either way (the tests check it).
  void set_first_update_shortcut(bool on) { first_update_shortcut_ = on; }

  /// reports the marches' progress to `progress` (the fraction of `expected`
  /// vertices finalised, every 65536 vertices); an inactive one: none.
  void set_progress(const Stage_progress& progress, std::size_t expected) {
    progress_ = progress;
    progress_expected_ = std::max<std::size_t>(1, expected);
  }

  /// returns the bytes of the workspace per slot.
  double bytes_per_slot() const { return 4. + 4. + 1. + (with_labels_ ? 4. : 0.); }

 private:
  // `outside`: not a band vertex (never updated); `settled`: finalised by
  // an earlier march of the incremental mode (a later one may lower it);
  // `settled_source`: the same for a vertex frozen by an earlier source
  enum : std::uint8_t { far = 0, trial = 1, frozen = 2, finalised = 3, outside = 4, settled = 5, settled_source = 6 };
  typedef Marching_entry Entry;

  void clear() {
    for (std::uint32_t v : touched_) {
      value_[v] = std::numeric_limits<float>::infinity();
      known_[v] = std::numeric_limits<float>::infinity();
      state_[v] = far;
      if (with_labels_) label_[v] = invalid;
    }
    touched_.clear();
    accepted_.clear();
    heap_.clear();
  }

  // Incremental: the vertices settled by an earlier march are updated too
  // (update() keeps only the values it lowers).
  template <bool Incremental>
  void march(double max_distance) {
    const Grid& g = *grid_;
    const double h = g.spacing(), h2 = h * h;
    std::uint32_t nb[2 * m];
    std::size_t next_frozen = 0;
    for (;;) {
      Entry top;
      if (next_frozen < frozen_.size() && (heap_.empty() || frozen_[next_frozen] < heap_.top()))
        top = frozen_[next_frozen++];
      else if (!heap_.empty())
        top = heap_.pop();
      else
        break;
      const std::uint32_t v = top.id();
      // stale: the vertex was finalised by a smaller entry (its value only
      // decreases, and the smallest entry pops first)
      if (state_[v] == finalised) continue;
      const double key = top.key();
      if (key > max_distance) break;  // (only frozen sources: updates beyond are not pushed)
      state_[v] = finalised;
      known_[v] = key;
      accepted_.push_back(v);
      if ((accepted_.size() & 0xFFFFu) == 0 && progress_.active())
        progress_(double(accepted_.size()) / double(progress_expected_));
      g.neighbors(v, nb);
      for (int k = 0; k < 2 * m; ++k) {
        const std::uint32_t u = nb[k];
        const std::uint8_t su = state_[u];
        if (su == far && first_update_shortcut_)
          first_update<Incremental>(u, v, key, nb[k ^ 1], h, max_distance);
        else if (su < frozen || (Incremental && su == settled))
          update<Incremental>(u, h, h2, max_distance);
      }
    }
  }

  // the finalised value at w for an update (infinity unless finalised;
  // incremental: unless finalised by the current march)
  template <bool Incremental>
  double known(std::uint32_t w) const {
    if (Incremental && state_[w] != finalised) return std::numeric_limits<double>::infinity();
    return known_[w];
  }

  typedef Godunov_axis Axis;

  // update() of a vertex u that no march step has updated yet (`far`): its
  // only finalised neighbour is v, of value `key`, just finalised (any
  // other would have updated u when it was finalised; a vertex updated
  // beyond `max_distance` leaves `far` too), and the vertex after v on the
  // same axis is `w2` (the upwind one of a second-order difference).  The
  // one-axis solution of update(), by the same operations: the same value,
  // without the neighbours' lookups.
  template <bool Incremental>
  void first_update(std::uint32_t u, std::uint32_t v, double key, std::uint32_t w2, double h, double max_distance) {
    double t = key + (0. + h);
    if (second_order_) {
      const double t2 = known<Incremental>(w2);
      if (t2 <= key) {
        const double a = (4. * key - t2) * one_third;
        const double t_second = key + ((a - key) + h * two_thirds);
        if (t_second >= key) t = t_second;  // (else the first-order value, as in update())
      }
    }
    touched_.push_back(u);
    state_[u] = trial;
    if (!(t <= max_distance)) return;
    const float tf = float(t);
    value_[u] = tf;
    if (with_labels_) label_[u] = label_[v];
    heap_.push(Entry(tf, u));
  }

  // Incremental: only the vertices finalised by this march (the new
  // source's front) are upwind neighbours: the update is the new source's
  // own distance, not a mix of its front with the older ones (which, where
  // fronts meet, solves for a front between them and comes out too small,
  // by up to (1 - 1/sqrt 2) dx at a vertex where two axes bring two fronts).
  template <bool Incremental>
  void update(std::uint32_t u, double h, double h2, double max_distance) {
    const Grid& g = *grid_;
    std::uint32_t nb[2 * m];
    g.neighbors(u, nb);
    Axis ax[m];
    int n = 0;
    bool second = false;
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t best_v = invalid;
    for (int axis = 0; axis < m; ++axis) {
      const std::uint32_t w0 = nb[2 * axis], w1 = nb[2 * axis + 1];
      // infinity unless finalised (and on the ghost block)
      const double t0 = known<Incremental>(w0), t1 = known<Incremental>(w1);
      const bool first = t0 <= t1;
      const double am = first ? t0 : t1;
      if (!(am < std::numeric_limits<double>::infinity())) continue;
      if (am < best) {
        best = am;
        best_v = first ? w0 : w1;
      }
      Axis x{am, am, 1.};
      if (second_order_) {
        const double t2 = known<Incremental>(g.second_neighbor(u, axis, first ? -1 : +1));
        if (t2 <= am) {
          x.a = (4. * am - t2) * one_third;
          x.c = 9. / 4.;
          second = true;
        }
      }
      int j = n++;  // stable insertion by key: equal keys keep the axis order
      for (; j > 0 && am < ax[j - 1].key; --j) ax[j] = ax[j - 1];
      ax[j] = x;
    }
    double t = godunov_update_sorted(ax, n, h2, h, false);
    // the second-order terms failed: first order (the same when none was used)
    if (second && !(t >= best)) t = godunov_update_sorted(ax, n, h2, h, true);
    // stored in single precision (the heap key too, so that the two agree)
    const float tf = float(t);
    if (tf < value_[u] && t <= max_distance) {
      const std::uint8_t su = state_[u];
      if (su == far) touched_.push_back(u);
      // a trial vertex has an entry of its value (or one that will be
      // rekeyed to it): when that entry's bucket, not loaded yet, is the new
      // value's too, it is rekeyed to the new value when loaded
      const bool held = su == trial && heap_.holds(value_[u], tf);
      value_[u] = tf;
      state_[u] = trial;
      if (with_labels_) label_[u] = label_[best_v];  // the front that arrived first
      if (!held) heap_.push(Entry(tf, u));
    }
  }

  const Grid* grid_;
  bool with_labels_;
  bool second_order_;
  bool first_update_shortcut_ = true;
  Stage_progress progress_;
  std::size_t progress_expected_ = 1;
  // Single precision: the values are distances of at most a few thousand dx,
  // stored to 6e-8 of their size, far below the error of the scheme, and
  // the workspaces (one per thread) take 8 bytes a slot less.
  std::vector<float> value_;
  std::vector<float> known_;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint32_t> label_;
  std::vector<std::uint32_t> touched_;
  std::vector<std::uint32_t> accepted_;
  std::vector<std::uint8_t> block_mark_;
  std::vector<std::uint32_t> blocks_;
  std::vector<Entry> frozen_;
  Monotone_bucket_queue heap_;
};

/// The contacts of a discrete geodesic Voronoi diagram: per pair of labels,
/// the key (min << 32 | max) and the number of band edges across which the
/// two meet, sorted by key.
typedef std::vector<std::pair<std::uint64_t, std::size_t>> Label_contacts;

/// appends to `keys` the key of every band edge from a finalised vertex of
/// the slots [begin, end) of `fm`'s last march, in the + direction of each
/// axis, to a finalised vertex of another label; the labels are taken
/// through `label_of` (`fm`'s label to the label counted).
template <int m, class LabelOf>
void append_contact_keys(const Fast_marching<m>& fm, std::size_t begin, std::size_t end, const LabelOf& label_of,
                         std::vector<std::uint64_t>& keys) {
  const Sparse_band_grid<m>& grid = fm.grid();
  for (std::size_t s = begin; s < end; ++s) {
    const std::uint32_t v = std::uint32_t(s);
    if (!grid.in_band(v) || !fm.is_finalised(v)) continue;
    const std::uint32_t lv = label_of(fm.label(v));
    for (int a = 0; a < m; ++a) {
      const std::uint32_t u = grid.neighbor(v, a, +1);
      if (u == Sparse_band_grid<m>::invalid || !grid.in_band(u) || !fm.is_finalised(u)) continue;
      const std::uint32_t lu = label_of(fm.label(u));
      if (lu != lv) keys.push_back((std::uint64_t(std::min(lu, lv)) << 32) | std::max(lu, lv));
    }
  }
}

/// sorts `keys` and appends each distinct key with its count to `out`.
inline void count_contact_keys(std::vector<std::uint64_t>& keys, Label_contacts& out) {
  std::sort(keys.begin(), keys.end());
  for (std::size_t a = 0; a < keys.size();) {
    std::size_t b = a;
    while (b < keys.size() && keys[b] == keys[a]) ++b;
    out.push_back({keys[a], b - a});
    a = b;
  }
}

/// merges contacts counted in parts: the counts of a pair summed, sorted by key.
inline Label_contacts merge_contacts(const std::vector<Label_contacts>& partial) {
  Label_contacts all;
  std::size_t total = 0;
  for (const Label_contacts& p : partial) total += p.size();
  all.reserve(total);
  for (const Label_contacts& p : partial) all.insert(all.end(), p.begin(), p.end());
  std::sort(all.begin(), all.end());
  Label_contacts contacts;
  for (std::size_t a = 0; a < all.size();) {
    std::size_t b = a, sum = 0;
    for (; b < all.size() && all[b].first == all[a].first; ++b) sum += all[b].second;
    contacts.push_back({all[a].first, sum});
    a = b;
  }
  return contacts;
}

/// returns the pairs of labels of `fm`'s last march that meet across a band
/// edge, each as the key (min << 32 | max) and the number of band edges
/// across which they meet (a measure of the area of their common Voronoi
/// face), sorted by key: the contacts of the discrete geodesic Voronoi
/// diagram (paper Sec. 6.2.2).  The slots are scanned in chunks of 16
/// blocks, on TBB's threads for `CGAL::Parallel_tag`, each chunk's contacts
/// counted on their own, then merged: the same contacts for any chunks and
/// threads.
template <int m, class ConcurrencyTag = CGAL::Sequential_tag>
Label_contacts label_contacts(const Fast_marching<m>& fm) {
  const std::size_t slots = fm.grid().number_of_slots();
  const std::size_t chunk = 16 * std::size_t(Sparse_band_grid<m>::block_size);
  const std::size_t chunks = (slots + chunk - 1) / chunk;
  std::vector<Label_contacts> partial(chunks);
  parallel_for<ConcurrencyTag>(0, chunks, [&](std::size_t c) {
    std::vector<std::uint64_t> keys;
    append_contact_keys(fm, c * chunk, std::min(slots, (c + 1) * chunk), [](std::uint32_t l) { return l; }, keys);
    count_contact_keys(keys, partial[c]);
  });
  return merge_contacts(partial);
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H
