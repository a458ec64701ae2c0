// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Loop subdivision (CGAL and OpenMesh), the Sec. 6.1 metrics, the PNG pictures,
// and the fast-marching oracle's subdivision of the sphere measured by them.

#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/metrics.h>
#include <CGAL/Meshless_subdivision/pictures.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>
#include <CGAL/Meshless_subdivision/surface_distance.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
using MS::Point_vector;
using MS::Vector;
typedef std::vector<std::array<std::size_t, 3>> Triangles;

namespace {

Vector<3> v3(double x, double y, double z) { return Vector<3>(x, y, z); }

/// a (possibly irregular) octahedron: vertex 0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z
Triangles octahedron_triangles() {
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

/// returns the index of the point of `pts` nearest to `p`, and its distance
std::pair<std::size_t, double> nearest(const Point_vector<3>& pts, const Vector<3>& p) {
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i)
    if ((pts[i] - p).norm() < d) d = (pts[i] - p).norm(), best = i;
  return {best, d};
}

/// the 12 vertices of the regular icosahedron on the unit sphere
Point_vector<3> icosahedron() {
  const double t = (1. + std::sqrt(5.)) / 2.;
  Point_vector<3> p;
  for (double a : {-1., 1.})
    for (double b : {-t, t}) {
      p.push_back(v3(0, a, b));
      p.push_back(v3(a, b, 0));
      p.push_back(v3(b, 0, a));
    }
  for (auto& x : p) x.normalize();
  return p;
}

std::string temp_dir() {
  const char* t = std::getenv("TMPDIR");
  return t ? t : "/tmp";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// returns the names in directory `dir`, without . and .., sorted
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") out.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

// ---------------------------------------------------------------- Loop

TEST(Loop, CgalAndOpenMeshAgreeOnTheSphereHull) {
  const Point_vector<3> pts = MS::regular_sphere_points<3>(2144, 1);
  MS::Exact_sphere_oracle<3> oracle;
  oracle.reset(pts);
  const Triangles& tri = oracle.hull_triangles();
  ASSERT_EQ(tri.size(), 2 * 2144u - 4);  // a closed triangulated sphere: F = 2V - 4

  const std::size_t expected[] = {2144, 8570, 34274};
  for (int it = 1; it <= 2; ++it) {
    const MS::Triangle_mesh_data a = MS::loop_subdivide(pts, tri, it, MS::Loop_implementation::cgal);
    const MS::Triangle_mesh_data b = MS::loop_subdivide(pts, tri, it, MS::Loop_implementation::openmesh);
    EXPECT_EQ(a.points.size(), expected[it]);
    EXPECT_EQ(b.points.size(), expected[it]);
    EXPECT_EQ(a.triangles.size(), 2 * expected[it] - 4);
    EXPECT_EQ(b.triangles.size(), 2 * expected[it] - 4);
    const double d = MS::point_set_distance<3>(a.points, b.points);
    std::printf("Loop, %d iteration(s): CGAL vs OpenMesh point-set distance %.3g\n", it, d);
    EXPECT_LT(d, 1e-9);
    // no two refined points coincide, so the nearest-neighbour matching is a bijection
    EXPECT_FALSE(MS::has_duplicate_points<3>(a.points, 1e-6));
    // the refined triangles are oriented outwards as the input was
    std::size_t inward = 0;
    for (const auto& t : a.triangles) {
      const Vector<3>& p = a.points[t[0]];
      if ((a.points[t[1]] - p).cross(a.points[t[2]] - p).dot(p) < 0) ++inward;
    }
    EXPECT_EQ(inward, 0u);
  }
}

TEST(Loop, OctahedronMatchesTheHandComputedMasks) {
  // an irregular octahedron: every vertex has valence 4
  Point_vector<3> p = {v3(1.5, 0.1, 0), v3(-1, 0, 0.2), v3(0, 1, 0), v3(0, -1.2, 0), v3(0, 0, 0.8), v3(0.1, 0, -1)};
  const double beta = 31. / 256.;  // (5/8 - (3/8 + 1/4 cos(pi/2))^2) / 4; Warren's 3/(8n) would be 3/32
  EXPECT_NEAR(MS::loop_beta(4), beta, 1e-15);
  EXPECT_NEAR(MS::loop_beta(6), 1. / 16., 1e-15);
  // vertex point of +x: neighbours +y, -y, +z, -z
  const Vector<3> vx = (1 - 4 * beta) * p[0] + beta * (p[2] + p[3] + p[4] + p[5]);
  // edge point of (+x, +y): opposite vertices +z and -z
  const Vector<3> exy = 3. / 8. * (p[0] + p[2]) + 1. / 8. * (p[4] + p[5]);
  // a second-generation check on the regular octahedron: (1,0,0) -> (33/64, 0, 0)
  Point_vector<3> reg = {v3(1, 0, 0), v3(-1, 0, 0), v3(0, 1, 0), v3(0, -1, 0), v3(0, 0, 1), v3(0, 0, -1)};
  for (auto impl : {MS::Loop_implementation::cgal, MS::Loop_implementation::openmesh}) {
    const auto r = MS::loop_subdivide(p, octahedron_triangles(), 1, impl);
    ASSERT_EQ(r.points.size(), 6u + 12u);
    ASSERT_EQ(r.triangles.size(), 32u);
    EXPECT_LT(nearest(r.points, vx).second, 1e-14);
    EXPECT_LT(nearest(r.points, exy).second, 1e-14);
    const auto s = MS::loop_subdivide(reg, octahedron_triangles(), 1, impl);
    EXPECT_LT(nearest(s.points, v3(33. / 64., 0, 0)).second, 1e-15);
    EXPECT_LT(nearest(s.points, v3(3. / 8., 3. / 8., 0)).second, 1e-15);
    // the vertex point must not be Warren's (1 - 4 * 3/32) = 0.625
    EXPECT_GT(nearest(s.points, v3(0.625, 0, 0)).second, 0.1);
  }
}

TEST(Loop, TetrahedronAndZeroIterations) {
  Point_vector<3> p = {v3(1, 1, 1), v3(1, -1, -1), v3(-1, 1, -1), v3(-1, -1, 1)};
  const Triangles t = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  // valence 3: beta = 3/16, vertex point of p0 = (1 - 9/16) p0 + 3/16 (p1 + p2 + p3) = 7/16 p0 - 3/16 p0
  const Vector<3> v0 = (1 - 3 * 3. / 16.) * p[0] + 3. / 16. * (p[1] + p[2] + p[3]);
  EXPECT_NEAR((v0 - 0.25 * p[0]).norm(), 0., 1e-15);
  for (auto impl : {MS::Loop_implementation::cgal, MS::Loop_implementation::openmesh}) {
    const auto r = MS::loop_subdivide(p, t, 1, impl);
    EXPECT_EQ(r.points.size(), 10u);
    EXPECT_LT(nearest(r.points, v0).second, 1e-15);
    const auto z = MS::loop_subdivide(p, t, 0, impl);
    EXPECT_EQ(z.points.size(), 4u);
    EXPECT_EQ(z.triangles.size(), 4u);
    EXPECT_LT(MS::point_set_distance<3>(z.points, p), 1e-15);
  }
}

TEST(Loop, BorderRulesAgree) {
  // the octahedron without its face (0, 2, 4): a disc with a triangular border
  Point_vector<3> p = {v3(1.5, 0.1, 0), v3(-1, 0, 0.2), v3(0, 1, 0), v3(0, -1.2, 0), v3(0, 0, 0.8), v3(0.1, 0, -1)};
  Triangles t = octahedron_triangles();
  t.erase(t.begin());
  // border vertex 0 with border neighbours 2 and 4: (p2 + 6 p0 + p4) / 8; border edge (0, 2): midpoint
  const Vector<3> v0 = (p[2] + 6 * p[0] + p[4]) / 8.;
  const Vector<3> e02 = (p[0] + p[2]) / 2.;
  // interior vertex 5 (neighbours 0, 1, 2, 3)
  const double beta = MS::loop_beta(4);
  const Vector<3> v5 = (1 - 4 * beta) * p[5] + beta * (p[0] + p[1] + p[2] + p[3]);
  MS::Triangle_mesh_data r[2];
  int i = 0;
  for (auto impl : {MS::Loop_implementation::cgal, MS::Loop_implementation::openmesh}) {
    r[i] = MS::loop_subdivide(p, t, 1, impl);
    EXPECT_EQ(r[i].points.size(), 6u + 12u);
    EXPECT_EQ(r[i].triangles.size(), 28u);
    EXPECT_LT(nearest(r[i].points, v0).second, 1e-15);
    EXPECT_LT(nearest(r[i].points, e02).second, 1e-15);
    EXPECT_LT(nearest(r[i].points, v5).second, 1e-15);
    ++i;
  }
  const auto a = MS::loop_subdivide(p, t, 3, MS::Loop_implementation::cgal);
  const auto b = MS::loop_subdivide(p, t, 3, MS::Loop_implementation::openmesh);
  EXPECT_EQ(a.points.size(), b.points.size());
  EXPECT_LT(MS::point_set_distance<3>(a.points, b.points), 1e-12);
}

TEST(Loop, HighValenceVertices) {
  // a bipyramid over a 64-gon: the two apices have valence 64, beyond the 50
  // valences that OpenMesh's LoopT tabulates by default
  const int N = 64;
  Point_vector<3> p = {v3(0, 0, 1.3), v3(0.05, 0, -0.9)};
  Triangles t;
  for (int i = 0; i < N; ++i) {
    const double a = 2 * M_PI * i / N;
    p.push_back(v3(std::cos(a), std::sin(a) * 1.1, 0.02 * (i % 3)));
    const std::size_t u = 2 + std::size_t(i), w = 2 + std::size_t((i + 1) % N);
    t.push_back({0, u, w});
    t.push_back({1, w, u});
  }
  const double beta = MS::loop_beta(N);
  Vector<3> sum = Vector<3>::Zero();
  for (int i = 0; i < N; ++i) sum += p[2 + std::size_t(i)];
  const Vector<3> top = (1 - N * beta) * p[0] + beta * sum;
  const auto a = MS::loop_subdivide(p, t, 1, MS::Loop_implementation::cgal);
  const auto b = MS::loop_subdivide(p, t, 1, MS::Loop_implementation::openmesh);
  EXPECT_LT(nearest(a.points, top).second, 1e-14);
  EXPECT_LT(nearest(b.points, top).second, 1e-14);
  EXPECT_LT(MS::point_set_distance<3>(a.points, b.points), 1e-14);
  const auto a2 = MS::loop_subdivide(p, t, 2, MS::Loop_implementation::cgal);
  const auto b2 = MS::loop_subdivide(p, t, 2, MS::Loop_implementation::openmesh);
  EXPECT_LT(MS::point_set_distance<3>(a2.points, b2.points), 1e-13);
}

TEST(Loop, RejectsInvalidMeshes) {
  Point_vector<3> p = {v3(1.5, 0.1, 0), v3(-1, 0, 0.2), v3(0, 1, 0), v3(0, -1.2, 0), v3(0, 0, 0.8), v3(0.1, 0, -1)};
  const auto expect_message = [&p](const Triangles& t, const std::string& part) {
    for (auto impl : {MS::Loop_implementation::cgal, MS::Loop_implementation::openmesh}) {
      try {
        MS::loop_subdivide(p, t, 1, impl);
        ADD_FAILURE() << "no exception, expected one mentioning '" << part << "'";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      }
    }
  };
  Triangles t = octahedron_triangles();
  t[3] = {0, 3, 4};  // flipped: inconsistent orientation
  expect_message(t, "consistently oriented");
  t = octahedron_triangles();
  t.push_back({0, 2, 3});  // a third triangle on edge (0, 2)
  expect_message(t, "more than two triangles");
  t = octahedron_triangles();
  t[0] = {0, 2, 7};
  expect_message(t, "refers to point 7");
  t = octahedron_triangles();
  t[0] = {0, 2, 2};
  expect_message(t, "degenerate");
}

TEST(Loop, RejectsNonManifoldVertexAndUnusedPoint) {
  // two tetrahedra sharing only vertex 0: a non-manifold vertex
  Point_vector<3> p = {v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1), v3(-1, 0, 0), v3(0, -1, 0), v3(0, 0, -1)};
  const Triangles bowtie = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                            {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  for (auto impl : {MS::Loop_implementation::cgal, MS::Loop_implementation::openmesh}) {
    try {
      MS::loop_subdivide(p, bowtie, 1, impl);
      ADD_FAILURE() << "a non-manifold vertex was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("around point 0"), std::string::npos) << e.what();
    }
    Point_vector<3> q = p;
    q.push_back(v3(5, 5, 5));
    const Triangles one = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    try {
      MS::loop_subdivide(q, one, 1, impl);
      ADD_FAILURE() << "unused points were accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("point 4 is not a corner"), std::string::npos) << e.what();
    }
    EXPECT_THROW(MS::loop_subdivide(p, bowtie, -1, impl), std::invalid_argument);
    EXPECT_THROW(MS::loop_subdivide(p, {}, 1, impl), std::invalid_argument);
  }
}

// ---------------------------------------------------------------- metrics

TEST(Metrics, RhoHatOfTheIcosahedronIsOne) {
  const Point_vector<3> p = icosahedron();
  for (bool spherical : {true, false}) {
    const auto r = MS::rho_hat<3>(p, spherical);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(r[std::size_t(k)], 1., 1e-12) << "k = " << k + 1;
    for (int k = 5; k < 10; ++k) EXPECT_NEAR(r[std::size_t(k)], 1., 1e-12) << "k = " << k + 1;  // next 5 also equal
  }
  // sd_1 is the edge length: chord 1/sin(2 pi / 5), arc atan(2)
  const auto sd = MS::kth_neighbor_distances<3>(p, 1, true);
  for (double d : sd) EXPECT_NEAR(d, std::atan(2.), 1e-12);
  const auto ch = MS::kth_neighbor_distances<3>(p, 5, false);
  for (double d : ch) EXPECT_NEAR(d, 1. / std::sin(2. * M_PI / 5.), 1e-12);
  // sd_6: the second ring, at arc pi - atan(2)
  const auto sd6 = MS::kth_neighbor_distances<3>(p, 6, true);
  for (double d : sd6) EXPECT_NEAR(d, M_PI - std::atan(2.), 1e-12);
}

TEST(Metrics, RhoHatOfAKnownSet) {
  // points on a line at 0, 1, 3, 6: nearest distances 1, 1, 2, 3 -> mean 7/4,
  // population variance (9/16 + 9/16 + 1/16 + 25/16) / 4 = 11/16, std sqrt(11)/4
  Point_vector<2> p = {Vector<2>(0, 0), Vector<2>(1, 0), Vector<2>(3, 0), Vector<2>(6, 0)};
  const auto sd = MS::kth_neighbor_distances<2>(p, 1, false);
  ASSERT_EQ(sd.size(), 4u);
  EXPECT_DOUBLE_EQ(sd[0], 1.);
  EXPECT_DOUBLE_EQ(sd[1], 1.);
  EXPECT_DOUBLE_EQ(sd[2], 2.);
  EXPECT_DOUBLE_EQ(sd[3], 3.);
  const MS::Mean_std s = MS::mean_std(sd);
  EXPECT_NEAR(s.mean, 1.75, 1e-15);
  EXPECT_NEAR(s.std, std::sqrt(11.) / 4., 1e-15);
  const double expected = (1.75 - std::sqrt(11.) / 4.) / (1.75 + std::sqrt(11.) / 4.);
  EXPECT_NEAR(MS::rho_hat_up_to<2>(p, 1, false)[0], expected, 1e-15);
  // k = 2: 3, 2, 3, 5 -> mean 13/4, variance (1/16 + 25/16 + 1/16 + 49/16) / 4 = 19/16
  const auto r = MS::rho_hat_up_to<2>(p, 3, false);
  EXPECT_NEAR(r[1], (3.25 - std::sqrt(19.) / 4.) / (3.25 + std::sqrt(19.) / 4.), 1e-15);
  EXPECT_THROW(MS::rho_hat<2>(p, false), std::invalid_argument);  // needs 11 points
  EXPECT_THROW(MS::kth_neighbor_distances<2>(p, 4, false), std::invalid_argument);
  EXPECT_THROW(MS::kth_neighbor_distances<2>(p, 0, false), std::invalid_argument);
}

TEST(Metrics, KthDistancesMatchBruteForce) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  Point_vector<3> p(500);
  for (auto& x : p) x = v3(u(gen), u(gen), u(gen));
  Point_vector<4> p4(300);
  for (auto& x : p4) x = Vector<4>(u(gen), u(gen), u(gen), u(gen));
  const int K = 12;
  for (bool spherical : {false, true}) {
    const auto all = MS::kth_neighbor_distances_up_to<3>(p, K, spherical);
    const auto all4 = MS::kth_neighbor_distances_up_to<4>(p4, K, spherical);
    double worst = 0.;
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::vector<double> d;
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const Vector<3> a = p[i].normalized(), b = p[j].normalized();
        d.push_back(spherical ? 2. * std::atan2((a - b).norm(), (a + b).norm()) : (p[i] - p[j]).norm());
      }
      std::sort(d.begin(), d.end());
      for (int k = 0; k < K; ++k) worst = std::max(worst, std::abs(all[std::size_t(k)][i] - d[std::size_t(k)]));
    }
    EXPECT_LT(worst, 1e-12) << (spherical ? "spherical" : "Euclidean");
    worst = 0.;
    for (std::size_t i = 0; i < p4.size(); ++i) {
      std::vector<double> d;
      for (std::size_t j = 0; j < p4.size(); ++j) {
        if (j == i) continue;
        const Vector<4> a = p4[i].normalized(), b = p4[j].normalized();
        d.push_back(spherical ? 2. * std::atan2((a - b).norm(), (a + b).norm()) : (p4[i] - p4[j]).norm());
      }
      std::sort(d.begin(), d.end());
      for (int k = 0; k < K; ++k) worst = std::max(worst, std::abs(all4[std::size_t(k)][i] - d[std::size_t(k)]));
    }
    EXPECT_LT(worst, 1e-12) << "m = 4, " << (spherical ? "spherical" : "Euclidean");
    // the single-k function is the same column
    const auto five = MS::kth_neighbor_distances<3>(p, 5, spherical);
    EXPECT_EQ(five, all[4]);
  }
}

