// The concept pages (doc/Meshless_subdivision/Concepts/) as contracts: a
// minimal model of each policy concept, with only what its page lists,
// plugged into the package's real hosts and checked on its results.
//
//  - Projector: the orthogonal projection onto the plane z = 0, which fails
//    out of reach as the concept says, inside Fast_marching_oracle.
//  - SubdivisionMasks: {p, q} with weights 1/2 for the refinement of a pair,
//    N_p with equal weights for the averaging of p, run by subdivide() with
//    the exact sphere oracle.
//  - SubdivisionWeights: weight d (the distance to the rule's reference),
//    run by the paper's masks inside subdivide().
//  - DistanceOracle and MeshlessSubdivisionTraits: a closed polygon with
//    chord distances and Euclidean centroids, on a point type of its own,
//    run by subdivide_point_set().
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <random>
#include <stdexcept>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace minimal {

// Projector: only dimension, reset() and project().  The plane z = 0; a point
// farther than `reach` from it is out of reach: std::runtime_error.
struct Plane_projector {
  static constexpr int dimension = 3;
  double reach = 1.;
  void reset(const Point_vector<3>& points) { resets += points.empty() ? 0 : 1; }
  Vector<3> project(const Vector<3>& x) const {
    if (!(std::abs(x[2]) <= reach)) throw std::runtime_error("beyond the plane projector's reach");
    return Vector<3>(x[0], x[1], 0.);
  }
  int resets = 0;
};

// SubdivisionMasks: only is_subdivision_masks and the two masks (no
// one_ring_averaging: the engine then resets the oracle for any use).
struct Pair_and_ring_masks {
  static constexpr bool is_subdivision_masks = true;
  template <class Oracle>
  void refinement_mask(const Oracle&, std::size_t p, std::size_t q, std::vector<std::size_t>& indices,
                       std::vector<double>& weights) const {
    indices.assign({p, q});
    weights.assign({0.5, 0.5});
  }
  template <class Oracle>
  void averaging_mask(const Oracle& oracle, std::size_t p, std::vector<std::size_t>& indices,
                      std::vector<double>& weights) const {
    indices = oracle.natural_neighbors(p);
    weights.assign(indices.size(), 1. / double(indices.size()));
  }
};

// SubdivisionWeights: only needs_distances and operator().
struct Distance_weights {
  static constexpr bool needs_distances = true;
  double operator()(double d) const { return d; }
};

// DistanceOracle: only what its page lists.  A closed polygon in the plane
// z = 0 of R^3 (a 1-manifold): neighbours i-1 and i+1, chord distances,
// Euclidean centroids.
struct Polygon_oracle {
  static constexpr int dimension = 3;
  void reset(const Point_vector<3>& pts) {
    pts_ = pts;
    nb_.assign(pts.size(), {});
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) {
      nb_[i] = {(i + n - 1) % n, (i + 1) % n};
      std::sort(nb_[i].begin(), nb_[i].end());
    }
  }
  std::size_t number_of_points() const { return pts_.size(); }
  const Point_vector<3>& points() const { return pts_; }
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return nb_[i]; }
  double geodesic_distance(std::size_t i, std::size_t j) const { return (pts_[i] - pts_[j]).norm(); }
  Vector<3> weighted_centroid(const std::vector<std::size_t>& idx, const std::vector<double>& w) const {
    Vector<3> c = Vector<3>::Zero();
    for (std::size_t k = 0; k < idx.size(); ++k) c += w[k] * pts_[idx[k]];
    return c;
  }
  Point_vector<3> pts_;
  std::vector<std::vector<std::size_t>> nb_;
};

// MeshlessSubdivisionTraits: a point type the package has never seen.
struct Traits {
  struct Point {
    double xyz[3];
  };
  static constexpr int dimension = 3;
  static double coordinate(const Point& p, int i) { return p.xyz[i]; }
  static Point construct(const Vector<3>& v) { return Point{{v[0], v[1], v[2]}}; }
};

}  // namespace minimal

namespace {

// the Riemannian gradient on S^2 of g -> 1/2 sum w_k d(g, p_k)^2, written
// here from scratch (not the oracle's): zero at the weighted Karcher mean
Vector<3> karcher_gradient(const Vector<3>& g, const Point_vector<3>& p, const std::vector<std::size_t>& idx,
                           const std::vector<double>& w) {
  Vector<3> u = Vector<3>::Zero();
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const Vector<3>& x = p[idx[k]];
    const double c = std::max(-1., std::min(1., g.dot(x)));
    const Vector<3> t = x - c * g;
    if (t.norm() > 0.) u += w[k] * std::acos(c) * t / t.norm();
  }
  return -u;
}

}  // namespace

