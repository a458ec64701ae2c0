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
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

// 1/3 and 2/3 rounded to the nearest double, as literals: CGAL code is
// compiled with -frounding-math, under which 1. / 3. is a division at run time.
constexpr double one_third = 0x1.5555555555555p-2, two_thirds = 0x1.5555555555555p-1;

// An axis of an upwind update: `key` the smaller finalised neighbour value
// (the first-order term), `a` and `c` the term and coefficient of the
// update (a = key and c = 1 at first order).
struct Godunov_axis {
  double key, a, c;
};

/// returns the upwind solution T of sum_i c_i max(T - a_i, 0)^2 = h2 on the
/// `n` axes `ax`, sorted by key (h = sqrt(h2)): the axes of the largest keys
/// are dropped while the solution is not above them.  c_i = 1 and a_i = key_i,
/// the smaller finalised neighbour value, is the first-order Godunov scheme
/// (`first_order` uses it on every axis); c_i = 9/4 and a_i = (4 T_1 - T_2) / 3
/// is the second-order one-sided difference (3T - 4T_1 + T_2) / (2 dx) of an
/// axis whose two upwind neighbours are finalised.  Solved for T - a_0 (a_0
/// the smallest key: the terms are of the size of dx rather than of the
/// distance, so that nothing cancels); with one axis T = a + h / sqrt(c)
/// (h or 2h/3); whether the solution stays below the next axis' key is
/// decided on squares, so that only the final T takes a square root and a
/// division (the tests compare it with the textbook form, which adds the
/// axes one by one and takes a root each time).
inline double godunov_update_sorted(const Godunov_axis* ax, int n, double h2, double h, bool first_order) {
  const double a0 = ax[0].key;
  const double c0 = first_order ? 1. : ax[0].c;
  const double b0 = first_order ? 0. : ax[0].a - a0;
  const double tau = b0 + (c0 == 1. ? h : h * two_thirds);  // one axis
  if (n == 1 || tau <= ax[1].key - a0) return a0 + tau;
  double sc = c0, s = c0 * b0, q = c0 * b0 * b0;
  int k = 1;
  for (; k < n; ++k) {
    const double ck = first_order ? 1. : ax[k].c, bk = (first_order ? ax[k].key : ax[k].a) - a0;
    const double sc1 = sc + ck, s1 = s + ck * bk, q1 = q + ck * bk * bk;
    const double disc = s1 * s1 - sc1 * (q1 - h2);
    if (disc < 0.) break;  // keep the solution with fewer axes
    sc = sc1;
    s = s1;
    q = q1;
    if (k + 1 < n) {
      // is tau = (s + sqrt(disc)) / sc above key_{k+1} - a_0?  Then add that axis.
      const double r = sc * (ax[k + 1].key - a0) - s;
      if (r < 0. || disc > r * r) continue;
    }
    return a0 + (s + std::sqrt(disc)) / sc;
  }
  // disc < 0 with k + 1 axes: the solution with the first k
  if (k == 1) return a0 + tau;
  return a0 + (s + std::sqrt(s * s - sc * (q - h2))) / sc;
}

// An entry of the march's queue: the bits of the value (a non-negative float, whose bits
// order as the values do) above the slot, so that one comparison of
// 64-bit integers orders by (value, slot), and 8 bytes an entry.
struct Marching_entry {
  std::uint64_t bits;
  Marching_entry() = default;
  Marching_entry(float key, std::uint32_t id) {
    std::uint32_t k;
    std::memcpy(&k, &key, sizeof k);
    bits = (std::uint64_t(k) << 32) | id;
  }
  float key() const {
    const std::uint32_t k = std::uint32_t(bits >> 32);
    float f;
    std::memcpy(&f, &k, sizeof f);
    return f;
  }
  std::uint32_t id() const { return std::uint32_t(bits); }
  /// the order of (value, slot)
  friend bool operator<(const Marching_entry& a, const Marching_entry& b) { return a.bits < b.bits; }
};