TEST(Metrics, HeightStatistics) {
  // radii 1, 2, 2, 3 (in several directions): mean 2, std sqrt(1/2)
  Point_vector<3> p = {v3(1, 0, 0), v3(0, -2, 0), v3(0, 1.2, 1.6), v3(-3, 0, 0)};
  const auto h = MS::height_values<3>(p);
  EXPECT_NEAR(h[2], 2., 1e-15);
  const auto s = MS::height_statistics<3>(p);
  EXPECT_NEAR(s.mean, 2., 1e-15);
  EXPECT_NEAR(s.std, std::sqrt(0.5), 1e-15);
}

TEST(Metrics, GradientNormOfTheHeight) {
  // on the unit sphere h = 1 everywhere: ||Dh|| = 0
  const Point_vector<3> s = MS::random_sphere_points<3>(400, 3);
  const auto g = MS::gradient_norm_statistics<3>(s, 10);
  EXPECT_LT(g.mean, 1e-14);
  EXPECT_LT(g.std, 1e-14);
  // points on a ray at radii 1, 2, 4, 8: each nearest neighbour lies on the ray,
  // so |h(x) - h(y)| / |x - y| = 1 for every pair
  const Vector<3> d = v3(1, 2, 2) / 3.;
  Point_vector<3> ray = {1 * d, 2 * d, 4 * d, 8 * d};
  for (double v : MS::gradient_norm_values<3>(ray, 3)) EXPECT_NEAR(v, 1., 1e-14);
  // a hand-built case: x = (1,0,0) with neighbours (1,1,0) [h = sqrt 2, dist 1]
  // and (0,0,1) [h = 1, dist sqrt 2]: ||Dh(x)|| over k = 2 is sqrt(2) - 1
  Point_vector<3> q = {v3(1, 0, 0), v3(1, 1, 0), v3(0, 0, 1)};
  const auto gv = MS::gradient_norm_values<3>(q, 2);
  EXPECT_NEAR(gv[0], std::sqrt(2.) - 1., 1e-15);
  // for (0,0,1): neighbours (1,0,0) [0 / sqrt 2] and (1,1,0) [(sqrt 2 - 1) / sqrt 3]
  EXPECT_NEAR(gv[2], (std::sqrt(2.) - 1.) / std::sqrt(3.), 1e-15);
  // with k = 1, x's nearest is (1,1,0) at distance 1
  EXPECT_NEAR(MS::gradient_norm_values<3>(q, 1)[0], std::sqrt(2.) - 1., 1e-15);
  EXPECT_NEAR(MS::gradient_norm_values<3>(q, 1)[2], 0., 1e-15);
}

