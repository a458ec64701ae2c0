// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A sparse Cartesian grid of R^m that stores only the vertices of an offset
// band around a point cloud (paper Sec. 4 and 6.2.1): blocks of 4^m vertices
// in a hash map, per-vertex data in contiguous arrays.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_SPARSE_BAND_GRID_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_SPARSE_BAND_GRID_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/band_blocks.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// thrown by `Sparse_band_grid::build()` when the estimated number of band
/// vertices exceeds the limit of `Sparse_band_grid::set_vertex_limit()`,
/// before the band is allocated: `estimate` is the estimate when it passed
/// the limit, counted over the balls of the first `points_counted` points.
struct Band_vertex_limit_exceeded : std::length_error {
  double estimate;
  double limit;
  std::size_t points_counted;
  Band_vertex_limit_exceeded(double estimate_, double limit_, std::size_t points_counted_)
      : std::length_error("the band would hold more grid vertices than its limit"), estimate(estimate_),
        limit(limit_), points_counted(points_counted_) {}
};

/// A sparse Cartesian grid of spacing `dx` in R^m restricted to a band.
///
/// Vertices are grouped in cubic blocks of side 4 (4^m vertices: 64 in R^3,
/// 256 in R^4).  A hash map takes the integer block coordinates to a block
/// index; a vertex is addressed by its slot `block * block_size + local`,
/// where `local` = sum_i c_i 4^i with c_i in [0,4) its coordinates in the
/// block.  Every block keeps the indices of its 2m face neighbours, so that
/// the 2m axis neighbours of a vertex are found by index arithmetic, without
/// hashing.  Only the blocks that hold at least one band vertex are stored:
/// the memory follows the band's volume, not the bounding box.
///
/// (Blocks of side 4 rather than 8 in R^3: the band of a surface is a few
/// vertices thick, and a side of 8 left most of each block outside the band,
/// doubling the slots for the same band.)
template <int m>
class Sparse_band_grid {
 public:
  static_assert(m >= 2 && m <= 6, "the sparse band grid supports 2 <= m <= 6");
  /// the side of a block, in vertices
  static constexpr int block_side = Band_blocks<m>::block_side;
  /// the number of vertices of a block, 4^m
  static constexpr std::uint32_t block_size = Band_blocks<m>::block_size;
  /// the index that stands for "no vertex"
  static constexpr std::uint32_t invalid = 0xffffffffu;
  /// integer coordinates of a grid vertex
  typedef std::array<std::int64_t, m> Coordinates;

  /// returns the grid spacing.
  double spacing() const { return dx_; }
  /// returns the position of the grid vertex of integer coordinates 0.
  const Vector<m>& origin() const { return origin_; }
  /// returns the number of blocks.
  std::size_t number_of_blocks() const { return block_coords_.size(); }
  /// returns the number of vertex slots (blocks times block size): the size
  /// of a per-vertex array.
  std::size_t number_of_slots() const { return block_coords_.size() * std::size_t(block_size); }
  /// returns the number of vertices in the band.
  std::size_t number_of_band_vertices() const { return band_vertices_; }
  /// returns whether slot `v` is a vertex of the band.
  bool in_band(std::uint32_t v) const { return flags_[v] != 0; }

  /// returns the bytes the grid and one fast-marching workspace use per band
  /// vertex (slots, hash map and neighbour tables included).
  double bytes_per_band_vertex() const {
    if (band_vertices_ == 0) return 0.;
    const double per_block = double(sizeof(std::uint32_t)) * 2 * m + sizeof(std::array<std::int32_t, m>) +
                             48.;  // the hash-map node and bucket
    return (double(number_of_slots()) * fast_marching_bytes_per_slot + double(number_of_blocks()) * per_block) /
           double(band_vertices_);
  }

  /// keeps, of the band's vertices, those where the estimate of
  /// `distance_near` (as for `build()`, by the same filter) is at most
  /// `max_distance`; the blocks and slots stay.
  template <class ConcurrencyTag, class DistanceNear>
  void restrict_band(const DistanceNear& distance_near, double max_distance,
                     const Stage_progress& progress = Stage_progress()) {
    filter_vertices<ConcurrencyTag>(distance_near, max_distance, progress);
    band_vertices_ = std::size_t(std::count(flags_.begin(), flags_.end(), std::uint8_t(1)));
  }

