// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The local fits of the Alexa-Adamson projector (Alexa_adamson_projector.h):
// the frame of the points around x (their weighted average a(x) and the
// eigenvectors of their weighted covariance), the quadric fitted to their
// normal coordinates in that frame, its Jacobian, its points above and
// nearest to x, and the noise estimate from the residuals of the fits.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_QUADRIC_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_QUADRIC_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The frames and quadric fits of `Alexa_adamson_projector` over the points
/// of `grid`, for a d-manifold of R^m: Gaussian weights of support `support`
/// times their width, quadrics in the monomials of the tangent coordinates
/// scaled by the projector's width `h`.  A view of the projector's state
/// (it holds a reference to the grid), made for each query.
template <int m>
class Local_quadric {
 public:
  typedef Meshless_subdivision::Vector<m> Vector;
  typedef Eigen::Matrix<double, m, m> Matrix;

  // The sizes of the quadric fits depend on the manifold dimension d, known
  // at run time, but are bounded by m: these types keep them off the heap.
  static constexpr int max_terms = 1 + (m - 1) + (m - 1) * m / 2;  // of the quadric in d <= m-1 variables
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, m, 1> Small_vector;                 // d or m-d values
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, m, m> Small_matrix;   // (m-d) x d, d x d
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_terms, 1> Terms;               // the monomials
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_terms, max_terms> Terms_matrix;
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_terms, m> Coefficients;

  struct Frame {
    Vector a;
    Matrix basis;  // the eigenvectors, by increasing eigenvalue: the normal space first
    std::vector<std::pair<std::size_t, double>> near;
  };

  Local_quadric(const Point_hash_grid<m>& grid, int d, double support, double h)
      : grid_(grid), d_(d), support_(support), h_(h) {}

  // the index of the point of largest weight (the nearest) in a frame
  static std::size_t nearest_in(const Frame& f) {
    return std::max_element(f.near.begin(), f.near.end(), [](const auto& a, const auto& b) {
             return a.second < b.second;
           })->first;
  }