TEST(Metrics, DuplicatesAreFoundExactly) {
  Point_vector<3> p = MS::random_sphere_points<3>(1000, 11);
  const std::size_t n = p.size();
  // exact duplicates: a copy of 900, two of 5 (a triple), a copy of 0
  p.push_back(p[900]);
  p.push_back(p[5]);
  p.push_back(p[5]);
  p.push_back(p[0]);
  EXPECT_FALSE(MS::has_duplicate_points<3>(MS::random_sphere_points<3>(1000, 11)));
  EXPECT_TRUE(MS::has_duplicate_points<3>(p));
  EXPECT_EQ(MS::count_duplicate_points<3>(p), 4u);
  const std::vector<std::size_t> expected = {n, n + 1, n + 2, n + 3};
  EXPECT_EQ(MS::duplicate_point_indices<3>(p), expected);
  // a near duplicate: found with a tolerance, not without
  p.push_back(p[100] + v3(1e-9, 0, 0));
  EXPECT_EQ(MS::count_duplicate_points<3>(p), 4u);
  EXPECT_EQ(MS::count_duplicate_points<3>(p, 1e-8), 5u);
  const std::vector<std::size_t> expected_tol = {n, n + 1, n + 2, n + 3, n + 4};
  EXPECT_EQ(MS::duplicate_point_indices<3>(p, 1e-8), expected_tol);
  // m = 4
  Point_vector<4> q = MS::random_sphere_points<4>(200, 2);
  EXPECT_EQ(MS::count_duplicate_points<4>(q), 0u);
  EXPECT_EQ(MS::count_duplicate_points<4>(q, 1e-9), 0u);
  q.push_back(q[17]);
  EXPECT_EQ(MS::duplicate_point_indices<4>(q), std::vector<std::size_t>{200});
  EXPECT_EQ(MS::duplicate_point_indices<4>(q, 1e-12), std::vector<std::size_t>{200});
}

