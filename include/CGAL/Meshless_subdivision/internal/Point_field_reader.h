// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The distance field of the farthest point simplification read at the
// input points.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FIELD_READER_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FIELD_READER_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The field of a labelled fast march read at the input points.  Every
/// point is attached to the 2^m corners of its grid cell or, when some
/// corner is not in the band, to the band vertices of the 4^m vertices
/// around its cell; a list per band vertex of the points attached to it
/// finds the points whose value a march may have changed.
///
/// The value at a point p is min over the labels L of its corners of d_L(p),
/// the distance to source s_L, each estimated from the corners c of label L
/// alone: d_L(p) = sum_c w_c T(c) |p - s_L| / |c - s_L| / sum_c w_c, with
/// w_c the multilinear weights of p in its cell (Gaussian weights of width dx
/// for an incomplete cell), i.e. the ratio of geodesic to Euclidean distance
/// interpolated rather than the distance itself.  Multilinear interpolation
/// of the field T = min_L d_L would cut its peaks: at a point where cells
/// meet, the farthest points of farthest point sampling, it mixes the
/// corners of several sources and comes out low by up to about dx / 2 (3%
/// of the covering radius of 2144 points on the 20000-point sphere); the
/// ratio also removes the interpolation error of the cone at a source.
template <int m>
class Point_field_reader {
 public:
  typedef Sparse_band_grid<m> Grid;
  static constexpr int corners = 1 << m;

  Point_field_reader(const Grid& grid, const Point_vector<m>& points) : grid_(&grid), points_(&points) {
    const std::size_t n = points.size();
    point_begin_.assign(n + 1, 0);
    complete_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      Vector<m> f;
      const typename Grid::Coordinates c = grid.cell(points[i], f);
      bool complete = true;
      std::uint32_t slots[corners];
      double w[corners];
      for (int q = 0; q < corners; ++q) {
        typename Grid::Coordinates cc = c;
        double wq = 1.;
        for (int a = 0; a < m; ++a) {
          cc[a] += (q >> a) & 1;
          wq *= ((q >> a) & 1) ? f[a] : 1. - f[a];
        }
        const std::uint32_t v = grid.vertex(cc);
        if (v == Grid::invalid || !grid.in_band(v)) complete = false;
        slots[q] = v;
        w[q] = wq;
      }
      if (complete) {
        complete_[i] = 1;
        for (int q = 0; q < corners; ++q) {
          slots_.push_back(slots[q]);
          weights_.push_back(w[q]);
        }
      } else {
        std::array<int, m> o;
        o.fill(-1);
        for (;;) {
          typename Grid::Coordinates cc = c;
          for (int a = 0; a < m; ++a) cc[a] += o[a];
          const std::uint32_t v = grid.vertex(cc);
          if (v != Grid::invalid && grid.in_band(v)) {
            slots_.push_back(v);
            weights_.push_back(0.);
          }
          int a = 0;
          for (; a < m; ++a) {
            if (++o[a] <= 2) break;
            o[a] = -1;
          }
          if (a == m) break;
        }
      }
      point_begin_[i + 1] = slots_.size();
    }
    // the points attached to every slot (compressed rows)
    if (slots_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw std::length_error("farthest point simplification: more than 2^32 point-vertex attachments");
    vertex_begin_.assign(grid.number_of_allocated_slots() + 1, 0);
    for (std::uint32_t v : slots_) ++vertex_begin_[v + 1];
    for (std::size_t s = 1; s < vertex_begin_.size(); ++s) vertex_begin_[s] += vertex_begin_[s - 1];
    vertex_points_.resize(slots_.size());
    std::vector<std::uint32_t> fill(vertex_begin_.begin(), vertex_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = point_begin_[i]; k < point_begin_[i + 1]; ++k)
        vertex_points_[fill[slots_[k]]++] = std::uint32_t(i);
  }

  /// calls `f(i)` for every point attached to slot `v`.
  template <class F>
  void for_each_point_of(std::uint32_t v, const F& f) const {
    for (std::size_t k = vertex_begin_[v]; k < vertex_begin_[v + 1]; ++k) f(std::size_t(vertex_points_[k]));
  }

  /// returns the field of the labelled march `fm` at point `i` (infinity
  /// when no attached vertex is reached); `source(label)` returns the
  /// position of the source of label `label`.
  template <class Marching, class Source>
  double value(const Marching& fm, std::size_t i, const Source& source) const {
    const std::size_t b = point_begin_[i], e = point_begin_[i + 1];
    const Vector<m>& p = (*points_)[i];
    const double inv_h2 = 1. / (grid_->spacing() * grid_->spacing());
    constexpr std::size_t most = std::size_t(1) << (2 * m);  // 4^m attached vertices at most
    std::uint32_t labels[most];
    double sum[most], weight[most];
    std::size_t count = 0;
    for (std::size_t k = b; k < e; ++k) {
      const std::uint32_t v = slots_[k];
      if (!fm.is_finalised(v)) continue;
      const std::uint32_t l = fm.label(v);
      const Vector<m> c = grid_->position(v);
      const Vector<m>& s = source(l);
      const double w = complete_[i] ? weights_[k] : std::exp(-(c - p).squaredNorm() * inv_h2);
      const double chord = (c - s).norm(), to_p = (p - s).norm();
      const double estimate = chord > 0. ? fm.value(v) * (to_p / chord) : to_p;
      std::size_t j = 0;
      while (j < count && labels[j] != l) ++j;
      if (j == count) {
        labels[count] = l;
        sum[count] = 0.;
        weight[count] = 0.;
        ++count;
      }
      sum[j] += w * estimate;
      weight[j] += w;
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < count; ++j)
      if (weight[j] > 0.) best = std::min(best, sum[j] / weight[j]);
    return best;
  }

  /// returns the number of points that are not inside a cell of band vertices.
  std::size_t number_of_incomplete_points() const {
    return std::size_t(std::count(complete_.begin(), complete_.end(), std::uint8_t(0)));
  }

 private:
  const Grid* grid_;
  const Point_vector<m>* points_;
  std::vector<std::size_t> point_begin_;
  std::vector<std::uint32_t> slots_;
  std::vector<double> weights_;
  std::vector<std::uint8_t> complete_;
  std::vector<std::uint32_t> vertex_begin_;
  std::vector<std::uint32_t> vertex_points_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FIELD_READER_H