  // the frame at x with the Gaussian width h (at most h_)
  bool frame(const Vector& x, Frame& f, double h) const {
    double wsum = 0.;
    f.a.setZero();
    f.near.clear();
    const double inv_h2 = 1. / (h * h);
    grid_.for_each_in_ball(x, support_ * h, [&](std::size_t j, double d2) {
      const double w = std::exp(-d2 * inv_h2);
      f.near.push_back({j, w});
      wsum += w;
      f.a += w * grid_.points()[j];
    });
    if (f.near.size() < static_cast<std::size_t>(d_ + 1) || !(wsum > 0.)) return false;
    f.a /= wsum;
    Matrix cov = Matrix::Zero();
    for (const auto& e : f.near) {
      const Vector dd = grid_.points()[e.first] - f.a;
      cov.noalias() += e.second * dd * dd.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Matrix> es(cov);
    f.basis = es.eigenvectors();
    return true;
  }

  // the monomials 1, u_i / h, u_i u_l / h^2 (i <= l) of tangent coordinates u
  void monomials(const Small_vector& u, Terms& row) const {
    const int d = d_;
    row.resize(1 + d + d * (d + 1) / 2);
    row[0] = 1.;
    int k = 1;
    for (int i = 0; i < d; ++i) row[k++] = u[i] / h_;
    for (int i = 0; i < d; ++i)
      for (int l = i; l < d; ++l) row[k++] = u[i] * u[l] / (h_ * h_);
  }

  // the weighted least-squares fit, in the frame at a(y), of the normal
  // coordinates of the points as a quadratic function of their tangent
  // coordinates: `coef` (one column per normal coordinate) multiplies the
  // monomials; false when the points are too few or degenerate
  bool fit_quadric(const Frame& f, Coefficients& coef) const {
    const int d = d_, c = m - d;
    const int q = 1 + d + d * (d + 1) / 2;
    if (f.near.size() < static_cast<std::size_t>(2 * q)) return false;
    const auto n = f.basis.leftCols(c);
    const auto t = f.basis.rightCols(d);
    Terms_matrix ata = Terms_matrix::Zero(q, q);
    Coefficients atb = Coefficients::Zero(q, c);
    if (d == 2 && c == 1) {  // a surface in R^3: the same sums, with the sizes known to the compiler
      accumulate<6, 1>(f, ata, atb);
    } else {
      Terms row;
      for (const auto& e : f.near) {
        const Vector dd = grid_.points()[e.first] - f.a;
        monomials(t.transpose() * dd, row);
        const Small_vector v = n.transpose() * dd;
        // the lower triangle of ata, the only part the LDLT reads
        for (int i = 0; i < q; ++i) {
          const double wr = e.second * row[i];
          for (int j = 0; j <= i; ++j) ata(i, j) += wr * row[j];
          for (int k = 0; k < c; ++k) atb(i, k) += wr * v[k];
        }
      }
    }
    Eigen::LDLT<Terms_matrix, Eigen::Lower> ldlt(ata);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return false;
    coef = ldlt.solve(atb);
    return coef.allFinite();
  }

  // the Jacobian (rows: the c normal coordinates) at tangent coordinates u
  // of the quadric H(u) = coef^T monomials(u); `jac` has c rows and d columns
  void quadric_jacobian(const Coefficients& coef, const Small_vector& u, Small_matrix& jac) const {
    const int d = d_;
    for (int k = 0; k < jac.rows(); ++k) {
      for (int i = 0; i < d; ++i) jac(k, i) = coef(1 + i, k) / h_;
      int idx = 1 + d;
      for (int i = 0; i < d; ++i)
        for (int l = i; l < d; ++l, ++idx) {
          const double a = coef(idx, k) / (h_ * h_);
          jac(k, i) += a * u[l];  // d(u_i u_l)/du_i = u_l (2 u_i when l = i)
          jac(k, l) += a * u[i];
        }
    }
  }

  // the point of the quadric above the tangent coordinates of x
  Vector quadric_above(const Frame& f, const Coefficients& coef, const Vector& x) const {
    const int d = d_, c = m - d;
    const Small_vector ux = f.basis.rightCols(d).transpose() * (x - f.a);
    Terms row;
    monomials(ux, row);
    return f.a + f.basis.rightCols(d) * ux + f.basis.leftCols(c) * (coef.transpose() * row);
  }

  // the point of the quadric nearest to x: Newton's method on
  // F(u) = |u - u_x|^2 / 2 + |H(u) - v_x|^2 / 2 in the frame's tangent (u)
  // and normal (H(u), the quadric's height) coordinates, from the tangent
  // coordinates of y, with Gauss-Newton steps where the Hessian is not
  // positive (near a focal point of the quadric) and a line search on F
  Vector nearest_on_quadric(const Frame& f, const Coefficients& coef, const Vector& x, const Vector& y) const {
    const int d = d_, c = m - d;
    const auto n = f.basis.leftCols(c);
    const auto t = f.basis.rightCols(d);
    const Small_vector ux = t.transpose() * (x - f.a), vx = n.transpose() * (x - f.a);
    // H(u) = coef^T row(u), with Jacobian J (c x d)
    Terms row;
    auto height = [&](const Small_vector& u) {
      monomials(u, row);
      return Small_vector(coef.transpose() * row);
    };
    auto objective = [&](const Small_vector& u) {
      return 0.5 * ((u - ux).squaredNorm() + (height(u) - vx).squaredNorm());
    };
    const double h2 = h_ * h_;
    Small_vector u = t.transpose() * (y - f.a);
    double fu = objective(u);
    Small_matrix jac(c, d), curvature(d, d);
    for (int it = 0; it < 30; ++it) {
      const Small_vector r = height(u) - vx;
      // J, and sum_k r_k Hess(H_k) (constant Hessians: H is quadratic)
      quadric_jacobian(coef, u, jac);
      curvature.setZero();
      for (int k = 0; k < c; ++k) {
        int idx = 1 + d;
        for (int i = 0; i < d; ++i)
          for (int l = i; l < d; ++l, ++idx) {
            const double a = coef(idx, k) / h2;
            curvature(i, l) += r[k] * a;
            curvature(l, i) += r[k] * a;
          }
      }
      const Small_vector grad = (u - ux) + jac.transpose() * r;
      const Small_matrix gn = Small_matrix::Identity(d, d) + jac.transpose() * jac;
      const Small_matrix full = gn + curvature;
      Small_vector step;
      Eigen::LLT<Small_matrix> llt(full);
      if (llt.info() == Eigen::Success)
        step = -llt.solve(grad);
      else
        step = -gn.llt().solve(grad);
      bool moved = false;
      for (double s = 1.; s > 1e-3; s *= 0.5) {
        const Small_vector u1 = u + s * step;
        const double f1 = objective(u1);
        if (f1 <= fu) {
          u = u1;
          fu = f1;
          moved = true;
          break;
        }
      }
      if (!moved || step.norm() < 1e-12 * h_) break;
    }
    return f.a + t * u + n * height(u);
  }

  // the weighted RMS distance of the points of the frame of width h at x
  // to the quadric fitted there (-1: no fit)
  double quadric_residual(const Vector& x, double h) const {
    const int d = d_, c = m - d;
    Frame f;
    Coefficients coef;
    Terms row;
    if (!frame(x, f, h) || !fit_quadric(f, coef)) return -1.;
    const auto n = f.basis.leftCols(c);
    const auto t = f.basis.rightCols(d);
    double sum = 0., weight = 0.;
    for (const auto& e : f.near) {
      const Vector dd = grid_.points()[e.first] - f.a;
      monomials(t.transpose() * dd, row);
      const Small_vector r = n.transpose() * dd - coef.transpose() * row;
      sum += e.second * r.squaredNorm();
      weight += e.second;
    }
    return weight > 0. ? std::sqrt(sum / weight) : -1.;
  }

  // the noise estimate of `points`, of mean nearest-neighbour distance
  // `spacing` (see Alexa_adamson_projector::noise_level()), 0 when they do
  // not look noisy
  double estimate_noise(const Point_vector<m>& points, double spacing) const {
    const std::size_t stride = std::max<std::size_t>(1, points.size() / noise_samples);
    std::vector<double> rms;
    std::size_t sampled = 0;
    for (std::size_t i = 0; i < points.size(); i += stride) {
      const double r1 = quadric_residual(points[i], spacing), r15 = quadric_residual(points[i], 1.5 * spacing);
      if (r1 < 0. || r15 < 0.) continue;
      ++sampled;
      if (r15 < noise_growth * r1 && r1 > noise_floor * spacing) rms.push_back(r1);
    }
    if (sampled == 0 || double(rms.size()) <= noisy_fraction * double(sampled)) return 0.;
    std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
    return rms[rms.size() / 2];
  }

  // the noise estimate's constants (see Alexa_adamson_projector::noise_level())
  static constexpr std::size_t noise_samples = 500;
  static constexpr double noise_growth = 1.75, noise_floor = 0.02, noisy_fraction = 0.5;

 private:
  // the sums of fit_quadric() for Q monomials and C normal coordinates
  // known at compile time, in the same order and so with the same values
  template <int Q, int C>
  void accumulate(const Frame& f, Terms_matrix& ata, Coefficients& atb) const {
    const int d = d_;
    const auto n = f.basis.leftCols(C);
    const auto t = f.basis.rightCols(d);
    double a[Q][Q] = {}, b[Q][C] = {};
    Terms row;
    for (const auto& e : f.near) {
      const Vector dd = grid_.points()[e.first] - f.a;
      monomials(t.transpose() * dd, row);
      const Small_vector v = n.transpose() * dd;
      double r[Q], nv[C];
      for (int i = 0; i < Q; ++i) r[i] = row[i];
      for (int k = 0; k < C; ++k) nv[k] = v[k];
      for (int i = 0; i < Q; ++i) {
        const double wr = e.second * r[i];
        for (int j = 0; j <= i; ++j) a[i][j] += wr * r[j];
        for (int k = 0; k < C; ++k) b[i][k] += wr * nv[k];
      }
    }
    for (int i = 0; i < Q; ++i) {
      for (int j = 0; j <= i; ++j) ata(i, j) = a[i][j];
      for (int k = 0; k < C; ++k) atb(i, k) = b[i][k];
    }
  }

  const Point_hash_grid<m>& grid_;
  int d_;
  double support_;
  double h_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_LOCAL_QUADRIC_H