TEST(Metrics, HistogramBins) {
  const std::vector<double> v = {-5., 0., 0.05, 0.1, 0.25, 0.5, 0.999, 1., 7., 0.3};
  const MS::Histogram h = MS::histogram(v, 4, 0., 1.);
  ASSERT_EQ(h.counts.size(), 4u);
  std::size_t total = 0;
  for (auto c : h.counts) total += c;
  EXPECT_EQ(total, v.size());
  // [0, .25): -5 (clamped), 0, 0.05, 0.1; [.25, .5): 0.25, 0.3; [.5, .75): 0.5; [.75, 1]: 0.999, 1, 7 (clamped)
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{4, 2, 1, 3}));
  EXPECT_THROW(MS::histogram(v, 0, 0., 1.), std::invalid_argument);
  EXPECT_THROW(MS::histogram(v, 4, 1., 1.), std::invalid_argument);
  const std::string text = MS::histogram_text(h, "test");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5);
  EXPECT_NE(text.find(std::string(50, '#')), std::string::npos);  // the fullest bin
  // automatic range
  const MS::Histogram a = MS::histogram(v, 3);
  EXPECT_EQ(a.lo, -5.);
  EXPECT_EQ(a.hi, 7.);
  EXPECT_EQ(a.counts, (std::vector<std::size_t>{1, 8, 1}));
}

// ---------------------------------------------------------------- pictures

