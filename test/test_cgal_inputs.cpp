// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Tests of the inputs users already have (CGAL::Point_set_3 with its
// property maps, ranges of point-normal pairs and tuples, read through CGAL's
// named parameters) and of the normals of the output.
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>
#include <CGAL/Meshless_subdivision/subdivide_point_set_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <cstdio>
#include <fstream>
#include <string>
#include <iterator>
#include <tuple>
#include <utility>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Normal;
typedef CGAL::Point_set_3<Point, Normal> Point_set;
typedef std::pair<Point, Normal> Point_with_normal;

// the same points, as a plain range, a point set with normals and colours,
// and a vector of point-normal pairs
struct Inputs {
  std::vector<Point> plain;
  Point_set set;
  std::vector<Point_with_normal> pairs;
  std::vector<std::tuple<int, Point, Normal>> tuples;

  explicit Inputs(const Point_vector<3>& v, double normal_sign = 1.) {
    set.add_normal_map();
    Point_set::Property_map<unsigned char> red = set.add_property_map<unsigned char>("red", 0).first;
    Point_set::Property_map<unsigned char> green = set.add_property_map<unsigned char>("green", 0).first;
    Point_set::Property_map<unsigned char> blue = set.add_property_map<unsigned char>("blue", 0).first;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point p(v[i][0], v[i][1], v[i][2]);
      const Normal n = normal_sign * (p - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length()));
      plain.push_back(p);
      const Point_set::Index k = *set.insert(p, n);
      red[k] = static_cast<unsigned char>(i % 256);
      green[k] = 128;
      blue[k] = static_cast<unsigned char>(255 - i % 256);
      pairs.emplace_back(p, n);
      tuples.emplace_back(int(i), p, n);
    }
  }
};

double angle_in_degrees(const Normal& a, const Normal& b) {
  const double c = CGAL::to_double(a * b) / std::sqrt(CGAL::to_double(a.squared_length() * b.squared_length()));
  return std::acos(std::max(-1., std::min(1., c))) * 180. / CGAL_PI;
}

}  // namespace

// Every way in gives the points of the plain-range call, bit for bit.
TEST(CgalInputs, PointSetPairsAndTuplesGiveThePlainRangePoints) {
  const Inputs in(regular_sphere_points<3>(600, 3));
  Exact_sphere_oracle<3> oracle;
  const auto np = CGAL::parameters::number_of_iterations(2);
  std::vector<Point> plain, set, set_with_map, set_points, pairs, tuples;
  subdivide_point_set(in.plain, oracle, std::back_inserter(plain), np);
  ASSERT_EQ(plain.size(), 4u * (4u * 600u - 6u) - 6u);
  subdivide_point_set(in.set, oracle, std::back_inserter(set), np);
  subdivide_point_set(in.set, oracle, std::back_inserter(set_with_map), np.point_map(in.set.point_map()));
  subdivide_point_set(in.set.points(), oracle, std::back_inserter(set_points), np);
  subdivide_point_set(in.pairs, oracle, std::back_inserter(pairs),
                      np.point_map(CGAL::First_of_pair_property_map<Point_with_normal>()));
  subdivide_point_set(in.tuples, oracle, std::back_inserter(tuples),
                      np.point_map(CGAL::Nth_of_tuple_property_map<1, std::tuple<int, Point, Normal>>()));
  EXPECT_EQ(set, plain);
  EXPECT_EQ(set_with_map, plain);
  EXPECT_EQ(set_points, plain);
  EXPECT_EQ(pairs, plain);
  EXPECT_EQ(tuples, plain);
}

