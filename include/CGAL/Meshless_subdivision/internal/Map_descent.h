// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The last stage of the fast-marching oracle: the local distance maps read
// at any point (multilinear interpolation, quadratic fits of the squared
// distance), geodesic distances, and the weighted geodesic centroids by
// descent (paper Algorithm 2) from the projection of the Euclidean centroid.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_MAP_DESCENT_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_MAP_DESCENT_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Local_distance_maps.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/projected_start.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The queries of the fast-marching oracle on its stages (`Band`: an
/// `Offset_band`, `Maps`: its `Local_distance_maps`), with the counts of
/// the descents' failures, far starts and map misses.  The stages are given
/// to every query, so that a copy of the oracle never points into another.
template <int m>
class Map_descent {
 public:
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Sparse_band_grid<m> Grid;

  /// sets the counts to 0.
  void clear_counts() {
    descent_failures_ = 0;
    far_starts_ = 0;
    map_misses_ = 0;
  }
  /// returns how many centroids were left at g_0 (a map did not reach it).
  std::size_t number_of_descent_failures() const { return descent_failures_; }
  /// returns how many centroids did not start from the projection of the Euclidean centroid.
  std::size_t number_of_far_starts() const { return far_starts_; }
  /// returns how many trial steps were refused because a map did not reach them.
  std::size_t number_of_map_misses() const { return map_misses_; }