TEST(Pictures, PngFilesAreWrittenAtomically) {
  const std::string dir = temp_dir();
  const std::string base = dir + "/meshless_test_" + std::to_string(::getpid());
  const std::string signature("\x89PNG\r\n\x1a\n", 8);

  const Point_vector<3> s = MS::regular_sphere_points<3>(600, 4, 4);
  const auto hist = MS::histogram(MS::kth_neighbor_distances<3>(s, 1, true), 20);
  const std::string hp = base + "_hist.png", rp = base + "_render.png", cp = base + "_colour.png";
  MS::write_histogram_png(hp, hist, "sd_1", 320, 200);
  MS::render_points_png(rp, s, nullptr, 200, 200, MS::view_rotation(30, 20));
  std::vector<double> z;
  for (const auto& p : s) z.push_back(p.z());
  MS::render_points_png(cp, s, &z, 240, 200);
  for (const std::string& path : {hp, rp, cp}) {
    const std::string data = read_file(path);
    EXPECT_GT(data.size(), 100u) << path;
    EXPECT_EQ(data.substr(0, 8), signature) << path;
    // IHDR: the width and height as written
    ASSERT_GT(data.size(), 24u);
    const auto be32 = [&data](std::size_t o) {
      return (std::uint32_t(std::uint8_t(data[o])) << 24) | (std::uint32_t(std::uint8_t(data[o + 1])) << 16) |
             (std::uint32_t(std::uint8_t(data[o + 2])) << 8) | std::uint32_t(std::uint8_t(data[o + 3]));
    };
    EXPECT_EQ(data.substr(12, 4), "IHDR");
    EXPECT_EQ(be32(16), path == hp ? 320u : (path == rp ? 200u : 240u));
    EXPECT_EQ(be32(20), 200u);
    std::remove(path.c_str());
  }

  const std::string missing = base + "_no_such_dir/out.png";
  EXPECT_THROW(MS::write_histogram_png(missing, hist), std::runtime_error);
  EXPECT_THROW(MS::render_points_png(missing, s), std::runtime_error);
  EXPECT_FALSE(file_exists(missing));
  try {
    MS::write_histogram_png(missing, hist);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // the final rename fails (the target is a directory): throws, and no
  // temporary file is left next to the target
  const std::string sub = base + "_dir";
  ASSERT_EQ(::mkdir(sub.c_str(), 0700), 0);
  const std::string target = sub + "/target.png";
  ASSERT_EQ(::mkdir(target.c_str(), 0700), 0);
  EXPECT_THROW(MS::write_histogram_png(target, hist), std::runtime_error);
  EXPECT_EQ(entries(sub), std::vector<std::string>{"target.png"});
  ::rmdir(target.c_str());
  EXPECT_THROW(MS::render_points_png(target, s, &z, 0, 100), std::invalid_argument);
  EXPECT_TRUE(entries(sub).empty());
  MS::render_points_png(target, s, &z, 64, 64);
  EXPECT_EQ(entries(sub), std::vector<std::string>{"target.png"});
  std::remove(target.c_str());
  ::rmdir(sub.c_str());
  EXPECT_FALSE(file_exists(hp));
  EXPECT_FALSE(file_exists(rp));
}

// ---------------------------------------------------------------- Loop on general shapes (AFSR)

namespace {

/// the signed volume bounded by the triangles (positive when oriented outward)
double signed_volume(const MS::Triangle_mesh_data& m) {
  double v = 0.;
  for (const auto& t : m.triangles) v += m.points[t[0]].dot(m.points[t[1]].cross(m.points[t[2]])) / 6.;
  return v;
}

}  // namespace

TEST(AdvancingFront, SphereGivesAClosedManifoldAndLoopAgrees) {
  const Point_vector<3> pts = MS::regular_sphere_points<3>(2144, 2);
  MS::Advancing_front_report report;
  const MS::Triangle_mesh_data mesh = MS::advancing_front_mesh(pts, MS::Advancing_front_parameters(), &report);
  EXPECT_EQ(report.input_points, 2144u);
  EXPECT_EQ(report.unreferenced_points, 0u);
  EXPECT_EQ(report.split_vertices, 0u);
  EXPECT_EQ(report.non_manifold_edges, 0u);
  EXPECT_EQ(report.non_manifold_vertices, 0u);
  ASSERT_EQ(mesh.points.size(), 2144u);
  EXPECT_EQ(mesh.triangles.size(), 2 * 2144u - 4);
  EXPECT_TRUE(report.topology.closed());
  EXPECT_EQ(report.topology.border_cycles, 0u);
  EXPECT_EQ(report.topology.components, 1u);
  EXPECT_EQ(report.topology.euler_characteristic, 2);
  EXPECT_EQ(report.topology.edges, 3 * 2144u - 6);
  // every point kept where it was, in input order
  ASSERT_EQ(report.input_index.size(), 2144u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(report.input_index[i], i);
    EXPECT_EQ(mesh.points[i], pts[i]);
  }
  // oriented outward, triangle by triangle on the sphere
  std::size_t inward = 0;
  for (const auto& t : mesh.triangles) {
    const Vector<3>& p = mesh.points[t[0]];
    if ((mesh.points[t[1]] - p).cross(mesh.points[t[2]] - p).dot(p) < 0) ++inward;
  }
  EXPECT_EQ(inward, 0u);
  EXPECT_GT(signed_volume(mesh), 4.);  // 4/3 pi = 4.19 for the unit ball

  const MS::Triangle_mesh_data a = MS::loop_subdivide(mesh.points, mesh.triangles, 1, MS::Loop_implementation::cgal);
  const MS::Triangle_mesh_data b =
      MS::loop_subdivide(mesh.points, mesh.triangles, 1, MS::Loop_implementation::openmesh);
  EXPECT_EQ(a.points.size(), 8570u);
  EXPECT_EQ(b.points.size(), 8570u);
  const double d1 = MS::point_set_distance<3>(a.points, b.points);
  EXPECT_LT(d1, 1e-12);
  const MS::Triangle_mesh_data a2 =
      MS::advancing_front_loop_subdivide(pts, 2, MS::Loop_implementation::cgal);
  const MS::Triangle_mesh_data b2 =
      MS::advancing_front_loop_subdivide(pts, 2, MS::Loop_implementation::openmesh);
  EXPECT_EQ(a2.points.size(), 34274u);
  const double d2 = MS::point_set_distance<3>(a2.points, b2.points);
  std::printf("AFSR sphere: CGAL vs OpenMesh Loop point-set distance %.3g (1 step), %.3g (2 steps)\n", d1, d2);
  EXPECT_LT(d2, 1e-12);
}

TEST(AdvancingFront, TorusHasEulerCharacteristicZero) {
  const Point_vector<3> pts = MS::torus_points(2000, 1., 0.4);
  MS::Advancing_front_report report;
  const MS::Triangle_mesh_data mesh = MS::advancing_front_mesh(pts, MS::Advancing_front_parameters(), &report);
  std::printf("AFSR torus: %zu points, %zu triangles, %zu unreferenced, %zu border edges, chi %ld\n", pts.size(),
              mesh.triangles.size(), report.unreferenced_points, report.topology.border_edges,
              report.topology.euler_characteristic);
  EXPECT_EQ(report.unreferenced_points, 0u);
  EXPECT_TRUE(report.topology.closed());
  EXPECT_EQ(report.topology.components, 1u);
  EXPECT_EQ(report.topology.euler_characteristic, 0);
  EXPECT_EQ(mesh.triangles.size(), 2 * mesh.points.size());  // F = 2V on a torus
  EXPECT_GT(signed_volume(mesh), 0.);  // outward: 2 pi^2 R r^2 = 3.16
  const MS::Triangle_mesh_data a = MS::loop_subdivide(mesh.points, mesh.triangles, 1, MS::Loop_implementation::cgal);
  const MS::Triangle_mesh_data b =
      MS::loop_subdivide(mesh.points, mesh.triangles, 1, MS::Loop_implementation::openmesh);
  EXPECT_EQ(a.points.size(), 4 * mesh.points.size());  // V + E = V + 3V
  EXPECT_LT(MS::point_set_distance<3>(a.points, b.points), 1e-12);
  const MS::Triangle_mesh_topology t = MS::triangle_mesh_topology(a.points.size(), a.triangles);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_TRUE(t.closed());
}

TEST(AdvancingFront, UnreferencedPointsAreDroppedOrRefused) {
  // an exact duplicate: AFSR leaves one copy out (the Delaunay triangulation merges them)
  Point_vector<3> pts = MS::regular_sphere_points<3>(500, 3);
  pts.push_back(pts[7]);
  MS::Advancing_front_report report;
  const MS::Triangle_mesh_data mesh = MS::advancing_front_mesh(pts, MS::Advancing_front_parameters(), &report);
  EXPECT_EQ(report.unreferenced_points, 1u);
  EXPECT_EQ(mesh.points.size(), 500u);
  ASSERT_EQ(report.input_index.size(), 500u);
  for (std::size_t i = 0; i < mesh.points.size(); ++i) EXPECT_EQ(mesh.points[i], pts[report.input_index[i]]);
  EXPECT_TRUE(report.topology.closed());
  EXPECT_EQ(MS::loop_subdivide(mesh.points, mesh.triangles, 1).points.size(), 500u + 3 * 500u - 6);

  MS::Advancing_front_parameters strict;
  strict.drop_unreferenced_points = false;
  try {
    MS::advancing_front_mesh(pts, strict);
    ADD_FAILURE() << "an unreferenced point was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 of 501 points"), std::string::npos) << e.what();
  }
  Point_vector<3> few = {v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0)};
  EXPECT_THROW(MS::advancing_front_mesh(few), std::invalid_argument);
  Point_vector<3> bad = pts;
  bad[3][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(MS::advancing_front_mesh(bad), std::invalid_argument);
}

