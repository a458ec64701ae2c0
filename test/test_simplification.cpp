// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Tests of the intrinsic farthest point simplification (paper Sec. 5.2) and
// of the incremental mode of the band's fast marching behind it: the
// farthest-point guarantee and the covering radius against exact
// great-circle distances, the natural neighbours against the exact
// spherical Delaunay triangulation, the stopping rules, the invariance
// under rotations and scalings, a flat torus in R^4, separate parts, the
// progress callback, the pairs fed to the oracle, and the errors.

#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/base_set_gap.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/sampling.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace {

// the exact covering radius of `base` (indices into `points`) over `points`,
// and the smallest distance between two base points, for a metric `dist`
template <class Points, class Distance>
std::pair<double, double> exact_cover_and_separation(const Points& points, const std::vector<std::size_t>& base,
                                                     const Distance& dist) {
  double cover = 0.;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j : base) best = std::min(best, dist(points[i], points[j]));
    cover = std::max(cover, best);
  }
  double separation = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < base.size(); ++a)
    for (std::size_t b = a + 1; b < base.size(); ++b)
      separation = std::min(separation, dist(points[base[a]], points[base[b]]));
  return {cover, separation};
}

// on the unit sphere: the great-circle distance is an increasing function
// of the chord, so the exact covering radius and separation come from the
// chords
std::pair<double, double> exact_sphere_cover_and_separation(const Point_vector<3>& points,
                                                            const std::vector<std::size_t>& base) {
  const auto chord = exact_cover_and_separation(
      points, base, [](const Vector<3>& p, const Vector<3>& q) { return (p - q).squaredNorm(); });
  auto arc = [](double c2) { return 2. * std::asin(std::min(1., 0.5 * std::sqrt(c2))); };
  return {arc(chord.first), arc(chord.second)};
}

// a dense, clean, fairly regular sample of the unit sphere: Euclidean
// farthest point sampling of 4n random points
const Point_vector<3>& sphere_20000() {
  static const Point_vector<3> p = regular_sphere_points<3>(20000, 17, 4);
  return p;
}

const Point_vector<3>& sphere_2000() {
  static const Point_vector<3> p = regular_sphere_points<3>(2000, 23, 4);
  return p;
}

// 2000 points of a bumpy, asymmetric star-shaped surface: the sphere's
// symmetry makes farthest point sampling choose among exact ties (the
// points on the equator of the first two), a generic surface does not
const Point_vector<3>& bumpy_2000() {
  static const Point_vector<3> p = [] {
    Point_vector<3> q = regular_sphere_points<3>(2000, 23, 4);
    for (auto& x : q) x *= 1. + 0.25 * x[0] + 0.15 * x[1] * x[1] - 0.2 * x[0] * x[2] + 0.1 * x[1] * x[2] * x[2];
    return q;
  }();
  return p;
}

void expect_non_increasing(const std::vector<double>& r) {
  for (std::size_t k = 1; k < r.size(); ++k) ASSERT_LE(r[k], r[k - 1]) << "k = " << k;
}

}  // namespace

