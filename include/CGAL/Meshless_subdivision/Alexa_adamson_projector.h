// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The almost orthogonal projection of Alexa and Adamson onto the implicit
// surface of a point cloud (paper Sec. 6.2.4, Algorithm 3), in any
// dimension and codimension.

#ifndef CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PROJECTOR_H
#define CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PROJECTOR_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_parameters.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <Eigen/Eigenvalues>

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
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionProjectors
/// Model of `Projector`: the almost orthogonal projection of Alexa and
/// Adamson onto the implicit surface of a point cloud (paper Algorithm 3),
/// generalised to a d-manifold in R^m.  With Gaussian weights
/// theta(d) = exp(-d^2/h^2), the weighted average is a(x) and the normal
/// space N(x) is spanned by the m-d eigenvectors of smallest eigenvalue of the
/// weighted covariance of the points about a(x).  Starting at x' = a(x), the
/// projection iterates x' = x - N N^T (x - a(x')), N taken at x', until
/// |N^T (a(x') - x')| < tolerance * h: x' is then on the surface
/// {y : N(y)^T (a(y) - y) = 0} and x' - x lies in the normal space at x'.
/// By default the iteration starts at the point of the cloud nearest to x
/// instead (`start_at_nearest_point`), which keeps points between the
/// faces of a thin part off the spurious sheet midway between them.
///
/// With `Projection_step::quadric` (the default) each iteration goes instead to the
/// quadric fitted to the normal coordinates of the points in the frame at
/// a(x'), above the tangent coordinates of x, until x' moves less than
/// tolerance * h: the same frame, without the h^2/(2R) inward bias of the
/// plane through a(x').  That step moves x' around a surface of curvature
/// radius R by -D/R times its offset (D: the distance from x to the
/// surface), which does not contract from D >= R, as between the thin legs
/// of a shape whose radius is about h.  With `Projection_step::nearest_point_on_quadric`
/// the step goes to the quadric's point nearest to x instead, so that
/// x' - x is normal to the fitted surface and the iteration converges from
/// any distance on the convex side of a surface (not the default: see
/// the parameter).
///
/// A projection should end within `reach` (1.2) mean nearest-neighbour
/// distances of a point of the cloud, as almost every point of the sampled
/// surface is; one that ends farther, on a sheet of the implicit surface
/// away from the points (across a gap between thin parts, near the axis of
/// a part sampled by a few points around), or that leaves the cloud's
/// support, is done again: with the nearest-point step, then from the foot
/// of x on the tangent plane at its nearest point.  When neither ends within
/// reach (a sparse spot of the cloud), the end nearest to a point is kept.
///
/// By default h = 1.5 times the mean nearest-neighbour distance of the
/// points: wide enough that a(x) averages over a few rings of neighbours
/// (a smooth surface, a stable covariance), narrow enough that a(x) stays
/// within about h^2 / (2 R) of a surface of curvature radius R.
/// `project()` is const and thread-safe.
/// \cgalModels `Projector`
/// \tparam m the ambient dimension.
template <int m>
class Alexa_adamson_projector {
 public:
  /// the ambient dimension m
  static constexpr int dimension = m;
  /// a point of R^m
  typedef Meshless_subdivision::Vector<m> Vector;
  /// an m x m matrix
  typedef Eigen::Matrix<double, m, m> Matrix;

  /// creates a projector with the settings `parameters`.
  explicit Alexa_adamson_projector(const Alexa_adamson_parameters& parameters = Alexa_adamson_parameters())
      : parameters_(parameters) {
    if (parameters_.manifold_dimension < 1 || parameters_.manifold_dimension >= m)
      throw std::invalid_argument("the manifold dimension must be in [1, " + std::to_string(m - 1) + "]");
  }

  /// rebuilds the neighbourhood search structure over `points` and chooses h.
  void reset(const Point_vector<m>& points) { reset(points, -1.); }