TEST(AdvancingFront, AnOpenSheetKeepsItsBorder) {
  // a regular grid on a paraboloid patch: one border cycle, chi 1
  Point_vector<3> pts;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const double x = (i + 0.5 * (j % 2)) / 29. - 0.5, y = j * 0.866 / 29. - 0.4;
      pts.push_back(v3(x, y, 0.3 * (x * x + y * y)));
    }
  MS::Advancing_front_report report;
  const MS::Triangle_mesh_data mesh = MS::advancing_front_mesh(pts, MS::Advancing_front_parameters(), &report);
  EXPECT_FALSE(report.topology.closed());
  EXPECT_EQ(report.topology.border_cycles, 1u);
  EXPECT_EQ(report.topology.euler_characteristic, 1);
  EXPECT_NO_THROW(MS::loop_subdivide(mesh.points, mesh.triangles, 1));
  MS::Advancing_front_parameters closed;
  closed.require_closed = true;
  EXPECT_THROW(MS::advancing_front_mesh(pts, closed), std::runtime_error);
}

// ---------------------------------------------------------------- distance to a surface

TEST(SurfaceDistance, PointsAtKnownOffsetsFromACube) {
  // the unit cube [0, 1]^3, as 12 triangles and as 6 quads (triangulated by the class)
  const Point_vector<3> corners = {v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
                                   v3(0, 0, 1), v3(1, 0, 1), v3(1, 1, 1), v3(0, 1, 1)};
  const std::vector<std::array<std::size_t, 4>> quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                         {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  Triangles tris;
  for (const auto& q : quads) {
    tris.push_back({q[0], q[1], q[2]});
    tris.push_back({q[0], q[2], q[3]});
  }
  MS::Surface_distance::Mesh quad_mesh;
  std::vector<MS::Surface_distance::Mesh::Vertex_index> vs;
  for (const auto& c : corners) vs.push_back(quad_mesh.add_vertex(MS::Surface_distance::Point_3(c[0], c[1], c[2])));
  for (const auto& q : quads) ASSERT_NE(quad_mesh.add_face(vs[q[0]], vs[q[1]], vs[q[2]], vs[q[3]]),
                                        MS::Surface_distance::Mesh::null_face());
  const MS::Surface_distance from_triangles(corners, tris), from_quads(quad_mesh);
  EXPECT_EQ(from_triangles.number_of_triangles(), 12u);
  EXPECT_EQ(from_quads.number_of_triangles(), 12u);

  // above a face, inside, off an edge, off a corner, on the surface
  const Point_vector<3> q = {v3(0.5, 0.5, 1.1), v3(0.3, 0.6, -0.02), v3(0.5, 0.5, 0.5), v3(0.2, 0.25, 0.5),
                             v3(1.3, 0.5, 1.4), v3(-0.1, -0.2, -0.2), v3(1, 0.4, 0.7)};
  const std::vector<double> expected = {0.1, 0.02, 0.5, 0.2, 0.5, 0.3, 0.};
  for (const MS::Surface_distance* sd : {&from_triangles, &from_quads}) {
    EXPECT_NEAR(sd->bbox_diagonal(), std::sqrt(3.), 1e-15);
    const std::vector<double> d = sd->distances<CGAL::Parallel_tag>(q);
    ASSERT_EQ(d.size(), expected.size());
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], expected[i], 1e-12) << "point " << i;
    const MS::Surface_distance_statistics s = sd->statistics(q);
    EXPECT_EQ(s.points, q.size());
    double mean = 0., sq = 0.;
    for (double e : expected) mean += e / double(expected.size()), sq += e * e / double(expected.size());
    EXPECT_NEAR(s.mean, mean, 1e-12);
    EXPECT_NEAR(s.rms, std::sqrt(sq), 1e-12);
    EXPECT_NEAR(s.max, 0.5, 1e-12);
    EXPECT_NEAR(s.p99, 0.5, 1e-12);  // ceil(0.99 * 7) = 7: the largest
    EXPECT_NEAR(s.max_percent(), 100. * 0.5 / std::sqrt(3.), 1e-10);
    EXPECT_NEAR(s.mean_percent(), 100. * mean / std::sqrt(3.), 1e-10);
    EXPECT_TRUE((sd->closest_point(v3(1.3, 0.5, 1.4)) - v3(1, 0.5, 1)).norm() < 1e-12);
  }
  EXPECT_NEAR(MS::surface_distance_statistics(q, quad_mesh).max, 0.5, 1e-12);
  {
    // 200 distances 0.001, 0.002, ..., 0.2: the 99th percentile is the 198th
    std::vector<double> d(200);
    for (std::size_t i = 0; i < d.size(); ++i) d[(i * 37) % 200] = 0.001 * double(i + 1);
    const MS::Surface_distance_statistics s = from_triangles.statistics_of(d);
    EXPECT_NEAR(s.p99, 0.198, 1e-12);
    EXPECT_NEAR(s.max, 0.2, 1e-12);
    EXPECT_NEAR(s.mean, 0.1005, 1e-12);
  }
  EXPECT_NEAR(MS::surface_distance_statistics(q, corners, tris).max, 0.5, 1e-12);
  Point_vector<3> bad = q;
  bad[2][0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(from_triangles.distances(bad), std::invalid_argument);
  EXPECT_THROW(MS::Surface_distance(corners, Triangles{}), std::invalid_argument);
}

