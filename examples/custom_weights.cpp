// A weights policy of one's own: any class with `needs_distances` and
// `double operator()(double d)` models SubdivisionWeights, and the paper's
// rules (Natural_neighbour_masks: the centroids of the natural neighbourhoods)
// take their weights from it.
// Here Gaussian weights exp(-(d/h)^2) of the geodesic distance d, on the unit
// sphere with the exact sphere oracle.  Checks that one iteration maps n
// points to 4n - 6 points on the sphere, and that the weights were used (the
// points differ from those of the uniform weights).  (To change the
// neighbourhoods themselves, model SubdivisionMasks instead: see Masks.h.)
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace MS = CGAL::Meshless_subdivision;

// A model of SubdivisionWeights: nearer neighbours count more.
struct Gaussian_weights {
  static constexpr bool needs_distances = true;  // the engine computes d for us
  double h;                                      // the width, a geodesic distance
  double operator()(double d) const { return std::exp(-(d / h) * (d / h)); }
};

int main() {
  const MS::Point_vector<3> input = MS::regular_sphere_points<3>(500, 1);
  MS::Exact_sphere_oracle<3> oracle;  // exact geodesics of S^2

  MS::Point_vector<3> gaussian = input, uniform = input;
  const MS::Natural_neighbour_masks<Gaussian_weights> masks(Gaussian_weights{0.1});  // h: 0.6 of the spacing
  MS::subdivide(gaussian, oracle, masks);
  MS::subdivide(uniform, oracle);  // the default: Natural_neighbour_masks<Uniform_weights>

  double off_sphere = 0., moved = 0.;  // the largest | |p| - 1 |, and the largest change from uniform
  for (std::size_t i = 0; i < gaussian.size(); ++i) {
    off_sphere = std::max(off_sphere, std::abs(gaussian[i].norm() - 1.));
    if (i < uniform.size()) moved = std::max(moved, (gaussian[i] - uniform[i]).norm());
  }
  std::cout << input.size() << " points -> " << gaussian.size() << " points, at most " << off_sphere
            << " off the sphere, at most " << moved << " from the uniform weights' points\n";
  return gaussian.size() == 4 * input.size() - 6 && off_sphere < 1e-12 && moved > 1e-3 ? 0 : 1;
}
