// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Seeded point samples for experiments and tests.

#ifndef CGAL_MESHLESS_SUBDIVISION_SAMPLING_H
#define CGAL_MESHLESS_SUBDIVISION_SAMPLING_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

namespace internal {
/// A normal deviate by Box–Muller from a 64-bit Mersenne twister: the same
/// numbers on every platform for the same seed (std::normal_distribution
/// differs between standard libraries).
class Portable_normal {
 public:
  explicit Portable_normal(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return (double(gen_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u = uniform(), v = uniform();
    const double r = std::sqrt(-2. * std::log(u)), t = 6.283185307179586 * v;
    spare_ = r * std::sin(t);
    has_spare_ = true;
    return r * std::cos(t);
  }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.;
  bool has_spare_ = false;
};
}  // namespace internal

/// returns `n` independent uniform random points on the unit sphere S^{m-1}
/// of R^m, reproducible from `seed`.
template <int m>
Point_vector<m> random_sphere_points(std::size_t n, std::uint64_t seed) {
  internal::Portable_normal normal(seed);
  Point_vector<m> out(n);
  for (auto& p : out) {
    do {
      for (int i = 0; i < m; ++i) p[i] = normal();
    } while (p.norm() < 1e-8);
    p /= p.norm();
  }
  return out;
}

/// returns the indices of `n` points of `points` chosen by farthest point
/// sampling in the Euclidean metric, starting at `first`: each next point is
/// the one farthest from those already chosen.  On a sphere the chord is an
/// increasing function of the great-circle distance, so this is intrinsic
/// farthest point sampling there; for general clouds use the geodesic
/// version of the fast-marching oracle.
template <int m>
std::vector<std::size_t> euclidean_farthest_point_sampling(const Point_vector<m>& points, std::size_t n,
                                                           std::size_t first = 0) {
  if (n > points.size()) throw std::invalid_argument("farthest point sampling: asked for more points than given");
  std::vector<std::size_t> chosen;
  if (n == 0) return chosen;
  std::vector<double> d(points.size(), std::numeric_limits<double>::infinity());
  std::size_t next = first;
  while (chosen.size() < n) {
    chosen.push_back(next);
    double best = -1.;
    std::size_t arg = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      d[i] = std::min(d[i], (points[i] - points[next]).squaredNorm());
      if (d[i] > best) {
        best = d[i];
        arg = i;
      }
    }
    next = arg;
  }
  return chosen;
}

/// returns a relatively regular uniform sample of `n` points of the unit
/// sphere: farthest point sampling of `oversampling * n` seeded random points.
template <int m>
Point_vector<m> regular_sphere_points(std::size_t n, std::uint64_t seed, std::size_t oversampling = 20) {
  const Point_vector<m> dense = random_sphere_points<m>(n * oversampling, seed);
  Point_vector<m> out;
  out.reserve(n);
  for (std::size_t i : euclidean_farthest_point_sampling<m>(dense, n)) out.push_back(dense[i]);
  return out;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SAMPLING_H
