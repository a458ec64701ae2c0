// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The natural neighbours of the points of a surface (manifold dimension 2,
// any ambient dimension) from the local chart of each point: the Delaunay
// star of the point among its nearest neighbours, laid out in its tangent
// plane by the second-order logarithm of the chart centroids, where a
// criterion certifies it; the fast-marching oracle takes the band's
// geodesic Voronoi diagram when any point fails it.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_NEIGHBORS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_NEIGHBORS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Chart_centroid.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>
#include <CGAL/Meshless_subdivision/internal/neighbor_graph.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// Why a point's chart was not trusted (`Chart_neighbor_report`).
enum class Chart_failure : unsigned char { none, bend, open_star, reach };

/// What `chart_natural_neighbors()` found.
struct Chart_neighbor_report {
  std::size_t untrusted = 0;      // points whose star is not certified
  std::size_t first = 0;          // the first of them
  Chart_failure reason = Chart_failure::none;  // the first one's reason
};

/// The star of the origin among the points `q` of the plane (none at the
/// origin): the indices of its Delaunay neighbours in the Delaunay
/// triangulation of {0} ∪ q, in counter-clockwise order, and the length of
/// the Voronoi edge it shares with each.  They are the vertices of the
/// convex hull of the inverted points 2 q / |q|^2: the Voronoi cell of the
/// origin is {x : x . a <= 1 for every inverted a}, bounded by the hull's
/// vertices, its own vertices the solutions of x . a = x . b = 1 on the
/// hull's edges.  Returns false when the origin is not strictly inside the
/// hull (the cell is unbounded: the origin is on the boundary of the
/// points), else sets `farthest` to the largest distance from the origin to
/// a vertex of its cell: every Delaunay triangle at the origin has its
/// circumcircle within twice that distance of the origin.
inline bool delaunay_star(const std::vector<Eigen::Vector2d>& q, std::vector<std::size_t>& star,
                          std::vector<double>& edge, double& farthest) {
  const std::size_t k = q.size();
  star.clear();
  edge.clear();
  farthest = 0.;
  if (k < 3) return false;
  std::vector<std::pair<Eigen::Vector2d, std::size_t>> a(k);
  for (std::size_t j = 0; j < k; ++j) a[j] = {2. * q[j] / q[j].squaredNorm(), j};
  std::sort(a.begin(), a.end(), [](const auto& x, const auto& y) {
    return x.first.x() < y.first.x() ||
           (x.first.x() == y.first.x() && (x.first.y() < y.first.y() || (x.first.y() == y.first.y() && x.second < y.second)));
  });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return (u.x() - o.x()) * (v.y() - o.y()) - (u.y() - o.y()) * (v.x() - o.x());
  };
  // Andrew's monotone chain, counter-clockwise, collinear points left out
  std::vector<std::size_t> h(2 * k);
  std::size_t t = 0;
  for (std::size_t i = 0; i < k; ++i) {
    while (t >= 2 && cross(a[h[t - 2]].first, a[h[t - 1]].first, a[i].first) <= 0.) --t;
    h[t++] = i;
  }
  for (std::size_t i = k - 1, lower = t + 1; i-- > 0;) {
    while (t >= lower && cross(a[h[t - 2]].first, a[h[t - 1]].first, a[i].first) <= 0.) --t;
    h[t++] = i;
  }
  --t;  // (the first point closes the chain)
  if (t < 3) return false;
  std::vector<Eigen::Vector2d> vertex(t);
  for (std::size_t e = 0; e < t; ++e) {
    const Eigen::Vector2d& u = a[h[e]].first;
    const Eigen::Vector2d& v = a[h[(e + 1) % t]].first;
    const double det = u.x() * v.y() - u.y() * v.x();  // > 0 iff the origin is left of the edge
    if (!(det > 0.)) return false;
    // x . u = 1, x . v = 1
    vertex[e] = Eigen::Vector2d((v.y() - u.y()) / det, (u.x() - v.x()) / det);
    farthest = std::max(farthest, vertex[e].norm());
  }
  for (std::size_t e = 0; e < t; ++e) {
    star.push_back(a[h[e]].second);
    edge.push_back((vertex[e] - vertex[(e + t - 1) % t]).norm());  // (the edges before and after its hull vertex)
  }
  return std::isfinite(farthest);
}

