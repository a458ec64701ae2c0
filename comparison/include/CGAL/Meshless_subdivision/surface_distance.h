// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The distance of points to a reference surface given as a triangle mesh:
// how far the points of a subdivision lie from the surface they sample (the
// real-shape experiment of the paper's Sec. 6, Figs. 9-12, where the dense
// mesh is the original surface).  Exact point-triangle distances by CGAL's
// AABB tree over the faces of a `Surface_mesh`, reported absolutely and
// relative to the diagonal of the mesh's bounding box.

#ifndef CGAL_MESHLESS_SUBDIVISION_SURFACE_DISTANCE_H
#define CGAL_MESHLESS_SUBDIVISION_SURFACE_DISTANCE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionMetrics
/// The distances of a point set to a surface (see `Surface_distance`).
struct Surface_distance_statistics {
  std::size_t points = 0;     ///< the points measured
  double mean = 0.;           ///< the mean distance
  double rms = 0.;            ///< the root mean square distance
  double max = 0.;            ///< the largest distance
  double p99 = 0.;            ///< the 99th percentile of the distances (99% of the points are as close or closer)
  double bbox_diagonal = 0.;  ///< the diagonal of the surface's bounding box
  /// the mean distance in percent of the bounding-box diagonal
  double mean_percent() const { return 100. * mean / bbox_diagonal; }
  /// the largest distance in percent of the bounding-box diagonal
  double max_percent() const { return 100. * max / bbox_diagonal; }
  /// the 99th percentile in percent of the bounding-box diagonal
  double p99_percent() const { return 100. * p99 / bbox_diagonal; }
};

/// \ingroup PkgMeshlessSubdivisionMetrics
/// The Euclidean distance from points of R^3 to a triangulated surface: an
/// AABB tree (`CGAL::AABB_tree` of `AABB_face_graph_triangle_primitive`)
/// over the faces of a copy of the surface, queried for the closest point.
/// Polygonal faces are triangulated first.  Queries are thread-safe.
class Surface_distance {
 public:
  /// the kernel of the surface
  typedef CGAL::Epick Kernel;
  /// a point of the surface
  typedef Kernel::Point_3 Point_3;
  /// the surface
  typedef CGAL::Surface_mesh<Point_3> Mesh;

  /// builds the tree of `mesh` (copied).  Throws `std::invalid_argument`
  /// for a mesh without faces or with a NaN or infinite coordinate.
  explicit Surface_distance(const Mesh& mesh) : mesh_(std::make_unique<Mesh>(mesh)) { build(); }

  /// builds the tree of the triangles `triangles` over `points` (e.g. the
  /// members of a `Triangle_mesh_data`); any triangle soup will do: a face
  /// that does not fit a manifold gets vertices of its own.
  Surface_distance(const Point_vector<3>& points, const std::vector<std::array<std::size_t, 3>>& triangles)
      : mesh_(std::make_unique<Mesh>()) {
    std::vector<Mesh::Vertex_index> vs;
    vs.reserve(points.size());
    for (const auto& p : points) vs.push_back(mesh_->add_vertex(Point_3(p[0], p[1], p[2])));
    for (const auto& f : triangles) {
      for (std::size_t c = 0; c < 3; ++c)
        if (f[c] >= points.size())
          throw std::invalid_argument("surface distance: a triangle refers to point " + std::to_string(f[c]) +
                                      " of " + std::to_string(points.size()));
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;  // no area
      // faces are added with fresh vertices when the soup is not a manifold
      if (mesh_->add_face(vs[f[0]], vs[f[1]], vs[f[2]]) == Mesh::null_face()) {
        const auto a = mesh_->add_vertex(mesh_->point(vs[f[0]]));
        const auto b = mesh_->add_vertex(mesh_->point(vs[f[1]]));
        const auto c = mesh_->add_vertex(mesh_->point(vs[f[2]]));
        mesh_->add_face(a, b, c);
      }
    }
    build();
  }

  Surface_distance(const Surface_distance&) = delete;
  Surface_distance& operator=(const Surface_distance&) = delete;

  /// returns the diagonal of the bounding box of the surface.
  double bbox_diagonal() const { return diagonal_; }
  /// returns the number of triangles of the surface.
  std::size_t number_of_triangles() const { return static_cast<std::size_t>(mesh_->number_of_faces()); }