  /// returns the number of slots of a per-vertex array indexed by the
  /// results of `neighbor()`: the slots and one ghost block, outside the
  /// band, that stands for every block not stored.
  std::size_t number_of_allocated_slots() const { return number_of_slots() + block_size; }

  /// returns the neighbour of vertex slot `v` along `axis` in direction
  /// `dir` (+1 or -1); a vertex of the ghost block when its block is not
  /// stored (the caller checks `in_band()`, false on the ghost block).
  std::uint32_t neighbor(std::uint32_t v, int axis, int dir) const {
    const std::uint32_t local = v & (block_size - 1);
    const int shift = 2 * axis;
    const std::uint32_t c = (local >> shift) & 3u;
    if (dir > 0) {
      if (c < 3u) return v + (1u << shift);
      return neighbors_[(v >> (2 * m)) * (2 * m) + 2 * axis + 1] * block_size + (local - (3u << shift));
    }
    if (c > 0u) return v - (1u << shift);
    return neighbors_[(v >> (2 * m)) * (2 * m) + 2 * axis] * block_size + (local + (3u << shift));
  }

  /// writes the 2m axis neighbours of slot `v` to `out`: `out[2 axis]` the
  /// neighbour in direction -1 and `out[2 axis + 1]` in direction +1 (the
  /// same slots as `neighbor()`, computed together, without branches).
  void neighbors(std::uint32_t v, std::uint32_t* out) const {
    const std::uint32_t local = v & (block_size - 1);
    const std::uint32_t* row = &neighbors_[std::size_t(v >> (2 * m)) * (2 * m)];
    for (int axis = 0; axis < m; ++axis) {
      const int shift = 2 * axis;
      const std::uint32_t c = (local >> shift) & 3u;
      const std::uint32_t lo = row[2 * axis] * block_size + (local + (3u << shift));
      const std::uint32_t hi = row[2 * axis + 1] * block_size + (local - (3u << shift));
      out[2 * axis] = c > 0u ? v - (1u << shift) : lo;
      out[2 * axis + 1] = c < 3u ? v + (1u << shift) : hi;
    }
  }

  /// returns the vertex two steps from slot `v` along `axis` in direction
  /// `dir` (the neighbour of `neighbor(v, axis, dir)` in the same direction).
  std::uint32_t second_neighbor(std::uint32_t v, int axis, int dir) const {
    const std::uint32_t local = v & (block_size - 1);
    const int shift = 2 * axis;
    const std::uint32_t c = (local >> shift) & 3u;
    const std::uint32_t* row = &neighbors_[std::size_t(v >> (2 * m)) * (2 * m)];
    if (dir > 0) return c < 2u ? v + (2u << shift) : row[2 * axis + 1] * block_size + (local - (2u << shift));
    return c >= 2u ? v - (2u << shift) : row[2 * axis] * block_size + (local + (2u << shift));
  }

  /// returns the integer coordinates of slot `v`.
  Coordinates coordinates(std::uint32_t v) const {
    const auto& b = block_coords_[v >> (2 * m)];
    const std::uint32_t local = v & (block_size - 1);
    Coordinates c;
    for (int i = 0; i < m; ++i) c[i] = std::int64_t(b[i]) * block_side + ((local >> (2 * i)) & 3u);
    return c;
  }

  /// returns the position of slot `v` in R^m.
  Vector<m> position(std::uint32_t v) const {
    const Coordinates c = coordinates(v);
    Vector<m> x;
    for (int i = 0; i < m; ++i) x[i] = origin_[i] + dx_ * double(c[i]);
    return x;
  }