// a 4-ary min-heap (shallower than a binary heap: fewer cache misses per
// pop), stored so that the 4 children of a node share one cache line
class Quaternary_heap {
 public:
  Quaternary_heap() = default;
  Quaternary_heap(const Quaternary_heap&) = delete;
  Quaternary_heap& operator=(const Quaternary_heap&) = delete;
  ~Quaternary_heap() { std::free(buf_); }
  bool empty() const { return n_ == 0; }
  const Marching_entry& top() const { return buf_[pad]; }
  void clear() { n_ = 0; }
  void push(const Marching_entry& x) {
    if (n_ + pad >= cap_) grow(2 * cap_ + 64);
    sift_up(n_++, x);
  }
  // moves x up from the hole at i to its place (the root at e[0]; the
  // children of i at e[4i+1..4i+4])
  void sift_up(std::size_t i, const Marching_entry& x) {
    Marching_entry* e = buf_ + pad;
    while (i > 0) {
      const std::size_t p = (i - 1) >> 2;
      if (!(x < e[p])) break;
      e[i] = e[p];
      i = p;
    }
    e[i] = x;
  }
  Marching_entry pop() {
    // bottom-up: move the hole to a leaf along the smallest children (no
    // comparison with the last entry on the way down), then sift the
    // last entry up from there (it rarely moves: it came from the bottom)
    Marching_entry* e = buf_ + pad;
    const Marching_entry top = e[0];
    const std::size_t n = --n_;
    if (n == 0) return top;
    const Marching_entry x = e[n];
    std::size_t i = 0;
    for (;;) {
      const std::size_t c = 4 * i + 1;
      if (c + 3 < n) {  // four children
        const std::size_t b01 = e[c + 1] < e[c] ? c + 1 : c;
        const std::size_t b23 = e[c + 3] < e[c + 2] ? c + 3 : c + 2;
        const std::size_t b = e[b23] < e[b01] ? b23 : b01;
        e[i] = e[b];
        i = b;
        continue;
      }
      if (c < n) {
        std::size_t b = c;
        for (std::size_t j = c + 1; j < n; ++j)
          if (e[j] < e[b]) b = j;
        e[i] = e[b];
        i = b;
      }
      break;
    }
    sift_up(i, x);
    return top;
  }

 private:
  // e[1..4] at buf_[4..7]: with buf_ on a 64-byte boundary and 8-byte
  // entries, every group of 4 children fills half a cache line
  static constexpr std::size_t pad = 3;
  void grow(std::size_t cap) {
    cap = (cap + 7) & ~std::size_t(7);  // whole cache lines
    Marching_entry* b = static_cast<Marching_entry*>(std::aligned_alloc(64, cap * sizeof(Marching_entry)));
    if (!b) throw std::bad_alloc();
    if (buf_) std::copy(buf_, buf_ + pad + n_, b);
    std::free(buf_);
    buf_ = b;
    cap_ = cap;
  }
  Marching_entry* buf_ = nullptr;
  std::size_t n_ = 0, cap_ = 0;
};
static_assert(sizeof(Marching_entry) == 8, "8-byte heap entries");

/// The priority queue of the march: the entries in the order of (value,
/// slot), exactly as a heap would give them, for a monotone use (an entry
/// pushed is never smaller than the last one popped, as in fast marching,
/// whose tentative values are never below the value just finalised; an
/// entry pushed below it is still returned next).  The values are cut into
/// buckets of width `w`: the entries of later buckets are only appended to
/// their bucket's array; the current bucket is sorted once when the march
/// reaches it, and the few entries pushed into it meanwhile go to a small
/// heap.  The bucket of a value, floor(value / w), does not decrease with
/// the value, so the buckets taken in turn give the global order.  A ring
/// of `ring` buckets holds the values within `ring` w of the current one
/// (the front of a march spans about dx); farther entries wait in an
/// overflow array, placed each time the ring turns (when only they are
/// left, the ring jumps to the smallest of them).
///
/// With w = dx / 16 a bucket holds a few hundred entries of a front of
/// thousands: pushing is an append, and sorting a small contiguous array
/// costs less than sifting every entry through a heap of the whole front.
///
/// With `rekey_from()`, the entries of a bucket take their slot's current
/// value when the bucket is loaded: a value lowered within the bucket of
/// its slot's pending entry then needs no entry of its own (`holds()`;
/// 22-30% of the pushes of the benchmark's marches).  The entries left
/// behind by values lowered to an earlier bucket are stale and skipped by
/// the march as before (rekeyed, they sort first in their bucket).
class Monotone_bucket_queue {
 public:
  typedef Marching_entry Entry;
  /// creates an empty queue with buckets of width `width`.
  explicit Monotone_bucket_queue(double width = 1.) : inv_width_(1. / width) {}
  Monotone_bucket_queue(const Monotone_bucket_queue&) = delete;
  Monotone_bucket_queue& operator=(const Monotone_bucket_queue&) = delete;
  /// sets the width of the buckets (the queue must be empty).
  void set_width(double width) { inv_width_ = 1. / width; }
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  /// returns the smallest entry (the queue must not be empty).
  const Entry& top() {
    if (!settled()) settle();
    if (pos_ < run_.size() && (small_.empty() || run_[pos_] < small_.top())) return run_[pos_];
    return small_.top();
  }
  /// removes and returns the smallest entry (the queue must not be empty).
  Entry pop() {
    if (!settled()) settle();
    --count_;
    if (pos_ < run_.size() && (small_.empty() || run_[pos_] < small_.top())) return run_[pos_++];
    return small_.pop();
  }
  void push(const Entry& x) {
    const std::uint64_t b = bucket(x);
    if (count_++ == 0) {  // empty: the ring starts at this bucket (which may receive smaller entries)
      run_.clear();
      pos_ = 0;
      loaded_ = false;
      current_ = b;
      buckets_[b & mask].push_back(x);
      return;
    }
    if (b <= current_) {
      if (loaded_)
        small_.push(x);
      else
        buckets_[current_ & mask].push_back(x);  // (sorted when the march reaches it)
      return;
    }
    if (b - current_ >= ring)
      overflow_.push_back(x);
    else
      buckets_[b & mask].push_back(x);
  }
  /// makes the keys of the entries follow `values` (indexed by slot): when
  /// a bucket is loaded, each of its entries takes the key values[slot]
  /// before the bucket is sorted.  An entry may then stand for a lower
  /// value of its slot in the same bucket (`holds()`), which needs no entry
  /// of its own.
  void rekey_from(const float* values) { rekey_ = values; }
  /// returns whether an entry of key `old_key`, already pushed, will be
  /// rekeyed to `new_key` (`rekey_from()`: the two keys fall in the same
  /// bucket, which is not loaded yet), so that `new_key` needs no entry.
  bool holds(float old_key, float new_key) const {
    if (!rekey_) return false;
    const std::uint64_t b = bucket_of(new_key);
    return b == bucket_of(old_key) && (b > current_ || (b == current_ && !loaded_));
  }
  void clear() {
    for (auto& v : buckets_) v.clear();
    run_.clear();
    overflow_.clear();
    small_.clear();
    count_ = pos_ = 0;
    loaded_ = false;
  }