// The incremental mode of the fast march: from one source it is run()
// bitwise; an added source changes exactly the vertices it reports, all
// downwards and to its label; from several sources the field agrees with
// the multi-source run() but near the Voronoi boundaries, where run() mixes
// two fronts in one Godunov update and comes out lower, and its labels are
// closer to the exact spherical Voronoi diagram (measured 99.4% of the band
// vertices against 98.3%).
TEST(Fast_marching, IncrementalSourcesMatchTheMultiSourceRun) {
  const Point_vector<3> pts = regular_sphere_points<3>(2144, 5);
  internal::Offset_band<3, CGAL::Parallel_tag> offset_band(Fast_marching_oracle_parameters{});  // the oracle's band
  offset_band.build(pts);
  const auto& grid = offset_band.grid();
  const double dx = offset_band.dx(), radius = 2. * dx;
  internal::Fast_marching<3> inc(grid, true), ref(grid, true);
  inc.add_source(pts[0], radius, 0);
  ref.run(Point_vector<3>(1, pts[0]), radius);
  std::size_t band = 0;
  for (std::uint32_t v = 0; v < grid.number_of_slots(); ++v) {
    if (!grid.in_band(v)) continue;
    ++band;
    ASSERT_EQ(inc.is_finalised(v), ref.is_finalised(v));
    ASSERT_EQ(inc.value(v), ref.value(v));
    ASSERT_EQ(inc.label(v), ref.label(v));
  }
  EXPECT_EQ(inc.finalised_vertices().size(), band);  // one connected band: the first march reaches it all

  // 40 sources, one at a time, against one multi-source run
  const std::size_t sources = 40;
  Point_vector<3> src;
  for (std::size_t s = 0; s < sources; ++s) src.push_back(pts[s * 53]);
  inc.reset();
  std::vector<double> before(grid.number_of_allocated_slots(), std::numeric_limits<double>::infinity());
  for (std::size_t s = 0; s < sources; ++s) {
    if (s + 1 == sources)  // the field before the last source
      for (std::uint32_t v = 0; v < grid.number_of_slots(); ++v)
        if (grid.in_band(v)) before[v] = inc.value(v);
    EXPECT_GT(inc.add_source(src[s], radius, std::uint32_t(s)), 0u);
  }
  std::vector<char> changed(grid.number_of_allocated_slots(), 0);
  for (std::uint32_t v : inc.finalised_vertices()) {
    changed[v] = 1;
    EXPECT_LT(inc.value(v), before[v]);
    EXPECT_EQ(inc.label(v), sources - 1);
  }
  EXPECT_GT(inc.finalised_vertices().size(), band / sources / 3);
  EXPECT_LT(inc.finalised_vertices().size(), band / 4);
  ref.run(src, radius);
  double max_diff = 0., sum_diff = 0., max_below = 0.;
  std::size_t same_label = 0, exact_inc = 0, exact_ref = 0;
  for (std::uint32_t v = 0; v < grid.number_of_slots(); ++v) {
    if (!grid.in_band(v)) continue;
    ASSERT_TRUE(inc.is_finalised(v));
    if (!changed[v]) ASSERT_EQ(inc.value(v), before[v]);
    const double diff = inc.value(v) - ref.value(v);
    max_diff = std::max(max_diff, std::abs(diff));
    max_below = std::max(max_below, -diff);
    sum_diff += std::abs(diff);
    if (inc.label(v) == ref.label(v)) ++same_label;
    // the exact Voronoi cell of the vertex's radial projection
    const Vector<3> x = grid.position(v).normalized();
    std::size_t nearest = 0;
    for (std::size_t s = 1; s < sources; ++s)
      if ((x - src[s]).squaredNorm() < (x - src[nearest]).squaredNorm()) nearest = s;
    exact_inc += inc.label(v) == nearest;
    exact_ref += ref.label(v) == nearest;
  }
  const double agree = double(same_label) / double(band);
  const double right_inc = double(exact_inc) / double(band), right_ref = double(exact_ref) / double(band);
  std::cout << "incremental vs multi-source march (" << sources << " sources, " << band
            << " band vertices, dx " << dx << "): max |difference| " << max_diff / dx << " dx (incremental below by "
            << max_below / dx << " dx at most), mean " << sum_diff / double(band) / dx << " dx; same label "
            << agree * 100. << "%; exact Voronoi labels: incremental " << right_inc * 100. << "%, run() "
            << right_ref * 100. << "%\n";
  EXPECT_LE(max_diff, 0.5 * dx);
  EXPECT_LE(max_below, 0.1 * dx);
  EXPECT_LE(sum_diff / double(band), 0.01 * dx);
  EXPECT_GE(agree, 0.98);
  EXPECT_GE(right_inc, 0.99);
  EXPECT_GE(right_inc, right_ref);
}

