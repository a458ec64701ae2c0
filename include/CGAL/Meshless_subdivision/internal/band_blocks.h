// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The blocks of the sparse band grid (Sparse_band_grid.h): their layout,
// the grid's origin, the blocks that a ball meets and the memory estimate
// of a band, counted before it is allocated.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_BLOCKS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_BLOCKS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The memory a sparse band grid and its fast-marching workspace need per
/// vertex slot (allocated vertex of a block), in bytes: the band flag (1),
/// the tentative and the finalised distance (4 + 4, single precision), the
/// state (1) and the label (4).
constexpr double fast_marching_bytes_per_slot = 14.;

/// The blocks of a sparse band grid of R^m (see `Sparse_band_grid`): cubes
/// of 4^m vertices, addressed by integer block coordinates of `key_bits`
/// bits each.
template <int m>
struct Band_blocks {
  /// the side of a block, in vertices
  static constexpr int block_side = 4;
  /// the number of vertices of a block, 4^m
  static constexpr std::uint32_t block_size = 1u << (2 * m);
  /// the bits of a block coordinate in a hash key
  static constexpr int key_bits = 64 / m;

  // The memory estimate of a band: per candidate block (one that meets a
  // ball: its flags and its hash-map entry) and per block kept
  // (`band_fraction` of the candidates: the workspace's slots, the entry
  // and the neighbour table).  `single_ball` is positive when one ball
  // alone would exceed `stop_bytes` (counted without storing its blocks:
  // a ball fills about half its box of blocks, or more): then the
  // estimate, extrapolated to all the points.  Counting stops after
  // `stop_blocks` candidates, which exceed `stop_bytes`.
  struct Estimate {
    double per_candidate = double(block_size) * 1. + 64.;
    double per_block = double(block_size) * fast_marching_bytes_per_slot + 48. + 8. * m;
    double band_fraction;
    double single_ball = 0.;
    std::size_t stop_blocks;
    Estimate(const Point_vector<m>& points, const std::vector<double>& radii, double dx, double fraction,
             double stop_bytes)
        : band_fraction(fraction) {
      const double side = dx * block_side;
      for (std::size_t i = 0; i < points.size(); ++i) {
        double in_box = 1.;
        for (int k = 0; k < m; ++k) in_box *= std::floor(2. * radii[i] / side) + 2.;
        if (bytes(in_box * 0.5) > stop_bytes) {
          single_ball = bytes(in_box * 0.5) * std::max(1., double(points.size()) / 8.);
          break;
        }
      }
      stop_blocks = std::size_t(stop_bytes / (per_candidate + band_fraction * per_block)) + 1;
    }
    double bytes(double blocks) const { return blocks * per_candidate + blocks * band_fraction * per_block; }
  };

  // the grid's origin: below the balls of `radii` around `points`, a multiple
  // of dx; throws `std::length_error` when an axis has too many blocks for a key
  static Vector<m> make_origin(const Point_vector<m>& points, const std::vector<double>& radii, double dx) {
    Vector<m> lo = Vector<m>::Constant(std::numeric_limits<double>::infinity());
    Vector<m> hi = -lo;
    for (std::size_t i = 0; i < points.size(); ++i) {
      lo = lo.cwiseMin(points[i] - Vector<m>::Constant(radii[i]));
      hi = hi.cwiseMax(points[i] + Vector<m>::Constant(radii[i]));
    }
    // The lattice is anchored half a cell from the first point along every axis: it moves with
    // the cloud, so that a translated cloud is marched on the translated grid (a lattice anchored
    // at the coordinates' origin would cut a translated cloud differently); it is the same for a
    // refinement, whose first points are the previous points; and the rotations of the cube map
    // it to the lattice of the rotated cloud (-dx/2 and dx/2 are a cell apart).
    const Vector<m> anchor =
        points.empty() ? Vector<m>::Zero() : Vector<m>(points[0] + Vector<m>::Constant(0.5 * dx));
    for (int k = 0; k < m; ++k) {
      lo[k] = anchor[k] + dx * std::floor((lo[k] - anchor[k]) / dx) - 2. * dx;
      if ((hi[k] - lo[k]) / dx / block_side + 2. >= double(std::int64_t(1) << key_bits)) {
        std::ostringstream os;
        os << "the grid of spacing " << dx << " has more than " << (std::int64_t(1) << key_bits) * block_side
           << " vertices along axis " << k << " (the points, widened by the band radius "
           << *std::max_element(radii.begin(), radii.end()) << ", span " << hi[k] - lo[k]
           << "); increase grid_spacing or reduce band_radius";
        throw std::length_error(os.str());
      }
    }
    return lo;
  }

