// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The exact intrinsic geometry of the unit sphere S^{m-1} in R^m (paper Sec. 6.1).

#ifndef CGAL_MESHLESS_SUBDIVISION_EXACT_SPHERE_ORACLE_H
#define CGAL_MESHLESS_SUBDIVISION_EXACT_SPHERE_ORACLE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Sphere_projector.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>

#include <CGAL/Delaunay_triangulation.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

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

/// Edges (and, for m = 3, triangles) of the convex hull of points on a sphere
/// around the origin, by Delaunay triangulation: the hull facets are the
/// finite facets of the infinite cells.
template <int m>
struct Sphere_hull {
  static void compute(const Point_vector<m>& points, std::vector<std::array<std::size_t, 2>>& edges,
                      std::vector<std::array<std::size_t, 3>>& triangles) {
    typedef CGAL::Epick_d<CGAL::Dimension_tag<m>> K;
    typedef CGAL::Triangulation_vertex<K, std::size_t> Vb;
    typedef CGAL::Triangulation_full_cell<K> Cb;
    typedef CGAL::Triangulation_data_structure<CGAL::Dimension_tag<m>, Vb, Cb> Tds;
    typedef CGAL::Delaunay_triangulation<K, Tds> DT;
    typedef typename K::Point_d Point_d;
    DT dt(m);
    const std::size_t none = static_cast<std::size_t>(-1);
    typename DT::Vertex_handle hint;
    for (std::size_t i = 0; i < points.size(); ++i) {
      Point_d p(points[i].data(), points[i].data() + m);
      std::size_t before = dt.number_of_vertices();
      hint = (hint == typename DT::Vertex_handle()) ? dt.insert(p) : dt.insert(p, hint);
      if (dt.number_of_vertices() == before) {
        std::ostringstream os;
        os << "points " << hint->data() << " and " << i
           << " are the same point; remove duplicate points from the input";
        throw std::invalid_argument(os.str());
      }
      hint->data() = i;
    }
    if (dt.current_dimension() < m) {
      throw std::invalid_argument(
          "the points lie in a hyperplane of R^" + std::to_string(m) +
          ": the natural neighbours of points on S^" + std::to_string(m - 1) +
          " need points all around the sphere");
    }
    (void)none;
    for (auto c = dt.full_cells_begin(); c != dt.full_cells_end(); ++c) {
      if (!dt.is_infinite(c)) continue;
      std::array<std::size_t, m> f;
      int k = 0;
      for (int i = 0; i <= m; ++i)
        if (!dt.is_infinite(c->vertex(i))) f[static_cast<std::size_t>(k++)] = c->vertex(i)->data();
      for (int a = 0; a < m; ++a)
        for (int b = a + 1; b < m; ++b) edges.push_back({f[a], f[b]});
    }
  }
};

template <>
struct Sphere_hull<3> {
  static void compute(const Point_vector<3>& points, std::vector<std::array<std::size_t, 2>>& edges,
                      std::vector<std::array<std::size_t, 3>>& triangles) {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
    typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
    typedef CGAL::Delaunay_triangulation_3<K, Tds> DT;
    DT dt;
    typename DT::Vertex_handle hint;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& v = points[i];
      std::size_t before = dt.number_of_vertices();
      hint = dt.insert(K::Point_3(v[0], v[1], v[2]), hint);
      if (dt.number_of_vertices() == before) {
        std::ostringstream os;
        os << "points " << hint->info() << " and " << i
           << " are the same point; remove duplicate points from the input";
        throw std::invalid_argument(os.str());
      }
      hint->info() = i;
    }
    if (dt.dimension() < 3)
      throw std::invalid_argument(
          "the points lie in a plane of R^3: the natural neighbours of points on S^2 need "
          "points all around the sphere");
    std::vector<typename DT::Cell_handle> cells;
    dt.incident_cells(dt.infinite_vertex(), std::back_inserter(cells));
    for (auto c : cells) {
      int inf = c->index(dt.infinite_vertex());
      std::array<std::size_t, 3> t;
      // orient so that the triangle normal points away from the origin
      for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = c->vertex((inf + 1 + k) & 3)->info();
      const Vector<3>& a = points[t[0]];
      const Vector<3>& b = points[t[1]];
      const Vector<3>& d = points[t[2]];
      if ((b - a).cross(d - a).dot(a + b + d) < 0) std::swap(t[1], t[2]);
      triangles.push_back(t);
      for (int k = 0; k < 3; ++k) {
        std::size_t u = t[static_cast<std::size_t>(k)], w = t[static_cast<std::size_t>((k + 1) % 3)];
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
/// \tparam m the ambient dimension, at least 3.
template <int m>
class Exact_sphere_oracle {
 public:
  static constexpr int dimension = m;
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
    for (int it = 0; it < 100; ++it) {
      Vector u = -karcher_gradient(indices, weights, g);
      g = internal::sphere_exp<m>(g, u);
      if (u.norm() < 1e-15) break;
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
