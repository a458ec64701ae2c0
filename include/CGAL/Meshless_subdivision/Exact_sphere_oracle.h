// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The exact intrinsic geometry of the unit sphere S^{m-1} in R^m (paper Sec. 6.1).

#ifndef CGAL_MESHLESS_SUBDIVISION_EXACT_SPHERE_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_EXACT_SPHERE_ORACLE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Sphere_projector.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/point_order.h>

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_d.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// What `Exact_sphere_oracle::reset()` does with a point that is not on the unit sphere.
enum class Off_sphere_policy {
  refuse,  ///< throw `std::invalid_argument` naming the first such point
  project  ///< move it radially onto the sphere and count it (`number_of_projected_points()`)
};

namespace internal {

/// returns the great-circle distance between two unit vectors, accurate for
/// near and for nearly antipodal pairs.
template <int m>
double great_circle_distance(const Vector<m>& p, const Vector<m>& q) {
  return 2. * std::atan2((p - q).norm(), (p + q).norm());
}

/// returns log_g(p) on the unit sphere: the tangent vector at g pointing to p
/// whose length is the great-circle distance.
template <int m>
Vector<m> sphere_log(const Vector<m>& g, const Vector<m>& p) {
  const double c = g.dot(p);
  Vector<m> v = p - c * g;
  const double s = v.norm();
  if (s == 0.) return Vector<m>::Zero();
  return (std::atan2(s, c) / s) * v;
}

/// returns exp_g(u) on the unit sphere.
template <int m>
Vector<m> sphere_exp(const Vector<m>& g, const Vector<m>& u) {
  const double t = u.norm();
  if (t == 0.) return g;
  Vector<m> x = std::cos(t) * g + (std::sin(t) / t) * u;
  return x / x.norm();
}

/// throws if two points are equal, naming both.
template <int m>
void check_distinct(const Point_vector<m>& points) {
  const std::vector<std::size_t> first = first_occurrences<m>(points);
  for (std::size_t j = 0; j < first.size(); ++j)
    if (first[j] != j) {
      std::ostringstream os;
      os << "points " << first[j] << " and " << j << " are the same point; remove duplicate points from the input";
      throw std::invalid_argument(os.str());
    }
}

inline std::invalid_argument flat_points_error(int m) {
  return std::invalid_argument("the points lie in a hyperplane of R^" + std::to_string(m) +
                               ": the natural neighbours of points on the sphere need points all around it");
}

inline std::invalid_argument interior_point_error(std::size_t i) {
  return std::invalid_argument("point " + std::to_string(i) +
                               " is not a vertex of the convex hull of the points: after normalisation it is "
                               "indistinguishable from the plane of its neighbours; remove near-duplicates");
}

/// Edges (and, for m = 3, triangles) of the convex hull of distinct points
/// on a sphere around the origin: the spherical Delaunay triangulation.
/// For m > 3, the hull facets are the finite facets of the infinite cells of
/// a dD triangulation (orientation predicates only: a Delaunay triangulation
/// would spend its time on the degenerate in-sphere tests of cospherical
/// points).
template <int m>
struct Sphere_hull {
  static void compute(const Point_vector<m>& points, std::vector<std::array<std::size_t, 2>>& edges,
                      std::vector<std::array<std::size_t, 3>>&) {
    typedef CGAL::Epick_d<CGAL::Dimension_tag<m>> K;
    typedef CGAL::Triangulation_vertex<K, std::size_t> Vb;
    typedef CGAL::Triangulation_full_cell<K> Cb;
    typedef CGAL::Triangulation_data_structure<CGAL::Dimension_tag<m>, Vb, Cb> Tds;
    typedef CGAL::Triangulation<K, Tds> T;
    typedef typename K::Point_d Point_d;
    const std::size_t none = static_cast<std::size_t>(-1);
    T tr(m);
    std::vector<Point_d> pts;
    pts.reserve(points.size());
    for (const auto& v : points) pts.emplace_back(v.data(), v.data() + m);
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto pmap = CGAL::make_property_map(pts);
    CGAL::spatial_sort(order.begin(), order.end(), CGAL::Spatial_sort_traits_adapter_d<K, decltype(pmap)>(pmap));
    typename T::Full_cell_handle hint;
    for (std::size_t i : order) {
      typename T::Vertex_handle v = tr.insert(pts[i], hint);
      v->data() = i;
      hint = v->full_cell();
    }
    if (tr.current_dimension() < m) throw flat_points_error(m);
    std::vector<char> on_hull(points.size(), 0);
    for (auto c = tr.full_cells_begin(); c != tr.full_cells_end(); ++c) {
      if (!tr.is_infinite(c)) continue;
      std::array<std::size_t, m> f;
      f.fill(none);
      int k = 0;
      for (int i = 0; i <= m; ++i)
        if (!tr.is_infinite(c->vertex(i))) f[static_cast<std::size_t>(k++)] = c->vertex(i)->data();
      for (int a = 0; a < m; ++a) {
        on_hull[f[a]] = 1;
        for (int b = a + 1; b < m; ++b) edges.push_back({f[a], f[b]});
      }
    }
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!on_hull[i]) throw interior_point_error(i);
  }
};

