// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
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
//
// The base mesh of a point set on a general surface comes from CGAL's
// advancing front surface reconstruction (`advancing_front_mesh()`),
// oriented and checked so that `loop_subdivide()` accepts it.

#ifndef CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H
#define CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/Geometry>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionLoop
/// The library that `loop_subdivide()` runs.
enum class Loop_implementation {
  cgal,     ///< `CGAL::Subdivision_method_3::Loop_subdivision` on a `Surface_mesh`
  openmesh  ///< `OpenMesh::Subdivider::Uniform::LoopT` on a `TriMesh_ArrayKernelT` with double points
};

/// \ingroup PkgMeshlessSubdivisionLoop
/// A triangle mesh as an indexed face set: the triangles index `points`.
struct Triangle_mesh_data {
  Point_vector<3> points;                              ///< the vertices
  std::vector<std::array<std::size_t, 3>> triangles;   ///< the triangles, three indices into `points` each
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


// ---------------------------------------------------------------------------
// The base mesh of a point set: advancing front surface reconstruction

/// \ingroup PkgMeshlessSubdivisionLoop
/// The combinatorial summary of a triangle mesh (see `triangle_mesh_topology()`).
struct Triangle_mesh_topology {
  std::size_t vertices = 0;       ///< the points that are corners of a triangle
  std::size_t edges = 0;          ///< the distinct undirected edges
  std::size_t faces = 0;          ///< the triangles
  std::size_t border_edges = 0;   ///< the edges in exactly one triangle
  std::size_t border_cycles = 0;  ///< the connected pieces of the border (its loops, on a manifold)
  std::size_t components = 0;     ///< the edge-connected components of the triangles
  long euler_characteristic = 0;  ///< V - E + F
  /// true when there is no border edge: then, on a connected orientable
  /// manifold, the genus is (2 - euler_characteristic) / 2
  bool closed() const { return border_edges == 0; }
};

/// \ingroup PkgMeshlessSubdivisionLoop
/// What `advancing_front_mesh()` did: what advancing front surface
/// reconstruction gave, and what was repaired.
struct Advancing_front_report {
  std::size_t input_points = 0;         ///< the points given
  std::size_t afsr_triangles = 0;       ///< the triangles of the reconstruction
  double max_edge_length = 0.;          ///< the edge bound applied (0: none)
  std::size_t long_triangles_removed = 0;  ///< triangles over the edge bound removed after AFSR
  std::size_t unreferenced_points = 0;  ///< input points in no triangle (dropped, or refused)
  std::size_t non_manifold_edges = 0;   ///< edges in more than two triangles, found while orienting
  std::size_t non_manifold_vertices = 0;  ///< vertices whose triangles do not form one fan, found while orienting
  std::size_t split_vertices = 0;       ///< copies of points added to cut the non-manifold vertices and edges apart
  std::size_t reoriented_triangles = 0;  ///< triangles turned over to orient the mesh consistently (and outward)
  Triangle_mesh_topology topology;      ///< of the returned mesh
  /// for every vertex of the returned mesh, the index of its input point
  /// (a split vertex repeats the index of the point it copies)
  std::vector<std::size_t> input_index;
};

/// \ingroup PkgMeshlessSubdivisionLoop
/// The settings of `advancing_front_mesh()`.
struct Advancing_front_parameters {
  /// AFSR's `radius_ratio_bound` (its default 5): candidate triangles next to
  /// the front outside the beta-wedge are refused when their radius exceeds
  /// this many times the radius of the triangle they would touch
  double radius_ratio_bound = 5.;
  /// AFSR's `beta` (its default 0.52): half the angle of the wedge in which
  /// only the radius of the candidate counts
  double beta = 0.52;
  /// refuse triangles with an edge longer than this many times the mean
  /// distance from a point to its nearest neighbour (0: no bound).  On a
  /// sparse sample of a shape with sharp tips AFSR can otherwise span a few
  /// huge triangles across the shape (measured: edges of 100 to 150 on a
  /// 3000-point armadillo of diagonal 229, whose median edge is 4.5); the
  /// bound makes AFSR's priority infinite for them (as CGAL's perimeter
  /// example does), and any that its hole filling still makes are removed
  /// afterwards (`Advancing_front_report::long_triangles_removed`), leaving
  /// holes that Loop treats as borders
  double max_edge_factor = 5.;
  /// drop the input points that are in no triangle (AFSR leaves out points
  /// it cannot attach, such as outliers and exact duplicates), reporting
  /// how many; otherwise refuse them (`std::runtime_error`)
  bool drop_unreferenced_points = true;
  /// cut non-manifold vertices and edges apart by copying their points
  /// (CGAL `orient_polygon_soup()`); the copies coincide, so the cloud of the
  /// Loop output then has coinciding points there.  Otherwise refuse them.
  bool split_non_manifold = false;
  /// refuse a mesh with border edges (holes AFSR did not close)
  bool require_closed = false;
  /// turn every closed component so that it bounds a positive volume
  /// (outward normals); components with a border keep AFSR's orientation
  bool orient_outward = true;
};

/// \ingroup PkgMeshlessSubdivisionLoop
/// returns the combinatorial summary of the triangles `triangles` over `n`
/// points (indices below `n`; a point in no triangle is not counted).
inline Triangle_mesh_topology triangle_mesh_topology(std::size_t n,
                                                     const std::vector<std::array<std::size_t, 3>>& triangles) {
  Triangle_mesh_topology t;
  t.faces = triangles.size();
  std::vector<char> used(n, 0);
  std::unordered_map<unsigned long long, std::size_t> edge_count;  // undirected edge -> triangles
  edge_count.reserve(3 * triangles.size());
  const auto key = [n](std::size_t a, std::size_t b) {
    if (a > b) std::swap(a, b);
    return static_cast<unsigned long long>(a) * static_cast<unsigned long long>(n) + b;
  };
  for (const auto& f : triangles)
    for (std::size_t c = 0; c < 3; ++c) {
      if (f[c] >= n) throw std::invalid_argument("triangle_mesh_topology: a triangle refers to point " +
                                                 std::to_string(f[c]) + " of " + std::to_string(n));
      used[f[c]] = 1;
      ++edge_count[key(f[c], f[(c + 1) % 3])];
    }
  t.vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), char(1)));
  t.edges = edge_count.size();
  // union-find over points: components of the triangles, and of the border
  std::vector<std::size_t> parent(n), border_parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  border_parent = parent;
  const auto find = [](std::vector<std::size_t>& p, std::size_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  };
  for (const auto& f : triangles)
    for (std::size_t c = 0; c < 3; ++c) parent[find(parent, f[c])] = find(parent, f[(c + 1) % 3]);
  std::vector<char> on_border(n, 0);
  for (const auto& e : edge_count)
    if (e.second == 1) {
      ++t.border_edges;
      const std::size_t a = static_cast<std::size_t>(e.first / n), b = static_cast<std::size_t>(e.first % n);
      on_border[a] = on_border[b] = 1;
      border_parent[find(border_parent, a)] = find(border_parent, b);
    }
  for (std::size_t v = 0; v < n; ++v) {
    if (used[v] && find(parent, v) == v) ++t.components;
    if (on_border[v] && find(border_parent, v) == v) ++t.border_cycles;
  }
  t.euler_characteristic = static_cast<long>(t.vertices) - static_cast<long>(t.edges) + static_cast<long>(t.faces);
  return t;
}

