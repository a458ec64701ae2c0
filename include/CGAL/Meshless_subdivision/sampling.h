// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Seeded point samples for experiments and tests.

#ifndef CGAL_MESHLESS_SUBDIVISION_SAMPLING_H
#define CGAL_MESHLESS_SUBDIVISION_SAMPLING_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <cmath>
#include <algorithm>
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

/// \ingroup PkgMeshlessSubdivisionSampling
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

/// \ingroup PkgMeshlessSubdivisionSampling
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

/// \ingroup PkgMeshlessSubdivisionSampling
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

/// \ingroup PkgMeshlessSubdivisionSampling
/// returns about `n` points spread evenly over the torus of radii `R`
/// (centre circle, in the plane z = 0) and `r` (tube), with the exact
/// normals in `normals` if given: rows of constant v, spaced for equal area
/// (inverse CDF of R + r cos v), staggered by half a step, each row's points
/// evenly in u.  Deterministic; for benchmarks and tests of general surfaces.
inline Point_vector<3> torus_points(std::size_t n, double R, double r, Point_vector<3>* normals = nullptr) {
  if (!(R > r && r > 0.)) throw std::invalid_argument("torus_points: need R > r > 0");
  const double pi = 3.141592653589793;
  const std::size_t rows = std::max<std::size_t>(3, std::size_t(std::llround(std::sqrt(double(n) * r / R))));
  Point_vector<3> out;
  if (normals) normals->clear();
  double v = -pi;
  for (std::size_t k = 0; k < rows; ++k) {
    // (the mean ring radius under the area density is R + r^2 / 2R)
    // v_k with F(v_k) = (k + 1/2) / rows, F the normalised area from -pi; Newton on F
    const double target = (double(k) + 0.5) / double(rows) * 2. * pi * R;
    for (int it = 0; it < 50; ++it) {
      const double F = R * (v + pi) + r * std::sin(v);
      v -= (F - target) / (R + r * std::cos(v));
    }
    const double ring = R + r * std::cos(v);
    const std::size_t cols =
        std::max<std::size_t>(3, std::size_t(std::llround(double(n) * ring / ((R + r * r / (2. * R)) * double(rows)))));
    for (std::size_t j = 0; j < cols; ++j) {
      const double u = 2. * pi * (double(j) + 0.5 * double(k % 2)) / double(cols);
      out.push_back(Vector<3>(ring * std::cos(u), ring * std::sin(u), r * std::sin(v)));
      if (normals) normals->push_back(Vector<3>(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)));
    }
  }
  return out;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SAMPLING_H