// The default path: one iteration of the fast-marching oracle on a point set
// and on point-normal pairs gives the plain range's points.
TEST(CgalInputs, FastMarchingOnAPointSetGivesThePlainRangePoints) {
  const Inputs in(regular_sphere_points<3>(400, 5));
  std::vector<Point> plain, set, pairs;
  {
    Fast_marching_oracle<3> oracle;
    subdivide_point_set(in.plain, oracle, std::back_inserter(plain), CGAL::parameters::default_values());
  }
  {
    Fast_marching_oracle<3> oracle;
    subdivide_point_set(in.set, oracle, std::back_inserter(set), CGAL::parameters::default_values());
  }
  {
    Fast_marching_oracle<3> oracle;
    subdivide_point_set(in.pairs, oracle, std::back_inserter(pairs),
                        CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>()));
  }
  EXPECT_GT(plain.size(), 3u * 400u);
  EXPECT_EQ(set, plain);
  EXPECT_EQ(pairs, plain);
}

// The simplification reads the same ranges and chooses the same points.
TEST(CgalInputs, SimplificationOfAPointSetChoosesThePlainRangePoints) {
  const Point_vector<3> v = regular_sphere_points<3>(2000, 23, 4);
  const Inputs in(v);
  Farthest_point_simplification_parameters prm;
  prm.size = 150;
  const Farthest_point_simplification_result plain = farthest_point_simplification<3>(v, prm);
  const Farthest_point_simplification_result set =
      farthest_point_simplification(in.set, CGAL::parameters::default_values(), prm);
  const Farthest_point_simplification_result pairs = farthest_point_simplification(
      in.pairs, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>()), prm);
  ASSERT_EQ(plain.indices.size(), 150u);
  EXPECT_EQ(set.indices, plain.indices);
  EXPECT_EQ(pairs.indices, plain.indices);
  EXPECT_EQ(set.natural_neighbor_pairs, plain.natural_neighbor_pairs);
}

// Normals out, on the exact sphere oracle: x / |x|, outward without input
// normals, and following the input's normals when they point inward.
TEST(CgalInputs, SphereOracleNormalsAreExactAndOutward) {
  const Inputs outward(regular_sphere_points<3>(600, 3));
  Exact_sphere_oracle<3> oracle;
  std::vector<Point> plain;
  subdivide_point_set(outward.plain, oracle, std::back_inserter(plain));
  std::vector<Point_with_normal> out;
  subdivide_point_set_with_normals(outward.plain, oracle, std::back_inserter(out), CGAL::parameters::default_values());
  ASSERT_EQ(out.size(), plain.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].first, plain[i]);
    EXPECT_LT(angle_in_degrees(out[i].second, out[i].first - CGAL::ORIGIN), 1e-6) << "point " << i;
  }
  const Inputs inward(regular_sphere_points<3>(600, 3), -1.);
  std::vector<Point_with_normal> in_out;
  subdivide_point_set_with_normals(inward.set, oracle, std::back_inserter(in_out), CGAL::parameters::default_values());
  ASSERT_EQ(in_out.size(), plain.size());
  for (std::size_t i = 0; i < in_out.size(); ++i)
    EXPECT_GT(angle_in_degrees(in_out[i].second, in_out[i].first - CGAL::ORIGIN), 180. - 1e-6) << "point " << i;
}

// Normals out, on the default path: the fast-marching oracle's Alexa-Adamson
// frame gives every normal within 1 degree of x / |x|, oriented outward.
TEST(CgalInputs, FastMarchingNormalsOnTheSphereAreWithinOneDegreeAndOutward) {
  const Inputs in(regular_sphere_points<3>(400, 5));
  Fast_marching_oracle<3> oracle;
  std::vector<Point_with_normal> out;
  subdivide_point_set_with_normals(in.plain, oracle, std::back_inserter(out), CGAL::parameters::default_values());
  ASSERT_GT(out.size(), 3u * 400u);
  double worst = 0.;
  for (const auto& pn : out) {
    EXPECT_NEAR(std::sqrt(CGAL::to_double(pn.second.squared_length())), 1., 1e-12);
    worst = std::max(worst, angle_in_degrees(pn.second, pn.first - CGAL::ORIGIN));
  }
  EXPECT_LT(worst, 1.);
  std::cout << "largest angle to x/|x|: " << worst << " degrees over " << out.size() << " points\n";
}