TEST(SurfaceDistance, RadialOffsetsFromASphereMesh) {
  // the AFSR mesh of 2144 points of the unit sphere; points at radius 1 + e
  // lie e + (the mesh's sag, below 1 - cos(edge) ~ 1e-3) from it
  const Point_vector<3> pts = MS::regular_sphere_points<3>(2144, 2);
  const MS::Triangle_mesh_data mesh = MS::advancing_front_mesh(pts);
  const MS::Surface_distance sd(mesh.points, mesh.triangles);
  EXPECT_NEAR(sd.bbox_diagonal(), 2. * std::sqrt(3.), 0.02);
  for (double e : {0.01, 0.05}) {
    Point_vector<3> off = MS::regular_sphere_points<3>(300, 9, 4);
    for (auto& p : off) p *= 1. + e;
    const MS::Surface_distance_statistics s = sd.statistics<CGAL::Parallel_tag>(off);
    EXPECT_GE(s.mean, e - 1e-12);
    EXPECT_LE(s.max, e + 2e-3);
  }
  // the vertices are on the mesh
  EXPECT_LT(sd.statistics(pts).max, 1e-12);
}

TEST(Metrics, MeanRhoHatOfTheIcosahedronIsOne) {
  const Point_vector<3> p = icosahedron();
  EXPECT_NEAR(MS::mean_rho_hat<3>(p, 5, false), 1., 1e-9);
  EXPECT_NEAR(MS::mean_rho_hat<3>(p, 5, true), 1., 1e-9);
  const Point_vector<3> r = MS::random_sphere_points<3>(500, 1);
  const std::vector<double> each = MS::rho_hat_up_to<3>(r, 10, false);
  double mean = 0.;
  for (double x : each) mean += x / 10.;
  EXPECT_NEAR(MS::mean_rho_hat<3>(r), mean, 1e-15);
}

// ---------------------------------------------------------------- compositions

TEST(Pictures, CompositionsWithCaptions) {
  const std::string path = temp_dir() + "/meshless_test_" + std::to_string(::getpid()) + "_grid.png";
  const Point_vector<3> s = MS::regular_sphere_points<3>(400, 4, 4);
  Point_vector<3> big = s;
  for (auto& p : big) p *= 2.;
  // one view for both: the small sphere takes half the picture
  const MS::Point_view view = MS::point_view(big, MS::view_rotation(20, 10));
  const auto a = MS::render_points_image(s, view, nullptr, 120, 100);
  const auto b = MS::render_points_image(big, view, nullptr, 120, 100);
  const auto h = MS::histogram_image(MS::histogram(MS::kth_neighbor_distances<3>(s, 1, false), 10), 90, 60);
  std::size_t ink_a = 0, ink_b = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) ink_a += a.rgb[i] != 250, ink_b += b.rgb[i] != 250;
  EXPECT_GT(ink_b, 3 * ink_a);  // area ratio 4 at the same scale
  EXPECT_GT(ink_a, 0u);

  const auto grid = MS::compose_images({a, b, h}, {"small 1%", "BIG (x2)"}, "Title: P0 - P2", 2, 1);
  // two columns of 120, gaps of 4; two rows under a title line
  EXPECT_EQ(grid.width, 2 * 120 + 3 * 4);
  EXPECT_GT(grid.height, 2 * 100);
  // the text is drawn: dark pixels in the title strip
  std::size_t dark = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < grid.width; ++x) dark += grid.rgb[3 * (std::size_t(y) * grid.width + x)] == 0;
  EXPECT_GT(dark, 20u);
  // every glyph of the font differs from the blank, the unknown ones are '?'
  for (char c : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.,:;-+=_()[]/%|#<>*'!?")) {
    const auto g = MS::internal::glyph_5x7(c);
    EXPECT_TRUE(std::any_of(g.begin(), g.end(), [](unsigned char r) { return r != 0; })) << c;
  }
  EXPECT_EQ(MS::internal::glyph_5x7('~'), MS::internal::glyph_5x7('?'));
  EXPECT_EQ(MS::internal::glyph_5x7('k'), MS::internal::glyph_5x7('K'));

  MS::write_composition_png(path, {a, b}, {"a", "b"}, "two");
  const std::string data = read_file(path);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::remove(path.c_str());
  EXPECT_THROW(MS::compose_images({}, {}), std::invalid_argument);
  EXPECT_THROW(MS::write_composition_png(temp_dir() + "/no_such_dir_meshless/x.png", {a}, {}), std::runtime_error);
}