/// For m = 3, CGAL's convex_hull_3 (quickhull); its faces come oriented outwards.
template <>
struct Sphere_hull<3> {
  static void compute(const Point_vector<3>& points, std::vector<std::array<std::size_t, 2>>& edges,
                      std::vector<std::array<std::size_t, 3>>& triangles) {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    std::vector<K::Point_3> pts;
    pts.reserve(points.size());
    for (const auto& v : points) pts.emplace_back(v[0], v[1], v[2]);
    // all in a plane? (convex_hull_3 would return a flat polygon)
    std::size_t b = 0, c = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (CGAL::squared_distance(pts[0], pts[i]) > CGAL::squared_distance(pts[0], pts[b])) b = i;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (CGAL::squared_area(pts[0], pts[b], pts[i]) > CGAL::squared_area(pts[0], pts[b], pts[c])) c = i;
    bool solid = false;
    for (std::size_t i = 1; i < pts.size() && !solid; ++i)
      solid = CGAL::orientation(pts[0], pts[b], pts[c], pts[i]) != CGAL::COPLANAR;
    if (!solid) throw flat_points_error(3);
    std::vector<K::Point_3> hull_points;
    std::vector<std::array<std::size_t, 3>> hull_faces;
    CGAL::convex_hull_3(pts.begin(), pts.end(), hull_points, hull_faces);
    // back from the hull's vertex numbering to the input's: the hull copies
    // the input coordinates exactly
    std::map<std::array<double, 3>, std::size_t> index;
    for (std::size_t i = 0; i < pts.size(); ++i) index.emplace(std::array<double, 3>{pts[i].x(), pts[i].y(), pts[i].z()}, i);
    std::vector<std::size_t> to_input(hull_points.size());
    for (std::size_t h = 0; h < hull_points.size(); ++h)
      to_input[h] = index.at({hull_points[h].x(), hull_points[h].y(), hull_points[h].z()});
    if (hull_points.size() < points.size()) {
      std::vector<char> on_hull(points.size(), 0);
      for (std::size_t i : to_input) on_hull[i] = 1;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!on_hull[i]) throw interior_point_error(i);
    }
    triangles.reserve(hull_faces.size());
    edges.reserve(3 * hull_faces.size() / 2);
    for (const auto& f : hull_faces) {
      const std::array<std::size_t, 3> t{to_input[f[0]], to_input[f[1]], to_input[f[2]]};
      triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const std::size_t u = t[static_cast<std::size_t>(k)], w = t[static_cast<std::size_t>((k + 1) % 3)];
        if (u < w) edges.push_back({u, w});  // every hull edge is in two triangles: keep it once
      }
    }
  }
};

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionOracles
/// Model of `DistanceOracle` for the unit sphere S^{m-1} in R^m, exactly:
/// great-circle distances, natural neighbours = edges of the spherical
/// Delaunay triangulation (the convex hull of the points), weighted geodesic
/// centroids = weighted Karcher means by the Buss–Fillmore iteration
/// (paper Sec. 6.1).
/// \cgalModels `DistanceOracle`
/// \tparam m the ambient dimension, at least 3.
template <int m>
class Exact_sphere_oracle {
 public:
  /// the ambient dimension m
  static constexpr int dimension = m;
  /// a point of R^m
  typedef Meshless_subdivision::Vector<m> Vector;

  /// creates an oracle; `tolerance` is how far from 1 the norm of an input
  /// point may be before `policy` applies.
  explicit Exact_sphere_oracle(Off_sphere_policy policy = Off_sphere_policy::refuse,
                               double tolerance = 1e-9)
      : policy_(policy), tolerance_(tolerance) {}