// 20000 points of the unit sphere simplified to 2144.  Tolerances (the
// measured values are printed): the exact separation of the chosen points
// is at least 0.95 times the exact covering radius (an exact farthest
// point sampling gives at least 1, the guarantee asked for is 1/2); the
// reported covering radius is within 1.5% of the exact one (the band's
// distances from a point err by up to 0.9% at the 10 to 20 dx of the
// covering radius); at least 95% of the exact spherical Delaunay edges, at
// most 5% extra pairs.
TEST(Farthest_point_simplification, Sphere20000To2144) {
  const Point_vector<3>& pts = sphere_20000();
  Farthest_point_simplification_parameters prm;
  prm.size = 2144;
  Farthest_point_simplification_result res;
  const Point_vector<3> base = farthest_point_simplified<3, CGAL::Parallel_tag>(pts, prm, &res);
  std::cout << "sphere 20000 -> 2144: " << res.seconds << " s (band " << res.band_seconds << " s; dx "
            << res.grid_spacing << ", r " << res.band_radius << ", " << res.band_vertices << " band vertices, "
            << res.vertex_updates << " vertex updates = " << double(res.vertex_updates) / double(res.band_vertices)
            << " per band vertex)\n";
  ASSERT_EQ(res.indices.size(), 2144u);
  ASSERT_EQ(base.size(), 2144u);
  EXPECT_FALSE(res.cancelled);
  EXPECT_TRUE(res.warnings.empty());
  EXPECT_EQ(res.indices[0], 0u);
  EXPECT_EQ(std::set<std::size_t>(res.indices.begin(), res.indices.end()).size(), 2144u);
  std::set<std::array<double, 3>> input;
  for (const auto& p : pts) input.insert({p[0], p[1], p[2]});
  for (std::size_t k = 0; k < base.size(); ++k) {
    ASSERT_LT(res.indices[k], pts.size());
    ASSERT_EQ(std::memcmp(base[k].data(), pts[res.indices[k]].data(), sizeof(double) * 3), 0);
    ASSERT_TRUE(input.count({base[k][0], base[k][1], base[k][2]}));
  }
  ASSERT_EQ(res.covering_radii.size(), 2144u);
  expect_non_increasing(res.covering_radii);
  EXPECT_EQ(res.covering_radius, res.covering_radii.back());

  const auto exact = exact_sphere_cover_and_separation(pts, res.indices);
  const double cover = exact.first, separation = exact.second;
  const double relative = (res.covering_radius - cover) / cover;
  std::cout << "  covering radius: reported " << res.covering_radius << ", exact " << cover << " (relative "
            << relative * 100. << "%); exact separation " << separation << " = " << separation / cover
            << " x the exact covering radius\n";
  EXPECT_GE(separation, 0.5 * cover);
  EXPECT_GE(separation, 0.95 * cover);
  EXPECT_LE(std::abs(relative), 0.015);

  // the natural neighbours against the exact spherical Delaunay triangulation
  Exact_sphere_oracle<3> delaunay;
  delaunay.reset(base);
  std::set<std::array<std::size_t, 2>> found;
  for (const auto& e : res.natural_neighbor_pairs) {
    ASSERT_LT(e[0], e[1]);
    ASSERT_LT(e[1], base.size());
    found.insert(e);
  }
  EXPECT_EQ(found.size(), res.natural_neighbor_pairs.size());  // each pair once
  std::size_t truth = 0, common = 0;
  for (std::size_t i = 0; i < base.size(); ++i)
    for (std::size_t j : delaunay.natural_neighbors(i))
      if (j > i) {
        ++truth;
        common += found.count({i, j});
      }
  const double recall = double(common) / double(truth), extra = double(found.size() - common) / double(truth);
  std::cout << "  natural neighbours: " << found.size() << " pairs, " << truth << " Delaunay edges: found "
            << recall * 100. << "%, extra " << extra * 100. << "%\n";
  EXPECT_GE(recall, 0.95);
  EXPECT_LE(extra, 0.05);

  // the grid follows the base spacing wanted: dx = 1/8 of the input's mean
  // nearest-neighbour distance times sqrt(20000 / 2144), not the input's 1/4
  internal::Offset_band<3> input_band(prm.band);
  input_band.estimate_surface(pts);
  const double expected_dx =
      prm.base_grid_spacing_factor * std::sqrt(20000. / 2144.) * input_band.mean_nearest_neighbor_distance();
  std::cout << "  grid spacing " << res.grid_spacing << " = " << res.grid_spacing / input_band.dx()
            << " x the input band's\n";
  EXPECT_NEAR(res.grid_spacing, expected_dx, 1e-12 * expected_dx);
  EXPECT_GT(res.grid_spacing, 1.5 * input_band.dx());
}

// The gap between a dense cloud and its base set's surface, on the unit
// sphere: every dense point is on the sphere, so its gap is at least the
// distance of its projection from the sphere, | |proj(p)| - 1 |, computed
// here by the test's own projector; the base set chosen from 20000 points
// (2144 of them) keeps 99% of the points within 0.1% of the radius (3.1e-5
// measured), its
// first 12 points (its prefix, a coarse base set) are much farther; the gap
// scales with the points; every k-th point is measured.
TEST(Base_set_gap, FineBaseSetsFollowTheSurfaceCoarseOnesDoNot) {
  const Point_vector<3>& dense = sphere_20000();
  Farthest_point_simplification_parameters prm;
  prm.size = 2144;
  const Point_vector<3> fine = farthest_point_simplified<3, CGAL::Parallel_tag>(dense, prm);
  const Point_vector<3> coarse(fine.begin(), fine.begin() + 12);
  const Base_set_gap g = base_set_gap<3, CGAL::Parallel_tag>(dense, fine, Alexa_adamson_projector<3>(), 0);
  const Base_set_gap c = base_set_gap<3, CGAL::Parallel_tag>(dense, coarse, Alexa_adamson_projector<3>(), 0);
  EXPECT_EQ(g.measured, 20000u);
  EXPECT_EQ(g.unprojected, 0u);
  Alexa_adamson_projector<3> projector;
  projector.reset(fine);
  double radial_max = 0., radial_mean = 0.;
  for (const Vector<3>& p : dense) {
    const double e = std::abs(projector.project(p).norm() - 1.);
    radial_max = std::max(radial_max, e);
    radial_mean += e / double(dense.size());
  }
  std::cout << "gap of 20000 sphere points from the surface of 2144 of them: mean " << g.mean << ", 99% "
            << g.quantile_99 << ", max " << g.max << " (radial: mean " << radial_mean << ", max " << radial_max
            << "); from 12 of them: mean " << c.mean << ", 99% " << c.quantile_99 << ", max " << c.max << "\n";
  EXPECT_GE(g.max, radial_max);
  EXPECT_GE(g.mean, radial_mean);
  EXPECT_LE(g.mean, 1.5 * radial_mean + 1e-4);
  EXPECT_LE(g.quantile_99, g.max);
  EXPECT_GE(g.quantile_99, g.mean);
  EXPECT_LT(g.quantile_99, 1e-3);
  EXPECT_GT(c.quantile_99, 10. * g.quantile_99);
  EXPECT_EQ((dense[g.farthest] - projector.project(dense[g.farthest])).norm(), g.max);
  // scaled by 3.7: the same gaps, scaled (to the projector's roundings)
  Point_vector<3> dense_s, fine_s;
  for (const Vector<3>& p : dense) dense_s.push_back(3.7 * p);
  for (const Vector<3>& p : fine) fine_s.push_back(3.7 * p);
  const Base_set_gap s = base_set_gap<3, CGAL::Parallel_tag>(dense_s, fine_s, Alexa_adamson_projector<3>(), 0);
  EXPECT_NEAR(s.mean, 3.7 * g.mean, 1e-6 * 3.7 * g.mean);
  EXPECT_NEAR(s.quantile_99, 3.7 * g.quantile_99, 1e-6 * 3.7 * g.quantile_99);
  // at most 3000 of the 20000 measured: every 7th point, 2858 of them
  const Base_set_gap k = base_set_gap<3, CGAL::Parallel_tag>(dense, fine, Alexa_adamson_projector<3>(), 3000);
  EXPECT_EQ(k.measured, 2858u);
  EXPECT_EQ(k.farthest % 7, 0u);
  EXPECT_NEAR(k.mean, g.mean, 0.2 * g.mean);
  EXPECT_THROW(base_set_gap<3>(Point_vector<3>(), fine), std::invalid_argument);
}

