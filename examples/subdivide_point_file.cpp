// Subdivides a point file with the defaults: reads the points with CGAL's IO,
// runs one iteration with the fast-marching oracle (geodesics from the points
// alone, default parameters) and writes the result with CGAL's IO.
//
//   subdivide_point_file [INPUT [OUTPUT]]    (.xyz, .ply or .off)
//
// Without INPUT it writes 600 points of a torus (radii 1 and 0.4) to a
// temporary .xyz file first, and checks that the result has about 4 times as
// many points, all near the torus (then removes the temporary files).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/IO/write_points.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
namespace MS = CGAL::Meshless_subdivision;

int main(int argc, char** argv) {
  // (a name of its own for each run, so that runs at the same time do not share files)
  const std::string temp = (std::filesystem::temp_directory_path() /
                            ("meshless_example_torus_" + std::to_string(std::random_device()()))).string();
  const bool sample = argc < 2;
  const std::string input = sample ? temp + ".xyz" : argv[1];
  const std::string output = argc > 2 ? argv[2] : temp + "_subdivided.ply";
  if (sample) {  // a torus around the z axis, written as a user's file would be
    std::vector<Point_3> torus;
    for (const auto& v : MS::torus_points(600, 1., 0.4)) torus.emplace_back(v[0], v[1], v[2]);
    if (!CGAL::IO::write_points(input, torus, CGAL::parameters::stream_precision(17))) return 1;
  }

  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(input, std::back_inserter(points))) {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }
  MS::Fast_marching_oracle<3> oracle;  // default parameters: the grid and band follow the points
  std::vector<Point_3> result;  // the paper's rules (uniform weights), one iteration
  MS::subdivide_point_set(points, oracle, std::back_inserter(result));
  if (!CGAL::IO::write_points(output, result, CGAL::parameters::stream_precision(17))) return 1;
  std::cout << input << ": " << points.size() << " points -> " << output << ": " << result.size() << " points\n";
  if (!sample) return 0;

  // n + one point per natural-neighbour pair: 4n on a closed surface of genus 1 (3n pairs)
  double worst = 0.;  // the largest distance to the torus
  for (const Point_3& p : result)
    worst = std::max(worst, std::abs(std::hypot(std::hypot(p.x(), p.y()) - 1., p.z()) - 0.4));
  std::cout << "largest distance to the torus: " << worst << "\n";
  std::filesystem::remove(input);  // the sample leaves nothing behind
  std::filesystem::remove(output);
  const bool count_ok = result.size() >= 38 * points.size() / 10 && result.size() <= 4 * points.size();
  return count_ok && worst < 0.015 ? 0 : 1;  // the sample spacing is 0.17
}
