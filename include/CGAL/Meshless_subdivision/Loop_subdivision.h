// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Loop subdivision of a triangle mesh, the mesh-based scheme the paper
// compares meshless subdivision with (Sec. 6.1, Figs. 5-8): one interface,
// two implementations (CGAL's Subdivision_method_3 and OpenMesh's LoopT).
//
// Both implementations use Loop's original masks, and give the same points
// up to rounding (measured: 3.4e-16 after one step, 3.8e-16 after two, on the
// hull of 2144 points on the unit sphere):
//  - edge point of an interior edge: 3/8 (a + b) + 1/8 (c + d);
//  - vertex point of an interior vertex of valence n:
//    (1 - n beta) v + beta sum(neighbours), with Loop's
//    beta(n) = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n
//    (CGAL: `Loop_mask_3::vertex_node`, Cn = n beta; OpenMesh:
//    `LoopT::compute_weight`, alpha = n beta; neither uses Warren's 3/(8n));
//  - border edge point: the midpoint; border vertex point: (a + 6 v + b) / 8
//    with a, b its two border neighbours (both libraries).
// OpenMesh tabulates the weights for valences below 50 only
// (`LoopT::init_weights(50)`) and reads past the table for higher valences;
// `loop_subdivide()` enlarges the table to the input's maximal valence.

#ifndef CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H
#define CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// The library that `loop_subdivide()` runs.
enum class Loop_implementation {
  cgal,     ///< `CGAL::Subdivision_method_3::Loop_subdivision` on a `Surface_mesh`
  openmesh  ///< `OpenMesh::Subdivider::Uniform::LoopT` on a `TriMesh_ArrayKernelT` with double points
};

/// A triangle mesh as an indexed face set: the triangles index `points`.
struct Triangle_mesh_data {
  Point_vector<3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

namespace internal {

/// returns the text "triangle t (a, b, c)".
inline std::string triangle_text(std::size_t t, const std::array<std::size_t, 3>& f) {
  return "triangle " + std::to_string(t) + " (" + std::to_string(f[0]) + ", " + std::to_string(f[1]) +
         ", " + std::to_string(f[2]) + ")";
}

/// checks that `triangles` over `n` points form an oriented 2-manifold,
/// closed or with border, using every point; throws `std::invalid_argument`
/// naming the first defect.  Returns the largest vertex valence.
inline std::size_t check_triangle_manifold(std::size_t n, const std::vector<std::array<std::size_t, 3>>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("Loop subdivision: the mesh has no triangles");
  // 1. indices in range, three distinct corners
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    for (std::size_t c = 0; c < 3; ++c)
      if (f[c] >= n)
        throw std::invalid_argument("Loop subdivision: " + triangle_text(t, f) + " refers to point " +
                                    std::to_string(f[c]) + ", but there are only " + std::to_string(n) +
                                    " points");
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
      throw std::invalid_argument("Loop subdivision: " + triangle_text(t, f) +
                                  " is degenerate (a point repeated)");
  }
  // 2. every directed edge at most once: consistent orientation, and no edge
  //    in more than two triangles (three triangles on an edge would repeat a direction)
  std::unordered_map<unsigned long long, std::size_t> directed;
  directed.reserve(3 * triangles.size());
  const auto key = [n](std::size_t a, std::size_t b) {
    return static_cast<unsigned long long>(a) * static_cast<unsigned long long>(n) + b;
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t a = f[c], b = f[(c + 1) % 3];
      auto ins = directed.emplace(key(a, b), t);
      if (!ins.second)
        throw std::invalid_argument(
            "Loop subdivision: " + triangle_text(ins.first->second, triangles[ins.first->second]) + " and " +
            triangle_text(t, f) + " both contain the edge " + std::to_string(a) + " -> " + std::to_string(b) +
            ": the edge is in more than two triangles, or the triangles are not consistently oriented");
    }
  }
  // 3. every point used, and the triangles around each point form one fan
  //    (a disc: a closed cycle, or a single open fan at the border)
  std::vector<std::vector<std::array<std::size_t, 2>>> link(n);  // link edges (b, c) of triangle (v, b, c)
  for (const auto& f : triangles)
    for (std::size_t c = 0; c < 3; ++c) link[f[c]].push_back({f[(c + 1) % 3], f[(c + 2) % 3]});
  std::size_t max_valence = 0;
  for (std::size_t v = 0; v < n; ++v) {
    auto& l = link[v];
    if (l.empty())
      throw std::invalid_argument("Loop subdivision: point " + std::to_string(v) +
                                  " is not a corner of any triangle; remove unused points");
    std::sort(l.begin(), l.end());
    const auto next = [&l](std::size_t b) -> const std::array<std::size_t, 2>* {
      auto it = std::lower_bound(l.begin(), l.end(), std::array<std::size_t, 2>{b, 0});
      return (it != l.end() && (*it)[0] == b) ? &*it : nullptr;
    };
    // a fan start is a link vertex with an outgoing but no incoming link edge
    std::size_t starts = 0, start = l.front()[0];
    std::vector<std::size_t> targets;
    targets.reserve(l.size());
    for (const auto& e : l) targets.push_back(e[1]);
    std::sort(targets.begin(), targets.end());
    for (const auto& e : l)
      if (!std::binary_search(targets.begin(), targets.end(), e[0])) {
        ++starts;
        start = e[0];
      }
    std::size_t walked = 0;
    if (starts <= 1) {
      std::size_t b = start;
      for (const std::array<std::size_t, 2>* e = next(b); e != nullptr && walked <= l.size(); e = next(b)) {
        ++walked;
        b = (*e)[1];
        if (b == start) break;
      }
    }
    if (starts > 1 || walked != l.size())
      throw std::invalid_argument("Loop subdivision: the triangles around point " + std::to_string(v) +
                                  " do not form a single fan (a non-manifold vertex where " +
                                  "several sheets or cones of triangles meet)");
    max_valence = std::max(max_valence, l.size() + (starts == 1 ? 1 : 0));
  }
  return max_valence;
}

