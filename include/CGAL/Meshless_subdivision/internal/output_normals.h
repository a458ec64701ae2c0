// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The unit normals of the subdivided points: from the oracle's frame of the
// surface, oriented consistently (after the input's normals when given,
// outward on closed surfaces otherwise).

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_OUTPUT_NORMALS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_OUTPUT_NORMALS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

// whether `Oracle` has bool normal(x, n) (the optional member of `DistanceOracle`)
template <class Oracle, class = void>
struct has_normal_member : std::false_type {};
template <class Oracle>
struct has_normal_member<Oracle, decltype(void(std::declval<const Oracle&>().normal(
                                     std::declval<const Vector<Oracle::dimension>&>(),
                                     std::declval<Vector<Oracle::dimension>&>())))> : std::true_type {};

// whether `Oracle` has a projector() with normal(x, n) (the oracles built
// on `Alexa_adamson_projector`)
template <class Oracle, class = void>
struct has_projector_normal : std::false_type {};
template <class Oracle>
struct has_projector_normal<Oracle, decltype(void(std::declval<const Oracle&>().projector().normal(
                                        std::declval<const Vector<Oracle::dimension>&>(),
                                        std::declval<Vector<Oracle::dimension>&>())))> : std::true_type {};

// the index, in `reference`, of the point nearest to each point of `points`
template <int m>
std::vector<std::size_t> nearest_points(const Point_vector<m>& reference, const Point_vector<m>& points) {
  const Point_kd_tree<m> tree(reference);
  std::vector<std::size_t> nearest(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<std::size_t> found = tree.nearest(points[i], 1);
    if (!found.empty()) nearest[i] = found.front();
  }
  return nearest;
}

// orients `normals` consistently over the k-nearest-neighbour graph of
// `points` (Hoppe et al.: from a point of each connected part, along the
// edges whose normals agree best first), then turns each part so that
// sum (x - c) . n >= 0 over it, c its centroid: outward on a closed surface
// (by the divergence theorem the sum approximates m times the enclosed volume).
template <int m>
void orient_normals_outward(const Point_vector<m>& points, Point_vector<m>& normals, std::size_t k = 10) {
  const std::size_t n = points.size();
  K_nearest_neighbors<m> knn;
  knn.compute(points, k);
  std::vector<std::vector<std::size_t>> graph(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < knn.k; ++j) {
      const std::size_t q = knn.index[i * knn.k + j];
      if (q == i) continue;
      graph[i].push_back(q);
      graph[q].push_back(i);
    }
  for (auto& g : graph) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
  std::vector<char> done(n, 0);
  std::vector<std::size_t> part;
  for (std::size_t s = 0; s < n; ++s) {
    if (done[s]) continue;
    part.clear();
    // (agreement, to, from): the best agreeing edge first, ties by index
    std::priority_queue<std::tuple<double, std::size_t, std::size_t>> heap;
    heap.push({2., s, s});
    while (!heap.empty()) {
      const auto top = heap.top();
      heap.pop();
      const std::size_t p = std::get<1>(top), from = std::get<2>(top);
      if (done[p]) continue;
      done[p] = 1;
      part.push_back(p);
      if (p != from && normals[p].dot(normals[from]) < 0.) normals[p] = -normals[p];
      for (std::size_t q : graph[p])
        if (!done[q]) heap.push({std::abs(normals[p].dot(normals[q])), q, p});
    }
    Vector<m> c = Vector<m>::Zero();
    for (std::size_t p : part) c += points[p];
    c /= double(part.size());
    double flux = 0.;
    for (std::size_t p : part) flux += (points[p] - c).dot(normals[p]);
    if (flux < 0.)
      for (std::size_t p : part) normals[p] = -normals[p];
  }
}

// the oriented unit normals of `points`, the output of a subdivision by
// `oracle`: unoriented from the oracle's own normal(), else from its
// projector's normal() (the quadric of the Alexa-Adamson projection), else
// from `own`, a projector (with reset(points) and normal(x, n): the callers
// pass an Alexa-Adamson projector of manifold dimension m - 1) reset on the points themselves; then turned to agree with the normal of the nearest input point
// when `input_normals` is not empty, else oriented by orient_normals_outward().
template <class Oracle, class Projector>
Point_vector<Oracle::dimension> output_normals(const Oracle& oracle, const Point_vector<Oracle::dimension>& points,
                                               const Point_vector<Oracle::dimension>& input_points,
                                               const Point_vector<Oracle::dimension>& input_normals, Projector own) {
  constexpr int m = Oracle::dimension;
  const std::size_t n = points.size();
  Point_vector<m> normals(n, Vector<m>::Zero());
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < n; ++i) {
    bool found = false;
    if constexpr (has_normal_member<Oracle>::value)
      found = oracle.normal(points[i], normals[i]);
    else if constexpr (has_projector_normal<Oracle>::value)
      found = oracle.projector().normal(points[i], normals[i]);
    if (!found) missing.push_back(i);
  }
  if (!missing.empty()) {  // the frame of the points themselves
    own.reset(points);
    for (std::size_t i : missing)
      if (!own.normal(points[i], normals[i]))
        throw std::runtime_error("no normal at output point " + std::to_string(i) +
                                 ": fewer than m points within the support of its frame");
  }
  if (!input_normals.empty()) {
    if (input_normals.size() != input_points.size())
      throw std::invalid_argument("the input has " + std::to_string(input_points.size()) + " points but " +
                                  std::to_string(input_normals.size()) + " normals");
    const std::vector<std::size_t> nearest = nearest_points<m>(input_points, points);
    for (std::size_t i = 0; i < n; ++i)
      if (normals[i].dot(input_normals[nearest[i]]) < 0.) normals[i] = -normals[i];
  } else {
    orient_normals_outward<m>(points, normals);
  }
  return normals;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_OUTPUT_NORMALS_H
