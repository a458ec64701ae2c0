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
#include <CGAL/Meshless_subdivision/internal/Local_quadric.h>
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
  /// fast-marching oracle's band measures it), and, when `local_spacings` is
  /// not null, every point's local spacing (see `local_spacing()`): no
  /// nearest-neighbour search is run again.  A negative `mean_spacing` means
  /// "not known".
  void reset(const Point_vector<m>& points, double mean_spacing,
             const std::vector<double>* local_spacings = nullptr) {
    if (points.size() < static_cast<std::size_t>(parameters_.manifold_dimension + 1))
      throw std::invalid_argument("the Alexa-Adamson projector needs at least " +
                                  std::to_string(parameters_.manifold_dimension + 1) + " points");
    if (local_spacings && local_spacings->size() != points.size())
      throw std::invalid_argument("local_spacings has " + std::to_string(local_spacings->size()) +
                                  " values for " + std::to_string(points.size()) + " points");
    h_ = parameters_.bandwidth;
    spacing_ = 0.;
    const bool local = !(h_ > 0.) && parameters_.sparse_spacing_ratio > 0.;
    std::vector<double> own_local;
    if (!(h_ > 0.) || parameters_.reach > 0.) {
      if (mean_spacing >= 0. && (local_spacings || !local)) {
        spacing_ = mean_spacing;
      } else {
        internal::K_nearest_neighbors<m> knn;
        const std::size_t k = std::min<std::size_t>(local ? local_spacing_neighbors : 1, points.size() - 1);
        knn.compute(points, k);
        double s = 0.;
        for (std::size_t i = 0; i < points.size(); ++i) s += knn.distance[i * k];
        spacing_ = mean_spacing >= 0. ? mean_spacing : s / double(points.size());
        if (local) own_local = internal::local_spacings(knn);
        if (local) local_spacings = &own_local;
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
      if (!refines) noise_ = quadric(h_).estimate_noise(points, spacing_);
      if (noise_ > 0.) {
        h_ = std::min(parameters_.noisy_bandwidth_factor,
                      parameters_.bandwidth_factor + noise_bandwidth_slope * noise_ / spacing_) *
             spacing_;
        grid_.build(points, parameters_.support * h_);
      }
    }
    // wider where the points are sparse (see Alexa_adamson_parameters::sparse_spacing_ratio)
    widths_.clear();
    h_max_ = h_;
    if (local && local_spacings) {
      const double limit = parameters_.sparse_spacing_ratio * spacing_;
      const double most = *std::max_element(local_spacings->begin(), local_spacings->end());
      if (most > limit) {
        widths_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
          widths_[i] = h_ * internal::sparse_width_factor((*local_spacings)[i], spacing_, parameters_.sparse_spacing_ratio);
        h_max_ = 2. * h_ * internal::sparse_width_factor(most, spacing_, parameters_.sparse_spacing_ratio);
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

  /// returns the Gaussian width h (where the points are not sparse; see `bandwidth_at()`).
  double bandwidth() const { return h_; }
  /// returns the Gaussian width used for the projection of `x`: h, or the
  /// wider one of the point of the cloud nearest to `x` where the points
  /// are sparse (see `Alexa_adamson_parameters::sparse_spacing_ratio`).
  double bandwidth_at(const Vector& x) const {
    if (widths_.empty()) return h_;
    // the width of the nearest point, and at least half the distance to
    // the `support_points`-th nearest (a hole of the sampling)
    // (within 2 h of x, k points leave h as it is: the first query, of
    // about 27 points on an even sampling, decides for almost every x)
    thread_local std::vector<std::pair<double, std::size_t>> near;
    const std::size_t k = std::min<std::size_t>(support_points, grid_.points().size());
    double radius = 2. * h_;
    for (;; radius *= 2.) {
      near.clear();
      grid_.for_each_in_ball(x, radius, [&](std::size_t j, double d2) { near.push_back({d2, j}); });
      if (near.size() >= k || radius > parameters_.support * h_max_) break;
    }
    if (near.empty()) return h_;
    const auto nearest = *std::min_element(near.begin(), near.end());
    double h = widths_[nearest.second];
    if (near.size() >= k && radius > 2. * h_) {
      std::nth_element(near.begin(), near.begin() + (k - 1), near.end());
      h = std::max(h, 0.5 * std::sqrt(near[k - 1].first));
    }
    return std::min(h, h_max_);
  }
  /// returns whether some points have a width wider than h (sparse parts).
  bool has_local_bandwidths() const { return !widths_.empty(); }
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
    if (!frame(x, f, bandwidth_at(x))) return false;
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
    const double h = bandwidth_at(x);
    Frame f;
    if (!frame(x, f, h)) return false;
    const Vector n0 = f.basis.col(0);
    Coefficients coef;
    if (!quadric(h).fit_quadric(f, coef)) {
      n = n0;
      return true;
    }
    // the surface a + t u + n0 H(u) has the normal n0 - t grad H(u)
    const auto t = f.basis.rightCols(d);
    Small_matrix jac(1, d);
    quadric(h).quadric_jacobian(coef, Small_vector(t.transpose() * (x - f.a)), jac);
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
    const double h = bandwidth_at(x);
    Frame f;
    if (!frame(x, f, h)) return false;
    Coefficients coef;
    const bool fitted = quadric(h).fit_quadric(f, coef);
    tangent_of(f, fitted ? &coef : nullptr, x, tangent, h);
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
    const double h = bandwidth_at(x);
    try {
      y = iterate(x, parameters_.step, h, true);
    } catch (const std::runtime_error&) {
      return false;
    }
    if (!(parameters_.reach > 0.)) return true;
    const double reach = reach_at(h);
    return nearest_distance(y, reach) <= reach;
  }

  /// as `project_nearby(x, y)`, and sets the d columns of `tangent` to an
  /// orthonormal basis of the tangent space at `y` of the quadric fitted in
  /// the iteration's last frame: what `tangent_basis(y, tangent)` gives, to
  /// the iteration's tolerance, without fitting it again.  Thread-safe.
  bool project_nearby(const Vector& x, Vector& y, Eigen::Matrix<double, m, Eigen::Dynamic>& tangent) const {
    if (parameters_.step == Projection_step::plane)  // (no quadric in the iteration)
      return project_nearby(x, y) && tangent_basis(y, tangent);
    const double h = bandwidth_at(x);
    Last_fit last;
    try {
      y = iterate(x, parameters_.step, h, true, &last);
    } catch (const std::runtime_error&) {
      return false;
    }
    tangent_of(last.frame, last.fitted ? &last.coef : nullptr, y, tangent, h);
    if (!(parameters_.reach > 0.)) return true;
    const double reach = reach_at(h);
    return nearest_distance(y, reach) <= reach;
  }

  /// returns the projection of `x` onto the implicit surface.
  /// Throws `std::runtime_error` when `x` is farther than the support from the points.
  Vector project(const Vector& x) const {
    const Projection_step step = parameters_.step;
    const double h = bandwidth_at(x);
    if (!(parameters_.reach > 0.)) return iterate(x, step, h);
    const double reach = reach_at(h);
    Vector best;
    double best_d = std::numeric_limits<double>::infinity();
    // the iteration from `start`; true when it ends within reach of a point
    // (it is then `best`), else `best` keeps the end nearest to a point
    auto ends_within_reach = [&](const Vector& start, Projection_step with) {
      Vector z;
      try {
        z = iterate(start, with, h);
      } catch (const std::runtime_error&) {  // the iteration left the cloud's support
        return false;
      }
      const double dz = nearest_distance(z, std::max(reach, parameters_.support * h));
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
    if (!frame(x, f, h)) throw_far(x, h);
    const Vector q = grid_.points()[Quadric::nearest_in(f)];
    if (frame(q, f, h)) {  // else q is a stray point, without the neighbours of a tangent plane
      const auto n = f.basis.leftCols(m - parameters_.manifold_dimension);
      if (ends_within_reach(Vector(x - n * (n.transpose() * (x - q))), step)) return best;
    }
    if (!(best_d < std::numeric_limits<double>::infinity())) throw_far(x, h);
    return best;
  }

 private:
  typedef internal::Local_quadric<m> Quadric;
  typedef typename Quadric::Small_vector Small_vector;
  typedef typename Quadric::Small_matrix Small_matrix;
  typedef typename Quadric::Coefficients Coefficients;
  typedef typename Quadric::Frame Frame;

  // the frames and fits over the points of the last reset(), at the width h
  Quadric quadric(double h) const { return Quadric(grid_, parameters_.manifold_dimension, parameters_.support, h); }

  // the reach of a projection at the width h: wider where the points are sparse
  double reach_at(double h) const { return parameters_.reach * spacing_ * (h / h_); }



  // the distance from y to the nearest point within `radius` (infinity: none)
  double nearest_distance(const Vector& y, double radius) const {
    double d2 = std::numeric_limits<double>::infinity();
    grid_.for_each_in_ball(y, radius, [&](std::size_t, double e2) { d2 = std::min(d2, e2); });
    return std::sqrt(d2);
  }

  // Algorithm 3, with the changes of the parameters and the step `step`,
  // from x (from_x: started at x itself)
  // the frame and the quadric of an iteration's last step
  struct Last_fit {
    Frame frame;
    Coefficients coef;
    bool fitted = false;
  };

  // sets `tangent` to an orthonormal basis of the tangent space at x of the
  // quadric `coef` fitted in frame f (of f's tangent space without one)
  void tangent_of(const Frame& f, const Coefficients* coef, const Vector& x,
                  Eigen::Matrix<double, m, Eigen::Dynamic>& tangent, double h) const {
    const int d = parameters_.manifold_dimension, c = m - d;
    const auto n = f.basis.leftCols(c);
    const auto t = f.basis.rightCols(d);
    if (!coef) {
      tangent = t;
      return;
    }
    // the surface a + t u + n H(u) has the tangent vectors t_i + n dH/du_i
    Small_matrix jac(c, d);
    quadric(h).quadric_jacobian(*coef, Small_vector(t.transpose() * (x - f.a)), jac);
    Eigen::Matrix<double, m, Eigen::Dynamic> span = t + n * jac;
    // Gram-Schmidt (d <= m - 1 columns, nearly orthonormal already)
    for (int i = 0; i < d; ++i) {
      for (int l = 0; l < i; ++l) span.col(i) -= span.col(l).dot(span.col(i)) * span.col(l);
      span.col(i).normalize();
    }
    tangent = span;
  }

  // Algorithm 3 from x at the width h (from a(x), or the point nearest to
  // it, unless from_x); `last`, when given, gets the frame and fit of the last step
  Vector iterate(const Vector& x, Projection_step step, double h, bool from_x = false, Last_fit* last = nullptr) const {
    const int d = parameters_.manifold_dimension, c = m - d;
    Frame local;
    Frame& f = last ? last->frame : local;
    Vector y = x;
    if (!from_x) {
      if (!frame(x, f, h)) throw_far(x, h);
      y = f.a;  // Algorithm 3, line 1
      if (parameters_.start_at_nearest_point) y = grid_.points()[Quadric::nearest_in(f)];
    }
    const double eps = parameters_.tolerance * h;
    const Quadric fits = quadric(h);
    for (int it = 0; it < parameters_.max_iterations; ++it) {
      if (!frame(y, f, h)) throw_far(y, h);
      const auto n = f.basis.leftCols(c);
      if (step == Projection_step::plane) {
        if ((n.transpose() * (f.a - y)).norm() < eps) break;
        y = x - n * (n.transpose() * (x - f.a));  // onto the support plane through a(y), normal space at y
        continue;
      }
      Vector s;
      Coefficients local_coef;
      Coefficients& coef = last ? last->coef : local_coef;
      const bool fitted = fits.fit_quadric(f, coef);
      if (last) last->fitted = fitted;
      if (!fitted)  // too few points for the quadric: the plane
        s = x - n * (n.transpose() * (x - f.a));
      else
        s = step == Projection_step::nearest_point_on_quadric ? fits.nearest_on_quadric(f, coef, x, y)
                                                              : fits.quadric_above(f, coef, x);
      const double moved = (s - y).norm();
      y = s;
      if (moved < eps) break;
    }
    return y;
  }

  bool frame(const Vector& x, Frame& f, double h) const { return quadric(h).frame(x, f, h); }

  [[noreturn]] void throw_far(const Vector& x, double h) const {
    std::ostringstream os;
    os << "cannot project (" << x.transpose() << "): it is farther than " << parameters_.support * h
       << " from the point cloud";
    throw std::runtime_error(os.str());
  }

  // the bandwidth factor grows by this much per unit of noise / spacing (see
  // Alexa_adamson_parameters::noisy_bandwidth_factor)
  static constexpr double noise_bandwidth_slope = 25.;

  // the neighbours of a point's local spacing (see local_spacings())
  static constexpr std::size_t local_spacing_neighbors = 8;
  // where the points are sparse, the support of a projection holds this many points within 2 h
  static constexpr std::size_t support_points = 10;

  Alexa_adamson_parameters parameters_;
  double h_ = 0.;
  double h_max_ = 0.;
  double spacing_ = 0.;
  double noise_ = 0.;
  std::vector<double> widths_;  // per point, where some points are sparse (else empty)
  internal::Point_hash_grid<m> grid_;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PROJECTOR_H