/// checks the points and triangles before subdivision.
inline std::size_t check_loop_input(const Point_vector<3>& points,
                                    const std::vector<std::array<std::size_t, 3>>& triangles, int iterations) {
  if (iterations < 0)
    throw std::invalid_argument("Loop subdivision: the number of iterations must be at least 0, got " +
                                std::to_string(iterations));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument("Loop subdivision: point " + std::to_string(i) +
                                  " has a NaN or infinite coordinate");
  return check_triangle_manifold(points.size(), triangles);
}

inline Triangle_mesh_data loop_subdivide_cgal(const Point_vector<3>& points,
                                              const std::vector<std::array<std::size_t, 3>>& triangles,
                                              int iterations) {
  typedef CGAL::Epick::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef Mesh::Vertex_index Vertex_index;
  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(points.size()),
               static_cast<Mesh::size_type>(3 * triangles.size() / 2 + 3),
               static_cast<Mesh::size_type>(triangles.size()));
  std::vector<Vertex_index> vs;
  vs.reserve(points.size());
  for (const auto& p : points) vs.push_back(mesh.add_vertex(Point_3(p[0], p[1], p[2])));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    if (mesh.add_face(vs[f[0]], vs[f[1]], vs[f[2]]) == Mesh::null_face())
      throw std::invalid_argument("Loop subdivision: CGAL::Surface_mesh cannot add " + triangle_text(t, f) +
                                  ": the triangles do not form an oriented 2-manifold");
  }
  if (iterations > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(iterations));
  if (mesh.has_garbage()) mesh.collect_garbage();

  Triangle_mesh_data out;
  out.points.reserve(mesh.number_of_vertices());
  for (Vertex_index v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    out.points.push_back(Vector<3>(p.x(), p.y(), p.z()));
  }
  out.triangles.reserve(mesh.number_of_faces());
  for (auto f : mesh.faces()) {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3) throw std::logic_error("Loop subdivision (CGAL) produced a face that is not a triangle");
      t[k++] = static_cast<std::size_t>(v.idx());
    }
    if (k != 3) throw std::logic_error("Loop subdivision (CGAL) produced a face that is not a triangle");
    out.triangles.push_back(t);
  }
  return out;
}