// A dense cloud in rows much closer along a row than the rows are apart
// (a mesh's vertices along long thin triangles): a cylinder of radius 1
// sampled on 24 lines along its axis, 0.05 apart on a line, 0.26 between
// lines.  The 8 nearest neighbours of a point lie on its own line and the
// plane fitted to them is undetermined around it; the 20 of the dense
// cloud's default band reach the next lines.  The estimated distance to the
// implicit surface of points 0.05 off the cylinder, outside and inside,
// measured: within 0.0063 of 0.05 with 20 neighbours, off by up to 0.065
// with 8.
TEST(Farthest_point_simplification, DenseCloudBandFitsPointsInRows) {
  Point_vector<3> pts;
  for (int a = 0; a < 24; ++a)
    for (int k = 0; k <= 40; ++k) {
      const double t = 2. * 3.14159265358979 * a / 24.;
      pts.push_back(Vector<3>(std::cos(t), std::sin(t), 0.05 * k));
    }
  auto worst_error = [&](const Fast_marching_oracle_parameters& prm) {
    internal::Offset_band<3> o(prm);  // the oracle's first stage: its implicit surface
    o.estimate_surface(pts);
    double worst = 0.;
    for (int a = 0; a < 40; ++a)
      for (double z : {0.6, 1.0, 1.4})
        for (double off : {0.05, -0.05}) {
          const double t = 2. * 3.14159265358979 * (a + 0.3) / 40.;
          const Vector<3> x((1. + off) * std::cos(t), (1. + off) * std::sin(t), z);
          worst = std::max(worst, std::abs(o.surface_distance(x) - 0.05));
        }
    return worst;
  };
  const Fast_marching_oracle_parameters dense = Farthest_point_simplification_parameters().band;
  EXPECT_EQ(dense.pca_neighbors, 20);
  const double with_dense = worst_error(dense), with_oracle = worst_error(Fast_marching_oracle_parameters());
  std::cout << "rows: surface distance error " << with_dense << " (dense-cloud band), " << with_oracle
            << " (the oracle's 8 neighbours)\n";
  EXPECT_LT(with_dense, 0.01);
  EXPECT_GT(with_oracle, 0.03);  // the rows do defeat 8 neighbours
}

