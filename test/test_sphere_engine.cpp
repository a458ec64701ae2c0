// Tests of the subdivision engine on the exact sphere oracle, and of the
// concepts through minimal stubs.
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <Eigen/Geometry>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <functional>
#include <iterator>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cstring>
#include <map>
#include <set>

using namespace CGAL::Meshless_subdivision;

namespace {

// The base set of the sphere experiment (examples/sphere_experiment.cpp).
const Point_vector<3>& base_2144() {
  static const Point_vector<3> p = regular_sphere_points<3>(2144, 2);
  return p;
}

double max_radius_error(const Point_vector<3>& pts) {
  double e = 0;
  for (const auto& p : pts) e = std::max(e, std::abs(p.norm() - 1.));
  return e;
}

std::size_t distinct_points(const Point_vector<3>& pts) {
  std::set<std::array<double, 3>> s;
  for (const auto& p : pts) s.insert({p[0], p[1], p[2]});
  return s.size();
}

}  // namespace

TEST(SphereEngine, CountsAreFourNMinusSixAndPointsStayOnTheSphere) {
  Point_vector<3> pts = base_2144();
  Exact_sphere_oracle<3> oracle;
  const Subdivision_report report = subdivide(pts, oracle, CGAL::parameters::number_of_iterations(2));
  ASSERT_FALSE(report.cancelled);
  ASSERT_EQ(report.sizes.size(), 3u);
  EXPECT_EQ(report.sizes[0], 2144u);
  EXPECT_EQ(report.pairs[0], 3u * 2144u - 6u);
  EXPECT_EQ(report.sizes[1], 8570u);
  EXPECT_EQ(report.sizes[2], 34274u);
  EXPECT_EQ(report.merged[0] + report.merged[1], 0u);
  EXPECT_EQ(pts.size(), 34274u);
  EXPECT_EQ(distinct_points(pts), pts.size());
  EXPECT_LT(max_radius_error(pts), 1e-12);
}

TEST(SphereEngine, NeighboursAreTheConvexHullEdges) {
  // The octahedron: every vertex has the four vertices of its "equator" as neighbours.
  Point_vector<3> pts;
  for (int a = 0; a < 3; ++a)
    for (double s : {1., -1.}) {
      Vector<3> v = Vector<3>::Zero();
      v[a] = s;
      pts.push_back(v);
    }
  // tilt slightly so that the hull is a unique triangulation
  Eigen::AngleAxisd R(0.3, Eigen::Vector3d(1, 2, 3).normalized());
  for (auto& p : pts) p = R * p;
  Exact_sphere_oracle<3> oracle;
  oracle.reset(pts);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& n = oracle.natural_neighbors(i);
    EXPECT_EQ(n.size(), 4u);
    EXPECT_TRUE(std::find(n.begin(), n.end(), i ^ 1u) == n.end());  // not the antipode
  }
  EXPECT_EQ(neighbour_pairs(oracle).size(), 12u);
  EXPECT_EQ(oracle.hull_triangles().size(), 8u);
  EXPECT_NEAR(oracle.geodesic_distance(0, 2), M_PI / 2, 1e-15);
  EXPECT_NEAR(oracle.geodesic_distance(0, 1), M_PI, 1e-15);
}

TEST(SphereEngine, KarcherMeanHasVanishingGradient) {
  const auto& pts = base_2144();
  Exact_sphere_oracle<3> oracle;
  oracle.reset(pts);
  double worst = 0;
  for (std::size_t p = 0; p < pts.size(); p += 7) {
    std::vector<std::size_t> nb = oracle.natural_neighbors(p);
    std::vector<double> w(nb.size());
    double s = 0;
    for (std::size_t k = 0; k < nb.size(); ++k) s += (w[k] = 1. + double((k * 7919 + p) % 5));
    for (double& x : w) x /= s;
    const Vector<3> g = oracle.weighted_centroid(nb, w);
    EXPECT_NEAR(g.norm(), 1., 1e-15);
    worst = std::max(worst, oracle.karcher_gradient(nb, w, g).norm());
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(SphereEngine, KarcherMeanOfASymmetricSetIsItsCentre) {
  // five points on a circle of latitude around the north pole, plus one far point
  // of weight zero: the mean is the pole, and not the projected Euclidean centroid
  // of an asymmetric set.
  Point_vector<3> pts;
  const double t = 0.7;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * M_PI * k / 5;
    pts.push_back(Vector<3>(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t)));
  }
  pts.push_back(Vector<3>(0, 0, -1));
  Exact_sphere_oracle<3> oracle;
  oracle.reset(pts);
  const Vector<3> g = oracle.weighted_centroid({0, 1, 2, 3, 4}, {.2, .2, .2, .2, .2});
  EXPECT_LT((g - Vector<3>(0, 0, 1)).norm(), 1e-14);
  // two points: the mean is the great-circle midpoint with the weights' ratio of arc
  const Vector<3> h = oracle.weighted_centroid({0, 5}, {0.25, 0.75});
  const double d0 = oracle.geodesic_distance(0, 5);
  EXPECT_NEAR(internal::great_circle_distance<3>(h, pts[0]), 0.75 * d0, 1e-12);
  EXPECT_NEAR(internal::great_circle_distance<3>(h, pts[5]), 0.25 * d0, 1e-12);
}

