// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The implicit surface of a point cloud in the fast-marching oracle's band
// (paper Sec. 6.2.1): the normal space of every point from a local PCA, the
// Gaussian averages of the points and of their normal-space projectors, and
// the distance to the surface estimated from them.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_IMPLICIT_SURFACE_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_IMPLICIT_SURFACE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <Eigen/Eigenvalues>
#include <Eigen/StdVector>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The implicit surface of the points of an offset band (see
/// `Fast_marching_oracle`): at x, the Gaussian average a(x) of width h of
/// the points within 3 h and the average P(x) of their normal-space
/// projectors (the projector of a point: from the local PCA of the point and
/// its nearest neighbours).
template <int m>
class Implicit_surface {
 public:
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Eigen::Matrix<double, m, m> Matrix;

  /// fits the normal space of a d-manifold at every point of `points` to
  /// the point and its `knn.k` nearest neighbours `knn` (local PCA), and
  /// takes the Gaussian width `h`, or per point the widths `widths` (at
  /// least h) when not empty; returns, per point, the RMS distance of that
  /// neighbourhood to its tangent space.  The loop runs on `ConcurrencyTag`.
  template <class ConcurrencyTag>
  std::vector<double> build(const Point_vector<m>& points, const K_nearest_neighbors<m>& knn, int d, double h,
                            const std::vector<double>& widths = std::vector<double>()) {
    const std::size_t n = points.size(), k = knn.k;
    d_ = d;
    normal_projectors_.assign(n, Matrix::Zero());
    std::vector<double> pca_residuals(n, 0.);
    parallel_for<ConcurrencyTag>(0, n, [&](std::size_t i) {
      Vector c = points[i];
      for (std::size_t j = 0; j < k; ++j) c += points[knn.index[i * k + j]];
      c /= double(k + 1);
      Matrix cov = (points[i] - c) * (points[i] - c).transpose();
      for (std::size_t j = 0; j < k; ++j) {
        const Vector e = points[knn.index[i * k + j]] - c;
        cov.noalias() += e * e.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Matrix> es(cov);
      const auto nrm = es.eigenvectors().leftCols(m - d);
      normal_projectors_[i] = nrm * nrm.transpose();
      // the RMS distance of the neighbourhood to its tangent plane: noise (and curvature)
      pca_residuals[i] = std::sqrt(std::max(0., es.eigenvalues().head(m - d).sum()) / double(k + 1));
    });
    h_ = h;
    widths_ = widths;
    h_max_ = widths_.empty() ? h_ : std::max(h_, *std::max_element(widths_.begin(), widths_.end()));
    grid_.build(points, 3. * h_);
    return pca_residuals;
  }

  /// returns the Gaussian width h (of the points without a width of their own).
  double bandwidth() const { return h_; }
  /// returns the largest Gaussian width of a point.
  double max_bandwidth() const { return h_max_; }
  /// returns the support radius of point `j`'s Gaussian, 3 times its width.
  double support(std::size_t j) const { return 3. * (widths_.empty() ? h_ : widths_[j]); }
  /// returns the hash grid of the points, of cell 3 h.
  const Point_hash_grid<m>& grid() const { return grid_; }

  /// returns the estimated distance from `x` to the implicit surface of the
  /// points (see `Fast_marching_oracle`; infinity far from the points).
  double surface_distance(const Vector& x) const {
    thread_local std::vector<std::size_t> near;
    near.clear();
    grid_.for_each_in_ball(x, 3. * h_max_, [&](std::size_t j, double) { near.push_back(j); });
    return surface_distance(x, near);
  }

  // the component of v in the tangent space at g (the m-d largest
  // eigenvectors of the averaged normal projector span the normal space)
  Vector tangent(const Vector& g, const Vector& v) const {
    Vector a;
    Matrix p;
    if (!surface_frame(g, a, p)) return v;
    Eigen::SelfAdjointEigenSolver<Matrix> es(p);
    const auto nrm = es.eigenvectors().rightCols(m - d_);
    return v - nrm * (nrm.transpose() * v);
  }

  // surface_distance(x) over the candidate points `near` (a superset of
  // the points within the support of x); with `smooth_only`, the first
  // estimate alone, sqrt((x-a)^T P (x-a)), a lower bound that varies
  // continuously with x
  double surface_distance(const Vector& x, const std::vector<std::size_t>& near, bool smooth_only = false) const {
    Surface_sums s;
    for (std::size_t j : near) add_to_surface_sums(s, j, (grid_.points()[j] - x).squaredNorm());
    if (!(s.weight > 0.)) return std::numeric_limits<double>::infinity();
    const Vector e = x - s.a * (1. / s.weight);
    const double smooth = std::max(0., e.dot(s.p * e) / s.weight);
    if (smooth_only) return std::sqrt(smooth);
    const Vector f = x - grid_.points()[s.nearest];
    return std::sqrt(std::max(smooth, f.dot(normal_projectors_[s.nearest] * f)));
  }

 private:
  // The sums behind the implicit surface at x: over the points p_j within
  // the support 3 h of x, the Gaussian weights w_j = exp(-|p_j - x|^2 / h^2)
  // (h: the point's own width where it has one),
  // their sums of w_j p_j and of w_j P_j (the normal-space projectors), and
  // the nearest point (the smallest index among equally near ones).
  struct Surface_sums {
    double weight = 0.;
    Vector a = Vector::Zero();
    Matrix p = Matrix::Zero();
    std::size_t nearest = std::numeric_limits<std::size_t>::max();
    double nearest_d2 = std::numeric_limits<double>::infinity();
  };

  // adds point j, at squared distance d2 from x, to the sums (nothing beyond the support)
  void add_to_surface_sums(Surface_sums& s, std::size_t j, double d2) const {
    const double h = widths_.empty() ? h_ : widths_[j];
    if (d2 > 9. * h * h) return;
    const double inv_h2 = 1. / (h * h);
    const double w = std::exp(-d2 * inv_h2);
    s.weight += w;
    s.a += w * grid_.points()[j];
    s.p += w * normal_projectors_[j];
    if (d2 < s.nearest_d2 || (d2 == s.nearest_d2 && j < s.nearest)) {
      s.nearest_d2 = d2;
      s.nearest = j;
    }
  }

  // a(x) and the averaged normal projector P(x); false far from the points
  bool surface_frame(const Vector& x, Vector& a, Matrix& p) const {
    Surface_sums s;
    grid_.for_each_in_ball(x, 3. * h_max_, [&](std::size_t j, double d2) { add_to_surface_sums(s, j, d2); });
    if (!(s.weight > 0.)) return false;
    a = s.a / s.weight;
    p = s.p / s.weight;
    return true;
  }

  Point_hash_grid<m> grid_;
  std::vector<Matrix, Eigen::aligned_allocator<Matrix>> normal_projectors_;
  std::vector<double> widths_;  // per point, where some points are sparse (else empty)
  double h_ = 0.;
  double h_max_ = 0.;
  int d_ = 1;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_IMPLICIT_SURFACE_H