// The stopping rules on 2000 points of the sphere: the size is exact; a
// spacing stops at the first covering radius at most that spacing, with
// the same sequence (a prefix of the sized run); both together stop at the
// first reached; `first` is the first index.
TEST(Farthest_point_simplification, StoppingRules) {
  const Point_vector<3>& pts = sphere_2000();
  Farthest_point_simplification_parameters prm;
  prm.size = 300;
  prm.base_grid_spacing_factor = 0.;  // one band for every stopping rule (a size would coarsen it)
  prm.first = 1234;
  const auto sized = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  ASSERT_EQ(sized.indices.size(), 300u);
  EXPECT_EQ(sized.indices[0], 1234u);
  ASSERT_EQ(sized.covering_radii.size(), 300u);
  expect_non_increasing(sized.covering_radii);
  // the covering radius falls like 1 / sqrt(k) on a surface (it halves from 75 to 300 points)
  EXPECT_NEAR(sized.covering_radii[74] / sized.covering_radii[299], 2., 0.4);

  // a spacing between the radii of 200 and 199 points: exactly 200 points
  Farthest_point_simplification_parameters sp;
  sp.first = 1234;
  sp.base_grid_spacing_factor = 0.;
  sp.spacing = 0.5 * (sized.covering_radii[199] + sized.covering_radii[198]);
  ASSERT_LT(sized.covering_radii[199], sized.covering_radii[198]);
  const auto spaced = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, sp);
  EXPECT_LE(spaced.covering_radius, sp.spacing);
  ASSERT_EQ(spaced.indices.size(), 200u);
  EXPECT_TRUE(std::equal(spaced.indices.begin(), spaced.indices.end(), sized.indices.begin()));
  EXPECT_EQ(spaced.covering_radius, sized.covering_radii[199]);
  // the exact covering radius of the spaced set is within 1.5% of the spacing
  const auto exact = exact_sphere_cover_and_separation(pts, spaced.indices);
  std::cout << "sphere 2000, spacing " << sp.spacing << ": " << spaced.indices.size()
            << " points, covering radius reported " << spaced.covering_radius << ", exact " << exact.first
            << "; exact separation / exact covering radius " << exact.second / exact.first << "\n";
  EXPECT_LE(exact.first, 1.015 * sp.spacing);
  EXPECT_GE(exact.second, 0.95 * exact.first);

  // both: the size first, or the spacing first
  Farthest_point_simplification_parameters both = sp;
  both.size = 150;
  EXPECT_EQ((farthest_point_simplification<3, CGAL::Parallel_tag>(pts, both).indices.size()), 150u);
  both.size = 250;
  EXPECT_EQ((farthest_point_simplification<3, CGAL::Parallel_tag>(pts, both).indices.size()), 200u);
  // a spacing beyond the first covering radius still gives d + 2 points
  Farthest_point_simplification_parameters wide;
  wide.spacing = 10.;
  EXPECT_EQ((farthest_point_simplification<3, CGAL::Parallel_tag>(pts, wide).indices.size()), 4u);
}