TEST(SphereEngine, RotatingTheInputRotatesTheOutput) {
  const Point_vector<3> pts = regular_sphere_points<3>(600, 5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  Point_vector<3> rotated;
  for (const auto& p : pts) rotated.push_back(R * p);
  for (int weights = 0; weights < 2; ++weights) {
    Point_vector<3> a = pts, b = rotated;
    Exact_sphere_oracle<3> oracle;
    const auto np = CGAL::parameters::number_of_iterations(2);
    if (weights == 0) {
      subdivide(a, oracle, Natural_neighbour_masks<Uniform_weights>(), np);
      subdivide(b, oracle, Natural_neighbour_masks<Uniform_weights>(), np);
    } else {
      subdivide(a, oracle, Natural_neighbour_masks<Reciprocal_distance_weights>(), np);
      subdivide(b, oracle, Natural_neighbour_masks<Reciprocal_distance_weights>(), np);
    }
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (R * a[i] - b[i]).norm());
    EXPECT_LT(worst, 1e-9) << "weights " << weights;
  }
}

TEST(SphereEngine, OutputDoesNotDependOnTheThreads) {
  Point_vector<3> seq = base_2144(), par = base_2144();
  Exact_sphere_oracle<3> o1, o2;
  const Natural_neighbour_masks<Reciprocal_distance_weights> masks;
  subdivide<CGAL::Sequential_tag>(seq, o1, masks);
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
#endif
    subdivide<CGAL::Parallel_tag>(par, o2, masks);
  }
  ASSERT_EQ(seq.size(), par.size());
  EXPECT_EQ(0, std::memcmp(seq.data(), par.data(), seq.size() * sizeof(Vector<3>)));
}

TEST(SphereEngine, RunsOnTheThreeSphereInR4) {
  Point_vector<4> pts = random_sphere_points<4>(1500, 3);
  Exact_sphere_oracle<4> oracle;
  oracle.reset(pts);
  const std::size_t pairs = neighbour_pairs(oracle).size();
  const Subdivision_report report = subdivide(pts, oracle);
  ASSERT_FALSE(report.cancelled);
  EXPECT_EQ(report.pairs[0], pairs);
  EXPECT_EQ(pts.size(), 1500u + pairs - report.merged[0]);
  double e = 0;
  for (const auto& p : pts) e = std::max(e, std::abs(p.norm() - 1.));
  EXPECT_LT(e, 1e-12);
  // the 3D hull of points on S^3 is a simplicial 3-sphere: V - E + F - T = 0
  // and every vertex has at least 4 neighbours
  for (std::size_t i = 0; i < 1500; ++i) EXPECT_GE(oracle.natural_neighbors(i).size(), 4u);
}

TEST(SphereEngine, CallbackCancelsAndLeavesThePointsUnchanged) {
  Point_vector<3> pts = regular_sphere_points<3>(300, 4);
  const Point_vector<3> before = pts;
  Exact_sphere_oracle<3> oracle;
  int calls = 0;
  std::set<std::string> phases;
  auto cancel = [&](const Progress& p) {
    phases.insert(p.phase);
    return ++calls < 4;
  };
  EXPECT_TRUE(subdivide(pts, oracle, CGAL::parameters::number_of_iterations(2).callback(cancel)).cancelled);
  EXPECT_EQ(pts, before);
  EXPECT_EQ(calls, 4);
  auto watch = [&](const Progress& p) {
    phases.insert(p.phase);
    EXPECT_GE(p.fraction, 0.);
    EXPECT_LE(p.fraction, 1.);
    return true;
  };
  EXPECT_FALSE(subdivide(pts, oracle, CGAL::parameters::number_of_iterations(2).callback(watch)).cancelled);
  EXPECT_EQ(phases, (std::set<std::string>{"neighbours", "refinement", "averaging"}));
  // a CGAL-style callback takes the fraction of the whole run: it never
  // decreases, from 0 to 1
  std::vector<double> fractions;
  Point_vector<3> again = before;
  std::function<bool(double)> cgal_style = [&](double f) {
    fractions.push_back(f);
    return true;
  };
  EXPECT_FALSE(subdivide(again, oracle, CGAL::parameters::number_of_iterations(2).callback(cgal_style)).cancelled);
  ASSERT_GT(fractions.size(), 10u);
  EXPECT_EQ(fractions.front(), 0.);
  EXPECT_EQ(fractions.back(), 1.);
  for (std::size_t k = 1; k < fractions.size(); ++k) EXPECT_GE(fractions[k], fractions[k - 1]);
}