  /// returns the slot of the vertex of integer coordinates `c`, or `invalid`
  /// when its block is not stored.
  std::uint32_t vertex(const Coordinates& c) const {
    std::array<std::int64_t, m> b;
    std::uint32_t local = 0;
    for (int i = 0; i < m; ++i) {
      if (c[i] < 0) return invalid;
      b[i] = c[i] >> 2;
      local |= std::uint32_t(c[i] & 3) << (2 * i);
    }
    const std::uint32_t blk = find_block(b);
    return blk == invalid ? invalid : blk * block_size + local;
  }

  /// returns the integer coordinates of the grid cell that contains `x`
  /// (its lowest corner) and, in `f`, the position of `x` in the cell, in [0,1]^m.
  Coordinates cell(const Vector<m>& x, Vector<m>& f) const {
    Coordinates c;
    for (int i = 0; i < m; ++i) {
      const double u = (x[i] - origin_[i]) / dx_;
      const double fl = std::floor(u);
      c[i] = std::int64_t(fl);
      f[i] = u - fl;
    }
    return c;
  }

  /// calls `f(slot, squared_distance)` for every band vertex within
  /// `radius` of `x`.
  template <class F>
  void for_each_band_vertex_in_ball(const Vector<m>& x, double radius, const F& f) const {
    Coordinates lo, hi;
    for (int i = 0; i < m; ++i) {
      lo[i] = std::max<std::int64_t>(0, std::int64_t(std::ceil((x[i] - radius - origin_[i]) / dx_)));
      hi[i] = std::int64_t(std::floor((x[i] + radius - origin_[i]) / dx_));
      if (hi[i] < lo[i]) return;
    }
    const double r2 = radius * radius;
    Coordinates c = lo;
    for (;;) {
      double d2 = 0.;
      for (int i = 0; i < m; ++i) {
        const double t = origin_[i] + dx_ * double(c[i]) - x[i];
        d2 += t * t;
      }
      if (d2 <= r2) {
        const std::uint32_t v = vertex(c);
        if (v != invalid && flags_[v]) f(v, d2);
      }
      int i = 0;
      for (; i < m; ++i) {
        if (++c[i] <= hi[i]) break;
        c[i] = lo[i];
      }
      if (i == m) return;
    }
  }