  // calls `f(b)` for the block coordinates b of every block whose vertices'
  // box meets the ball of centre p and radius r (origin `org`, spacing dx)
  template <class F>
  static void for_each_block_meeting_ball(const Vector<m>& org, double dx, const Vector<m>& p, double r,
                                          const F& f) {
    const double side = dx * block_side;
    std::array<std::int64_t, m> lo, hi, b;
    for (int i = 0; i < m; ++i) {
      lo[i] = std::max<std::int64_t>(0, std::int64_t(std::floor((p[i] - r - org[i]) / side)));
      hi[i] = std::int64_t(std::floor((p[i] + r - org[i]) / side));
    }
    b = lo;
    const double r2 = r * r;
    for (;;) {
      // the squared distance from p to the box of the block's vertices
      double d2 = 0.;
      for (int i = 0; i < m; ++i) {
        const double a = org[i] + side * double(b[i]), e = a + dx * (block_side - 1);
        const double t = p[i] < a ? a - p[i] : (p[i] > e ? p[i] - e : 0.);
        d2 += t * t;
      }
      if (d2 <= r2) f(b);
      int i = 0;
      for (; i < m; ++i) {
        if (++b[i] <= hi[i]) break;
        b[i] = lo[i];
      }
      if (i == m) return;
    }
  }

  // marks in `flags` (the block's block_size flags) the vertices of the
  // block of coordinates `bc` within the balls of the points
  // [first, last) (indices into `points` and `radii`), until every vertex
  // is marked
  static void mark_balls(const Vector<m>& org, double dx, const std::array<std::int32_t, m>& bc,
                         const std::uint32_t* first, const std::uint32_t* last, const Point_vector<m>& points,
                         const std::vector<double>& radii, std::uint8_t* flags) {
    std::uint32_t marked = 0;
    for (const std::uint32_t* k = first; k != last && marked < block_size; ++k) {
      const std::size_t i = *k;
      const double r2 = radii[i] * radii[i];
      const Vector<m>& p = points[i];
      // the squared offsets along each axis of the block's 4 coordinates
      // on it, summed per vertex in the order of the axes
      double t2[m][block_side];
      double farthest = 0.;  // (a floating-point sum does not decrease with its terms)
      for (int a = 0; a < m; ++a) {
        double largest = 0.;
        for (std::uint32_t c = 0; c < block_side; ++c) {
          const double t = org[a] + dx * double(std::int64_t(bc[a]) * block_side + c) - p[a];
          t2[a][c] = t * t;
          largest = std::max(largest, t2[a][c]);
        }
        farthest += largest;
      }
      if (farthest <= r2) {  // the ball holds the whole block
        std::fill(flags, flags + block_size, std::uint8_t(1));
        break;
      }
      for (std::uint32_t l = 0; l < block_size; ++l) {
        if (flags[l]) continue;  // (already in an earlier ball)
        double d2 = 0.;
        for (int a = 0; a < m; ++a) d2 += t2[a][(l >> (2 * a)) & 3u];
        if (d2 <= r2) {
          flags[l] = 1;
          ++marked;
        }
      }
    }
  }
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_BAND_BLOCKS_H