// Rotations and scalings, on an asymmetric surface.  Scalings give the
// same indices for the whole run (by 2: bitwise the same distances, scaled).
// A rotation that maps the grid's axes onto themselves gives the same
// lattice, but the band's blocks start elsewhere, and its block-wise filter
// keeps a few different vertices (54 of the original's 207,821 vertices are
// not in the band of the rotated points, which has 543 more: at most 0.1%
// and 0.5% asserted).  Any rotation changes the
// discretisation, hence the distances by their error (a few 1e-3 of their
// value), which reorders the farthest point's near-ties: the first choices
// agree (15 for the cube rotation, 9 for a generic one, measured; it was 131
// and 26 with an earlier band, which shows how chaotic the order of
// near-ties is), then many of the same points (150 and 69 of 150 measured
// on the default grid, which the size of 150 coarsens to 0.46 of the
// input's spacing; 139 and 103 on the input's own grid, 0.25), and the same
// covering radius within 1.5% (1.1% measured for the generic rotation).
TEST(Farthest_point_simplification, InvariantUnderRotationsAndScalings) {
  const Point_vector<3>& pts = bumpy_2000();
  Farthest_point_simplification_parameters prm;
  prm.size = 150;
  const auto ref = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  auto transformed = [&](const Eigen::Matrix3d& a) {
    Point_vector<3> q;
    for (const auto& p : pts) q.push_back(a * p);
    return farthest_point_simplification<3, CGAL::Parallel_tag>(q, prm);
  };
  auto prefix = [&](const std::vector<std::size_t>& a) {
    std::size_t k = 0;
    while (k < a.size() && k < ref.indices.size() && a[k] == ref.indices[k]) ++k;
    return k;
  };
  auto shared = [&](const std::vector<std::size_t>& a) {
    const std::set<std::size_t> r(ref.indices.begin(), ref.indices.end());
    std::size_t c = 0;
    for (std::size_t i : a) c += r.count(i);
    return c;
  };
  Eigen::Matrix3d cube;
  cube << 0, -1, 0, 0, 0, 1, -1, 0, 0;  // a rotation (determinant 1) of the cube
  const auto r1 = transformed(cube);
  const auto s1 = transformed(2. * Eigen::Matrix3d::Identity());
  const auto s2 = transformed(3.7 * Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d generic = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
  const auto r2 = transformed(generic);
  std::cout << "bumpy surface 2000 -> 150: same first indices as the original: " << prefix(r1.indices)
            << " (cube rotation), " << prefix(s1.indices) << " (x 2), " << prefix(s2.indices) << " (x 3.7), "
            << prefix(r2.indices) << " (generic rotation, " << shared(r2.indices)
            << " points shared); covering radius " << ref.covering_radius << ", " << r1.covering_radius << ", "
            << s1.covering_radius / 2. << ", " << s2.covering_radius / 3.7 << ", " << r2.covering_radius << "\n";
  // the band, rotated, against the band of the rotated points
  {
    const Fast_marching_oracle_parameters prm;
    internal::Offset_band<3, CGAL::Parallel_tag> a(prm), b(prm);  // the oracle's band
    a.build(pts);
    Point_vector<3> q;
    for (const auto& p : pts) q.push_back(cube * p);
    b.build(q);
    const double dx = a.dx();
    ASSERT_EQ(dx, b.dx());
    auto key = [dx](const Vector<3>& x) {
      return std::array<long, 3>{std::lround(4. * x[0] / dx), std::lround(4. * x[1] / dx), std::lround(4. * x[2] / dx)};
    };
    std::set<std::array<long, 3>> in_b;
    for (std::uint32_t v = 0; v < b.grid().number_of_slots(); ++v)
      if (b.grid().in_band(v)) in_b.insert(key(b.grid().position(v)));
    std::size_t missing = 0;
    for (std::uint32_t v = 0; v < a.grid().number_of_slots(); ++v)
      if (a.grid().in_band(v)) missing += in_b.count(key(cube * a.grid().position(v))) == 0;
    const double n = double(a.grid().number_of_band_vertices());
    std::cout << "band of 2000 bumpy points (" << n << " vertices), rotated by the cube rotation: " << missing
              << " vertices differ; sizes " << n << " and " << b.grid().number_of_band_vertices() << "\n";
    EXPECT_LE(double(missing), 1e-3 * n);
    EXPECT_NEAR(double(b.grid().number_of_band_vertices()), n, 5e-3 * n);
  }
  EXPECT_GE(prefix(r1.indices), 5u);
  EXPECT_GE(shared(r1.indices), 130u);
  EXPECT_NEAR(r1.covering_radius, ref.covering_radius, 0.015 * ref.covering_radius);
  EXPECT_EQ(s1.indices, ref.indices);
  EXPECT_EQ(s1.covering_radius, 2. * ref.covering_radius);
  EXPECT_EQ(s1.natural_neighbor_pairs, ref.natural_neighbor_pairs);
  EXPECT_EQ(s2.indices, ref.indices);
  // the march stores its values in single precision: the same to a few
  // float roundings (measured 9e-8 relative)
  EXPECT_NEAR(s2.covering_radius, 3.7 * ref.covering_radius, 1e-6 * 3.7 * ref.covering_radius);
  EXPECT_GE(prefix(r2.indices), 5u);
  EXPECT_GE(shared(r2.indices), 55u);  // 37%
  EXPECT_NEAR(r2.covering_radius, ref.covering_radius, 0.015 * ref.covering_radius);
}

// The Clifford torus (cos a, sin a, cos b, sin b) / sqrt 2 in R^4, a flat
// square torus of side 2 pi / sqrt 2 whose geodesic distance is
// |(da, db)| / sqrt 2 (angles modulo 2 pi): a jittered lattice of 1296
// points simplified to 40.  The natural neighbours are compared with the
// exact Delaunay triangulation of the flat torus (the plane's, of the
// points and their 8 periodic copies).
TEST(Farthest_point_simplification, CliffordTorusInR4) {
  const int k = 36;
  const double side = 2. * M_PI / std::sqrt(2.);
  internal::Portable_normal random(7);
  Point_vector<4> pts;
  std::vector<std::array<double, 2>> flat;  // the coordinates on the flat torus
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double a = 2. * M_PI * (i + 0.5 * (j % 2) + 0.3 * (random.uniform() - 0.5)) / k;
      const double b = 2. * M_PI * (j + 0.3 * (random.uniform() - 0.5)) / k;
      pts.push_back(Vector<4>(std::cos(a), std::sin(a), std::cos(b), std::sin(b)) / std::sqrt(2.));
      flat.push_back({a / std::sqrt(2.), b / std::sqrt(2.)});
    }
  auto wrap = [&](double t) {
    t = std::fmod(std::abs(t), side);
    return std::min(t, side - t);
  };
  auto distance = [&](const std::array<double, 2>& p, const std::array<double, 2>& q) {
    return std::hypot(wrap(p[0] - q[0]), wrap(p[1] - q[1]));
  };
  Farthest_point_simplification_parameters prm;
  prm.size = 40;
  prm.band.manifold_dimension = 2;
  const auto res = farthest_point_simplification<4, CGAL::Parallel_tag>(pts, prm);
  ASSERT_EQ(res.indices.size(), 40u);
  EXPECT_EQ(std::set<std::size_t>(res.indices.begin(), res.indices.end()).size(), 40u);
  expect_non_increasing(res.covering_radii);
  const auto exact = exact_cover_and_separation(flat, res.indices, distance);
  const double relative = (res.covering_radius - exact.first) / exact.first;

  // the exact Delaunay triangulation of the flat torus
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> Dt;
  std::vector<std::pair<K::Point_2, std::size_t>> copies;
  const std::size_t n0 = res.indices.size();
  for (int cx = -1; cx <= 1; ++cx)
    for (int cy = -1; cy <= 1; ++cy)
      for (std::size_t q = 0; q < n0; ++q) {
        const auto& f = flat[res.indices[q]];
        const std::size_t copy = std::size_t((cx + 1) * 3 + (cy + 1));  // 4: the original
        copies.push_back({K::Point_2(f[0] + cx * side, f[1] + cy * side), copy * n0 + q});
      }
  Dt dt(copies.begin(), copies.end());
  std::set<std::array<std::size_t, 2>> truth;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::size_t a = e->first->vertex(Dt::cw(e->second))->info();
    const std::size_t b = e->first->vertex(Dt::ccw(e->second))->info();
    if (a / n0 != 4 && b / n0 != 4) continue;
    const std::size_t qa = a % n0, qb = b % n0;
    if (qa != qb) truth.insert({std::min(qa, qb), std::max(qa, qb)});
  }
  std::size_t common = 0;
  for (const auto& e : res.natural_neighbor_pairs) common += truth.count(e);
  const double recall = double(common) / double(truth.size());
  const double extra = double(res.natural_neighbor_pairs.size() - common) / double(truth.size());
  std::cout << "Clifford torus 1296 -> 40: " << res.seconds << " s (band " << res.band_seconds << " s), dx "
            << res.grid_spacing << ", " << res.band_vertices << " band vertices; covering radius reported "
            << res.covering_radius << ", exact " << exact.first << " (relative " << relative * 100.
            << "%); exact separation / covering radius " << exact.second / exact.first << "; "
            << res.natural_neighbor_pairs.size() << " neighbour pairs, " << truth.size()
            << " Delaunay edges: found " << recall * 100. << "%, extra " << extra * 100. << "%\n";
  EXPECT_EQ(truth.size(), 3u * n0);  // a triangulation of the torus: E = 3V
  EXPECT_GE(exact.second, 0.95 * exact.first);
  EXPECT_LE(std::abs(relative), 0.015);
  EXPECT_GE(recall, 0.95);
  EXPECT_LE(extra, 0.05);
  // the spacing rule in R^4: 30 points (the prefix of the sized run)
  Farthest_point_simplification_parameters sp = prm;
  sp.size = 0;
  sp.band.grid_spacing = res.grid_spacing;  // the sized run's band (its size coarsened the grid)
  sp.spacing = res.covering_radii[29];
  const auto spaced = farthest_point_simplification<4, CGAL::Parallel_tag>(pts, sp);
  EXPECT_LE(spaced.covering_radius, sp.spacing);
  ASSERT_EQ(spaced.indices.size(), 30u);
  EXPECT_TRUE(std::equal(spaced.indices.begin(), spaced.indices.end(), res.indices.begin()));
}