TEST(Concepts, PlaneProjectorInsideTheFastMarchingOracle) {
  // a jittered triangular lattice of spacing h over the unit square, in the
  // plane z = 0 (jittered, so that no four points are cocircular)
  const int n = 20;
  const double h = 1. / n, row = h * std::sqrt(3.) / 2.;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.15 * h, 0.15 * h);
  Point_vector<3> points;
  for (int j = 0; j * row <= 1.; ++j)
    for (int i = 0; i < n; ++i)
      points.push_back(Vector<3>((i + 0.5 * (j % 2)) * h + jitter(rng), j * row + jitter(rng), 0.));

  minimal::Plane_projector plane;
  // the concept's failure out of reach
  EXPECT_THROW(plane.project(Vector<3>(0.5, 0.5, 2.)), std::runtime_error);
  EXPECT_EQ(plane.project(Vector<3>(0.5, 0.25, 0.5)), Vector<3>(0.5, 0.25, 0.));

  Fast_marching_oracle_parameters parameters;
  Fast_marching_oracle<3, minimal::Plane_projector> oracle(parameters, plane);
  oracle.reset(points);
  ASSERT_EQ(oracle.number_of_points(), points.size());
  EXPECT_GE(oracle.projector().resets, 1);  // the oracle prepares its projector on the points

  // natural neighbours: symmetric, sorted, without i; about 6 inside the patch
  double interior = 0.;
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& ni = oracle.natural_neighbors(i);
    ASSERT_TRUE(std::is_sorted(ni.begin(), ni.end()));
    ASSERT_FALSE(std::binary_search(ni.begin(), ni.end(), i));
    for (std::size_t j : ni) {
      const auto& nj = oracle.natural_neighbors(j);
      ASSERT_TRUE(std::binary_search(nj.begin(), nj.end(), i)) << i << " " << j;
    }
    const Vector<3>& p = points[i];
    if (p[0] > 3 * h && p[0] < 1 - 4 * h && p[1] > 3 * h && p[1] < 1 - 4 * h) {
      EXPECT_GE(ni.size(), 5u) << i;
      EXPECT_LE(ni.size(), 7u) << i;
      interior += double(ni.size());
      ++count;
    }
  }
  ASSERT_GT(count, 100u);
  interior /= double(count);
  EXPECT_NEAR(interior, 6., 0.25);  // a planar Delaunay triangulation: 6 on average

  // geodesic distances of a plane are Euclidean: within a grid spacing's error
  for (std::size_t i = 0; i < points.size(); i += 37)
    for (std::size_t j : oracle.natural_neighbors(i)) {
      const double e = (points[i] - points[j]).norm();
      EXPECT_NEAR(oracle.geodesic_distance(i, j), e, 0.05 * e) << i << " " << j;
    }

  // the centroids the engine asks for lie on the plane exactly, and near the
  // Euclidean centroid (the plane's geodesic centroid)
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& ni = oracle.natural_neighbors(i);
    const std::vector<double> w(ni.size(), 1. / double(ni.size()));
    Vector<3> e = Vector<3>::Zero();
    for (std::size_t j : ni) e += points[j] / double(ni.size());
    const Vector<3> g = oracle.weighted_centroid(ni, w);
    ASSERT_EQ(g[2], 0.) << i;
    EXPECT_LT((g - e).norm(), 0.05 * h) << i;
  }

  // one iteration of the engine on this host: every point stays on the plane
  Point_vector<3> subdivided = points;
  const Subdivision_report report = subdivide(subdivided, oracle);
  ASSERT_FALSE(report.cancelled);
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_EQ(subdivided.size(), points.size() + report.pairs[0] - report.merged[0]);
  EXPECT_GT(report.pairs[0], 2 * points.size());  // about 3n edges, fewer along the border
  for (const auto& p : subdivided) ASSERT_EQ(p[2], 0.);
}

TEST(Concepts, MinimalMasksRunByTheEngineOnTheSphere) {
  const Point_vector<3> base = regular_sphere_points<3>(200, 3);
  const std::size_t n = base.size();
  Exact_sphere_oracle<3> oracle;
  Point_vector<3> points = base;
  const Subdivision_report report = subdivide(points, oracle, minimal::Pair_and_ring_masks());
  ASSERT_FALSE(report.cancelled);

  // counts: a closed genus-0 surface, exact natural neighbours, distinct
  // midpoints: n -> n + (3n - 6) = 4n - 6, nothing merged
  ASSERT_EQ(points.size(), 4 * n - 6);
  ASSERT_EQ(report.pairs, std::vector<std::size_t>{3 * n - 6});
  ASSERT_EQ(report.merged, std::vector<std::size_t>{0});
  for (const auto& p : points) ASSERT_NEAR(p.norm(), 1., 1e-12);

  // what the masks prescribe, computed beside the engine: the refinement
  // point of {p, q} is their great-circle midpoint, in the order of the pairs
  Exact_sphere_oracle<3> check;
  check.reset(base);
  const auto pairs = neighbour_pairs(check);
  ASSERT_EQ(pairs.size(), 3 * n - 6);
  Point_vector<3> refined = base;
  for (const auto& e : pairs) refined.push_back((base[e[0]] + base[e[1]]).normalized());
  // then every point moves to the Karcher mean of its natural neighbours in
  // the refined set, equal weights: the output is that mean (zero gradient),
  // and it lies near the refined point it comes from
  check.reset(refined);
  for (std::size_t i = 0; i < refined.size(); ++i) {
    const auto& ni = check.natural_neighbors(i);
    const std::vector<double> w(ni.size(), 1. / double(ni.size()));
    ASSERT_LT(karcher_gradient(points[i], refined, ni, w).norm(), 1e-10) << i;
    ASSERT_LT((points[i] - refined[i]).norm(), 0.2) << i;
  }
}