namespace internal {

/// counts what `orient_polygon_soup()` reports (a `PMPPolygonSoupOrientationVisitor`);
/// the visitor is copied, so it counts through a pointer.  (CGAL compares
/// `link_connected_polygons` with the default's: it is inherited, not redefined.)
struct Orientation_counter : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  struct Counts {
    std::size_t non_manifold_edges = 0, non_manifold_vertices = 0, duplicated = 0, reversed = 0;
    std::size_t first_edge[2] = {0, 0};
    std::size_t first_vertex = 0;
  };
  explicit Orientation_counter(Counts* c) : counts(c) {}
  Counts* counts;
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) {
    if (counts->non_manifold_edges++ == 0) counts->first_edge[0] = a, counts->first_edge[1] = b;
  }
  void non_manifold_vertex(std::size_t v, std::size_t) {
    if (counts->non_manifold_vertices++ == 0) counts->first_vertex = v;
  }
  void duplicated_vertex(std::size_t, std::size_t) { ++counts->duplicated; }
  void vertex_id_in_polygon_replaced(std::size_t, std::size_t, std::size_t) {}
  void polygon_orientation_reversed(std::size_t) { ++counts->reversed; }
};

/// The priority of AFSR's candidate facets: CGAL's default (the radius of the
/// smallest Delaunay sphere), infinite (never chosen) for a facet with an
/// edge longer than the square root of `squared_bound` (if positive).
struct Edge_bounded_priority {
  double squared_bound = 0.;
  template <typename AdvancingFront, typename Cell_handle>
  double operator()(const AdvancingFront& adv, Cell_handle& c, const int& index) const {
    if (squared_bound > 0.)
      for (int a = 1; a <= 3; ++a)
        for (int b = a + 1; b <= 3; ++b)
          if (CGAL::squared_distance(c->vertex((index + a) & 3)->point(), c->vertex((index + b) & 3)->point()) >
              squared_bound)
            return adv.infinity();
    return adv.smallest_radius_delaunay_sphere(c, index);
  }
};