/// returns the eigenvectors of the scatter of `points[centre]` and the
/// points `indices` about their mean, in increasing order of their
/// eigenvalues: for a d-manifold the last d span its tangent space at the
/// centre, the first m - d its normal space (the local PCA).
template <int m>
Eigen::Matrix<double, m, m> local_pca_basis(const Point_vector<m>& points, std::size_t centre,
                                            const std::vector<std::size_t>& indices) {
  Vector<m> c = points[centre];
  for (std::size_t j : indices) c += points[j];
  c /= double(indices.size() + 1);
  Eigen::Matrix<double, m, m> C = (points[centre] - c) * (points[centre] - c).transpose();
  for (std::size_t j : indices) {
    const Vector<m> e = points[j] - c;
    C += e * e.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m, m>>(C).eigenvectors();
}

/// The star of point `i` of `points` (`tree`: their kd-tree) among its `K`
/// nearest neighbours in its local chart, with the lengths of its Voronoi
/// edges, and why it is not certified (see `chart_natural_neighbors()`).
template <int m>
Chart_failure chart_star(const Point_vector<m>& points, const Point_kd_tree<m>& tree, std::size_t i, std::size_t K,
                         double max_bend, double min_chord, std::vector<std::size_t>& star, std::vector<double>& edge) {
  typedef Eigen::Matrix<double, m, m> Matrix;
  star.clear();
  edge.clear();
  // the K nearest and the next one, whose distance bounds the reach
  std::vector<std::pair<double, std::size_t>> near = tree.nearest_with_squared_distances(points[i], K + 2);
  near.erase(std::remove_if(near.begin(), near.end(), [i](const auto& f) { return f.second == i; }), near.end());
  std::sort(near.begin(), near.end());
  if (near.size() < K + 1) return Chart_failure::open_star;
  std::vector<std::size_t> chart(K);
  for (std::size_t j = 0; j < K; ++j) chart[j] = near[j].second;
  const Matrix basis = local_pca_basis<m>(points, i, chart);
  Eigen::Matrix<double, m, 2> T;
  T.col(0) = basis.col(m - 1);
  T.col(1) = basis.col(m - 2);
  std::vector<Eigen::Vector2d> q(K);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1> u(2), log(2);
  for (std::size_t j = 0; j < K; ++j) {
    const Vector<m> e = points[near[j].second] - points[i];
    u = T.transpose() * e;
    if (!chart_logarithm(e.squaredNorm(), u, max_bend, min_chord, log) || !(log.squaredNorm() > 0.))
      return Chart_failure::bend;
    q[j] = Eigen::Vector2d(log(0), log(1));
  }
  double farthest = 0.;
  if (!delaunay_star(q, star, edge, farthest)) {
    star.clear();
    return Chart_failure::open_star;
  }
  if (!(4. * farthest * farthest < near[K].first)) {
    star.clear();
    return Chart_failure::reach;
  }
  for (std::size_t& j : star) j = near[j].second;
  return Chart_failure::none;
}

/// Computes in `graph` the natural neighbours of `points`, samples of a
/// surface (manifold dimension 2) in R^m, from their local charts, and
/// returns whether every point's star is certified (else `graph` is left
/// empty and `report` says where and why it failed).
///
/// The chart of p_i: its `neighbors` nearest neighbours, laid out in the
/// tangent plane of their local PCA by the logarithm of the chart centroids
/// (`chart_logarithm()`: along the tangent part of the chord, the length of
/// the arc of the circle tangent at p_i through the point).  The star of p_i
/// is its Delaunay star among them (`delaunay_star()`).  It is certified
/// when
/// - every neighbour bends at most `max_bend` away from the tangent plane
///   (2 delta / max(c, `min_chord`) <= max_bend: delta its offset, c its
///   chord), as the chart centroids require of their masks, so that another
///   sheet, a thin part, a crease or a curvature radius near the spacing
///   among the neighbours fails it;
/// - p_i lies inside their hull (its cell is bounded);
/// - no point outside the neighbours can change the star: every Delaunay
///   triangle at p_i has its circumcircle within twice the farthest vertex of
///   the cell, which must be less than the distance to the next nearest
///   point (its arc in the chart is no shorter than its chord).
/// Two points are neighbours when either star holds the other; a pair held
/// by one star only (four nearly cocircular points, their two charts
/// choosing different diagonals) makes a 4-clique, whose weaker diagonal
/// (shorter Voronoi edge) is dropped by the crossing rule when
/// `resolve_crossing`.  Deterministic and independent of the threads.
template <int m, class ConcurrencyTag>
bool chart_natural_neighbors(const Point_vector<m>& points, int neighbors, double max_bend, double min_chord,
                             bool resolve_crossing, Neighbor_graph& graph, Chart_neighbor_report& report,
                             const Stage_progress& progress = Stage_progress()) {
  const std::size_t n = points.size();
  report = Chart_neighbor_report();
  graph.assign(0, {});
  if (n < std::size_t(neighbors) + 2) {
    report.untrusted = n;
    report.reason = Chart_failure::open_star;
    return false;
  }
  const Point_kd_tree<m> tree(points);
  progress(0.1);
  std::vector<std::vector<std::size_t>> star(n);
  std::vector<std::vector<double>> edge(n);
  std::vector<Chart_failure> failure(n, Chart_failure::none);
  parallel_for_reporting<ConcurrencyTag>(
      n,
      [&](std::size_t i) {
        // (a star whose cell is open or reaches past the nearest `neighbors`
        // is tried again among 3 and 8 times as many: a larger hole in the
        // sampling)
        for (const std::size_t times : {1, 3, 8}) {
          const std::size_t K = std::size_t(neighbors) * times;
          failure[i] = chart_star<m>(points, tree, i, std::min(K, n - 2), max_bend, min_chord, star[i], edge[i]);
          if (failure[i] != Chart_failure::reach && failure[i] != Chart_failure::open_star) break;
        }
      },
      progress.sub(0.1, 0.9));
  for (std::size_t i = 0; i < n; ++i)
    if (failure[i] != Chart_failure::none) {
      if (report.untrusted++ == 0) {
        report.first = i;
        report.reason = failure[i];
      }
    }
  if (report.untrusted > 0) return false;
  // the pairs, each with its Voronoi edge (the mean of both charts' where both have it)
  std::vector<std::pair<std::uint64_t, double>> directed;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t x = 0; x < star[i].size(); ++x) {
      const std::size_t j = star[i][x];
      directed.push_back({(std::uint64_t(std::min(i, j)) << 32) | std::max(i, j), edge[i][x]});
    }
  std::sort(directed.begin(), directed.end());
  std::vector<std::pair<std::uint64_t, std::size_t>> contacts;  // (edge lengths in units of 1e-6 of the mean)
  double mean = 0.;
  for (const auto& d : directed) mean += d.second;
  mean /= double(std::max<std::size_t>(1, directed.size()));
  for (std::size_t a = 0; a < directed.size();) {
    std::size_t b = a + 1;
    double sum = directed[a].second;
    while (b < directed.size() && directed[b].first == directed[a].first) sum += directed[b++].second;
    contacts.push_back({directed[a].first, std::size_t(std::llround(1e6 * sum / double(b - a) / mean))});
    a = b;
  }
  natural_neighbor_graph<m>(points, contacts, 0., resolve_crossing, graph);
  progress(1.);
  return true;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_CHART_NEIGHBORS_H