  /// the same as `reset(points)`, given the mean distance from a point of
  /// `points` to its nearest neighbour when the caller has it (the
  /// fast-marching oracle's band measures it): no nearest-neighbour search is
  /// run again.  A negative `mean_spacing` means "not known".
  void reset(const Point_vector<m>& points, double mean_spacing) {
    if (points.size() < static_cast<std::size_t>(parameters_.manifold_dimension + 1))
      throw std::invalid_argument("the Alexa-Adamson projector needs at least " +
                                  std::to_string(parameters_.manifold_dimension + 1) + " points");
    h_ = parameters_.bandwidth;
    spacing_ = 0.;
    if (!(h_ > 0.) || parameters_.reach > 0.) {
      if (mean_spacing >= 0.) {
        spacing_ = mean_spacing;
      } else {
        internal::K_nearest_neighbors<m> knn;
        knn.compute(points, 1);
        double s = 0.;
        for (double d : knn.distance) s += d;
        spacing_ = s / double(points.size());
      }
    }
    if (!(h_ > 0.)) {
      h_ = parameters_.bandwidth_factor * spacing_;
      if (!(h_ > 0.)) throw std::invalid_argument("the points are all the same point");
    }
    // a refinement of the previous points (they are its first points, as
    // the engine's refined levels are) keeps their noise estimate: its new
    // points are centroids, smoother than the noise its old points still carry
    const Point_vector<m>& previous = grid_.points();
    const bool refines = !previous.empty() && points.size() > previous.size() &&
                         std::equal(previous.begin(), previous.end(), points.begin());
    // (the noise estimate fits at widths up to 1.5 s: the grid's cells hold that support)
    const bool adapts = !(parameters_.bandwidth > 0.) && parameters_.noisy_bandwidth_factor > parameters_.bandwidth_factor;
    grid_.build(points, parameters_.support * (adapts ? std::max(h_, 1.5 * spacing_) : h_));
    if (!refines) noise_ = 0.;
    if (adapts) {
      if (!refines) noise_ = estimate_noise(points);
      if (noise_ > 0.) {
        h_ = std::min(parameters_.noisy_bandwidth_factor,
                      parameters_.bandwidth_factor + noise_bandwidth_slope * noise_ / spacing_) *
             spacing_;
        grid_.build(points, parameters_.support * h_);
      }
    }
  }

  /// returns the noise estimate of the last `reset()` (0: the points do not
  /// look noisy), or of the reset before when the points of that one are the
  /// first points of this one, unchanged (a refinement of them).  At about 500 of the points, evenly spread over their
  /// order, the quadric is fitted with Gaussian widths s and 1.5 s (s: the
  /// mean nearest-neighbour distance) and the weighted RMS distance r of the
  /// frame's points to it is measured.  Noise leaves about the same r at
  /// both widths (a little more at 1.5 s, the fit's fewer degrees of freedom
  /// per point), while a smooth surface's higher orders, a sharp feature or
  /// a part thinner than the frame make r grow with the width; a point looks
  /// noisy when r(1.5 s) < 1.75 r(s) and r(s) > 0.02 s.  When more than half
  /// of them do, the estimate is the median r(s) over those (about 0.6
  /// sigma for Gaussian noise of deviation sigma, measured on the sphere).
  /// Measured on 1000 of the points: 64-82% of the points of the 2144-point
  /// sphere with radial noise of 0.003 to 0.022 look noisy, none of clean
  /// spheres of 150 to 8570 points, of tori and of knot1, 19% of fandisk's
  /// and 23% of camel's (their creases and thin legs).
  double noise_level() const { return noise_; }

  /// returns the Gaussian width h.
  double bandwidth() const { return h_; }
  /// returns the mean distance from a point to its nearest neighbour (0 when
  /// neither the bandwidth nor the reach needs it).
  double spacing() const { return spacing_; }
  /// returns the points of the last `reset()`.
  const Point_vector<m>& points() const { return grid_.points(); }