  /// returns the geodesic distance between points `i` and `j`: the mean of
  /// the local map of i at p_j and that of j at p_i (either alone when the
  /// other does not reach; through their closest common natural neighbour
  /// when neither does).  Throws `std::out_of_range` when neither map
  /// reaches, i.e. j is far beyond the 2-ring of i.
  template <class Band, class Maps>
  double geodesic_distance(const Band& band, const Maps& maps, const Neighbor_graph& graph, std::size_t i,
                           std::size_t j) const {
    const Point_vector<m>& points = band.points();
    if (i == j) return 0.;
    double a, b;
    typename Maps::Extended_maps extended;  // (empty unless a shortened map is extended)
    const bool ha = map_value(band, maps, i, points[j], a, extended);
    const bool hb = map_value(band, maps, j, points[i], b, extended);
    if (ha && hb) return 0.5 * (a + b);
    if (ha) return a;
    if (hb) return b;
    // neither map reaches (j in the 2-ring of i): the shortest path through a
    // common natural neighbour, an upper bound of the geodesic distance
    const auto& ni = graph.neighbors(i);
    const auto& nj = graph.neighbors(j);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c : ni)
      if (std::binary_search(nj.begin(), nj.end(), c)) {
        double dic, dcj;
        if (map_value(band, maps, i, points[c], dic, extended) && map_value(band, maps, c, points[j], dcj, extended))
          best = std::min(best, dic + dcj);
      }
    if (best < std::numeric_limits<double>::infinity()) return best;
    throw std::out_of_range("points " + std::to_string(i) + " and " + std::to_string(j) +
                            " are beyond each other's local distance map (farther than the 2-ring)");
  }

  /// returns g_0 of Algorithm 2 for the points `indices` with weights
  /// `weights` (summing to 1): the projection of their weighted Euclidean
  /// centroid (see `project_or_nearest_of()`, far starts counted).  Thread-safe.
  template <class Band, class Projector>
  Vector start(const Band& band, const Projector& projector, const std::vector<std::size_t>& indices,
               const std::vector<double>& weights) const {
    const Point_vector<m>& points = band.points();
    Vector e = Vector::Zero();
    for (std::size_t k = 0; k < indices.size(); ++k) e += weights[k] * points[indices[k]];
    return project_or_nearest_of(projector, points, indices, e, &far_starts_);
  }

  /// returns the weighted geodesic centroid of the points `indices` with
  /// weights `weights` by the descent of Algorithm 2 from `g` (g_0: see
  /// `start()`).  Thread-safe.
  template <class Band, class Maps, class Projector>
  Vector descend(const Band& band, const Maps& maps, const Projector& projector,
                 const std::vector<std::size_t>& indices, const std::vector<double>& weights, Vector g) const {
    double j0;
    Vector v;
    typename Maps::Extended_maps extended;  // (empty unless a shortened map is extended)
    if (!energy(band, maps, indices, weights, g, j0, v, extended)) {
      ++descent_failures_;
      return g;
    }
    const double stop = band.parameters().descent_tolerance * band.dx();
    for (int it = 0; it < band.parameters().max_descent_steps; ++it) {
      const Vector step = band.tangent(g, v);
      if (step.norm() < stop) break;
      bool moved = false;
      for (double t = 1.; t > 1. / 64.; t *= 0.5) {
        Vector g1;
        try {
          g1 = projector.project(g - t * step);
        } catch (const std::runtime_error&) {
          continue;
        }
        double j1;
        Vector v1;
        if (!energy(band, maps, indices, weights, g1, j1, v1, extended)) {
          ++map_misses_;
          continue;
        }
        if (j1 < j0) {
          g = g1;
          j0 = j1;
          v = v1;
          moved = true;
          break;
        }
      }
      if (!moved) break;
    }
    return g;
  }

  /// returns the geodesic distances from point `i` to every point (infinity
  /// beyond `max_distance`), by a fresh march: for tests and diagnostics.
  template <class Band>
  static std::vector<double> distances_from(const Band& band, std::size_t i, double max_distance) {
    const Point_vector<m>& points = band.points();
    Fast_marching<m> fm(band.grid(), false);
    fm.run(Point_vector<m>(1, points[i]), band.parameters().source_radius * band.dx(), max_distance);
    std::vector<double> out(points.size(), std::numeric_limits<double>::infinity());
    auto value = [&](std::uint32_t v) {
      return fm.is_finalised(v) ? fm.value(v) : std::numeric_limits<double>::quiet_NaN();
    };
    for (std::size_t j = 0; j < points.size(); ++j) {
      double d;
      if (evaluate(band.grid(), band.dx(), value, points[j], d, nullptr)) out[j] = d;
    }
    out[i] = 0.;
    return out;
  }

  /// the value (and gradient) at x of a map given as slot -> value (NaN when
  /// absent): multilinear in the cell of x when its 2^m corners are known,
  /// else a weighted least-squares affine fit to the known vertices of the
  /// 4^m vertices around the cell; `strict`: false unless the 2^m corners are
  /// known (the map may be shorter than the one the distance needs).
  template <class ValueOf>
  static bool evaluate(const Grid& grid, double dx, const ValueOf& value_of, const Vector& x, double& value,
                       Vector* gradient, bool strict = false) {
    Vector f;
    const typename Grid::Coordinates c = grid.cell(x, f);
    constexpr int corners = 1 << m;
    double t[corners];
    bool complete = true;
    for (int q = 0; q < corners; ++q) {
      typename Grid::Coordinates cc = c;
      for (int i = 0; i < m; ++i) cc[i] += (q >> i) & 1;
      const std::uint32_t v = grid.vertex(cc);
      t[q] = (v == Grid::invalid || !grid.in_band(v)) ? std::numeric_limits<double>::quiet_NaN() : value_of(v);
      if (std::isnan(t[q])) complete = false;
    }
    if (complete) {
      value = 0.;
      if (gradient) gradient->setZero();
      for (int q = 0; q < corners; ++q) {
        double wq = 1.;
        for (int i = 0; i < m; ++i) wq *= ((q >> i) & 1) ? f[i] : 1. - f[i];
        value += wq * t[q];
        if (gradient)
          for (int i = 0; i < m; ++i) {
            double gi = ((q >> i) & 1) ? 1. : -1.;
            for (int l = 0; l < m; ++l)
              if (l != i) gi *= ((q >> l) & 1) ? f[l] : 1. - f[l];
            (*gradient)[i] += gi * t[q] / dx;
          }
      }
      return true;
    }
    if (strict) return false;
    // the fallback fit: unknowns (c0, grad) of T(y) = c0 + grad . (y - x)
    Eigen::Matrix<double, m + 1, m + 1> ata = Eigen::Matrix<double, m + 1, m + 1>::Zero();
    Eigen::Matrix<double, m + 1, 1> atb = Eigen::Matrix<double, m + 1, 1>::Zero();
    int count = 0;
    std::array<int, m> o;
    o.fill(-1);
    const double inv = 1. / (dx * dx);
    for (;;) {
      typename Grid::Coordinates cc = c;
      for (int i = 0; i < m; ++i) cc[i] += o[i];
      const std::uint32_t v = grid.vertex(cc);
      if (v != Grid::invalid && grid.in_band(v)) {
        const double tv = value_of(v);
        if (!std::isnan(tv)) {
          Eigen::Matrix<double, m + 1, 1> row;
          row[0] = 1.;
          for (int i = 0; i < m; ++i) row[i + 1] = (double(o[i]) - f[i]) * dx;
          const double wv = std::exp(-row.template tail<m>().squaredNorm() * inv);
          ata.noalias() += wv * row * row.transpose();
          atb += wv * tv * row;
          ++count;
        }
      }
      int i = 0;
      for (; i < m; ++i) {
        if (++o[i] <= 2) break;
        o[i] = -1;
      }
      if (i == m) break;
    }
    if (count < m + 1) return false;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m + 1, m + 1>> es(ata);
    if (!(es.eigenvalues()[0] > 1e-9 * es.eigenvalues()[m])) {
      // degenerate: the known vertices lie in a hyperplane; no gradient
      if (gradient) return false;
      double s = 0., ws = 0.;
      // the weighted mean of the known values, from the normal equations' first row
      s = atb[0];
      ws = ata(0, 0);
      value = s / ws;
      return ws > 0.;
    }
    const Eigen::Matrix<double, m + 1, 1> sol = ata.ldlt().solve(atb);
    value = sol[0];
    if (gradient) *gradient = sol.template tail<m>();
    return true;
  }

 private:
  // the value of the map of point i at x (see evaluate() and Local_distance_maps::read_map())
  template <class Band, class Maps>
  bool map_value(const Band& band, const Maps& maps, std::size_t i, const Vector& x, double& value,
                 typename Maps::Extended_maps& extended) const {
    return maps.read_map(band, i, extended, [&](const typename Maps::Map& map, bool strict) {
      return evaluate(band.grid(), band.dx(), map, x, value, nullptr, strict);
    });
  }

  // J = 1/2 sum w d^2 and V = sum w d grad d at g
  // J(g) = 1/2 sum_k w_k d_k(g)^2 and V(g) = grad J = 1/2 sum_k w_k grad(d_k^2)
  // (eq. 9), from quadratic fits of the squared distance maps around g: the
  // squared distance is smooth at its source, where the distance has a cone,
  // and a least-squares quadratic over the 3^m stencil differentiates it
  // without the grid-scale noise of a multilinear interpolant's gradient.
  //
  // A map shortened by `Centroid_use::averaging` that does not reach every
  // band vertex of the stencil around g is replaced, for the rest of this
  // centroid only, by the map of the point's full extent (`extended`).  The
  // maps of both uses have the same values where they reach (quantised over
  // the full extent in both), so that the centroid is exactly the one the
  // full maps give, whatever its weights; the extensions depend on the
  // centroid alone (not on the threads), and are rare
  // (`Fast_marching_statistics::map_extensions`).
  template <class Band, class Maps>
  bool energy(const Band& band, const Maps& maps, const std::vector<std::size_t>& indices,
              const std::vector<double>& weights, const Vector& g, double& j, Vector& v,
              typename Maps::Extended_maps& extended) const {
    j = 0.;
    v.setZero();
    for (std::size_t k = 0; k < indices.size(); ++k) {
      double q;
      Vector grad;
      if (!maps.read_map(band, indices[k], extended, [&](const typename Maps::Map& map, bool strict) {
            return squared_distance_fit(band.grid(), band.dx(), map, g, q, grad, strict);
          }))
        return false;
      j += 0.5 * weights[k] * q;
      v += 0.5 * weights[k] * grad;
    }
    return true;
  }

  // The monomials 1, y_i, y_i y_j (i <= j) of a quadratic in m variables.
  static constexpr int quadratic_terms = 1 + m + m * (m + 1) / 2;
  typedef Eigen::Matrix<double, quadratic_terms, 1> Quadratic;
  static Quadratic monomials(const Vector& y) {
    Quadratic r;
    r[0] = 1.;
    int t = 1;
    for (int i = 0; i < m; ++i) r[t++] = y[i];
    for (int i = 0; i < m; ++i)
      for (int l = i; l < m; ++l) r[t++] = y[i] * y[l];
    return r;
  }
  static constexpr int power_of_three() {
    int n = 1;
    for (int i = 0; i < m; ++i) n *= 3;
    return n;
  }
  // offset of stencil vertex s (0 <= s < 3^m) from its centre, in cells
  static Vector stencil_offset(int s) {
    Vector o;
    for (int i = 0; i < m; ++i) {
      o[i] = double(s % 3 - 1);
      s /= 3;
    }
    return o;
  }
  // the least-squares operator of the full 3^m stencil: coefficients = P t
  static const Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic>& full_stencil_operator() {
    static const Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic> op = [] {
      const int n = power_of_three();
      Eigen::Matrix<double, Eigen::Dynamic, quadratic_terms> a(n, quadratic_terms);
      for (int s = 0; s < n; ++s) a.row(s) = monomials(stencil_offset(s)).transpose();
      const Eigen::Matrix<double, quadratic_terms, quadratic_terms> ata = a.transpose() * a;
      return Eigen::Matrix<double, quadratic_terms, Eigen::Dynamic>(ata.ldlt().solve(a.transpose()));
    }();
    return op;
  }

  // fits q(y) to the squared map values on the 3^m stencil around the grid
  // vertex nearest to x; returns q(x) and its gradient, false when fewer
  // than twice the unknowns are in the band and reached by the map.
  // `strict`: false as well when a band vertex of the stencil is not reached
  // (the map may be shorter than the one the centroid needs).
  template <class Map>
  static bool squared_distance_fit(const Grid& grid, double dx, const Map& map, const Vector& x, double& value,
                                   Vector& gradient, bool strict = false) {
    Vector f;
    typename Grid::Coordinates c = grid.cell(x, f);
    for (int i = 0; i < m; ++i)
      if (f[i] > 0.5) {
        ++c[i];
        f[i] -= 1.;
      }
    const int n = power_of_three();
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, power_of_three(), 1> t(n);  // (on the stack)
    int known = 0;
    for (int s = 0; s < n; ++s) {
      typename Grid::Coordinates cc = c;
      int r = s;
      for (int i = 0; i < m; ++i) {
        cc[i] += r % 3 - 1;
        r /= 3;
      }
      const std::uint32_t v = grid.vertex(cc);
      const bool band = v != Grid::invalid && grid.in_band(v);
      const double d = band ? map(v) : std::numeric_limits<double>::quiet_NaN();
      if (std::isnan(d)) {
        if (band && strict) return false;
      } else {
        ++known;
      }
      t[s] = d * d;
    }
    Quadratic coef;
    if (known == n) {
      coef = full_stencil_operator() * t;
    } else {
      if (known < 2 * quadratic_terms) return false;
      Eigen::Matrix<double, quadratic_terms, quadratic_terms> ata =
          Eigen::Matrix<double, quadratic_terms, quadratic_terms>::Zero();
      Quadratic atb = Quadratic::Zero();
      for (int s = 0; s < n; ++s) {
        if (std::isnan(t[s])) continue;
        const Quadratic row = monomials(stencil_offset(s));
        ata.noalias() += row * row.transpose();
        atb += t[s] * row;
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, quadratic_terms, quadratic_terms>> es(ata);
      if (!(es.eigenvalues()[0] > 1e-6 * es.eigenvalues()[quadratic_terms - 1])) return false;
      coef = es.eigenvectors() * (es.eigenvalues().cwiseInverse().asDiagonal() * (es.eigenvectors().transpose() * atb));
    }
    // q(y) = c0 + b.y + sum_{i<=l} c_il y_i y_l, y = f (in cells)
    value = coef[0];
    Vector grad_cells;
    for (int i = 0; i < m; ++i) {
      value += coef[1 + i] * f[i];
      grad_cells[i] = coef[1 + i];
    }
    int tt = 1 + m;
    for (int i = 0; i < m; ++i)
      for (int l = i; l < m; ++l, ++tt) {
        value += coef[tt] * f[i] * f[l];
        grad_cells[i] += coef[tt] * f[l];
        grad_cells[l] += coef[tt] * f[i];
      }
    gradient = grad_cells / dx;
    value = std::max(0., value);
    return true;
  }

  mutable Atomic_counter descent_failures_, far_starts_, map_misses_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_MAP_DESCENT_H
