// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The parts of a fast march that know nothing of the grid: the Godunov
// upwind update, and the priority queues of the march's entries (a 4-ary
// heap, and the monotone bucket queue the march uses).

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_MARCHING_QUEUE_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_MARCHING_QUEUE_H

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

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_MARCHING_QUEUE_H