  /// computes a(x) and the orthonormal basis `normal` of the normal space
  /// at x (its m-d columns); returns false when fewer than d+1 points are
  /// within the support.
  bool average_and_normal(const Vector& x, Vector& a, Eigen::Matrix<double, m, Eigen::Dynamic>& normal) const {
    Frame f;
    if (!frame(x, f)) return false;
    a = f.a;
    normal = f.basis.leftCols(m - parameters_.manifold_dimension);
    return true;
  }

  /// sets `n` to the unit normal, either orientation, at `x` of the surface
  /// of a hypersurface's projector (manifold dimension m - 1): the normal,
  /// above the tangent coordinates of `x`, of the quadric that the
  /// projection fits in the frame at a(x) (the frame's normal where the fit
  /// fails); returns false when fewer than d+1 points are within the support.
  /// Throws `std::invalid_argument` when the manifold dimension is not m - 1.
  bool normal(const Vector& x, Vector& n) const {
    const int d = parameters_.manifold_dimension;
    if (d != m - 1)
      throw std::invalid_argument("normals are defined on hypersurfaces only (manifold dimension " +
                                  std::to_string(m - 1) + "); the projector's manifold dimension is " +
                                  std::to_string(d));
    Frame f;
    if (!frame(x, f)) return false;
    const Vector n0 = f.basis.col(0);
    Coefficients coef;
    if (!fit_quadric(f, coef)) {
      n = n0;
      return true;
    }
    // the surface a + t u + n0 H(u) has the normal n0 - t grad H(u)
    const auto t = f.basis.rightCols(d);
    Small_matrix jac(1, d);
    quadric_jacobian(coef, Small_vector(t.transpose() * (x - f.a)), jac);
    n = (n0 - t * jac.row(0).transpose()).normalized();
    return true;
  }

  /// sets the d columns of `tangent` to an orthonormal basis of the tangent
  /// space at `x` (a point on the surface: a projection) of the quadric that
  /// the projection fits in the frame at a(x), above the tangent coordinates
  /// of `x` (the frame's tangent space where the fit fails); returns false
  /// when fewer than d+1 points are within the support.  Any manifold
  /// dimension.  Thread-safe.
  bool tangent_basis(const Vector& x, Eigen::Matrix<double, m, Eigen::Dynamic>& tangent) const {
    const int d = parameters_.manifold_dimension, c = m - d;
    Frame f;
    if (!frame(x, f)) return false;
    const auto n = f.basis.leftCols(c);
    const auto t = f.basis.rightCols(d);
    Coefficients coef;
    if (!fit_quadric(f, coef)) {
      tangent = t;
      return true;
    }
    // the surface a + t u + n H(u) has the tangent vectors t_i + n dH/du_i
    Small_matrix jac(c, d);
    quadric_jacobian(coef, Small_vector(t.transpose() * (x - f.a)), jac);
    Eigen::Matrix<double, m, Eigen::Dynamic> span = t + n * jac;
    // Gram-Schmidt (d <= m - 1 columns, nearly orthonormal already)
    for (int i = 0; i < d; ++i) {
      for (int l = 0; l < i; ++l) span.col(i) -= span.col(l).dot(span.col(i)) * span.col(l);
      span.col(i).normalize();
    }
    tangent = span;
    return true;
  }

  /// sets `y` to the projection of `x`, a point near the surface (a small
  /// part of h off it, as the centroid of a few neighbouring points, or a
  /// short tangent step from a point of the surface), by the iteration of
  /// `project()` started at `x` itself rather than at the point of the cloud
  /// nearest to it: fewer iterations.  Returns false, `y` unspecified, when
  /// the iteration leaves the points' support or ends beyond `reach` of
  /// every point (`project()` then tries the other starts).  Thread-safe.
  bool project_nearby(const Vector& x, Vector& y) const {
    try {
      y = iterate(x, parameters_.step, true);
    } catch (const std::runtime_error&) {
      return false;
    }
    if (!(parameters_.reach > 0.)) return true;
    const double reach = parameters_.reach * spacing_;
    return nearest_distance(y, reach) <= reach;
  }