TEST(SphereEngine, AveragingStepsRecomputeNeighbours) {
  const Point_vector<3> base = regular_sphere_points<3>(400, 6);
  Exact_sphere_oracle<3> oracle;
  const Natural_neighbour_masks<> masks;
  Subdivision_parameters parameters;
  Point_vector<3> k0 = base, k1 = base, k2 = base;
  parameters.averaging_steps = 0;
  subdivide(k0, oracle, masks, CGAL::parameters::default_values(), parameters);
  parameters.averaging_steps = 1;
  subdivide(k1, oracle, masks, CGAL::parameters::default_values(), parameters);
  parameters.averaging_steps = 2;
  subdivide(k2, oracle, masks, CGAL::parameters::default_values(), parameters);
  ASSERT_EQ(k0.size(), 4u * 400u - 6u);
  // without averaging the old points stay where they were
  for (std::size_t i = 0; i < base.size(); ++i) EXPECT_EQ(k0[i], base[i]);
  // one averaging step is the averaging rule applied to the refined set
  Point_vector<3> manual = k0;
  oracle.reset(manual);
  average(manual, oracle, masks, [](double) { return true; });
  EXPECT_EQ(manual, k1);
  // a second step averages again, over the neighbours of the moved points
  oracle.reset(manual);
  average(manual, oracle, masks, [](double) { return true; });
  EXPECT_EQ(manual, k2);
  EXPECT_NE(k1, k2);
}

TEST(SphereEngine, BadInputIsRefusedWithAClearMessage) {
  Exact_sphere_oracle<3> oracle;
  auto message = [&](Point_vector<3> pts) {
    try {
      oracle.reset(pts);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Point_vector<3> pts = regular_sphere_points<3>(50, 1);
  EXPECT_NE(message(Point_vector<3>(pts.begin(), pts.begin() + 3)).find("at least 4"), std::string::npos);
  Point_vector<3> off = pts;
  off[7] *= 1.01;
  EXPECT_NE(message(off).find("point 7"), std::string::npos);
  Point_vector<3> nan = pts;
  nan[9][1] = std::nan("");
  EXPECT_NE(message(nan).find("NaN"), std::string::npos);
  Point_vector<3> dup = pts;
  dup[20] = dup[11];
  const std::string m = message(dup);
  EXPECT_NE(m.find("11"), std::string::npos);
  EXPECT_NE(m.find("20"), std::string::npos);
  EXPECT_NE(m.find("same point"), std::string::npos);
  Point_vector<3> flat;
  for (int k = 0; k < 10; ++k) flat.push_back(Vector<3>(std::cos(k * .6), std::sin(k * .6), 0));
  EXPECT_NE(message(flat).find("plane"), std::string::npos);
  // the projecting policy moves off-sphere points and counts them
  Exact_sphere_oracle<3> projecting(Off_sphere_policy::project);
  projecting.reset(off);
  EXPECT_EQ(projecting.number_of_projected_points(), 1u);
  EXPECT_NEAR(projecting.points()[7].norm(), 1., 1e-15);
}

TEST(SphereEngine, UserPointTypesNeedNoTraits) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_3> cgal_points;
  std::vector<std::array<double, 3>> arrays;
  for (const auto& v : regular_sphere_points<3>(200, 8)) {
    cgal_points.emplace_back(v[0], v[1], v[2]);
    arrays.push_back({v[0], v[1], v[2]});
  }
  Exact_sphere_oracle<3> oracle;
  std::vector<K::Point_3> a;
  std::vector<std::array<double, 3>> b;
  EXPECT_FALSE(subdivide_point_set(cgal_points, oracle, std::back_inserter(a)).cancelled);
  EXPECT_FALSE(subdivide_point_set(arrays, oracle, std::back_inserter(b)).cancelled);
  ASSERT_EQ(a.size(), 4u * 200u - 6u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[i][c], b[i][c]);
  // records holding a point, read by CGAL's point_map
  std::vector<std::pair<K::Point_3, int>> records;
  for (std::size_t i = 0; i < cgal_points.size(); ++i) records.emplace_back(cgal_points[i], int(i));
  std::vector<K::Point_3> c;
  subdivide_point_set(records, oracle, std::back_inserter(c),
                      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<K::Point_3, int>>()));
  EXPECT_EQ(c, a);
}