TEST(AdvancingFront, EdgeBound) {
  const Point_vector<3> pts = MS::regular_sphere_points<3>(1000, 5);
  // the default bound (5 mean nearest-neighbour distances) changes nothing on a regular sample
  MS::Advancing_front_report bounded, free_report;
  MS::Advancing_front_parameters no_bound;
  no_bound.max_edge_factor = 0.;
  const MS::Triangle_mesh_data a = MS::advancing_front_mesh(pts, MS::Advancing_front_parameters(), &bounded);
  const MS::Triangle_mesh_data b = MS::advancing_front_mesh(pts, no_bound, &free_report);
  // the same triangles (AFSR may list them in another order)
  const auto canonical = [](Triangles t) {
    for (auto& f : t) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_EQ(canonical(a.triangles), canonical(b.triangles));
  EXPECT_EQ(a.triangles.size(), 2 * 1000u - 4);
  EXPECT_EQ(bounded.long_triangles_removed, 0u);
  EXPECT_GT(bounded.max_edge_length, 0.);
  EXPECT_EQ(free_report.max_edge_length, 0.);
  double longest = 0.;
  for (const auto& t : a.triangles)
    for (std::size_t c = 0; c < 3; ++c) longest = std::max(longest, (a.points[t[c]] - a.points[t[(c + 1) % 3]]).norm());
  EXPECT_LE(longest, bounded.max_edge_length);
  // a bound below every edge leaves nothing
  MS::Advancing_front_parameters tiny;
  tiny.max_edge_factor = 0.1;
  try {
    MS::advancing_front_mesh(pts, tiny);
    ADD_FAILURE() << "an empty reconstruction was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_edge_factor"), std::string::npos) << e.what();
  }
  MS::Advancing_front_parameters bad;
  bad.max_edge_factor = -1.;
  EXPECT_THROW(MS::advancing_front_mesh(pts, bad), std::invalid_argument);
  // a bound between the short and the long edges of a sample with a sparse cap
  // keeps the dense part's triangles and refuses the long ones
  Point_vector<3> capped;
  for (const auto& p : MS::regular_sphere_points<3>(3000, 6, 4))
    if (p.z() < 0.6) capped.push_back(p);
  capped.push_back(v3(0, 0, 1));  // the pole, far from the rest
  MS::Advancing_front_report cap;
  MS::Advancing_front_parameters three;
  three.max_edge_factor = 3.;
  const MS::Triangle_mesh_data c = MS::advancing_front_mesh(capped, three, &cap);
  for (const auto& t : c.triangles)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_LE((c.points[t[k]] - c.points[t[(k + 1) % 3]]).norm(), cap.max_edge_length);
  EXPECT_EQ(cap.unreferenced_points, 1u);  // the pole
  EXPECT_FALSE(cap.topology.closed());
  EXPECT_GE(cap.topology.border_cycles, 1u);
  // without the bound, AFSR spans the cap with long triangles to the pole
  MS::Advancing_front_report open_report;
  const MS::Triangle_mesh_data d = MS::advancing_front_mesh(capped, no_bound, &open_report);
  double longest_free = 0.;
  for (const auto& t : d.triangles)
    for (std::size_t k = 0; k < 3; ++k)
      longest_free = std::max(longest_free, (d.points[t[k]] - d.points[t[(k + 1) % 3]]).norm());
  EXPECT_GT(longest_free, cap.max_edge_length);
  std::printf("AFSR capped sphere: bound %.3g, %zu removed, %zu holes, chi %ld\n", cap.max_edge_length,
              cap.long_triangles_removed, cap.topology.border_cycles, cap.topology.euler_characteristic);
}

// One iteration of the engine on the clean 2144-point sphere with the
// fast-marching oracle (the default path) against the exact oracle.
TEST(Fast_marching_oracle, SubdivisionOfTheSphereMatchesTheExactOracle) {
  using namespace CGAL::Meshless_subdivision;
  const Point_vector<3> base = regular_sphere_points<3>(2144, 2);
  Point_vector<3> exact_points = base, fm_points = base;
  Exact_sphere_oracle<3> exact;
  subdivide(exact_points, exact);
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
  const Subdivision_report report = subdivide<CGAL::Parallel_tag>(fm_points, oracle);
  ASSERT_FALSE(report.cancelled);
  std::cout << "fast marching P1: " << fm_points.size() << " points, " << report.pairs[0] << " pairs, "
            << oracle.statistics().descent_failures << " descent failures\n";
  EXPECT_NEAR(double(fm_points.size()), 8570., 0.03 * 8570.);
  double mean_h = 0.;
  for (const auto& p : fm_points) mean_h += p.norm();
  mean_h /= double(fm_points.size());
  EXPECT_NEAR(mean_h, 1., 0.002);
  std::set<std::array<double, 3>> distinct;
  for (const auto& p : fm_points) distinct.insert({p[0], p[1], p[2]});
  EXPECT_EQ(distinct.size(), fm_points.size());
  const auto re = rho_hat<3>(exact_points, true), rf = rho_hat<3>(fm_points, true);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(rf[k], re[k], 0.03) << "k = " << k + 1;
  EXPECT_EQ(oracle.statistics().descent_failures, 0u);
  // the engine's last reset was for the averaging (shorter maps): no step of
  // its descents went beyond a map, and no map had to be extended
  EXPECT_EQ(oracle.statistics().map_misses, 0u);
  EXPECT_EQ(oracle.statistics().map_extensions, 0u);
}
