// A surface that is not in R^3: the flat (Clifford) torus
// (cos u, sin u, cos v, sin v) / sqrt(2) of R^4, a 2-manifold without any
// curvature of its own.  The fast-marching oracle works in any ambient
// dimension m (here 4, with the manifold dimension 2 of its parameters), on
// points given as std::array<double, 4>.  Checks that one iteration gives
// about 4n points (genus 1), every one within 0.005 of the torus.
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <iterator>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
typedef std::array<double, 4> Point_4;

int main() {
  const double pi = 3.141592653589793, s = 1. / std::sqrt(2.);
  std::vector<Point_4> points;
  const int k = 24;  // a k x k triangular lattice in (u, v): rows staggered by half a step
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double u = 2. * pi * (i + 0.5 * (j % 2)) / k, v = 2. * pi * j / k;
      points.push_back({s * std::cos(u), s * std::sin(u), s * std::cos(v), s * std::sin(v)});
    }

  MS::Fast_marching_oracle_parameters parameters;
  parameters.manifold_dimension = 2;     // (the default) a surface of R^4
  parameters.grid_spacing_factor = 0.5;  // grid spacing: half the nearest-neighbour distance (default
                                         // a quarter); a band in R^4 has many vertices: twice as fast,
                                         // as accurate here
  MS::Fast_marching_oracle<4> oracle(parameters);
  std::vector<Point_4> result;
  MS::subdivide_point_set(points, oracle, std::back_inserter(result));

  double worst = 0.;  // the distance to the torus: both circles have radius 1/sqrt(2)
  for (const Point_4& p : result)
    worst = std::max(worst, std::hypot(std::hypot(p[0], p[1]) - s, std::hypot(p[2], p[3]) - s));
  std::cout << points.size() << " points -> " << result.size() << " points, at most " << worst
            << " from the torus\n";
  const bool count_ok = result.size() >= 38 * points.size() / 10 && result.size() <= 4 * points.size();
  return count_ok && worst < 0.005 ? 0 : 1;  // the lattice spacing is 0.185
}