// Two separate spheres (expect_connected false): the second sphere is not
// reached from the first point, hence at infinite distance and chosen
// next; no natural neighbour across them; each gets about half the points.
TEST(Farthest_point_simplification, SeparateParts) {
  Point_vector<3> pts = regular_sphere_points<3>(600, 4, 4);
  const std::size_t half = pts.size();
  for (std::size_t i = 0; i < half; ++i) pts.push_back(pts[i] + Vector<3>(3., 0., 0.));
  Farthest_point_simplification_parameters prm;
  prm.size = 20;
  prm.band.expect_connected = false;
  const auto res = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  ASSERT_EQ(res.indices.size(), 20u);
  EXPECT_LT(res.indices[0], half);
  EXPECT_GE(res.indices[1], half);
  EXPECT_EQ(res.covering_radii[0], std::numeric_limits<double>::infinity());
  EXPECT_LT(res.covering_radii[1], 3.5);  // pi on a unit sphere
  std::size_t second = 0;
  for (std::size_t i : res.indices) second += i >= half;
  EXPECT_GE(second, 8u);
  EXPECT_LE(second, 12u);
  for (const auto& e : res.natural_neighbor_pairs)
    EXPECT_EQ(res.indices[e[0]] < half, res.indices[e[1]] < half) << e[0] << " " << e[1];
  EXPECT_FALSE(res.natural_neighbor_pairs.empty());
  EXPECT_EQ(res.number_of_surfaces, 0u);  // parts 1 apart: not close sheets facing each other
  EXPECT_TRUE(res.surfaces.empty());
}