// A PLY written with normals (binary and ASCII) is read back by CGAL's PLY
// reader into a Point_set_3 with its normal map, and by the package's reader,
// with the same doubles.
TEST(CgalInputs, PlyWithNormalsIsReadBack) {
  const Inputs in(regular_sphere_points<3>(300, 7));
  Exact_sphere_oracle<3> oracle;
  std::vector<Point_with_normal> out;
  subdivide_point_set_with_normals(in.plain, oracle, std::back_inserter(out), CGAL::parameters::default_values());
  Point_vector<3> points, normals;
  for (const auto& pn : out) {
    points.push_back(Vector<3>(pn.first.x(), pn.first.y(), pn.first.z()));
    normals.push_back(Vector<3>(pn.second.x(), pn.second.y(), pn.second.z()));
  }
  for (bool ascii : {false, true}) {
    const std::string path = ::testing::TempDir() + (ascii ? "normals_ascii.ply" : "normals_binary.ply");
    write_points_with_normals<3>(path, points, normals, ascii);
    Point_set set;
    std::ifstream is(path, std::ios::binary);
    ASSERT_TRUE(CGAL::IO::read_PLY(is, set)) << path;
    ASSERT_TRUE(set.has_normal_map());
    ASSERT_EQ(set.size(), points.size());
    std::size_t i = 0;
    for (Point_set::Index k : set) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(set.point(k)[c], points[i][c]) << "point " << i;
        EXPECT_EQ(set.normal(k)[c], normals[i][c]) << "normal " << i;
      }
      ++i;
    }
    const Point_vector<3> back = read_points<3>(path);
    EXPECT_TRUE(back == points);
    std::remove(path.c_str());
  }
}

namespace {

// rho_hat(1) of the paper's Table 1 with great-circle distances:
// (mean(sd_1) - std(sd_1)) / (mean(sd_1) + std(sd_1)), sd_1 the distance from
// a point to its nearest neighbour
double rho_hat_1(const Point_vector<3>& pts) {
  CGAL::Meshless_subdivision::internal::K_nearest_neighbors<3> knn;
  knn.compute(pts, 1);
  double sum = 0., sum2 = 0.;
  for (double c : knn.distance) {
    const double d = 2. * std::asin(std::min(1., c / 2.));
    sum += d;
    sum2 += d * d;
  }
  const double n = double(knn.distance.size()), mean = sum / n;
  const double sd = std::sqrt(std::max(0., sum2 / n - mean * mean));
  return (mean - sd) / (mean + sd);
}

// the 2144 points of the sphere experiment, subdivided to 10000 points with
// `oracle`, against one whole iteration
template <class Oracle>
void check_output_size(Oracle& oracle, const char* name) {
  const Point_vector<3> base = regular_sphere_points<3>(2144, 2);
  Point_vector<3> whole = base, sized = base;
  subdivide(whole, oracle, CGAL::parameters::number_of_iterations(1));
  const Subdivision_report report = subdivide(sized, oracle, CGAL::parameters::number_of_output_points(10000));
  ASSERT_FALSE(report.cancelled);
  ASSERT_EQ(report.sizes.size(), 3u);  // a whole iteration, then the partial one
  EXPECT_EQ(report.pairs[1], 10000u - report.sizes[1]);
  EXPECT_NEAR(double(sized.size()), 10000., 10.);
  const double r_whole = rho_hat_1(whole), r_sized = rho_hat_1(sized);
  std::cout << name << ": " << whole.size() << " points after one iteration, rho_hat(1) " << r_whole << "; "
            << sized.size() << " points asked 10000, rho_hat(1) " << r_sized << " (" << report.merged[1]
            << " merged)\n";
  EXPECT_GE(r_sized, r_whole - 0.02);
  for (const auto& p : sized) EXPECT_NEAR(p.norm(), 1., 0.01);
}

}  // namespace

// number_of_output_points: 10000 points (+-10) from the 2144 sphere, as
// uniform as a whole iteration (rho_hat(1) no more than 0.02 below)
TEST(OutputSize, TenThousandPointsFromThe2144SphereExactOracle) {
  Exact_sphere_oracle<3> oracle;
  check_output_size(oracle, "exact sphere oracle");
}