 private:
  static constexpr std::uint64_t ring = 64, mask = ring - 1;
  std::uint64_t bucket_of(float key) const {
    // (through a signed conversion, one instruction: an unsigned one branches)
    return std::uint64_t(std::int64_t(std::min(double(key) * inv_width_, 9e18)));
  }
  std::uint64_t bucket(const Entry& x) const { return bucket_of(x.key()); }
  // whether the current bucket is loaded and holds an entry
  bool settled() const { return loaded_ && (pos_ < run_.size() || !small_.empty()); }
  // makes the current bucket the first that holds an entry
  void settle() {
    if (loaded_) advance();
    if (!overflow_.empty() && count_ == overflow_.size()) {  // the ring is empty: jump to the smallest entry of the overflow
      std::uint64_t b = bucket(overflow_.front());
      for (const Entry& x : overflow_) b = std::min(b, bucket(x));
      current_ = b;
      place_overflow();
    }
    while (buckets_[current_ & mask].empty()) advance();
    run_.clear();
    run_.swap(buckets_[current_ & mask]);
    if (rekey_)
      for (Entry& x : run_) x = Entry(rekey_[x.id()], x.id());
    std::sort(run_.begin(), run_.end());
    pos_ = 0;
    loaded_ = true;
  }
  void advance() {
    ++current_;
    if ((current_ & mask) == 0 && !overflow_.empty()) place_overflow();  // the ring turns
  }
  // moves the entries of the overflow now within reach of the ring to their buckets
  void place_overflow() {
    std::size_t k = 0;
    for (const Entry& x : overflow_) {
      const std::uint64_t b = bucket(x);
      if (b - current_ < ring)
        buckets_[b & mask].push_back(x);
      else
        overflow_[k++] = x;
    }
    overflow_.resize(k);
  }
  double inv_width_;
  const float* rekey_ = nullptr;
  std::vector<Entry> buckets_[ring];
  std::vector<Entry> run_, overflow_;
  Quaternary_heap small_;
  std::size_t count_ = 0, pos_ = 0;
  std::uint64_t current_ = 0;
  bool loaded_ = false;
};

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

/// returns the pairs of labels of `fm`'s last march that meet across a band
/// edge, each as the key (min << 32 | max) and the number of band edges
/// across which they meet (a measure of the area of their common Voronoi
/// face), sorted by key: the contacts of the discrete geodesic Voronoi
/// diagram (paper Sec. 6.2.2).
template <int m>
std::vector<std::pair<std::uint64_t, std::size_t>> label_contacts(const Fast_marching<m>& fm) {
  const Sparse_band_grid<m>& grid = fm.grid();
  std::vector<std::uint64_t> keys;
  const std::size_t slots = grid.number_of_slots();
  for (std::size_t s = 0; s < slots; ++s) {
    const std::uint32_t v = std::uint32_t(s);
    if (!grid.in_band(v) || !fm.is_finalised(v)) continue;
    const std::uint32_t lv = fm.label(v);
    for (int a = 0; a < m; ++a) {
      const std::uint32_t u = grid.neighbor(v, a, +1);
      if (u == Sparse_band_grid<m>::invalid || !grid.in_band(u) || !fm.is_finalised(u)) continue;
      const std::uint32_t lu = fm.label(u);
      if (lu != lv) keys.push_back((std::uint64_t(std::min(lu, lv)) << 32) | std::max(lu, lv));
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::uint64_t, std::size_t>> contacts;
  for (std::size_t a = 0; a < keys.size();) {
    std::size_t b = a;
    while (b < keys.size() && keys[b] == keys[a]) ++b;
    contacts.push_back({keys[a], b - a});
    a = b;
  }
  return contacts;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_FAST_MARCHING_H