  /// returns the projection of `x` onto the implicit surface.
  /// Throws `std::runtime_error` when `x` is farther than the support from the points.
  Vector project(const Vector& x) const {
    const Projection_step step = parameters_.step;
    if (!(parameters_.reach > 0.)) return iterate(x, step);
    const double reach = parameters_.reach * spacing_;
    Vector best;
    double best_d = std::numeric_limits<double>::infinity();
    // the iteration from `start`; true when it ends within reach of a point
    // (it is then `best`), else `best` keeps the end nearest to a point
    auto ends_within_reach = [&](const Vector& start, Projection_step with) {
      Vector z;
      try {
        z = iterate(start, with);
      } catch (const std::runtime_error&) {  // the iteration left the cloud's support
        return false;
      }
      const double dz = nearest_distance(z, std::max(reach, parameters_.support * h_));
      if (dz < best_d || dz <= reach) {
        best = z;
        best_d = dz;
      }
      return dz <= reach;
    };
    if (ends_within_reach(x, step)) return best;
    // the iteration ended on a sheet of the implicit surface away from the
    // points, or left them: again with the nearest-point step (when the step
    // was the other), then from x's foot on the tangent plane at the point
    // nearest to x.  (Not from that point itself: where the surface is far
    // from the points, a sparse spot, it would land on the point.)
    if (step == Projection_step::quadric && ends_within_reach(x, Projection_step::nearest_point_on_quadric))
      return best;
    Frame f;
    if (!frame(x, f)) throw_far(x);
    const Vector q = grid_.points()[nearest_in(f)];
    if (frame(q, f)) {  // else q is a stray point, without the neighbours of a tangent plane
      const auto n = f.basis.leftCols(m - parameters_.manifold_dimension);
      if (ends_within_reach(Vector(x - n * (n.transpose() * (x - q))), step)) return best;
    }
    if (!(best_d < std::numeric_limits<double>::infinity())) throw_far(x);
    return best;
  }

 private:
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

  // the index of the point of largest weight (the nearest) in a frame
  static std::size_t nearest_in(const Frame& f) {
    return std::max_element(f.near.begin(), f.near.end(), [](const auto& a, const auto& b) {
             return a.second < b.second;
           })->first;
  }

  // the distance from y to the nearest point within `radius` (infinity: none)
  double nearest_distance(const Vector& y, double radius) const {
    double d2 = std::numeric_limits<double>::infinity();
    grid_.for_each_in_ball(y, radius, [&](std::size_t, double e2) { d2 = std::min(d2, e2); });
    return std::sqrt(d2);
  }

  // Algorithm 3, with the changes of the parameters and the step `step`,
  // from x (from_x: started at x itself)
  Vector iterate(const Vector& x, Projection_step step, bool from_x = false) const {
    const int d = parameters_.manifold_dimension, c = m - d;
    Frame f;
    Vector y = x;
    if (!from_x) {
      if (!frame(x, f)) throw_far(x);
      y = f.a;  // Algorithm 3, line 1
      if (parameters_.start_at_nearest_point) y = grid_.points()[nearest_in(f)];
    }
    const double eps = parameters_.tolerance * h_;
    for (int it = 0; it < parameters_.max_iterations; ++it) {
      if (!frame(y, f)) throw_far(y);
      const auto n = f.basis.leftCols(c);
      if (step == Projection_step::plane) {
        if ((n.transpose() * (f.a - y)).norm() < eps) break;
        y = x - n * (n.transpose() * (x - f.a));  // onto the support plane through a(y), normal space at y
        continue;
      }
      Vector s;
      Coefficients coef;
      if (!fit_quadric(f, coef))  // too few points for the quadric: the plane
        s = x - n * (n.transpose() * (x - f.a));
      else
        s = step == Projection_step::nearest_point_on_quadric ? nearest_on_quadric(f, coef, x, y)
                                                              : quadric_above(f, coef, x);
      const double moved = (s - y).norm();
      y = s;
      if (moved < eps) break;
    }
    return y;
  }

