// The smallest use of the package: subdivide CGAL points on the unit sphere
// twice with the exact sphere oracle.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/meshless_subdivision.h>

#include <iostream>
#include <iterator>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace MS = CGAL::Meshless_subdivision;

int main() {
  std::vector<K::Point_3> points;
  for (const auto& v : MS::regular_sphere_points<3>(500, 1)) points.emplace_back(v[0], v[1], v[2]);

  MS::Exact_sphere_oracle<3> oracle;          // exact geodesics of S^2
  std::vector<K::Point_3> result;             // Algorithm 1, twice:
  MS::subdivide_point_set(points, oracle, std::back_inserter(result), CGAL::parameters::number_of_iterations(2));

  std::cout << points.size() << " points -> " << result.size() << " points\n";  // 500 -> 7970
  return result.size() == 4 * (4 * 500 - 6) - 6 ? 0 : 1;
}