TEST(OutputSize, TenThousandPointsFromThe2144SphereFastMarching) {
  Fast_marching_oracle<3> oracle;
  check_output_size(oracle, "fast-marching oracle");
}

// the target is reached exactly when it is a whole iteration's size, and a
// target below the input is refused
TEST(OutputSize, WholeIterationTargetAndTooSmallATarget) {
  const Point_vector<3> base = regular_sphere_points<3>(600, 3);
  Exact_sphere_oracle<3> oracle;
  Point_vector<3> whole = base, sized = base, same = base;
  subdivide(whole, oracle, CGAL::parameters::number_of_iterations(1));
  subdivide(sized, oracle, CGAL::parameters::number_of_output_points(4 * 600 - 6));
  EXPECT_TRUE(sized == whole);
  const Subdivision_report r = subdivide(same, oracle, CGAL::parameters::number_of_output_points(600));
  EXPECT_TRUE(same == base);
  EXPECT_EQ(r.sizes.size(), 1u);
  EXPECT_THROW(subdivide(same, oracle, CGAL::parameters::number_of_output_points(599)), std::invalid_argument);
  // with number_of_iterations, the most iterations run
  Point_vector<3> capped = base;
  subdivide(capped, oracle, CGAL::parameters::number_of_output_points(100000).number_of_iterations(1));
  EXPECT_TRUE(capped == whole);
}

// A Point_set_3 into a Point_set_3: the points of the plain-range call, the
// normals outward (within 1 degree of x/|x| on the sphere), the colours
// carried in their type: a constant (green 128) stays constant, a colour
// linear in the position follows its position, a property of another type
// is named as not carried.
TEST(CgalInputs, PointSetIntoPointSetCarriesNormalsAndColours) {
  Inputs in(regular_sphere_points<3>(600, 3));
  // red, recoloured: linear in z
  Point_set::Property_map<unsigned char> red = in.set.property_map<unsigned char>("red").first;
  for (const auto i : in.set) red[i] = static_cast<unsigned char>(std::lround(127.5 * (in.set.point(i).z() + 1.)));
  in.set.add_property_map<std::string>("label", "a");
  Exact_sphere_oracle<3> o1, o2;
  std::vector<Point> plain;
  subdivide_point_set(in.plain, o1, std::back_inserter(plain));
  Point_set out;
  std::vector<std::string> not_carried;
  ASSERT_FALSE(subdivide_point_set_3(in.set, o2, out, Natural_neighbour_masks<>(), CGAL::parameters::default_values(),
                                     Subdivision_parameters(), &not_carried)
                   .cancelled);
  ASSERT_EQ(out.size(), plain.size());
  EXPECT_EQ(not_carried, std::vector<std::string>{"label"});
  ASSERT_TRUE(out.has_normal_map());
  const auto out_red = out.property_map<unsigned char>("red");
  const auto out_green = out.property_map<unsigned char>("green");
  ASSERT_TRUE(out_red.second && out_green.second && out.property_map<unsigned char>("blue").second);
  EXPECT_FALSE(out.property_map<std::string>("label").second);
  double worst_angle = 0., worst_red = 0.;
  std::size_t k = 0;
  for (const auto i : out) {
    ASSERT_EQ(out.point(i), plain[k++]);
    const Normal x = out.point(i) - CGAL::ORIGIN;
    worst_angle = std::max(worst_angle, angle_in_degrees(out.normal(i), x));
    EXPECT_EQ(out_green.first[i], 128);
    worst_red = std::max(worst_red, std::abs(double(out_red.first[i]) - 127.5 * (out.point(i).z() + 1.)));
  }
  std::cout << "normals within " << worst_angle << " degrees of x/|x|; red within " << worst_red
            << " of 127.5 (z + 1)\n";
  EXPECT_LT(worst_angle, 1.);
  EXPECT_LT(worst_red, 6.);  // (the averaged colour follows the Euclidean centroid, inside the sphere)
}