// Close sheets: a sphere of 2000 points and a turned copy 1.3 times as
// large, 0.3 (about three spacings) apart.  Simplified to 300 points, whose
// spacing (about 0.3) would join them, the band holds them apart: each
// input point is named on its own sphere, no pair joins them; the lone
// sphere is one surface.
TEST(Farthest_point_simplification, CloseSheetsAreNamedSurfaces) {
  const Point_vector<3>& one = sphere_2000();
  Point_vector<3> pts = one;
  for (const Vector<3>& p : one) pts.push_back(1.3 * Vector<3>(p[1], p[2], p[0]));
  Farthest_point_simplification_parameters prm;
  prm.size = 300;
  const auto res = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  std::cout << "nested spheres 2 x 2000 -> 300: " << res.number_of_surfaces << " surfaces, gap " << res.surface_gap
            << "\n";
  ASSERT_EQ(res.number_of_surfaces, 2u);
  ASSERT_EQ(res.surfaces.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) ASSERT_EQ(res.surfaces[i], i < one.size() ? 0u : 1u) << i;
  EXPECT_NEAR(res.surface_gap, 0.3, 0.05);
  for (const auto& e : res.natural_neighbor_pairs)
    EXPECT_EQ(res.indices[e[0]] < one.size(), res.indices[e[1]] < one.size()) << e[0] << " " << e[1];
  const auto lone = farthest_point_simplification<3, CGAL::Parallel_tag>(one, prm);
  EXPECT_EQ(lone.number_of_surfaces, 0u);
}

// The progress callback: fractions in [0, 1], non-decreasing, ending at 1;
// returning false cancels with the points chosen so far.
TEST(Farthest_point_simplification, ProgressAndCancel) {
  const Point_vector<3>& pts = sphere_2000();
  Farthest_point_simplification_parameters prm;
  prm.size = 200;
  std::vector<double> seen;
  prm.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  const auto full = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  ASSERT_FALSE(seen.empty());
  EXPECT_FALSE(full.cancelled);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.);
  EXPECT_EQ(seen.back(), 1.);
  EXPECT_LE(seen.size(), 201u);
  prm.progress = [&](double f) { return f < 0.5; };
  const auto part = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  EXPECT_TRUE(part.cancelled);
  ASSERT_EQ(part.indices.size(), 100u);  // cancelled when 100 of 200 were chosen
  EXPECT_TRUE(std::equal(part.indices.begin(), part.indices.end(), full.indices.begin()));
  EXPECT_EQ(part.covering_radius, full.covering_radii[99]);
  EXPECT_FALSE(part.natural_neighbor_pairs.empty());
}

// The natural-neighbour pairs feed the oracle as they are.
TEST(Farthest_point_simplification, PairsFeedTheOracle) {
  const Point_vector<3>& pts = sphere_2000();
  Farthest_point_simplification_parameters prm;
  prm.size = 250;
  Farthest_point_simplification_result res;
  const Point_vector<3> base = farthest_point_simplified<3, CGAL::Parallel_tag>(pts, prm, &res);
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
  oracle.reset(base, res.natural_neighbor_pairs);
  ASSERT_EQ(oracle.number_of_points(), 250u);
  std::size_t degree = 0;
  for (std::size_t i = 0; i < base.size(); ++i) degree += oracle.natural_neighbors(i).size();
  EXPECT_EQ(degree, 2 * res.natural_neighbor_pairs.size());
  EXPECT_NEAR(double(degree) / 250., 6., 0.3);  // a triangulation of the sphere: 6 - 12 / V
}

TEST(Farthest_point_simplification, Errors) {
  const Point_vector<3> pts = regular_sphere_points<3>(300, 9, 4);
  auto message = [&](const Farthest_point_simplification_parameters& prm) -> std::string {
    try {
      farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  Farthest_point_simplification_parameters prm;
  EXPECT_NE(message(prm).find("both are 0"), std::string::npos) << message(prm);
  prm.size = 301;
  EXPECT_NE(message(prm).find("301 points out of 300"), std::string::npos) << message(prm);
  prm.size = 3;
  EXPECT_NE(message(prm).find("at least 4"), std::string::npos) << message(prm);
  prm.size = 10;
  prm.first = 300;
  EXPECT_NE(message(prm).find("first point 300"), std::string::npos) << message(prm);
  prm.first = 0;
  prm.spacing = -0.1;
  EXPECT_NE(message(prm).find("spacing must be"), std::string::npos) << message(prm);
  prm.spacing = std::nan("");
  EXPECT_NE(message(prm).find("spacing must be"), std::string::npos) << message(prm);
  prm.spacing = 0.;
  prm.band.manifold_dimension = 3;  // not below the ambient dimension
  EXPECT_THROW((farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm)), std::invalid_argument);
  prm.band.manifold_dimension = 2;
  // the band's own errors come through
  Point_vector<3> dup = pts;
  dup[7] = dup[3];
  EXPECT_THROW((farthest_point_simplification<3, CGAL::Parallel_tag>(dup, prm)), std::invalid_argument);
  // the whole input is allowed
  prm.size = 300;
  const auto all = farthest_point_simplification<3, CGAL::Parallel_tag>(pts, prm);
  EXPECT_EQ(all.indices.size(), 300u);
  EXPECT_EQ(all.covering_radius, 0.);
}