  /// computes the natural neighbours of `points`.
  /// \pre at least m+1 distinct points not all in one hyperplane.
  void reset(const Point_vector<m>& points) {
    if (points.size() < static_cast<std::size_t>(m + 1))
      throw std::invalid_argument("the sphere oracle needs at least " + std::to_string(m + 1) +
                                  " points on S^" + std::to_string(m - 1) + ", got " +
                                  std::to_string(points.size()));
    points_ = points;
    projected_ = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double r = points_[i].norm();
      if (!std::isfinite(r))
        throw std::invalid_argument("point " + std::to_string(i) + " has a NaN or infinite coordinate");
      if (std::abs(r - 1.) > tolerance_) {
        if (policy_ == Off_sphere_policy::refuse || r == 0.) {
          std::ostringstream os;
          os << "point " << i << " is at distance " << r
             << " from the origin, not on the unit sphere; project the input onto the sphere, "
                "or use an oracle for general point clouds";
          throw std::invalid_argument(os.str());
        }
        ++projected_;
      }
      points_[i] /= r;
    }
    internal::check_distinct<m>(points_);
    std::vector<std::array<std::size_t, 2>> edges;
    triangles_.clear();
    internal::Sphere_hull<m>::compute(points_, edges, triangles_);
    graph_.assign(points_.size(), edges);
  }

  /// returns the number of points of the current set.
  std::size_t number_of_points() const { return points_.size(); }
  /// returns the current points (on the sphere).
  const Point_vector<m>& points() const { return points_; }
  /// returns the natural neighbours of point `i`, sorted, without `i`.
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return graph_.neighbors(i); }
  /// returns the great-circle distance between points `i` and `j`.
  double geodesic_distance(std::size_t i, std::size_t j) const {
    return internal::great_circle_distance<m>(points_[i], points_[j]);
  }

  /// returns the weighted Karcher mean of the points `indices` with weights
  /// `weights` (summing to 1), by the Buss–Fillmore iteration started at the
  /// projected Euclidean centroid.  Thread-safe.
  Vector weighted_centroid(const std::vector<std::size_t>& indices,
                           const std::vector<double>& weights) const {
    Vector e = Vector::Zero();
    for (std::size_t k = 0; k < indices.size(); ++k) e += weights[k] * points_[indices[k]];
    if (e.norm() < 1e-12)
      throw std::runtime_error("the weighted centroid is undefined: the points are spread over the sphere");
    return karcher_mean(indices, weights, projector_.project(e));
  }

  /// sets `n` to the outward unit normal of the sphere at `x`, x / |x|;
  /// false at the origin.  Thread-safe.
  bool normal(const Vector& x, Vector& n) const {
    const double r = x.norm();
    if (!(r > 0.)) return false;
    n = x / r;
    return true;
  }

  /// returns the Riemannian gradient of J(g) = 1/2 sum w_k d(g, p_k)^2 at `g`.
  Vector karcher_gradient(const std::vector<std::size_t>& indices, const std::vector<double>& weights,
                          const Vector& g) const {
    Vector u = Vector::Zero();
    for (std::size_t k = 0; k < indices.size(); ++k)
      u += weights[k] * internal::sphere_log<m>(g, points_[indices[k]]);
    return -u;
  }

  /// returns the number of points that the last `reset()` moved onto the sphere.
  std::size_t number_of_projected_points() const { return projected_; }
  /// returns the triangles of the convex hull (m = 3 only), oriented outwards:
  /// the base mesh of the Loop comparison.
  const std::vector<std::array<std::size_t, 3>>& hull_triangles() const { return triangles_; }

 private:
  Vector karcher_mean(const std::vector<std::size_t>& indices, const std::vector<double>& weights,
                      Vector g) const {
    // The fixed-point iteration g <- exp_g(sum w log_g p) converges linearly
    // with a rate that falls with the spread of the points; a step of 1e-13
    // leaves a gradient far below it.  Rounding keeps |u| near 1e-16, so a
    // tighter threshold would only spin.
    for (int it = 0; it < 100; ++it) {
      Vector u = -karcher_gradient(indices, weights, g);
      g = internal::sphere_exp<m>(g, u);
      if (u.norm() < 1e-13) break;
    }
    return g;
  }

  Off_sphere_policy policy_;
  double tolerance_;
  Sphere_projector<m> projector_;
  Point_vector<m> points_;
  internal::Neighbor_graph graph_;
  std::vector<std::array<std::size_t, 3>> triangles_;
  std::size_t projected_ = 0;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_EXACT_SPHERE_ORACLE_H