/// OpenMesh traits with double precision points and normals.
struct Open_mesh_double_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::TriMesh_ArrayKernelT<Open_mesh_double_traits> Open_tri_mesh;

inline Triangle_mesh_data loop_subdivide_openmesh(const Point_vector<3>& points,
                                                  const std::vector<std::array<std::size_t, 3>>& triangles,
                                                  int iterations, std::size_t max_valence) {
  typedef Open_tri_mesh Mesh;
  Mesh mesh;
  mesh.reserve(points.size(), 3 * triangles.size() / 2 + 3, triangles.size());
  std::vector<Mesh::VertexHandle> vs;
  vs.reserve(points.size());
  for (const auto& p : points) vs.push_back(mesh.add_vertex(Mesh::Point(p[0], p[1], p[2])));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    if (!mesh.add_face(vs[f[0]], vs[f[1]], vs[f[2]]).is_valid())
      throw std::invalid_argument("Loop subdivision: OpenMesh cannot add " + triangle_text(t, f) +
                                  ": the triangles do not form an oriented 2-manifold");
  }
  if (iterations > 0) {
    OpenMesh::Subdivider::Uniform::LoopT<Mesh, double> loop;
    // LoopT tabulates weights for valences < 50 and indexes the table by valence
    loop.init_weights(std::max<std::size_t>(50, max_valence + 1));
    if (!loop.attach(mesh) || !loop(static_cast<std::size_t>(iterations)))
      throw std::runtime_error("Loop subdivision: OpenMesh LoopT failed");
    loop.detach();
  }
  Triangle_mesh_data out;
  out.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    out.points.push_back(Vector<3>(p[0], p[1], p[2]));
  }
  out.triangles.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for (auto v : mesh.fv_range(f)) {
      if (k == 3) throw std::logic_error("Loop subdivision (OpenMesh) produced a face that is not a triangle");
      t[k++] = static_cast<std::size_t>(v.idx());
    }
    if (k != 3) throw std::logic_error("Loop subdivision (OpenMesh) produced a face that is not a triangle");
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionLoop
/// computes `iterations` steps of Loop subdivision of the triangle mesh
/// (`points`, `triangles`) with the library `impl`, and returns the refined
/// vertices and triangles (oriented as the input).  After each step a closed
/// mesh has V + E vertices.  Both implementations give the same points up to
/// rounding, possibly in another order (see the top of this file).
/// \pre the triangles form an oriented 2-manifold, closed or with border, and
///      every point is a corner of a triangle; otherwise throws
///      `std::invalid_argument` naming the offending triangle, edge or point.
inline Triangle_mesh_data loop_subdivide(const Point_vector<3>& points,
                                         const std::vector<std::array<std::size_t, 3>>& triangles, int iterations,
                                         Loop_implementation impl = Loop_implementation::cgal) {
  const std::size_t max_valence = internal::check_loop_input(points, triangles, iterations);
  if (impl == Loop_implementation::openmesh)
    return internal::loop_subdivide_openmesh(points, triangles, iterations, max_valence);
  return internal::loop_subdivide_cgal(points, triangles, iterations);
}

/// \ingroup PkgMeshlessSubdivisionLoop
/// returns Loop's vertex weight beta(n) = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n
/// of an interior vertex of valence `n`, as both implementations use it.
inline double loop_beta(int n) {
  const double c = 3. / 8. + 0.25 * std::cos(2. * 3.14159265358979323846 / n);
  return (5. / 8. - c * c) / n;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H