TEST(Concepts, MinimalWeightsRunByThePapersMasks) {
  const Point_vector<3> base = regular_sphere_points<3>(100, 5);
  Exact_sphere_oracle<3> oracle;
  Point_vector<3> points = base;
  Subdivision_parameters parameters;
  parameters.averaging_steps = 0;  // the refinement alone
  ASSERT_FALSE(subdivide(points, oracle, Natural_neighbour_masks<minimal::Distance_weights>(),
                         CGAL::parameters::default_values(), parameters)
                   .cancelled);
  ASSERT_EQ(points.size(), 4 * base.size() - 6);

  // the refinement point of the first pair {p, q}: the Karcher mean of
  // N_p ∪ N_q, weights (d(p, x) + d(q, x)) / 2 normalised
  Exact_sphere_oracle<3> check;
  check.reset(base);
  const auto pairs = neighbour_pairs(check);
  const std::size_t p = pairs[0][0], q = pairs[0][1];
  std::vector<std::size_t> idx;
  const auto& np = check.natural_neighbors(p);
  const auto& nq = check.natural_neighbors(q);
  std::set_union(np.begin(), np.end(), nq.begin(), nq.end(), std::back_inserter(idx));
  std::vector<double> w;
  double sum = 0.;
  for (std::size_t x : idx) {
    w.push_back(0.5 * (check.geodesic_distance(p, x) + check.geodesic_distance(q, x)));
    sum += w.back();
  }
  for (double& x : w) x /= sum;
  EXPECT_LT(karcher_gradient(points[base.size()], base, idx, w).norm(), 1e-10);
}

TEST(Concepts, MinimalOracleAndTraitsRunByTheEngine) {
  // a regular 10-gon: refinement puts the centroid of {i-1, i, i+1, i+2} on each
  // edge, averaging moves each point to the mean of its two neighbours
  std::vector<minimal::Traits::Point> pts;
  const int n = 10;
  for (int i = 0; i < n; ++i) pts.push_back({{std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.}});
  minimal::Polygon_oracle oracle;
  Subdivision_parameters parameters;
  parameters.averaging_steps = 0;
  std::vector<minimal::Traits::Point> refined;
  subdivide_point_set(pts, oracle, std::back_inserter(refined), Natural_neighbour_masks<>(),
                      CGAL::parameters::geom_traits(minimal::Traits()), parameters);
  ASSERT_EQ(refined.size(), 2u * n);
  // pair {0, 1} is the first pair: N_0 ∪ N_1 = {9, 0, 1, 2} (sorted {0,1,2,9})
  auto P = [&](int i) { return Vector<3>(pts[i].xyz[0], pts[i].xyz[1], pts[i].xyz[2]); };
  const Vector<3> expected = (P(9) + P(0) + P(1) + P(2)) / 4.;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(refined[n].xyz[c], expected[c], 1e-15);
  // distance weights and one averaging step: the polygon oracle's neighbours
  // are the previous and next indices, so after the refinement (the old
  // points first) old point i, 0 < i < n-1, has the old points i-1 and i+1,
  // equally far: it moves to their midpoint, at its own angle and radius
  // cos(2 pi / n)
  parameters.averaging_steps = 1;
  std::vector<minimal::Traits::Point> averaged;
  subdivide_point_set(pts, oracle, std::back_inserter(averaged), Natural_neighbour_masks<minimal::Distance_weights>(),
                      CGAL::parameters::geom_traits(minimal::Traits()), parameters);
  ASSERT_EQ(averaged.size(), 2u * n);
  for (int i = 1; i + 1 < n; ++i) {
    const auto& p = averaged[std::size_t(i)];
    EXPECT_NEAR(std::hypot(p.xyz[0], p.xyz[1]), std::cos(2 * M_PI / n), 1e-12) << i;
    EXPECT_NEAR(std::atan2(p.xyz[1], p.xyz[0]), std::remainder(2 * M_PI * i / n, 2 * M_PI), 1e-12) << i;
    EXPECT_EQ(p.xyz[2], 0.) << i;
  }
}