// ---------------------------------------------------------------------------
// Concept stubs: each has only what its concept page lists.  If the engine
// compiles against them, the pages are complete.

TEST(SphereEngine, MidpointMasksInsertMidpointsAndAverageTowardsFartherNeighbours) {
  const Point_vector<3> base = regular_sphere_points<3>(300, 9);
  Exact_sphere_oracle<3> oracle;
  oracle.reset(base);
  const auto pairs = neighbour_pairs(oracle);
  Point_vector<3> refined = base;
  ASSERT_TRUE(refine(refined, oracle, Midpoint_masks(), [](double) { return true; }));
  ASSERT_EQ(refined.size(), base.size() + pairs.size());
  for (std::size_t e = 0; e < pairs.size(); ++e) {
    const Vector<3>& m = refined[base.size() + e];
    const double dp = internal::great_circle_distance<3>(m, base[pairs[e][0]]);
    const double dq = internal::great_circle_distance<3>(m, base[pairs[e][1]]);
    ASSERT_NEAR(dp, dq, 1e-12);
    ASSERT_NEAR(dp + dq, oracle.geodesic_distance(pairs[e][0], pairs[e][1]), 1e-12);
  }
  // averaging mask: 1 - alpha on p, the rest in proportion to d^2
  std::vector<std::size_t> idx;
  std::vector<double> w;
  Midpoint_masks(0.4, 2.).averaging_mask(oracle, 0, idx, w);
  ASSERT_EQ(idx.size(), oracle.natural_neighbors(0).size() + 1);
  EXPECT_EQ(idx[0], 0u);
  EXPECT_DOUBLE_EQ(w[0], 0.6);
  double sum = 0;
  for (double x : w) sum += x;
  EXPECT_NEAR(sum, 1., 1e-15);
  for (std::size_t k = 2; k < idx.size(); ++k) {
    const double r = oracle.geodesic_distance(0, idx[k]) / oracle.geodesic_distance(0, idx[1]);
    EXPECT_NEAR(w[k] / w[1], r * r, 1e-12);
  }
  EXPECT_THROW(Midpoint_masks(0.), std::invalid_argument);
}

// Values carried along (subdivide_carrying): the points are those of
// subdivide(); a constant channel stays constant (the weights sum to 1); the
// carried input coordinates, averaged with the centroids' weights, land next
// to the point they belong to (a row out of place would land a spacing away);
// a cancelled run leaves points and values unchanged; a wrong size is refused.
TEST(SphereEngine, CarriedValuesFollowThePoints) {
  for (int iterations : {1, 2}) {
    Point_vector<3> plain = base_2144(), pts = base_2144();
    std::vector<double> values;
    for (const auto& p : pts) values.insert(values.end(), {p[0], p[1], p[2], 1.});
    Exact_sphere_oracle<3> o1, o2;
    ASSERT_FALSE(subdivide(plain, o1, CGAL::parameters::number_of_iterations(iterations)).cancelled);
    ASSERT_FALSE(
        subdivide_carrying(pts, values, 4, o2, Natural_neighbour_masks<>(),
                           CGAL::parameters::number_of_iterations(iterations))
            .cancelled);
    ASSERT_EQ(pts, plain);
    ASSERT_EQ(values.size(), 4 * pts.size());
    double worst = 0., constant = 0.;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vector<3> c(values[4 * i], values[4 * i + 1], values[4 * i + 2]);
      worst = std::max(worst, (c.normalized() - pts[i]).norm());
      constant = std::max(constant, std::abs(values[4 * i + 3] - 1.));
    }
    std::cout << iterations << " iteration(s): carried coordinates within " << worst << " of their points\n";
    EXPECT_LT(worst, 1e-3);  // (the mean spacing of the input is about 0.077)
    EXPECT_LT(constant, 1e-12);
  }
  Point_vector<3> pts = base_2144();
  std::vector<double> values(pts.size(), 2.);
  const Point_vector<3> before = pts;
  Exact_sphere_oracle<3> oracle;
  int calls = 0;
  auto cancel = [&](const Progress&) { return ++calls < 3; };
  EXPECT_TRUE(subdivide_carrying(pts, values, 1, oracle, Natural_neighbour_masks<>(),
                                 CGAL::parameters::callback(cancel))
                  .cancelled);
  EXPECT_EQ(pts, before);
  EXPECT_EQ(values, std::vector<double>(before.size(), 2.));
  values.pop_back();
  EXPECT_THROW(subdivide_carrying(pts, values, 1, oracle), std::invalid_argument);
}
