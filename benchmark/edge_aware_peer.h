// The peer of the point-cloud benchmarks: CGAL's edge_aware_upsample_point_set
// (TBB), given the normals it needs, asked for a number of output points.
// The target counts the input's points too, and only the new points are
// output: asked for 4n-6 from n points, as one meshless iteration gives, it
// outputs 3n-6.
#ifndef MESHLESS_BENCHMARK_EDGE_AWARE_PEER_H
#define MESHLESS_BENCHMARK_EDGE_AWARE_PEER_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/edge_aware_upsample_point_set.h>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Peer_kernel;
typedef std::pair<Peer_kernel::Point_3, Peer_kernel::Vector_3> Point_with_normal;

/// the points `p` with the normals `n`, as the peer takes them
inline std::vector<Point_with_normal> with_normals(const CGAL::Meshless_subdivision::Point_vector<3>& p,
                                                   const CGAL::Meshless_subdivision::Point_vector<3>& n) {
  std::vector<Point_with_normal> in;
  for (std::size_t i = 0; i < p.size(); ++i)
    in.emplace_back(Peer_kernel::Point_3(p[i][0], p[i][1], p[i][2]), Peer_kernel::Vector_3(n[i][0], n[i][1], n[i][2]));
  return in;
}

/// upsamples `in` to `target` points, the input's included; returns the
/// number of new points output (`target` - `in.size()` when it reaches it)
inline std::size_t edge_aware_upsample(const std::vector<Point_with_normal>& in, std::size_t target) {
  std::vector<Point_with_normal> result;
  CGAL::edge_aware_upsample_point_set<CGAL::Parallel_tag>(
      in, std::back_inserter(result),
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
          .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())
          .number_of_output_points(target));
  return result.size();
}

#endif  // MESHLESS_BENCHMARK_EDGE_AWARE_PEER_H