  /// builds the band: the grid vertices within `radii[i]` of some point
  /// `points[i]` whose estimated distance to the sampled manifold is at most
  /// `max_distance`.  For every block, `distance_near(centre, reach)` returns
  /// a callable `f` with `f(x)` the estimated distance at any x within
  /// `reach` of `centre` (so that the estimator gathers its data once per
  /// block); it is called concurrently on TBB threads when `Parallel_tag` is
  /// given and must be thread-safe.  A whole block is dropped without
  /// visiting its vertices when `f(centre, true)`, a 1.5-Lipschitz lower
  /// bound of the estimate (the estimate itself when that is 1.5-Lipschitz),
  /// exceeds `max_distance` by more than 1.5 times the block's half-diagonal
  /// (this test comes before the union of balls is marked, which then
  /// visits the blocks kept only).  Throws `std::length_error` when the
  /// estimated memory exceeds `budget_bytes`, before allocating the band:
  /// the candidate blocks are counted as they are found, and the count stops
  /// as soon as it passes the budget.  Throws `Band_vertex_limit_exceeded`
  /// likewise when the estimated number of band vertices exceeds the limit
  /// of `set_vertex_limit()`.
  template <class ConcurrencyTag, class DistanceNear>
  void build(const Point_vector<m>& points, const std::vector<double>& radii, double dx, double budget_bytes,
             double band_fraction, const DistanceNear& distance_near, double max_distance,
             const Stage_progress& progress = Stage_progress()) {
    if (!(dx > 0.) || !std::isfinite(dx)) throw std::invalid_argument("the grid spacing must be positive and finite");
    double rmax = 0.;
    for (double r : radii) {
      if (!(r > 0.) || !std::isfinite(r)) throw std::invalid_argument("the band radii must be positive and finite");
      rmax = std::max(rmax, r);
    }
    dx_ = dx;
    origin_ = Blocks::make_origin(points, radii, dx);
    map_.clear();
    block_coords_.clear();
    // The candidate blocks (those that meet a ball), in a deterministic
    // order (points in order, blocks lexicographically), counted against
    // the budget as they come (`Estimate`), without a pass of their own.
    const Estimate e(points, radii, dx, band_fraction, budget_bytes);
    auto refuse = [&](double est) {
      std::ostringstream os;
      os.precision(3);
      os << "the grid of spacing " << dx << " and band radius " << rmax << " needs about " << est / 1073741824.
         << " GiB, more than the budget " << budget_bytes / 1073741824.
         << " GiB; increase grid_spacing or reduce band_radius";
      *this = Sparse_band_grid();  // (nothing of the refused band is kept)
      throw std::length_error(os.str());
    };
    if (e.single_ball > budget_bytes) refuse(e.single_ball);
    const double limit = vertex_limit_;
    const double vertex_fraction = vertex_fraction_;
    auto estimated_vertices = [&] { return double(block_coords_.size()) * double(block_size) * vertex_fraction; };
    auto refuse_vertices = [&](double est, std::size_t counted) {
      *this = Sparse_band_grid();
      throw Band_vertex_limit_exceeded(est, limit, counted);
    };
    // (and the pairs (block, point) of the balls meeting the blocks, for
    // the union of balls below, counted against the budget too: 8 bytes a
    // pair and 4 for its place in the lists of the blocks)
    std::vector<std::array<std::uint32_t, 2>> meets;
    const double pair_bytes = 12.;
    auto candidate_bytes = [&] { return e.bytes(double(block_coords_.size())) + pair_bytes * double(meets.size()); };
    for (std::size_t i = 0; i < points.size(); ++i) {
      if ((i & 1023u) == 0) progress.sub(0., 0.2)(double(i) / double(points.size()));
      Blocks::for_each_block_meeting_ball(origin_, dx, points[i], radii[i], [&](const std::array<std::int64_t, m>& b) {
        if (block_coords_.size() > e.stop_blocks) return;
        auto ins = map_.emplace(pack(b), std::uint32_t(block_coords_.size()));
        if (ins.second) {
          std::array<std::int32_t, m> bc;
          for (int k = 0; k < m; ++k) bc[k] = std::int32_t(b[k]);
          block_coords_.push_back(bc);
        }
        meets.push_back({ins.first->second, std::uint32_t(i)});
      });
      if (block_coords_.size() > e.stop_blocks || candidate_bytes() > budget_bytes) {
        refuse(candidate_bytes() * double(points.size()) / double(i + 1));
      }
      if (limit > 0. && estimated_vertices() > limit) refuse_vertices(estimated_vertices(), i + 1);
    }
    if (candidate_bytes() > budget_bytes) {
      refuse(candidate_bytes());
    }
    const double estimate = estimated_vertices();
    if (block_coords_.size() >= std::size_t(invalid / block_size))
      throw std::length_error("the band has more than 2^32 vertex slots; increase grid_spacing");
    // The filter's test of whole blocks first (a whole block is dropped
    // when the lower bound of the estimate at its centre exceeds
    // max_distance by more than 1.5 half-diagonals), so that the union of
    // balls is marked only in the blocks kept: with balls much thicker
    // than the thin band, most candidate blocks are dropped.
    const double half_diagonal = 0.5 * dx * (block_side - 1) * std::sqrt(double(m));
    std::vector<std::uint8_t> keep(block_coords_.size(), 0);
    parallel_for_reporting<ConcurrencyTag>(
        block_coords_.size(),
        [&](std::size_t blk) {
          const Vector<m> centre = block_centre(blk);
          const auto distance = distance_near(centre, half_diagonal);
          keep[blk] = distance(centre, true) > max_distance + 1.5 * half_diagonal ? 0 : 1;
        },
        progress.sub(0.2, 0.3));
    flags_.assign(number_of_slots(), 0);
    // the union of balls, block by block (in parallel): the balls meeting
    // each block kept, listed by a counting sort of the pairs
    std::vector<std::size_t> first_meet(block_coords_.size() + 1, 0);
    for (const auto& bp : meets)
      if (keep[bp[0]]) ++first_meet[bp[0] + 1];
    for (std::size_t blk = 0; blk < block_coords_.size(); ++blk) first_meet[blk + 1] += first_meet[blk];
    std::vector<std::uint32_t> meeting(first_meet.back());
    {
      std::vector<std::size_t> fill(first_meet.begin(), first_meet.end() - 1);
      for (const auto& bp : meets)
        if (keep[bp[0]]) meeting[fill[bp[0]]++] = bp[1];
    }
    std::vector<std::array<std::uint32_t, 2>>().swap(meets);
    parallel_for_reporting<ConcurrencyTag>(block_coords_.size(), [&](std::size_t blk) {
      Blocks::mark_balls(origin_, dx, block_coords_[blk], meeting.data() + first_meet[blk],
                         meeting.data() + first_meet[blk + 1], points, radii, flags_.data() + blk * block_size);
    }, progress.sub(0.3, 0.45));
    // the filter of the vertices (the blocks dropped above hold none)
    filter_vertices<ConcurrencyTag>(distance_near, max_distance, progress.sub(0.45, 1.));
    // drop the empty blocks
    std::vector<std::array<std::int32_t, m>> coords;
    std::vector<std::uint8_t> flags;
    for (std::size_t blk = 0; blk < block_coords_.size(); ++blk) {
      const auto first = flags_.begin() + std::ptrdiff_t(blk * block_size);
      if (std::find(first, first + block_size, std::uint8_t(1)) == first + block_size) continue;
      coords.push_back(block_coords_[blk]);
      flags.insert(flags.end(), first, first + block_size);
    }
    block_coords_.swap(coords);
    flags_.swap(flags);
    map_.clear();
    map_.reserve(block_coords_.size());
    for (std::size_t blk = 0; blk < block_coords_.size(); ++blk) {
      std::array<std::int64_t, m> b;
      for (int k = 0; k < m; ++k) b[k] = block_coords_[blk][k];
      map_.emplace(pack(b), std::uint32_t(blk));
    }
    const std::uint32_t ghost = std::uint32_t(block_coords_.size());
    neighbors_.assign((block_coords_.size() + 1) * 2 * m, ghost);
    for (std::size_t blk = 0; blk < block_coords_.size(); ++blk)
      for (int a = 0; a < m; ++a)
        for (int s = 0; s < 2; ++s) {
          std::array<std::int64_t, m> b;
          for (int k = 0; k < m; ++k) b[k] = block_coords_[blk][k];
          b[a] += s ? 1 : -1;
          const std::uint32_t nb = (b[a] < 0) ? invalid : find_block(b);
          neighbors_[blk * 2 * m + 2 * a + s] = nb == invalid ? ghost : nb;
        }
    flags_.resize(flags_.size() + block_size, 0);  // the ghost block
    band_vertices_ = std::size_t(std::count(flags_.begin(), flags_.end(), std::uint8_t(1)));
    estimated_vertices_ = estimate;
  }