/// returns the mean distance from a point of `points` to its nearest other
/// point (the package's kd-tree); 0 for fewer than 2 points.
inline double mean_nearest_neighbor_distance(const Point_vector<3>& points) {
  if (points.size() < 2) return 0.;
  K_nearest_neighbors<3> knn;
  knn.compute(points, 1);
  double sum = 0.;
  for (double d : knn.distance) sum += d;
  return sum / double(points.size());
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionLoop
/// returns the triangle mesh of the point set `points` by CGAL's advancing
/// front surface reconstruction (Cohen-Steiner and Da, `CGAL::
/// advancing_front_surface_reconstruction()`), ready for `loop_subdivide()`:
/// an oriented 2-manifold using every returned point, each closed component
/// oriented outward.  What AFSR gives on real data is handled so:
///  - points in no triangle (outliers, exact duplicates, points AFSR could
///    not attach): dropped and counted, or refused (`drop_unreferenced_points`);
///    `report->input_index` maps the returned points to the input;
///  - inconsistent orientation: fixed by CGAL `orient_polygon_soup()`;
///  - non-manifold edges and vertices (rare: AFSR grows a manifold, but its
///    final hole filling can pinch): refused with the first one named, or
///    cut apart by copying points (`split_non_manifold`);
///  - huge triangles spanning the shape (AFSR on sparse samples of sharp
///    tips): refused above `max_edge_factor` times the mean nearest-neighbour
///    distance, through AFSR's priority, and removed if its hole filling
///    still makes them;
///  - borders (holes AFSR did not close): kept (Loop has border rules), or
///    refused (`require_closed`); counted in `report->topology`.
/// Throws `std::invalid_argument` for fewer than 4 points or a NaN or
/// infinite coordinate, `std::runtime_error` when the reconstruction is
/// empty or a refused defect occurs, with what to change.
inline Triangle_mesh_data advancing_front_mesh(const Point_vector<3>& points,
                                               const Advancing_front_parameters& parameters = Advancing_front_parameters(),
                                               Advancing_front_report* report = nullptr) {
  typedef CGAL::Epick::Point_3 Point_3;
  Advancing_front_report r;
  r.input_points = points.size();
  if (points.size() < 4)
    throw std::invalid_argument("advancing front reconstruction: needs at least 4 points, got " +
                                std::to_string(points.size()));
  std::vector<Point_3> cpts;
  cpts.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw std::invalid_argument("advancing front reconstruction: point " + std::to_string(i) +
                                  " has a NaN or infinite coordinate");
    cpts.push_back(Point_3(points[i][0], points[i][1], points[i][2]));
  }
  if (!(parameters.max_edge_factor >= 0.) || !std::isfinite(parameters.max_edge_factor))
    throw std::invalid_argument("advancing front reconstruction: max_edge_factor must be a finite number >= 0");
  r.max_edge_length = parameters.max_edge_factor > 0.
                          ? parameters.max_edge_factor * internal::mean_nearest_neighbor_distance(points)
                          : 0.;
  std::vector<std::array<std::size_t, 3>> soup;
  CGAL::advancing_front_surface_reconstruction(cpts.begin(), cpts.end(), std::back_inserter(soup),
                                               internal::Edge_bounded_priority{r.max_edge_length * r.max_edge_length},
                                               parameters.radius_ratio_bound, parameters.beta);
  r.afsr_triangles = soup.size();
  if (r.max_edge_length > 0.) {  // what the hole filling made beyond the bound
    const double b2 = r.max_edge_length * r.max_edge_length;
    const auto too_long = [&](const std::array<std::size_t, 3>& f) {
      for (std::size_t c = 0; c < 3; ++c)
        if ((points[f[c]] - points[f[(c + 1) % 3]]).squaredNorm() > b2) return true;
      return false;
    };
    const std::size_t before = soup.size();
    soup.erase(std::remove_if(soup.begin(), soup.end(), too_long), soup.end());
    r.long_triangles_removed = before - soup.size();
  }
  if (soup.empty())
    throw std::runtime_error("advancing front reconstruction of " + std::to_string(points.size()) +
                             " points gave no triangle (are the points coplanar or collinear?" +
                             std::string(r.max_edge_length > 0. ? " Is max_edge_factor too small?" : "") + ")");

  // 1. the points in use, renumbered in input order
  std::vector<std::size_t> new_index(points.size(), std::size_t(-1));
  for (const auto& f : soup)
    for (std::size_t v : f) new_index[v] = 0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (new_index[i] == 0) {
      new_index[i] = kept++;
      r.input_index.push_back(i);
    }
  r.unreferenced_points = points.size() - kept;
  if (r.unreferenced_points > 0 && !parameters.drop_unreferenced_points) {
    std::size_t first = 0;
    while (new_index[first] != std::size_t(-1)) ++first;
    throw std::runtime_error("advancing front reconstruction left " + std::to_string(r.unreferenced_points) +
                             " of " + std::to_string(points.size()) + " points out of every triangle (the first: point " +
                             std::to_string(first) + "; exact duplicates and outliers are left out); remove them, or "
                             "let them be dropped (drop_unreferenced_points)");
  }
  std::vector<Point_3> opts;
  opts.reserve(kept);
  for (std::size_t i : r.input_index) opts.push_back(cpts[i]);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(soup.size());
  for (const auto& f : soup) polygons.push_back({new_index[f[0]], new_index[f[1]], new_index[f[2]]});

  // 2. one orientation; non-manifold simplices are found (and cut) on the way
  internal::Orientation_counter::Counts counts;
  const bool manifold = CGAL::Polygon_mesh_processing::orient_polygon_soup(
      opts, polygons, CGAL::parameters::visitor(internal::Orientation_counter(&counts)));
  r.non_manifold_edges = counts.non_manifold_edges;
  r.non_manifold_vertices = counts.non_manifold_vertices;
  r.split_vertices = opts.size() - kept;
  r.reoriented_triangles = counts.reversed;
  if (!manifold && !parameters.split_non_manifold) {
    std::string where;
    if (counts.non_manifold_edges > 0)
      where = ", the first the edge of input points " + std::to_string(r.input_index[counts.first_edge[0]]) +
              " and " + std::to_string(r.input_index[counts.first_edge[1]]);
    else if (counts.non_manifold_vertices > 0)
      where = ", the first at input point " + std::to_string(r.input_index[counts.first_vertex]);
    throw std::runtime_error(
        "advancing front reconstruction gave a mesh that is not an orientable 2-manifold: " +
        std::to_string(counts.non_manifold_edges) + " edge(s) in more than two triangles and " +
        std::to_string(counts.non_manifold_vertices) + " vertex(es) where several fans of triangles meet" + where +
        "; sample the surface more densely there, or cut them apart (split_non_manifold)");
  }
  for (std::size_t k = kept; k < opts.size(); ++k) {
    // orient_polygon_soup() appends copies; find the point each copies
    std::size_t orig = std::size_t(-1);
    for (std::size_t j = 0; j < kept && orig == std::size_t(-1); ++j)
      if (opts[j] == opts[k]) orig = j;
    r.input_index.push_back(orig == std::size_t(-1) ? std::size_t(-1) : r.input_index[orig]);
  }

  Triangle_mesh_data out;
  out.points.reserve(opts.size());
  for (const Point_3& p : opts) out.points.push_back(Vector<3>(p.x(), p.y(), p.z()));
  out.triangles.reserve(polygons.size());
  for (const auto& f : polygons) {
    if (f.size() != 3) throw std::logic_error("advancing front reconstruction: a polygon is not a triangle");
    out.triangles.push_back({f[0], f[1], f[2]});
  }

  // 3. outward: every closed component bounds a positive signed volume
  r.topology = triangle_mesh_topology(out.points.size(), out.triangles);
  if (parameters.orient_outward) {
    const std::size_t n = out.points.size();
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    const auto find = [&parent](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const auto& f : out.triangles) {
      parent[find(f[0])] = find(f[1]);
      parent[find(f[1])] = find(f[2]);
    }
    std::unordered_map<unsigned long long, int> edge_triangles;  // undirected edge -> its triangles
    for (const auto& f : out.triangles)
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t a = f[c], b = f[(c + 1) % 3];
        edge_triangles[static_cast<unsigned long long>(std::min(a, b)) * n + std::max(a, b)] += 1;
      }
    std::vector<char> has_border(n, 0);
    for (const auto& e : edge_triangles)
      if (e.second == 1) has_border[find(static_cast<std::size_t>(e.first / n))] = 1;
    std::vector<double> volume(n, 0.);
    Vector<3> centre = Vector<3>::Zero();
    for (const auto& p : out.points) centre += p;
    centre /= double(n);
    for (const auto& f : out.triangles)
      volume[find(f[0])] += (out.points[f[0]] - centre).dot((out.points[f[1]] - centre).cross(out.points[f[2]] - centre));
    for (auto& f : out.triangles) {
      const std::size_t c = find(f[0]);
      if (!has_border[c] && volume[c] < 0.) {
        std::swap(f[1], f[2]);
        ++r.reoriented_triangles;
      }
    }
  }
  if (parameters.require_closed && !r.topology.closed())
    throw std::runtime_error("advancing front reconstruction left " + std::to_string(r.topology.border_cycles) +
                             " hole(s) (" + std::to_string(r.topology.border_edges) +
                             " border edges) in the surface; sample the surface more densely or more evenly, or "
                             "accept a border (Loop has border rules)");
  // the mesh is now what loop_subdivide() accepts
  internal::check_triangle_manifold(out.points.size(), out.triangles);
  if (report) *report = std::move(r);
  return out;
}

/// \ingroup PkgMeshlessSubdivisionLoop
/// computes `iterations` steps of Loop subdivision of the advancing front
/// mesh of `points` (see `advancing_front_mesh()`), with the library `impl`.
inline Triangle_mesh_data advancing_front_loop_subdivide(
    const Point_vector<3>& points, int iterations, Loop_implementation impl = Loop_implementation::cgal,
    const Advancing_front_parameters& parameters = Advancing_front_parameters(),
    Advancing_front_report* report = nullptr) {
  const Triangle_mesh_data base = advancing_front_mesh(points, parameters, report);
  return loop_subdivide(base.points, base.triangles, iterations, impl);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_LOOP_SUBDIVISION_H
