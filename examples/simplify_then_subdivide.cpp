// From a dense cloud to a subdivided base set: intrinsic farthest point
// simplification (geodesic distances in the band of the dense cloud) picks
// 300 base points of 4000, and the subdivision starts from the geodesic
// Voronoi diagram of that simplification (its natural-neighbour pairs), so
// the first iteration does not compute the base points' neighbours again.
// Checks that one iteration gives about 4n - 6 points (a closed surface of
// genus 0), all near the ellipsoid x^2 + (y/0.8)^2 + (z/0.6)^2 = 1.
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace MS = CGAL::Meshless_subdivision;

int main() {
  const MS::Vector<3> axes(1., 0.8, 0.6);
  MS::Point_vector<3> dense = MS::random_sphere_points<3>(4000, 7);  // a dense, irregular scan
  for (auto& p : dense) p = p.cwiseProduct(axes);

  MS::Farthest_point_simplification_parameters simplification;
  simplification.size = 300;  // the base set: the 300 points farthest apart, geodesically
  MS::Farthest_point_simplification_result r;
  MS::Point_vector<3> points = MS::farthest_point_simplified<3>(dense, simplification, &r);
  std::cout << dense.size() << " points -> " << points.size() << " base points, covering radius "
            << r.covering_radius << ", " << r.natural_neighbor_pairs.size() << " natural-neighbour pairs\n";

  MS::Fast_marching_oracle<3> oracle;
  MS::Subdivision_parameters parameters;  // the first iteration resets the oracle with these pairs
  parameters.natural_neighbor_pairs = r.natural_neighbor_pairs;  // (it calls oracle.reset(points, pairs))
  const std::size_t n = points.size();
  MS::subdivide(points, oracle, MS::Natural_neighbour_masks<>(), CGAL::parameters::default_values(), parameters);

  double worst = 0.;  // the largest distance to the ellipsoid, to first order |f| / |grad f|
  for (const auto& p : points) {
    const MS::Vector<3> q = p.cwiseQuotient(axes);
    worst = std::max(worst, std::abs(q.squaredNorm() - 1.) / (2. * q.cwiseQuotient(axes).norm()));
  }
  std::cout << "subdivided: " << points.size() << " points, largest distance to the ellipsoid " << worst << "\n";
  return points.size() >= 38 * n / 10 && points.size() <= 4 * n - 6 && worst < 0.01 ? 0 : 1;
}