  /// returns the distance from `p` to the surface.
  double distance(const Vector<3>& p) const {
    return std::sqrt(tree_->squared_distance(Point_3(p[0], p[1], p[2])));
  }

  /// returns the closest point of the surface to `p`.
  Vector<3> closest_point(const Vector<3>& p) const {
    const Point_3 c = tree_->closest_point(Point_3(p[0], p[1], p[2]));
    return Vector<3>(c.x(), c.y(), c.z());
  }

  /// returns the distance of every point of `pts` to the surface (in
  /// parallel with `CGAL::Parallel_tag`).  Throws `std::invalid_argument`
  /// for a NaN or infinite coordinate.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  std::vector<double> distances(const Point_vector<3>& pts) const {
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!pts[i].allFinite())
        throw std::invalid_argument("surface distance: point " + std::to_string(i) + " is not finite");
    std::vector<double> d(pts.size());
    internal::parallel_for<ConcurrencyTag>(0, pts.size(), [&](std::size_t i) { d[i] = distance(pts[i]); });
    return d;
  }

  /// returns the mean, root mean square and largest distance of `pts` to the
  /// surface, with the bounding-box diagonal of the surface.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Surface_distance_statistics statistics(const Point_vector<3>& pts) const {
    return statistics_of(distances<ConcurrencyTag>(pts));
  }

  /// returns the statistics of the distances `d` (from `distances()`).
  Surface_distance_statistics statistics_of(const std::vector<double>& d) const {
    Surface_distance_statistics s;
    s.points = d.size();
    s.bbox_diagonal = diagonal_;
    if (d.empty()) {
      s.mean = s.rms = s.max = s.p99 = std::numeric_limits<double>::quiet_NaN();
      return s;
    }
    double sum = 0., sq = 0.;
    for (double x : d) {
      sum += x;
      sq += x * x;
      s.max = std::max(s.max, x);
    }
    s.mean = sum / double(d.size());
    s.rms = std::sqrt(sq / double(d.size()));
    // the smallest distance that at least 99% of the points do not exceed
    std::vector<double> sorted(d);
    const std::size_t k = std::size_t(std::ceil(0.99 * double(d.size()))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
    s.p99 = sorted[k];
    return s;
  }

 private:
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

  void build() {
    if (mesh_->number_of_faces() == 0) throw std::invalid_argument("surface distance: the surface has no faces");
    for (auto v : mesh_->vertices()) {
      const Point_3& p = mesh_->point(v);
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        throw std::invalid_argument("surface distance: vertex " + std::to_string(std::size_t(v)) +
                                    " of the surface is not finite");
    }
    if (!CGAL::is_triangle_mesh(*mesh_)) CGAL::Polygon_mesh_processing::triangulate_faces(*mesh_);
    const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(*mesh_);
    diagonal_ = std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) + (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                          (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));
    tree_ = std::make_unique<Tree>(faces(*mesh_).first, faces(*mesh_).second, *mesh_);
    tree_->build();
    tree_->accelerate_distance_queries();
    // the first query builds the tree's internal search structure: do it here, on one thread
    tree_->squared_distance(mesh_->point(*mesh_->vertices().begin()));
  }

  std::unique_ptr<Mesh> mesh_;
  std::unique_ptr<Tree> tree_;
  double diagonal_ = 0.;
};

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the mean, root mean square and largest distance of the points
/// `pts` to the triangulated surface `mesh`, with its bounding-box diagonal.
template <class ConcurrencyTag = CGAL::Sequential_tag>
Surface_distance_statistics surface_distance_statistics(const Point_vector<3>& pts,
                                                        const Surface_distance::Mesh& mesh) {
  return Surface_distance(mesh).statistics<ConcurrencyTag>(pts);
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// the same for the surface of the triangles `triangles` over `points`.
template <class ConcurrencyTag = CGAL::Sequential_tag>
Surface_distance_statistics surface_distance_statistics(const Point_vector<3>& pts, const Point_vector<3>& points,
                                                        const std::vector<std::array<std::size_t, 3>>& triangles) {
  return Surface_distance(points, triangles).statistics<ConcurrencyTag>(pts);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SURFACE_DISTANCE_H