  /// returns the indices of the points of `points` without a band vertex
  /// within `radius` (the points off the band), in increasing order.
  std::vector<std::size_t> points_off_band(const Point_vector<m>& points, double radius) const {
    std::vector<std::size_t> off;
    for (std::size_t i = 0; i < points.size(); ++i) {
      bool found = false;
      for_each_band_vertex_in_ball(points[i], radius, [&found](std::uint32_t, double) { found = true; });
      if (!found) off.push_back(i);
    }
    return off;
  }

  /// returns the estimate of the number of band vertices that the last
  /// `build()` checked against the vertex limit.
  double estimated_band_vertices() const { return estimated_vertices_; }

  /// sets the most band vertices that `build()` may estimate (0, the
  /// default: no limit), the estimate being the candidate blocks' vertices
  /// times `fraction`; kept until the next assignment of the grid.
  void set_vertex_limit(double limit, double fraction) {
    vertex_limit_ = limit;
    vertex_fraction_ = fraction;
  }

 private:
  typedef Band_blocks<m> Blocks;
  typedef typename Blocks::Estimate Estimate;
  static constexpr int key_bits = Blocks::key_bits;

  // unmarks, block by block, the band's vertices where the estimate of
  // `distance_near` (see `build()`) exceeds `max_distance`
  template <class ConcurrencyTag, class DistanceNear>
  void filter_vertices(const DistanceNear& distance_near, double max_distance, const Stage_progress& progress) {
    const double half_diagonal = 0.5 * dx_ * (block_side - 1) * std::sqrt(double(m));
    parallel_for_reporting<ConcurrencyTag>(block_coords_.size(), [&](std::size_t blk) {
      const std::uint32_t first = std::uint32_t(blk) * block_size;
      if (std::find(flags_.begin() + first, flags_.begin() + first + block_size, std::uint8_t(1)) ==
          flags_.begin() + first + block_size)
        return;
      const auto distance = distance_near(block_centre(blk), half_diagonal);
      // The block's 2^m cells of 2 vertices a side first, by the blocks' test
      // at a cell's centre (an estimate there beyond max_distance by 1.5 of
      // the cell's half-diagonals drops its vertices; an undefined one, no
      // point within the estimate's support, leaves them to their own test),
      // then the vertices left one by one: on the 2144-point sphere, 2/3 of
      // the vertices that the balls hold lie outside the thin band.
      auto cell_of = [](std::uint32_t l) {
        std::uint32_t c = 0;
        for (int a = 0; a < m; ++a) c |= (((l >> (2 * a)) & 3u) >> 1) << a;
        return c;
      };
      std::uint64_t dropped = 0;  // (a bit per cell)
      if constexpr (m <= 6) {
        std::uint64_t occupied = 0;
        for (std::uint32_t l = 0; l < block_size; ++l)
          if (flags_[first + l]) occupied |= std::uint64_t(1) << cell_of(l);
        const double cell_limit = max_distance + 1.5 * 0.5 * dx_ * std::sqrt(double(m));
        for (std::uint32_t c = 0; c < (1u << m); ++c) {
          if (!((occupied >> c) & 1u)) continue;
          Vector<m> centre;
          for (int a = 0; a < m; ++a)
            centre[a] = origin_[a] + dx_ * (double(block_coords_[blk][a]) * block_side + 2. * double((c >> a) & 1u) + 0.5);
          const double estimate = distance(centre, true);
          if (estimate > cell_limit && estimate < std::numeric_limits<double>::infinity())
            dropped |= std::uint64_t(1) << c;
        }
      }
      for (std::uint32_t l = 0; l < block_size; ++l) {
        const std::uint32_t v = first + l;
        if (flags_[v] && (((dropped >> cell_of(l)) & 1u) || !(distance(position(v)) <= max_distance))) flags_[v] = 0;
      }
    }, progress);
  }