  bool frame(const Vector& x, Frame& f) const { return frame(x, f, h_); }

  // the frame at x with the Gaussian width h (at most h_)
  bool frame(const Vector& x, Frame& f, double h) const {
    double wsum = 0.;
    f.a.setZero();
    f.near.clear();
    const double inv_h2 = 1. / (h * h);
    grid_.for_each_in_ball(x, parameters_.support * h, [&](std::size_t j, double d2) {
      const double w = std::exp(-d2 * inv_h2);
      f.near.push_back({j, w});
      wsum += w;
      f.a += w * grid_.points()[j];
    });
    if (f.near.size() < static_cast<std::size_t>(parameters_.manifold_dimension + 1) || !(wsum > 0.)) return false;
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
    const int d = parameters_.manifold_dimension;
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
    const int d = parameters_.manifold_dimension, c = m - d;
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

  // the sums of fit_quadric() for Q monomials and C normal coordinates
  // known at compile time, in the same order and so with the same values
  template <int Q, int C>
  void accumulate(const Frame& f, Terms_matrix& ata, Coefficients& atb) const {
    const int d = parameters_.manifold_dimension;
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

  // the Jacobian (rows: the c normal coordinates) at tangent coordinates u
  // of the quadric H(u) = coef^T monomials(u); `jac` has c rows and d columns
  void quadric_jacobian(const Coefficients& coef, const Small_vector& u, Small_matrix& jac) const {
    const int d = parameters_.manifold_dimension;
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
    const int d = parameters_.manifold_dimension, c = m - d;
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
    const int d = parameters_.manifold_dimension, c = m - d;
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
    const int d = parameters_.manifold_dimension, c = m - d;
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

  // see noise_level(): the noise estimate, 0 when the points do not look noisy
  double estimate_noise(const Point_vector<m>& points) const {
    const std::size_t stride = std::max<std::size_t>(1, points.size() / noise_samples);
    std::vector<double> rms;
    std::size_t sampled = 0;
    for (std::size_t i = 0; i < points.size(); i += stride) {
      const double r1 = quadric_residual(points[i], spacing_), r15 = quadric_residual(points[i], 1.5 * spacing_);
      if (r1 < 0. || r15 < 0.) continue;
      ++sampled;
      if (r15 < noise_growth * r1 && r1 > noise_floor * spacing_) rms.push_back(r1);
    }
    if (sampled == 0 || double(rms.size()) <= noisy_fraction * double(sampled)) return 0.;
    std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
    return rms[rms.size() / 2];
  }

  // the noise estimate's constants (see noise_level())
  static constexpr std::size_t noise_samples = 500;
  static constexpr double noise_growth = 1.75, noise_floor = 0.02, noisy_fraction = 0.5;

  [[noreturn]] void throw_far(const Vector& x) const {
    std::ostringstream os;
    os << "cannot project (" << x.transpose() << "): it is farther than " << parameters_.support * h_
       << " from the point cloud";
    throw std::runtime_error(os.str());
  }

  // the bandwidth factor grows by this much per unit of noise / spacing (see
  // Alexa_adamson_parameters::noisy_bandwidth_factor)
  static constexpr double noise_bandwidth_slope = 25.;

  Alexa_adamson_parameters parameters_;
  double h_ = 0.;
  double spacing_ = 0.;
  double noise_ = 0.;
  internal::Point_hash_grid<m> grid_;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PROJECTOR_H
