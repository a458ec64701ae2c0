// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Traits that tell the package how to read and build the user's points.

#ifndef CGAL_MESHLESS_SUBDIVISION_POINT_TRAITS_H
#define CGAL_MESHLESS_SUBDIVISION_POINT_TRAITS_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionTraits
/// The coordinate vector the engine and the oracles compute on: a fixed-size
/// Eigen column vector of `m` doubles, whatever the user's point type.
template <int m>
using Vector = Eigen::Matrix<double, m, 1>;

/// \ingroup PkgMeshlessSubdivisionTraits
/// A point set in the engine's own coordinates.
template <int m>
using Point_vector = std::vector<Vector<m>, Eigen::aligned_allocator<Vector<m>>>;

/// \ingroup PkgMeshlessSubdivisionOracles
/// What the weighted centroids asked of an oracle after a `reset()` will be,
/// for an oracle that sizes its work to them (`reset(points, use)`, optional
/// in the `DistanceOracle` concept): the engine says it when its masks are
/// one-ring masks (`Natural_neighbour_masks`, `Midpoint_masks`).
enum class Centroid_use {
  /// any centroid of the natural neighbourhoods: pairs' masks N_p ∪ N_q and
  /// points' masks N_p (what `reset(points)` prepares)
  any,
  /// only the averaging masks of the points, N_p or {p} ∪ N_p, whose
  /// centroids lie near p: the fast-marching oracle's local maps reach less
  /// far (the distance to the neighbours' mask centroids, not to the
  /// midpoints of the neighbours' pairs)
  averaging
};

/// \ingroup PkgMeshlessSubdivisionTraits
/// Model of `MeshlessSubdivisionTraits` for the 3D points of a CGAL kernel
/// (`Epick`, `Simple_cartesian<double>`, `Epeck`, ...).
/// \cgalModels `MeshlessSubdivisionTraits`
/// \tparam K a CGAL kernel.
template <class K>
struct Kernel_3_traits {
  /// the kernel
  typedef K Kernel;
  /// the kernel's 3D point
  typedef typename K::Point_3 Point;
  /// the ambient dimension, 3
  static constexpr int dimension = 3;

  /// returns coordinate `i` of `p` as a double.
  static double coordinate(const Point& p, int i) { return CGAL::to_double(p[i]); }
  /// returns the point with the coordinates `v`.
  static Point construct(const Vector<3>& v) { return Point(v[0], v[1], v[2]); }
  /// the kernel's 3D vector: the type of the output normals
  typedef typename K::Vector_3 Normal;
  /// returns the vector with the coordinates `v`.
  static Normal construct_normal(const Vector<3>& v) { return Normal(v[0], v[1], v[2]); }
};

/// \ingroup PkgMeshlessSubdivisionTraits
/// Model of `MeshlessSubdivisionTraits` for points of R^m stored as
/// `std::array<double, m>`.
/// \cgalModels `MeshlessSubdivisionTraits`
/// \tparam m the ambient dimension, at least 3.
template <int m>
struct Cartesian_d_traits {
  static_assert(m >= 2, "the ambient dimension m must be at least 2");
  /// the point: m doubles
  typedef std::array<double, m> Point;
  /// the ambient dimension m
  static constexpr int dimension = m;

  /// returns coordinate `i` of `p`.
  static double coordinate(const Point& p, int i) { return p[static_cast<std::size_t>(i)]; }
  /// returns the point with the coordinates `v`.
  static Point construct(const Vector<m>& v) {
    Point p;
    for (int i = 0; i < m; ++i) p[static_cast<std::size_t>(i)] = v[i];
    return p;
  }
};

/// \ingroup PkgMeshlessSubdivisionTraits
/// Model of `MeshlessSubdivisionTraits` for the engine's own vectors.
/// \cgalModels `MeshlessSubdivisionTraits`
/// \tparam m the ambient dimension.
template <int m>
struct Eigen_vector_traits {
  /// the point: the engine's vector itself
  typedef Vector<m> Point;
  /// the ambient dimension m
  static constexpr int dimension = m;
  /// returns coordinate `i` of `p`.
  static double coordinate(const Point& p, int i) { return p[i]; }
  /// returns `v`.
  static Point construct(const Vector<m>& v) { return v; }
};

/// \ingroup PkgMeshlessSubdivisionTraits
/// chooses the default traits of a point type: `Kernel_3_traits` of its
/// kernel for a CGAL 3D point; `Cartesian_d_traits<m>` for `std::array<double,m>`;
/// `Eigen_vector_traits<m>` for `Vector<m>`.
template <class Point, class = void>
struct Default_point_traits {
  /// the traits of `Point`
  typedef Kernel_3_traits<typename CGAL::Kernel_traits<Point>::Kernel> type;
};
template <std::size_t m>
struct Default_point_traits<std::array<double, m>> {
  typedef Cartesian_d_traits<static_cast<int>(m)> type;
};
template <int m>
struct Default_point_traits<Vector<m>> {
  typedef Eigen_vector_traits<m> type;
};

namespace internal {
// the type of the normals that `Traits` builds: its optional `Normal` and
// `construct_normal()`, else the engine's vector
template <class Traits, class = void>
struct Normal_of {
  typedef Vector<Traits::dimension> type;
  static type construct(const Vector<Traits::dimension>& v) { return v; }
};
template <class Traits>
struct Normal_of<Traits, decltype(void(Traits::construct_normal(std::declval<const Vector<Traits::dimension>&>())))> {
  typedef typename Traits::Normal type;
  static type construct(const Vector<Traits::dimension>& v) { return Traits::construct_normal(v); }
};
}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionTraits
/// converts a range of user points to the engine's coordinates.
/// \tparam Traits a model of `MeshlessSubdivisionTraits`.
template <class Traits, class PointRange>
Point_vector<Traits::dimension> to_vectors(const PointRange& points) {
  Point_vector<Traits::dimension> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    Vector<Traits::dimension> v;
    for (int i = 0; i < Traits::dimension; ++i) v[i] = Traits::coordinate(p, i);
    out.push_back(v);
  }
  return out;
}

/// \ingroup PkgMeshlessSubdivisionTraits
/// converts the engine's coordinates back to user points.
/// \tparam Traits a model of `MeshlessSubdivisionTraits`.
template <class Traits>
std::vector<typename Traits::Point> from_vectors(const Point_vector<Traits::dimension>& vs) {
  std::vector<typename Traits::Point> out;
  out.reserve(vs.size());
  for (const auto& v : vs) out.push_back(Traits::construct(v));
  return out;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_POINT_TRAITS_H
