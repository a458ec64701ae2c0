// A program of an outside project built against the installed package: it
// subdivides points of the unit sphere once with the exact sphere oracle and
// checks the count of a closed genus-0 surface, 4n - 6.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/meshless_subdivision.h>
#include <CGAL/Meshless_subdivision/version.h>

#include <iostream>
#include <iterator>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace MS = CGAL::Meshless_subdivision;

int main() {
  std::vector<K::Point_3> points;
  for (const auto& v : MS::regular_sphere_points<3>(200, 1)) points.emplace_back(v[0], v[1], v[2]);
  MS::Exact_sphere_oracle<3> oracle;
  std::vector<K::Point_3> result;
  MS::subdivide_point_set(points, oracle, std::back_inserter(result));
  std::cout << "Meshless subdivision " << CGAL_MESHLESS_SUBDIVISION_VERSION << ": " << points.size() << " -> "
            << result.size() << " points\n";
  return result.size() == 4 * 200 - 6 ? 0 : 1;
}
