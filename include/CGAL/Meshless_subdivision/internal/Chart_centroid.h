// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The weighted geodesic centroid of a small neighbourhood on the local chart
// of the projector's surface: the Karcher mean by the fixed-point iteration
// g <- P(g + sum_k w_k log_g(p_k)), the logarithm taken to second order from
// each point's chord and its offset from the tangent space at g.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_CENTROID_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_CENTROID_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/projector_members.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The settings of `chart_centroid()`.
struct Chart_settings {
  /// the largest bend 2 delta / c of a point of the neighbourhood (c: its
  /// chord from g, delta: its offset from the tangent space at g; the
  /// curvature times the chord of the circle through the point tangent at g)
  double max_bend = 0.5;
  /// the bend of a point nearer to g than this is measured as if its chord
  /// were this long: its offset then comes from the points' own distance to
  /// the surface rather than from the curvature
  double min_chord = 0.;
  /// the iteration stops when its step is shorter than this
  double tolerance = 0.;
  /// the most steps
  int max_steps = 8;
};

/// The logarithm at g, to second order, of a point at chord e = p - g
/// (`chord2` = |e|^2) with tangent part `u`: along u, the length of the arc
/// of the circle tangent to u at g through p, s = asin(kappa |u|) / kappa
/// with kappa = 2 delta / |e|^2 (delta: the offset of p from the tangent
/// space), exact on a sphere.  A point nearer than `min_chord` is taken at
/// that chord: kappa = 2 delta / min_chord^2, so that a point off the
/// surface by delta, near g, pulls by its tangent distance.  Returns false
/// when the bend kappa max(|e|, min_chord) exceeds `max_bend`.
/// `bend`, if given, is raised to the point's bend.
template <class Small>
bool chart_logarithm(double chord2, const Small& u, double max_bend, double min_chord, Small& log,
                     double* bend = nullptr) {
  const double t2 = u.squaredNorm();
  if (!(t2 > 0.)) {
    log = Small::Zero(u.size());
    return !(chord2 > 0.);  // (a point straight above g: no direction)
  }
  const double c = std::max(std::sqrt(chord2), min_chord), t = std::sqrt(t2);
  const double delta = std::sqrt(std::max(0., chord2 - t2));
  const double kappa = 2. * delta / (c * c);
  if (!(kappa * c <= max_bend)) return false;
  if (bend) *bend = std::max(*bend, kappa * c);
  const double x = kappa * t;  // <= kappa c <= max_bend
  if (!(x < 1.)) return false;
  const double ratio = x > 1e-4 ? std::asin(x) / x : 1. + x * x / 6.;
  log = ratio * u;
  return true;
}

/// Computes in `g` the weighted Karcher mean of the points `indices` of
/// `points` with weights `weights` (summing to 1) on the surface of
/// `projector`: from g_0, the projection of their weighted Euclidean
/// centroid, by the iteration g <- P(g + T v), v = sum_k w_k log_g(p_k) in
/// the tangent basis T at g.  The iteration contracts by about the square
/// of the largest bend b of the mask a step: it stops when the step is below
/// `settings.tolerance`, or when the step just taken times b^2 is (the next
/// one would be shorter).  Returns false, `g` unspecified, when the chart
/// cannot be trusted: a point bends more than `settings.max_bend` away from
/// the tangent space at g (a neighbourhood large against the curvature
/// radius, across a sharp feature, or reaching another sheet), a projection
/// fails, or the iteration does not settle within `settings.max_steps`.
template <int m, class Projector>
bool chart_centroid(const Projector& projector, const Point_vector<m>& points,
                    const std::vector<std::size_t>& indices, const std::vector<double>& weights,
                    const Chart_settings& settings, Vector<m>& g) {
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, m, 1> Small;
  Vector<m> euclidean = Vector<m>::Zero();
  for (std::size_t k = 0; k < indices.size(); ++k) euclidean += weights[k] * points[indices[k]];
  // (each projection gives the tangent space at its end, from its last fit)
  Eigen::Matrix<double, m, Eigen::Dynamic> tangent;
  if (!project_nearby_with_tangent<m>(projector, euclidean, g, tangent)) return false;
  Small u, log, v;
  for (int step = 0; step < settings.max_steps; ++step) {
    v = Small::Zero(tangent.cols());
    double bend = 0.;
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const Vector<m> e = points[indices[k]] - g;
      u = tangent.transpose() * e;
      if (!chart_logarithm(e.squaredNorm(), u, settings.max_bend, settings.min_chord, log, &bend)) return false;
      v += weights[k] * log;
    }
    const double length = v.norm();
    if (!std::isfinite(length)) return false;
    if (!(length >= settings.tolerance)) return true;
    if (!project_nearby_with_tangent<m>(projector, Vector<m>(g + tangent * v), g, tangent)) return false;
    if (length * bend * bend < settings.tolerance) return true;
  }
  return false;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_CENTROID_H