  Vector<m> block_centre(std::size_t blk) const {
    Vector<m> centre;
    for (int k = 0; k < m; ++k)
      centre[k] = origin_[k] + dx_ * (double(block_coords_[blk][k]) * block_side + 0.5 * (block_side - 1));
    return centre;
  }

  static std::uint64_t pack(const std::array<std::int64_t, m>& b) {
    std::uint64_t k = 0;
    for (int i = 0; i < m; ++i) k |= std::uint64_t(b[i]) << (key_bits * i);
    return k;
  }

  std::uint32_t find_block(const std::array<std::int64_t, m>& b) const {
    for (int i = 0; i < m; ++i)
      if (b[i] >= (std::int64_t(1) << key_bits)) return invalid;
    auto it = map_.find(pack(b));
    return it == map_.end() ? invalid : it->second;
  }


  double dx_ = 1.;
  Vector<m> origin_ = Vector<m>::Zero();
  std::unordered_map<std::uint64_t, std::uint32_t> map_;
  std::vector<std::array<std::int32_t, m>> block_coords_;
  std::vector<std::uint32_t> neighbors_;
  std::vector<std::uint8_t> flags_;
  std::size_t band_vertices_ = 0;
  double vertex_limit_ = 0.;
  double estimated_vertices_ = 0.;
  double vertex_fraction_ = 1.;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_SPARSE_BAND_GRID_H
