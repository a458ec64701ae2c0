// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Tests of the fast-marching oracle: geodesic distances against closed forms
// (sphere in R^3, flat torus in R^4), natural neighbours against the exact
// spherical Delaunay triangulation, intrinsic separation of close sheets,
// weighted geodesic centroids against the exact Karcher mean, the
// Alexa-Adamson projection, and the errors on bad input.

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/internal/Chart_neighbors.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Offset_band.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/Voronoi_regions.h>
#include <CGAL/Meshless_subdivision/isolated_points.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace {

// the oracle as the tools run it: its reset() on TBB's threads
template <int m>
using Parallel_oracle = Fast_marching_oracle<m, Alexa_adamson_projector<m>, CGAL::Parallel_tag>;
// the oracle with the paper's descent for every centroid: the local
// distance maps of every point, computed by reset()
template <int m>
using Descent_oracle = Fast_marching_oracle<m, Alexa_adamson_projector<m>, CGAL::Parallel_tag, Geodesic_centroids>;

struct Error_stats {
  double mean = 0., max = 0., bias = 0.;
  int count = 0;
};

template <class Exact>
Error_stats relative_errors(const std::vector<double>& computed, std::size_t n, double min_distance,
                            const Exact& exact) {
  Error_stats s;
  for (std::size_t j = 0; j < n; ++j) {
    const double g = exact(j);
    if (g < min_distance) continue;
    const double e = (computed[j] - g) / g;
    s.mean += std::abs(e);
    s.bias += e;
    s.max = std::max(s.max, std::abs(e));
    ++s.count;
  }
  s.mean /= s.count;
  s.bias /= s.count;
  return s;
}

// the points of a square lattice of `k` x `k` points of spacing `s` at height `z`
Point_vector<3> sheet(int k, double s, double z) {
  Point_vector<3> p;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) p.push_back(Vector<3>(s * i, s * j, z));
  return p;
}

const Point_vector<3>& sphere_2144() {
  static const Point_vector<3> p = regular_sphere_points<3>(2144, 1);
  return p;
}

// one oracle on the 2144-point sphere, with default parameters, shared by the tests
const Parallel_oracle<3>& oracle_2144() {
  static Parallel_oracle<3> o = [] {
    Parallel_oracle<3> x;
    x.reset(sphere_2144());
    return x;
  }();
  return o;
}

// the paper's method throughout: the natural neighbours from the band's
// geodesic Voronoi diagram, the descent for every centroid (and every local map)
const Descent_oracle<3>& descent_oracle_2144() {
  static Descent_oracle<3> o = [] {
    Fast_marching_oracle_parameters band;
    band.chart_neighbors = 0;
    Descent_oracle<3> x(band);
    x.reset(sphere_2144());
    return x;
  }();
  return o;
}

// The textbook Godunov update, the reference of the march's solver: returns
// the upwind solution T of sum_i c_i max(T - a_i, 0)^2 = h2 for
// the per-axis values `a[0..n)` and coefficients `c[0..n)`, taken in the
// order of their first-order values `key`: the axes of the largest are
// dropped while the solution is not above them (c_i = 1 and a_i = key_i:
// first order; c_i = 9/4 and a_i = (4 T_1 - T_2) / 3: second order).
template <int m>
double reference_godunov_update(double* a, double* c, const double* key, int n, double h2) {
  int order[m];
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = 1; i < n; ++i)  // insertion sort by the first-order neighbour value: n <= m
    for (int j = i; j > 0 && key[order[j]] < key[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
  double sc = 0., s = 0., q = 0., t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const int i = order[k];
    sc += c[i];
    s += c[i] * a[i];
    q += c[i] * a[i] * a[i];
    const double disc = s * s - sc * (q - h2);
    if (disc < 0.) break;  // keep the solution with fewer axes
    t = (s + std::sqrt(disc)) / sc;
    if (k + 1 == n || t <= key[order[k + 1]]) break;
  }
  return t;
}

// a uniform number in [0, 1) from a 64-bit linear congruential generator
// (a fixed sequence for a seed, whatever the standard library)
double next_uniform(std::uint64_t& seed) {
  seed = seed * 6364136223846793005ull + 1442695040888963407ull;
  return double(seed >> 11) * (1. / 9007199254740992.);
}

// the natural neighbours of `o` against the exact spherical Delaunay edges
// of `exact`: the share of the edges found, and the extra pairs per edge
template <class Oracle>
std::array<double, 2> delaunay_recall(const Oracle& o, const Exact_sphere_oracle<3>& exact, std::size_t n) {
  std::size_t common = 0, found = 0, truth = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = o.natural_neighbors(i);
    const auto& b = exact.natural_neighbors(i);
    std::vector<std::size_t> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    common += both.size();
    found += a.size();
    truth += b.size();
  }
  return {double(common) / double(truth), double(found - common) / double(truth)};
}

}  // namespace

// The Godunov update solves sum (T - a_i)^2 = dx^2 dropping the axes above the solution.
TEST(Fast_marching, GodunovUpdate) {
  double a[3] = {0., 0., 0.}, c[3] = {1., 1., 1.}, k[3] = {0., 0., 0.};
  EXPECT_NEAR(reference_godunov_update<3>(a, c, k, 3, 1.), 1. / std::sqrt(3.), 1e-15);
  double a1[3] = {0., 5., 7.}, k1[3] = {0., 5., 7.};
  EXPECT_NEAR(reference_godunov_update<3>(a1, c, k1, 3, 1.), 1., 1e-15);  // one axis only
  double a2[2] = {1., 0.}, c2[2] = {1., 1.}, k2[2] = {1., 0.};
  EXPECT_NEAR(reference_godunov_update<3>(a2, c2, k2, 2, 1.), (1. + std::sqrt(1.)) / 2., 1e-15);
  // the march's solver on the same axes, sorted by key
  const internal::Godunov_axis s3[3] = {{0., 0., 1.}, {0., 0., 1.}, {0., 0., 1.}};
  EXPECT_NEAR(internal::godunov_update_sorted(s3, 3, 1., 1., false), 1. / std::sqrt(3.), 1e-15);
  const internal::Godunov_axis s1[3] = {{0., 0., 1.}, {5., 5., 1.}, {7., 7., 1.}};
  EXPECT_NEAR(internal::godunov_update_sorted(s1, 3, 1., 1., false), 1., 1e-15);
  const internal::Godunov_axis s2[2] = {{0., 0., 1.}, {1., 1., 1.}};
  EXPECT_NEAR(internal::godunov_update_sorted(s2, 2, 1., 1., false), (1. + std::sqrt(1.)) / 2., 1e-15);
}

// The march's solver on sorted axes (shifted by the smallest value, its
// comparisons on squares) agrees with reference_godunov_update() on random first- and
// second-order axes, including the cases where axes are dropped; shifted by
// a distance of 1000 dx it shifts its solution by that distance to the
// rounding of the inputs (the unshifted form loses 1000^2 times more there).
TEST(Fast_marching, SortedGodunovUpdateAgreesWithTheReference) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01(0., 1.);
  const double h = 0.37, h2 = h * h, offset = 1000. * h;
  int dropped = 0, second = 0;
  double worst = 0., worst_shifted = 0.;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + int(trial % 3);
    double a[3], c[3], key[3];
    for (int i = 0; i < n; ++i) {
      key[i] = 1.5 * h * u01(rng);
      const bool second_order = u01(rng) < 0.5;
      // a second-order term: (4 T_1 - T_2) / 3 with T_2 <= T_1
      a[i] = second_order ? (4. * key[i] - (key[i] - 1.5 * h * u01(rng))) / 3. : key[i];
      c[i] = second_order ? 9. / 4. : 1.;
      second += second_order;
    }
    // sorted by key, stably (as the march inserts them)
    int order[3] = {0, 1, 2};
    std::stable_sort(order, order + n, [&](int x, int y) { return key[x] < key[y]; });
    internal::Godunov_axis ax[3], shifted[3];
    for (int i = 0; i < n; ++i) {
      ax[i] = {key[order[i]], a[order[i]], c[order[i]]};
      shifted[i] = {ax[i].key + offset, ax[i].a + offset, ax[i].c};
    }
    for (const bool first_order : {false, true}) {
      double ra[3], rc[3];
      for (int i = 0; i < n; ++i) {
        ra[i] = first_order ? key[i] : a[i];
        rc[i] = first_order ? 1. : c[i];
      }
      const double expected = reference_godunov_update<3>(ra, rc, key, n, h2);
      const double t = internal::godunov_update_sorted(ax, n, h2, h, first_order);
      ASSERT_NEAR(t, expected, 1e-12 * h) << "trial " << trial << ", " << n << " axes, first order " << first_order;
      const double ts = internal::godunov_update_sorted(shifted, n, h2, h, first_order);
      ASSERT_NEAR(ts - offset, t, 1e-11 * h) << "trial " << trial << ", shifted by " << offset;
      worst = std::max(worst, std::abs(t - expected));
      worst_shifted = std::max(worst_shifted, std::abs(ts - offset - t));
      if (t <= ax[n - 1].key) ++dropped;
    }
  }
  std::cout << "sorted Godunov update: largest difference " << worst / h << " dx against the reference, "
            << worst_shifted / h << " dx under a shift of 1000 dx; " << dropped << " solutions dropped an axis\n";
  EXPECT_GT(dropped, 1000);  // the cases that drop axes were reached
  EXPECT_GT(second, 5000);
}

// The march's bucket queue returns its entries in the order of (value, slot)
// exactly as a heap does, under the march's use: pushes interleaved with
// pops, never (or, here, sometimes) below the last value popped; equal
// values told apart by slot; values far beyond the ring of buckets (the
// overflow) and in the same bucket as the current one; emptied and reused.
TEST(Fast_marching, BucketQueueGivesTheHeapOrder) {
  typedef internal::Marching_entry Entry;
  internal::Monotone_bucket_queue q(0.01);
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<std::uint64_t>> ref;
  std::uint64_t seed = 12345;
  auto next = [&seed] { return next_uniform(seed); };
  std::size_t popped = 0, overflowed = 0, below = 0;
  for (int round = 0; round < 3; ++round) {
    float last = 0.f;
    ASSERT_TRUE(q.empty());
    for (int step = 0; step < 20000; ++step) {
      const int pushes = int(next() * 4.);
      for (int k = 0; k < pushes; ++k) {
        const double u = next();
        // mostly within 0.05 of the last value (5 buckets), sometimes far
        // beyond the ring of 64 buckets, sometimes just below the last value
        double v = u < 0.05 ? last + 0.7 + 3. * next() : u < 0.08 ? last - 0.001 * next() : last + 0.05 * next();
        if (u < 0.05) ++overflowed;
        if (u >= 0.05 && u < 0.08) ++below;
        if (next() < 0.1) v = last;  // equal values, told apart by the slot
        const Entry e(float(std::max(0., v)), std::uint32_t(next() * 1000.));
        q.push(e);
        ref.push(e.bits);
      }
      if (next() < 0.7 && !ref.empty()) {
        ASSERT_EQ(q.size(), ref.size());
        ASSERT_EQ(q.top().bits, ref.top());
        const Entry e = q.pop();
        ASSERT_EQ(e.bits, ref.top()) << "at pop " << popped;
        ref.pop();
        last = e.key();
        ++popped;
      }
    }
    while (!ref.empty()) {  // drain: through the ring and the overflow
      ASSERT_FALSE(q.empty());
      ASSERT_EQ(q.pop().bits, ref.top());
      ref.pop();
      ++popped;
    }
    EXPECT_TRUE(q.empty());
    if (round == 1) q.clear();
  }
  EXPECT_GT(overflowed, 1000u);
  EXPECT_GT(below, 1000u);
  EXPECT_GT(popped, 50000u);
  // a gap of 1e11 buckets: the ring jumps to the overflow's smallest entry
  // instead of turning through the gap
  q.push(Entry(1.f, 7));
  q.push(Entry(3e9f, 2));
  q.push(Entry(1e9f, 5));
  q.push(Entry(1e9f, 4));
  EXPECT_EQ(q.pop().bits, Entry(1.f, 7).bits);
  EXPECT_EQ(q.pop().bits, Entry(1e9f, 4).bits);
  q.push(Entry(2e9f, 1));
  EXPECT_EQ(q.pop().bits, Entry(1e9f, 5).bits);
  EXPECT_EQ(q.pop().bits, Entry(2e9f, 1).bits);
  EXPECT_EQ(q.pop().bits, Entry(3e9f, 2).bits);
  EXPECT_TRUE(q.empty());
}

// With `rekey_from()`, a lowered value that falls in the bucket of its
// slot's pending entry (`holds()`) needs no entry of its own: the queue
// still gives every slot once, at its lowest value, in the order of
// (value, slot), as a set of the current values does.  The march's use:
// slots pushed, lowered (within a bucket, to an earlier one, into the
// bucket being taken) and popped in turn, the older entries of a popped
// slot skipped; ten rounds on the emptied queue.
TEST(Fast_marching, RekeyedBucketQueueGivesTheCurrentValues) {
  typedef internal::Marching_entry Entry;
  const std::uint32_t slots = 20000;
  std::vector<float> value(slots, std::numeric_limits<float>::infinity());
  std::vector<int> state(slots, 0);  // 0: not pushed, 1: pending, 2: popped
  internal::Monotone_bucket_queue q(0.01);
  q.rekey_from(value.data());
  std::set<std::uint64_t> ref;  // (value, slot) of the pending slots
  std::uint64_t seed = 987654321;
  auto next = [&seed] { return next_uniform(seed); };
  std::size_t held = 0, pushed = 0, popped = 0, stale = 0;
  for (int round = 0; round < 10; ++round) {
    std::fill(value.begin(), value.end(), std::numeric_limits<float>::infinity());
    std::fill(state.begin(), state.end(), 0);
    float last = 0.f;
    std::uint32_t fresh = 0;
    for (int step = 0; step < 20000; ++step) {
      if (next() < 0.8) {  // push a new slot or lower one of the last 64 pushed
        if (fresh == slots) break;
        const std::uint32_t s = next() < 0.4 || fresh < 64 ? fresh++ : fresh - 1 - std::uint32_t(next() * 64.);
        if (state[s] == 2) continue;
        const float v = float(last + 0.03 * next());  // within 3 buckets of the last value popped
        if (state[s] == 1 && !(v < value[s])) continue;
        if (state[s] == 1) ref.erase(Entry(value[s], s).bits);
        if (state[s] == 1 && q.holds(value[s], v)) {
          ++held;
        } else {
          q.push(Entry(v, s));
          ++pushed;
        }
        value[s] = v;
        state[s] = 1;
        ref.insert(Entry(v, s).bits);
      } else if (!q.empty()) {
        const Entry e = q.pop();
        if (state[e.id()] == 2) {
          ++stale;
          continue;
        }
        ASSERT_FALSE(ref.empty());
        ASSERT_EQ(e.bits, *ref.begin()) << "at pop " << popped;
        ASSERT_EQ(e.key(), value[e.id()]);
        ref.erase(ref.begin());
        state[e.id()] = 2;
        last = e.key();
        ++popped;
      }
    }
    while (!q.empty()) {  // drain: every slot still pending, in order
      const Entry e = q.pop();
      if (state[e.id()] == 2) continue;
      ASSERT_EQ(e.bits, *ref.begin());
      ref.erase(ref.begin());
      state[e.id()] = 2;
    }
    EXPECT_TRUE(ref.empty());
  }
  std::cout << "rekeyed queue: " << pushed << " entries pushed, " << held << " lowered values held by an entry, "
            << stale << " stale entries skipped\n";
  EXPECT_GT(held, 5000u);
  EXPECT_GT(stale, 5000u);
}

// The hash grid behind the implicit surface and the projector reports every
// point within the radius exactly once, as a brute-force scan does (cells
// whose hashes collide must not report each other's points: with the hash
// as the key, 1.5% of the visits here were duplicates).
TEST(Point_hash_grid, ReportsEveryPointInTheBallOnce) {
  const Point_vector<3> p = random_sphere_points<3>(20000, 5);
  internal::Point_hash_grid<3> g;
  g.build(p, 0.05);
  const Point_vector<3> q = random_sphere_points<3>(1000, 7);
  std::size_t visits = 0, expected = 0;
  for (const auto& x0 : q)
    for (double r : {0.01, 0.05, 0.07, 0.15}) {
      const Vector<3> x = 1.01 * x0;
      std::vector<std::size_t> got;
      g.for_each_in_ball(x, r, [&](std::size_t j, double d2) {
        got.push_back(j);
        EXPECT_DOUBLE_EQ(d2, (p[j] - x).squaredNorm());
      });
      std::vector<std::size_t> brute;
      for (std::size_t j = 0; j < p.size(); ++j)
        if ((p[j] - x).squaredNorm() <= r * r) brute.push_back(j);
      visits += got.size();
      expected += brute.size();
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute) << "query at " << x.transpose() << ", radius " << r;
    }
  EXPECT_GT(expected, 100000u);
  EXPECT_EQ(visits, expected);
}

// A plane wave is exact for the first-order scheme; the band stores only
// the blocks near the points, whatever the bounding box.
TEST(Sparse_band_grid, StorageFollowsTheBand) {
  Point_vector<3> pts;
  pts.push_back(Vector<3>(0., 0., 0.));
  pts.push_back(Vector<3>(100., 100., 100.));  // a huge bounding box
  std::vector<double> radii(2, 0.1);
  internal::Sparse_band_grid<3> g;
  g.build<CGAL::Sequential_tag>(pts, radii, 0.01, 1e9, 1., [](const Vector<3>&, double) {
    return [](const Vector<3>&, bool = false) { return 0.; };
  }, 0.);
  // two balls of 4/3 pi 10^3 = 4189 vertices each
  EXPECT_NEAR(double(g.number_of_band_vertices()), 2 * 4189., 2 * 4189. * 0.02);
  EXPECT_LT(g.number_of_slots(), 6 * g.number_of_band_vertices());
  EXPECT_GT(g.bytes_per_band_vertex(), 20.);
  EXPECT_LT(g.bytes_per_band_vertex(), 140.);
  // neighbours across blocks agree with the coordinates
  for (std::uint32_t v = 0; v < g.number_of_slots(); v += 7)
    for (int a = 0; a < 3; ++a) {
      const std::uint32_t u = g.neighbor(v, a, +1);
      if (!g.in_band(u)) continue;
      auto cu = g.coordinates(u), cv = g.coordinates(v);
      cv[a] += 1;
      EXPECT_EQ(cu, cv);
    }
}

// A vertex limit refuses the band while its blocks are counted, before
// anything of the band is allocated, and leaves the grid empty; the estimate
// it checks (with fraction 1: the candidate blocks' vertices) is at least
// the band's count, and a limit at the estimate builds the same band.
TEST(Sparse_band_grid, VertexLimitRefusesBeforeAllocating) {
  const Point_vector<3> pts = random_sphere_points<3>(2000, 5);
  const std::vector<double> radii(pts.size(), 0.1);
  const double dx = 0.01;
  auto near_sphere = [](const Vector<3>&, double) {
    return [](const Vector<3>& x, bool = false) { return std::abs(x.norm() - 1.); };
  };
  internal::Sparse_band_grid<3> whole;
  whole.build<CGAL::Sequential_tag>(pts, radii, dx, 8e9, 1., near_sphere, 2. * dx);
  const double band = double(whole.number_of_band_vertices()), estimate = whole.estimated_band_vertices();
  std::cout << "band vertices " << band << ", estimate " << estimate << "\n";
  ASSERT_GT(band, 0.);
  EXPECT_GE(estimate, band);
  internal::Sparse_band_grid<3> refused;
  refused.set_vertex_limit(0.5 * estimate, 1.);
  try {
    refused.build<CGAL::Sequential_tag>(pts, radii, dx, 8e9, 1., near_sphere, 2. * dx);
    ADD_FAILURE() << "a band beyond its vertex limit was built";
  } catch (const internal::Band_vertex_limit_exceeded& e) {
    EXPECT_GT(e.estimate, 0.5 * estimate);
    EXPECT_EQ(e.limit, 0.5 * estimate);
    EXPECT_LT(e.points_counted, pts.size());
    EXPECT_GT(e.points_counted, 0u);
  }
  EXPECT_EQ(refused.number_of_band_vertices(), 0u);
  EXPECT_EQ(refused.number_of_slots(), 0u);
  internal::Sparse_band_grid<3> at_limit;
  at_limit.set_vertex_limit(estimate, 1.);
  at_limit.build<CGAL::Sequential_tag>(pts, radii, dx, 8e9, 1., near_sphere, 2. * dx);
  EXPECT_EQ(double(at_limit.number_of_band_vertices()), band);
}

namespace {

// the band of the balls `radii` around `pts` within 2 dx of the unit sphere
// S^{m-1} (the distance to the sphere is |x| - 1, of Lipschitz constant 1)
template <int m>
internal::Sparse_band_grid<m> sphere_band(const Point_vector<m>& pts, const std::vector<double>& radii, double dx) {
  internal::Sparse_band_grid<m> g;
  g.template build<CGAL::Sequential_tag>(
      pts, radii, dx, 8e9, 1.,
      [](const Vector<m>&, double) { return [](const Vector<m>& x, bool = false) { return std::abs(x.norm() - 1.); }; },
      2. * dx);
  return g;
}

// the band of points on the unit sphere S^{m-1} (balls of varied radii,
// restricted to the vertices within 2 dx of the sphere), against the
// vertices found one by one from each ball's bounding box
template <int m>
void check_band_is_union_of_balls_near_the_surface(std::size_t n, double dx) {
  const Point_vector<m> pts = random_sphere_points<m>(n, 11);
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) radii[i] = dx * (1.5 + 4. * double((i * 7919) % 101) / 100.);
  const double w = 2. * dx;
  const internal::Sparse_band_grid<m> g = sphere_band(pts, radii, dx);
  const Vector<m> o = g.origin();
  std::set<std::array<std::int64_t, m>> expected;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<std::int64_t, m> lo, hi, c;
    for (int a = 0; a < m; ++a) {
      lo[a] = std::int64_t(std::floor((pts[i][a] - radii[i] - o[a]) / dx)) - 1;
      hi[a] = std::int64_t(std::ceil((pts[i][a] + radii[i] - o[a]) / dx)) + 1;
    }
    c = lo;
    for (;;) {
      Vector<m> x;
      double d2 = 0.;
      for (int a = 0; a < m; ++a) {
        x[a] = o[a] + dx * double(c[a]);
        const double t = x[a] - pts[i][a];
        d2 += t * t;
      }
      if (d2 <= radii[i] * radii[i] && std::abs(x.norm() - 1.) <= w) expected.insert(c);
      int a = 0;
      for (; a < m; ++a) {
        if (++c[a] <= hi[a]) break;
        c[a] = lo[a];
      }
      if (a == m) break;
    }
  }
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_EQ(g.number_of_band_vertices(), expected.size()) << "m = " << m;
  std::size_t found = 0;
  for (const auto& c : expected) {
    typename internal::Sparse_band_grid<m>::Coordinates cc;
    for (int a = 0; a < m; ++a) cc[a] = c[a];
    const std::uint32_t v = g.vertex(cc);
    if (v != internal::Sparse_band_grid<m>::invalid && g.in_band(v)) ++found;
  }
  EXPECT_EQ(found, expected.size()) << "m = " << m;
  std::cout << "band of " << n << " points in R^" << m << ": " << expected.size() << " vertices, as found one by one\n";
}

}  // namespace

// The band is exactly the union of the points' balls within the distance
// of the surface: the balls marked block by block from per-axis offsets
// (whole blocks in one ball at once), the blocks dropped by the estimate at
// their centre, the vertices of the others tested one by one (a distance
// of Lipschitz constant 1 here, under which the block test drops no vertex
// of the band).
TEST(Sparse_band_grid, BandIsTheUnionOfBallsNearTheSurface) {
  check_band_is_union_of_balls_near_the_surface<3>(400, 0.02);
  check_band_is_union_of_balls_near_the_surface<4>(300, 0.05);
}

namespace {

// the finalised vertices of fm's last march, in order, with their values' bits and labels
template <int m>
std::vector<std::uint64_t> march_record(const internal::Fast_marching<m>& fm, bool labels) {
  std::vector<std::uint64_t> r;
  for (std::uint32_t v : fm.finalised_vertices()) {
    const float f = float(fm.value(v));
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    r.push_back((std::uint64_t(v) << 32) | bits);
    if (labels) r.push_back(fm.label(v));
  }
  return r;
}

// the band within 2 dx of the unit sphere S^{m-1}, around n random points
template <int m>
internal::Sparse_band_grid<m> unit_sphere_band(std::size_t n, double dx, double radius) {
  const Point_vector<m> pts = random_sphere_points<m>(n, 5);
  return sphere_band(pts, std::vector<double>(pts.size(), radius), dx);
}

// the same marches with the first-update shortcut on and off
template <int m>
void check_first_update_shortcut(const internal::Sparse_band_grid<m>& g, std::size_t* compared) {
  const double dx = g.spacing();
  const Point_vector<m> sources = random_sphere_points<m>(40, 9);
  for (const bool second_order : {true, false})
    for (const bool labels : {false, true}) {
      internal::Fast_marching<m> on(g, labels, second_order), off(g, labels, second_order);
      off.set_first_update_shortcut(false);
      auto same = [&](const char* what) {
        const auto a = march_record(on, labels), b = march_record(off, labels);
        ASSERT_FALSE(a.empty()) << what;
        ASSERT_EQ(a, b) << what << ", m = " << m << ", second order " << second_order << ", labels " << labels;
        *compared += on.finalised_vertices().size();
      };
      // one source, to the end; many sources (the Voronoi march); a local
      // map stopped at a distance (vertices updated beyond it)
      on.run(Point_vector<m>(1, sources[0]), 2. * dx);
      off.run(Point_vector<m>(1, sources[0]), 2. * dx);
      same("single source");
      on.run(sources, 2. * dx);
      off.run(sources, 2. * dx);
      same("all sources");
      for (std::size_t i = 1; i < 6; ++i) {
        on.run(Point_vector<m>(1, sources[i]), 4. * dx, 0.3);
        off.run(Point_vector<m>(1, sources[i]), 4. * dx, 0.3);
        same("local map");
      }
      // the incremental mode
      on.reset();
      off.reset();
      for (std::size_t i = 0; i < 8; ++i) {
        on.add_source(sources[i], 2. * dx, std::uint32_t(i));
        off.add_source(sources[i], 2. * dx, std::uint32_t(i));
        same("added source");
      }
    }
}

}  // namespace

// A vertex's first update takes a one-axis shortcut (its only finalised
// neighbour is the vertex just finalised): the same values, labels and
// order as the general update, for every kind of march, in R^3 and R^4.
TEST(Fast_marching, FirstUpdateShortcutChangesNothing) {
  std::size_t compared = 0;
  check_first_update_shortcut<3>(unit_sphere_band<3>(4000, 1. / 40., 0.15), &compared);
  check_first_update_shortcut<4>(unit_sphere_band<4>(3000, 1. / 12., 0.5), &compared);
  std::cout << "first-update shortcut: " << compared << " finalised vertices compared, all identical\n";
  EXPECT_GT(compared, 500000u);
}

// Tolerances: mean relative error <= 2%, max <= 5% (measured: about 0.3% / 0.7%).
TEST(Fast_marching_oracle, SphereGeodesicDistances) {
  const std::size_t n = 8570;
  const Point_vector<3> pts = regular_sphere_points<3>(n, 7);
  Fast_marching_oracle_parameters prm;
  prm.map_extent_factor = 0.;  // this test uses fresh full maps only
  prm.map_margin = 1.;
  Parallel_oracle<3> o(prm);
  o.reset(pts);
  for (std::size_t src : {std::size_t(0), std::size_t(4321)}) {
    const std::vector<double> d = o.distances_from(src);
    const Error_stats s = relative_errors(d, n, 0.3, [&](std::size_t j) {
      return internal::great_circle_distance<3>(pts[src], pts[j]);
    });
    std::cout << "sphere 8570: dx " << o.statistics().grid_spacing << " r " << o.statistics().band_radius
              << " band vertices "
              << o.statistics().band_vertices << ": mean relative error " << s.mean << ", max " << s.max
              << ", bias " << s.bias << " over " << s.count << " points\n";
    EXPECT_GT(s.count, 7000);
    EXPECT_LE(s.mean, 0.02);
    EXPECT_LE(s.max, 0.05);
  }
}

// The flat torus S^1 x S^1 in R^4: mean relative error <= 3%.
TEST(Fast_marching_oracle, FlatTorusInR4) {
  const int k = 40;
  const double scale = 1.;
  Point_vector<4> pts;
  std::vector<std::pair<double, double>> angles;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double a = 2. * M_PI * (i + 0.5 * (j % 2)) / k, b = 2. * M_PI * j / k;  // a triangular lattice
      pts.push_back(Vector<4>(std::cos(a), std::sin(a), std::cos(b), std::sin(b)) * (scale / std::sqrt(2.)));
      angles.push_back({a, b});
    }
  Descent_oracle<4> o;
  o.reset(pts);
  auto wrap = [](double t) {
    t = std::fmod(std::abs(t), 2. * M_PI);
    return std::min(t, 2. * M_PI - t);
  };
  const std::vector<double> d = o.distances_from(0);
  const Error_stats s = relative_errors(d, pts.size(), 0.3, [&](std::size_t j) {
    const double da = wrap(angles[j].first - angles[0].first), db = wrap(angles[j].second - angles[0].second);
    return scale * std::sqrt(da * da + db * db) / std::sqrt(2.);
  });
  std::cout << "flat torus in R^4 (" << pts.size() << " points): dx " << o.statistics().grid_spacing
            << " band vertices "
            << o.statistics().band_vertices << ", " << o.statistics().bytes_per_band_vertex
            << " bytes/vertex: mean relative error " << s.mean << ", max " << s.max << ", bias " << s.bias << "\n";
  EXPECT_LE(s.mean, 0.03);
  // the memory estimate checked against the budget covers the maps, without
  // refusing levels that fit (1.14 x measured)
  std::cout << "local maps: " << o.statistics().local_map_bytes << " bytes, estimated "
            << o.statistics().local_map_bytes_estimate << "\n";
  EXPECT_GE(o.statistics().local_map_bytes_estimate, double(o.statistics().local_map_bytes));
  EXPECT_LE(o.statistics().local_map_bytes_estimate, 1.5 * double(o.statistics().local_map_bytes));
  // every point has neighbours; the lattice has 6 each
  double degree = 0.;
  for (std::size_t i = 0; i < pts.size(); ++i) degree += double(o.natural_neighbors(i).size());
  EXPECT_NEAR(degree / double(pts.size()), 6., 0.3);
}

// Recall >= 97% of the exact spherical Delaunay edges, <= 5% extra pairs.
TEST(Fast_marching_oracle, NaturalNeighboursOfTheSphere) {
  const Point_vector<3>& pts = sphere_2144();
  const auto& o = descent_oracle_2144();
  Exact_sphere_oracle<3> exact;
  exact.reset(pts);
  std::size_t common = 0, found = 0, truth = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& a = o.natural_neighbors(i);
    const auto& b = exact.natural_neighbors(i);
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
    for (std::size_t j : a) {
      const auto& back = o.natural_neighbors(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i));  // symmetric
      EXPECT_NE(j, i);
    }
    std::vector<std::size_t> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    common += both.size();
    found += a.size();
    truth += b.size();
  }
  const double recall = double(common) / double(truth), extra = double(found - common) / double(truth);
  std::cout << "sphere 2144: dx " << o.statistics().grid_spacing << " r " << o.statistics().band_radius
            << " band vertices "
            << o.statistics().band_vertices << ": Delaunay edges found " << recall * 100. << "%, extra pairs "
            << extra * 100. << "%\n";
  EXPECT_GE(recall, 0.97);
  EXPECT_LE(extra, 0.05);
  EXPECT_TRUE(o.warnings().empty());
  // the memory estimate of the maps covers them (1.17 x measured here)
  std::cout << "local maps: " << o.statistics().local_map_bytes << " bytes, estimated "
            << o.statistics().local_map_bytes_estimate << "\n";
  EXPECT_GE(o.statistics().local_map_bytes_estimate, double(o.statistics().local_map_bytes));
  EXPECT_LE(o.statistics().local_map_bytes_estimate, 1.5 * double(o.statistics().local_map_bytes));
}

// The natural neighbours of a surface from the local charts (the default,
// chart_neighbors 12): on the 2144-point sphere every point's star is
// certified, no band is built, and they are the spherical Delaunay graph
// (100% of its edges, no extra pair, measured; the band's Voronoi diagram
// finds 98.5% with 1.2% extra); on 2144 uniformly random points, whose
// larger holes need the wider charts, 99.63% and 0.016% extra.  The two
// independent paths, the charts and the band's geodesic Voronoi diagram,
// agree on 97.5% of the pairs.
TEST(Fast_marching_oracle, ChartNeighboursAreTheDelaunayGraph) {
  const Point_vector<3>& pts = sphere_2144();
  const auto& o = oracle_2144();
  ASSERT_TRUE(o.statistics().chart_natural_neighbors);
  EXPECT_EQ(o.statistics().chart_untrusted_points, 0u);
  Exact_sphere_oracle<3> exact;
  exact.reset(pts);
  const auto chart = delaunay_recall(o, exact, pts.size());
  Fast_marching_oracle_parameters band;
  band.chart_neighbors = 0;
  Parallel_oracle<3> voronoi(band);
  voronoi.reset(pts);
  EXPECT_FALSE(voronoi.statistics().chart_natural_neighbors);
  EXPECT_TRUE(voronoi.statistics().band_built);
  const auto fm = delaunay_recall(voronoi, exact, pts.size());
  std::size_t common = 0, pairs = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& a = o.natural_neighbors(i);
    const auto& b = voronoi.natural_neighbors(i);
    for (std::size_t j : a) {
      const auto& back = o.natural_neighbors(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i));  // symmetric
    }
    std::vector<std::size_t> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    common += both.size();
    pairs += std::max(a.size(), b.size());
  }
  std::cout << "sphere 2144, charts: Delaunay edges found " << chart[0] * 100. << "%, extra " << chart[1] * 100.
            << "%; band: " << fm[0] * 100. << "%, " << fm[1] * 100. << "%; the two agree on "
            << 100. * double(common) / double(pairs) << "% of the pairs\n";
  EXPECT_GE(chart[0], 0.995);
  EXPECT_LE(chart[1], 0.005);
  EXPECT_GE(double(common) / double(pairs), 0.97);

  const Point_vector<3> random = random_sphere_points<3>(2144, 5);
  Parallel_oracle<3> r;
  r.reset(random);
  ASSERT_TRUE(r.statistics().chart_natural_neighbors);
  EXPECT_FALSE(r.statistics().band_built);
  Exact_sphere_oracle<3> exact_random;
  exact_random.reset(random);
  const auto rr = delaunay_recall(r, exact_random, random.size());
  std::cout << "random sphere 2144, charts: Delaunay edges found " << rr[0] * 100. << "%, extra " << rr[1] * 100.
            << "%\n";
  EXPECT_GE(rr[0], 0.99);
  EXPECT_LE(rr[1], 0.01);
}

// One iteration on the chart neighbours inserts a point on every Delaunay
// edge: 4n - 6 points exactly on the sphere (Euler), and a torus (R 1, r 0.4)
// and the flat torus in R^4 (a triangular lattice of 6 neighbours a point)
// get the same pairs from the charts as from the band's diagram, within 2%
// (98.6% and 100% measured).
TEST(Fast_marching_oracle, ChartNeighboursOnATorusAndInR4) {
  {
    Point_vector<3> pts = sphere_2144();
    Parallel_oracle<3> o;
    subdivide<CGAL::Parallel_tag>(pts, o);
    EXPECT_EQ(pts.size(), 4 * sphere_2144().size() - 6);
    EXPECT_TRUE(o.statistics().chart_natural_neighbors);
  }
  auto agreement = [](const auto& a, const auto& b, std::size_t n) {
    std::size_t common = 0, pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& x = a.natural_neighbors(i);
      const auto& y = b.natural_neighbors(i);
      std::vector<std::size_t> both;
      std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(both));
      common += both.size();
      pairs += std::max(x.size(), y.size());
    }
    return double(common) / double(pairs);
  };
  Fast_marching_oracle_parameters band;
  band.chart_neighbors = 0;
  {
    const Point_vector<3> torus = torus_points(5000, 1., 0.4);
    Parallel_oracle<3> chart, voronoi(band);
    chart.reset(torus);
    voronoi.reset(torus);
    ASSERT_TRUE(chart.statistics().chart_natural_neighbors);
    const double a = agreement(chart, voronoi, torus.size());
    std::cout << "torus 5000: charts and band agree on " << a * 100. << "% of the pairs\n";
    EXPECT_GE(a, 0.98);
  }
  {
    const int k = 40;
    Point_vector<4> pts;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const double a = 2. * M_PI * (i + 0.5 * (j % 2)) / k, b = 2. * M_PI * j / k;
        pts.push_back(Vector<4>(std::cos(a), std::sin(a), std::cos(b), std::sin(b)) / std::sqrt(2.));
      }
    Parallel_oracle<4> chart, voronoi(band);
    chart.reset(pts);
    voronoi.reset(pts);
    ASSERT_TRUE(chart.statistics().chart_natural_neighbors);
    const double a = agreement(chart, voronoi, pts.size());
    double degree = 0.;
    for (std::size_t i = 0; i < pts.size(); ++i) degree += double(chart.natural_neighbors(i).size());
    std::cout << "flat torus in R^4: charts and band agree on " << a * 100. << "% of the pairs, mean degree "
              << degree / double(pts.size()) << "\n";
    EXPECT_GE(a, 0.98);
    EXPECT_NEAR(degree / double(pts.size()), 6., 0.3);
  }
}

// The chart neighbours do not depend on where the cloud is, how it is
// turned or how large it is, nor on the threads.
TEST(Fast_marching_oracle, ChartNeighboursAreInvariant) {
  const Point_vector<3> base = regular_sphere_points<3>(1000, 5);
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized())).toRotationMatrix();
  Point_vector<3> moved;
  for (const auto& p : base) moved.push_back(50. * (turn * p) + Vector<3>(500000., 4000000., 100.));
  Fast_marching_oracle<3> sequential;
  Parallel_oracle<3> parallel, transformed;
  sequential.reset(base);
  parallel.reset(base);
  transformed.reset(moved);
  ASSERT_TRUE(sequential.statistics().chart_natural_neighbors);
  ASSERT_TRUE(transformed.statistics().chart_natural_neighbors);
  for (std::size_t i = 0; i < base.size(); ++i) {
    ASSERT_EQ(sequential.natural_neighbors(i), parallel.natural_neighbors(i)) << "point " << i;
    EXPECT_EQ(sequential.natural_neighbors(i), transformed.natural_neighbors(i)) << "point " << i;
  }
}

// Where a chart cannot be trusted, every neighbour comes from the band's
// geodesic Voronoi diagram, as with chart_neighbors 0: a noisy sphere (radial
// noise 0.011; the neighbours bend off the tangent planes: 1207 of 2144
// charts not trusted, measured), two parallel
// sheets 1.9 spacings apart (the other sheet is among the nearest points),
// an open sheet (its boundary points' cells are unbounded in their charts).
TEST(Fast_marching_oracle, ChartsNotTrustedLeaveTheNeighboursToTheBand) {
  auto check = [](const Point_vector<3>& pts, Fast_marching_oracle_parameters prm, const char* what) {
    Parallel_oracle<3> chart(prm);
    chart.reset(pts);
    prm.chart_neighbors = 0;
    Parallel_oracle<3> voronoi(prm);
    voronoi.reset(pts);
    std::cout << what << ": " << chart.statistics().chart_untrusted_points << " of " << pts.size()
              << " charts not trusted\n";
    EXPECT_FALSE(chart.statistics().chart_natural_neighbors) << what;
    EXPECT_GT(chart.statistics().chart_untrusted_points, 0u) << what;
    EXPECT_TRUE(chart.statistics().band_built) << what;
    for (std::size_t i = 0; i < pts.size(); ++i)
      ASSERT_EQ(chart.natural_neighbors(i), voronoi.natural_neighbors(i)) << what << ", point " << i;
  };
  {
    Point_vector<3> noisy = sphere_2144();
    std::uint64_t seed = 17;
    for (auto& p : noisy) {
      const double u = std::max(next_uniform(seed), 1e-300), v = next_uniform(seed);
      p *= 1. + 0.011 * std::sqrt(-2. * std::log(u)) * std::cos(2. * M_PI * v);
    }
    check(noisy, Fast_marching_oracle_parameters(), "noisy sphere");
  }
  {
    Point_vector<3> pts = sheet(20, 0.1, 0.);
    for (const auto& p : sheet(20, 0.1, 0.19)) pts.push_back(p);
    Fast_marching_oracle_parameters prm;
    prm.band_radius = 0.07;
    prm.expect_connected = false;
    check(pts, prm, "two sheets");
  }
  check(sheet(30, 0.1, 0.), Fast_marching_oracle_parameters(), "open sheet");
}

// After a reset on the charts, the first query that needs the band builds
// it, once, whichever thread asks: geodesic distances then come from local
// maps on it as they do after a reset on the band (within 2% of the great
// circles on the 2144-point sphere; 1.9% measured), the same from 2 threads
// as from one.
TEST(Fast_marching_oracle, BandBuiltForTheFirstQueryThatNeedsIt) {
  const Point_vector<3>& pts = sphere_2144();
  Parallel_oracle<3> o;
  o.reset(pts);
  ASSERT_TRUE(o.statistics().chart_natural_neighbors);
  ASSERT_FALSE(o.statistics().band_built);
  Parallel_oracle<3> copy = o;  // (a copy waits for its own band)
  std::vector<double> d(pts.size(), 0.);
  {
    // (two threads ask at once)
    auto half = [&](std::size_t first) {
      for (std::size_t i = first; i < pts.size(); i += 2) d[i] = o.geodesic_distance(i, o.natural_neighbors(i)[0]);
    };
    std::thread other(half, 1);
    half(0);
    other.join();
  }
  EXPECT_TRUE(o.statistics().band_built);
  EXPECT_FALSE(copy.statistics().band_built);
  double worst = 0.;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::size_t j = o.natural_neighbors(i)[0];
    const double exact = std::acos(std::max(-1., std::min(1., pts[i].dot(pts[j]))));
    worst = std::max(worst, std::abs(d[i] - exact) / exact);
    EXPECT_EQ(d[i], copy.geodesic_distance(i, j)) << "point " << i;
  }
  std::cout << "sphere 2144, distances to a neighbour on the band built at the first query: max relative error "
            << worst << "\n";
  EXPECT_LE(worst, 0.02);
  EXPECT_TRUE(copy.statistics().band_built);
}

// The star of the origin among points of the plane, from the hull of the
// inverted points: a hexagon around it with farther points outside; none
// when the origin lies outside the points' hull.
TEST(Chart_neighbors, DelaunayStarOfTheOrigin) {
  std::vector<Eigen::Vector2d> q;
  for (int k = 0; k < 6; ++k) q.push_back(Eigen::Vector2d(std::cos(k * M_PI / 3.), std::sin(k * M_PI / 3.)));
  for (int k = 0; k < 6; ++k)
    q.push_back(2. * Eigen::Vector2d(std::cos((k + 0.5) * M_PI / 3.), std::sin((k + 0.5) * M_PI / 3.)));
  std::vector<std::size_t> star;
  std::vector<double> edge;
  double farthest = 0.;
  ASSERT_TRUE(internal::delaunay_star(q, star, edge, farthest));
  std::sort(star.begin(), star.end());
  EXPECT_EQ(star, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_NEAR(farthest, 1. / std::sqrt(3.), 1e-12);  // (the circumradius of the hexagon's triangles)
  for (double e : edge) EXPECT_NEAR(e, 1. / std::sqrt(3.), 1e-12);
  std::vector<Eigen::Vector2d> side;
  for (int k = 0; k < 8; ++k) side.push_back(Eigen::Vector2d(1. + 0.1 * k, std::sin(k)));
  EXPECT_FALSE(internal::delaunay_star(side, star, edge, farthest));
}

// A reset for the averaging masks builds its grid at half the mean
// nearest-neighbour distance (averaging_grid_spacing_factor) instead of a
// quarter: on the 8570-point sphere (a refined level's density) its natural
// neighbours still hold >= 97% of the exact spherical Delaunay edges with
// <= 5% extra pairs (97.7% and 1.8% measured, against 98.6% and 1.1%), with a
// quarter of the band vertices (the thin band keeps its width in dx).
TEST(Fast_marching_oracle, AveragingGridFindsTheNaturalNeighbours) {
  const Point_vector<3> pts = regular_sphere_points<3>(8570, 7);
  Exact_sphere_oracle<3> exact;
  exact.reset(pts);
  Parallel_oracle<3> fine, coarse;
  fine.reset(pts);
  coarse.reset(pts, Centroid_use::averaging);
  EXPECT_NEAR(coarse.statistics().grid_spacing, 2. * fine.statistics().grid_spacing, 1e-12);
  for (const Parallel_oracle<3>* o : {&fine, &coarse}) {
    const std::array<double, 2> r = delaunay_recall(*o, exact, pts.size());
    const double recall = r[0], extra = r[1];
    std::cout << "sphere 8570, dx " << o->statistics().grid_spacing << ", " << o->statistics().band_vertices
              << " band vertices: Delaunay edges found " << recall * 100. << "%, extra pairs " << extra * 100.
              << "%\n";
    EXPECT_GE(recall, 0.97);
    EXPECT_LE(extra, 0.05);
  }
  EXPECT_LE(4 * coarse.statistics().band_vertices, fine.statistics().band_vertices + fine.statistics().band_vertices / 20);
}

// One pass of resolve_crossing_pairs() leaves no 4-clique: on the complete
// graph of 5 points (5 4-cliques sharing their edges) with tied contacts,
// and on the natural neighbours of the 2144 sphere.  (A 4-clique is met
// once per edge; with tied contacts its labellings can drop different
// diagonals: of the 10 edges here 1 stays.)
TEST(Fast_marching_oracle, CrossingPairsLeaveNoFourClique) {
  const auto four_cliques = [](const internal::Neighbor_graph& g) {
    std::size_t found = 0;
    const auto has = [&](std::size_t a, std::size_t b) {
      return std::binary_search(g.neighbors(a).begin(), g.neighbors(a).end(), b);
    };
    for (std::size_t p = 0; p < g.size(); ++p)
      for (std::size_t q : g.neighbors(p))
        for (std::size_t a : g.neighbors(q))
          for (std::size_t b : g.neighbors(a))
            if (p < q && q < a && a < b && has(p, a) && has(p, b) && has(q, b)) ++found;
    return found;
  };
  Point_vector<3> points;
  for (int i = 0; i < 5; ++i) points.push_back(Vector<3>(std::cos(i), std::sin(i), 0.1 * i));
  std::vector<std::array<std::size_t, 2>> all;
  for (std::size_t a = 0; a < 5; ++a)
    for (std::size_t b = a + 1; b < 5; ++b) all.push_back({a, b});
  internal::Neighbor_graph complete;
  complete.assign(5, all);
  ASSERT_EQ(four_cliques(complete), 5u);
  internal::resolve_crossing_pairs<3>(points, complete,
                                      [](std::size_t a, std::size_t b) { return 1 + (a * 7 + b * 3) % 5; });
  EXPECT_EQ(four_cliques(complete), 0u);

  const auto& o = oracle_2144();
  std::vector<std::array<std::size_t, 2>> pairs;
  for (std::size_t p = 0; p < o.number_of_points(); ++p)
    for (std::size_t q : o.natural_neighbors(p))
      if (q > p) pairs.push_back({p, q});
  internal::Neighbor_graph sphere;
  sphere.assign(o.number_of_points(), pairs);
  EXPECT_EQ(four_cliques(sphere), 0u);
}

// The averaging's reset of a refined set keeps the grid of the refinement's
// reset (its set is the refinement's points followed by the inserted ones,
// and that grid, 1.17 times as coarse as the averaging's own choice on the
// 2144 sphere, is within max_grid_coarsening of it): the same grid spacing,
// and of its band the vertices within the thin band of the refined set's own
// implicit surface (every one of them, and fewer than the kept band's);
// natural neighbours that find the exact spherical
// Delaunay edges of the refined set within 1% of a fresh oracle's own grid
// (share found and extra pairs); and an averaging step that lands within
// 0.12 mean spacings of the exact oracle's on average, at most 1.2 times as
// far as the fresh oracle's.  A set that does not extend the last one, or one
// whose own spacing is too far from the grid's, gets a grid of its own.
TEST(Fast_marching_oracle, AveragingResetKeepsTheRefinementsGrid) {
  const Point_vector<3>& p0 = sphere_2144();
  Fast_marching_oracle_parameters band_only;  // (the neighbours from the band: its grid is what is kept)
  band_only.chart_neighbors = 0;
  Parallel_oracle<3> o(band_only);
  o.reset(p0);
  const Fast_marching_statistics refinement = o.statistics();
  Point_vector<3> p1 = p0;
  ASSERT_TRUE(refine<CGAL::Parallel_tag>(p1, o, Natural_neighbour_masks<>(), [](double) { return true; }));
  ASSERT_GT(p1.size(), 4 * p0.size() - 100);
  o.reset(p1, Centroid_use::averaging);
  EXPECT_EQ(o.statistics().grid_spacing, refinement.grid_spacing);
  // (its thin band: the kept one's vertices near the refined set's own implicit surface)
  EXPECT_LE(o.statistics().band_vertices, refinement.band_vertices);
  EXPECT_GE(o.statistics().band_vertices, refinement.band_vertices * 8 / 10);
  {
    // the band itself: the kept vertices are those near the refined set's surface
    internal::Offset_band<3, CGAL::Parallel_tag> band{Fast_marching_oracle_parameters()};
    band.build(p0);
    const std::size_t before = band.grid().number_of_band_vertices();
    ASSERT_TRUE(band.extends_points(p1));
    band.estimate_surface(p1, true);
    ASSERT_TRUE(band.reuse_grid());
    EXPECT_EQ(band.grid().number_of_band_vertices(), o.statistics().band_vertices);
    EXPECT_LT(band.grid().number_of_band_vertices(), before);
    std::size_t beyond = 0;
    for (std::size_t v = 0; v < band.grid().number_of_slots(); ++v)
      if (band.grid().in_band(std::uint32_t(v)) &&
          !(band.surface_distance(band.grid().position(std::uint32_t(v))) <= band.surface_band_half_width()))
        ++beyond;
    std::cout << "kept band: " << band.grid().number_of_band_vertices() << " of " << before
              << " vertices, none beyond the refined set's thin band: " << beyond << "\n";
    EXPECT_EQ(beyond, 0u);
  }
  Parallel_oracle<3> fresh(band_only);
  fresh.reset(p1, Centroid_use::averaging);
  EXPECT_NEAR(fresh.statistics().grid_spacing, 0.5 * fresh.statistics().mean_nearest_neighbor_distance, 1e-15);
  EXPECT_GT(refinement.grid_spacing, 1.1 * fresh.statistics().grid_spacing);  // (so the two grids differ)

  // (the refined set, before its averaging, has many nearly cocircular
  // quadruples, whose Delaunay edges either grid can miss: its own finds 97.4%)
  Point_vector<3> on_sphere = p1;
  for (Vector<3>& x : on_sphere) x.normalize();
  Exact_sphere_oracle<3> exact;
  exact.reset(on_sphere);
  const std::array<double, 2> kept = delaunay_recall(o, exact, p1.size());
  const std::array<double, 2> own = delaunay_recall(fresh, exact, p1.size());
  std::cout << "refined sphere " << p1.size() << ", Delaunay edges found and extra pairs: the refinement's grid (dx "
            << o.statistics().grid_spacing << ") " << kept[0] * 100. << "%, " << kept[1] * 100.
            << "%; its own (dx " << fresh.statistics().grid_spacing << ") " << own[0] * 100. << "%, "
            << own[1] * 100. << "%\n";
  EXPECT_GE(kept[0], own[0] - 0.01);
  EXPECT_LE(kept[1], own[1] + 0.01);
  // the averaging step on either: as close to the exact oracle's
  const auto averaged = [&](const auto& oracle, const Point_vector<3>& from) {
    Point_vector<3> x = from;
    EXPECT_TRUE(average<CGAL::Parallel_tag>(x, oracle, Natural_neighbour_masks<>(), [](double) { return true; }));
    return x;
  };
  const Point_vector<3> a_kept = averaged(o, p1), a_own = averaged(fresh, p1), a_exact = averaged(exact, on_sphere);
  double mean_kept = 0., mean_own = 0., max_kept = 0., max_own = 0.;
  for (std::size_t i = 0; i < p1.size(); ++i) {
    const double k = (a_kept[i] - a_exact[i]).norm(), w = (a_own[i] - a_exact[i]).norm();
    mean_kept += k / double(p1.size());
    mean_own += w / double(p1.size());
    max_kept = std::max(max_kept, k);
    max_own = std::max(max_own, w);
  }
  const double s = o.statistics().mean_nearest_neighbor_distance;
  std::cout << "averaged, from the exact oracle's (in mean spacings " << s << "): the refinement's grid mean "
            << mean_kept / s << " max " << max_kept / s << "; its own mean " << mean_own / s << " max "
            << max_own / s << "\n";
  // (measured: mean 0.098 and 0.086 spacings, max 1.03 and 1.17)
  EXPECT_LE(mean_kept, 0.12 * s);
  EXPECT_LE(mean_kept, 1.2 * mean_own);
  EXPECT_LE(max_kept, 1.5 * max_own);

  // not an extension of the last set (its first point moved): a grid of its own
  Point_vector<3> moved = p1;
  moved[0] = (moved[0] + 1e-3 * moved[1]).normalized();
  o.reset(moved, Centroid_use::averaging);
  EXPECT_NEAR(o.statistics().grid_spacing, 0.5 * o.statistics().mean_nearest_neighbor_distance, 1e-15);
  // an extension whose own grid would be about twice as coarse as the last one's
  o.reset(p0);
  Point_vector<3> few = p0;
  for (std::size_t i = 0; i < 10; ++i) {
    const Vector<3> x = (p0[i] + p0[o.natural_neighbors(i).back()]).normalized();
    if (std::find(few.begin(), few.end(), x) == few.end()) few.push_back(x);
  }
  o.reset(few, Centroid_use::averaging);
  EXPECT_NEAR(o.statistics().grid_spacing, 0.5 * o.statistics().mean_nearest_neighbor_distance, 1e-15);
  EXPECT_GT(o.statistics().grid_spacing, 1.5 * refinement.grid_spacing);
}

// Two parallel sheets 0.19 apart, closer than a Euclidean 10-neighbourhood
// (the lattice's 10th neighbour is 0.2 away), farther than the band of
// radius 0.07: no natural neighbour across them.  (The bands' balls leave a
// gap of 0.05, two grid spacings, wherever the lattice falls; a radius of
// 0.09 leaves 0.01, under one spacing, and whether the bands' grids meet
// then depends on where the lattice cuts the gap.)
TEST(Fast_marching_oracle, IntrinsicSeparationOfParallelSheets) {
  Point_vector<3> pts = sheet(20, 0.1, 0.);
  const std::size_t half = pts.size();
  for (const auto& p : sheet(20, 0.1, 0.19)) pts.push_back(p);
  // the setting is meaningful: Euclidean 10-nearest neighbourhoods cross the gap
  internal::K_nearest_neighbors<3> knn;
  knn.compute(pts, 10);
  std::size_t crossing = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < 10; ++j)
      if ((i < half) != (knn.index[i * 10 + j] < half)) ++crossing;
  EXPECT_GT(crossing, pts.size() / 2);
  Fast_marching_oracle_parameters prm;
  prm.band_radius = 0.07;
  prm.expect_connected = false;
  Parallel_oracle<3> o(prm);
  o.reset(pts);
  std::size_t across = 0, pairs = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j : o.natural_neighbors(i)) {
      ++pairs;
      if ((i < half) != (j < half)) ++across;
    }
  EXPECT_EQ(across, 0u);
  EXPECT_GE(pairs, 2u * 2u * 2u * 20u * 19u);  // at least the lattice edges of both sheets, both ways
  // with expect_connected, the two sheets are refused, naming a radius
  Fast_marching_oracle_parameters one = prm;
  one.expect_connected = true;
  Parallel_oracle<3> o1(one);
  try {
    o1.reset(pts);
    ADD_FAILURE() << "two separate sheets accepted as one manifold";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("band radius of about"), std::string::npos) << e.what();
  }
}

// Two sheets 0.25 apart (2.5 spacings, as the fandisk's fin) with the
// default band, whose balls (radius 0.19) fill the gap.  Midway between
// them the weighted average of the points lies midway too, so the distance
// to the plane through it vanishes there and the band joined the sheets
// through the gap (400 pairs across, measured, for 400 points a sheet); the
// distance to the nearest point's tangent plane keeps the band off the
// middle: only the four corners, where the band wraps around the sheets'
// rim, have a neighbour across.  The projection of a point midway lands near
// a sheet (0.024 off, the pull of the other sheet's weights); Algorithm 3's
// start at a(x) stays midway (0.125 from both sheets, 0.144 or 1.44
// spacings from the nearest point) unless the reach check (1.2 spacings)
// projects it again, which lands it 0.024 off a sheet as well.
TEST(Fast_marching_oracle, ThinSlabWithTheDefaultBand) {
  const double gap = 0.25;
  Point_vector<3> pts = sheet(20, 0.1, 0.);
  const std::size_t half = pts.size();
  for (const auto& p : sheet(20, 0.1, gap)) pts.push_back(p);
  Fast_marching_oracle_parameters prm;
  prm.expect_connected = false;
  Parallel_oracle<3> o(prm);
  o.reset(pts);
  ASSERT_GT(o.statistics().band_radius, 0.5 * gap);  // the union of balls crosses the gap
  internal::Offset_band<3> band(prm);  // the oracle's first stage: its implicit surface
  band.estimate_surface(pts);
  EXPECT_GT(band.surface_distance(Vector<3>(0.95, 0.95, 0.5 * gap)), o.statistics().surface_band_half_width);
  auto on_rim = [](const Vector<3>& p) {
    return std::min({p.x(), p.y(), 1.9 - p.x(), 1.9 - p.y()}) < 0.05;
  };
  std::size_t across = 0, through = 0;
  for (std::size_t i = 0; i < half; ++i)
    for (std::size_t j : o.natural_neighbors(i))
      if (j >= half) {
        ++across;
        through += !on_rim(pts[i]) || !on_rim(pts[j]);
      }
  EXPECT_EQ(through, 0u);
  EXPECT_LE(across, 4u);
  for (const Vector<3>& x : {Vector<3>(0.95, 0.95, 0.12), Vector<3>(1.02, 0.97, 0.13), Vector<3>(0.5, 1.3, 0.125)}) {
    const Vector<3> g = o.projector().project(x);
    EXPECT_LT(std::min(std::abs(g.z()), std::abs(g.z() - gap)), 0.03) << g.transpose();
  }
  Alexa_adamson_parameters a3;
  a3.start_at_nearest_point = false;
  a3.reach = 0.;
  Alexa_adamson_projector<3> algorithm3(a3);
  algorithm3.reset(pts);
  EXPECT_NEAR(algorithm3.project(Vector<3>(0.95, 0.95, 0.125)).z(), 0.125, 0.01);
  a3.reach = Alexa_adamson_parameters().reach;
  Alexa_adamson_projector<3> checked(a3);
  checked.reset(pts);
  const Vector<3> g = checked.project(Vector<3>(0.95, 0.95, 0.125));
  std::cout << "thin slab: Algorithm 3's start with the reach check lands at z = " << g.z() << "\n";
  EXPECT_LT(std::min(std::abs(g.z()), std::abs(g.z() - gap)), 0.03) << g.transpose();
}

// Close sheets: two spheres of 2144 points, of radii 1 and 1.15 (the gap,
// about two spacings, is within twice the band radius, 0.165), and two
// parallel lattices three spacings apart (two spacings apart, the thin band
// joins their rims, 48 pairs across, and the two are taken for one surface:
// not handled).  The thin band separates them (no
// natural neighbour crosses), each part is sampled on its own and faces the
// other across the gap: the reset refuses them as one surface with
// Separate_surfaces, which labels each point's surface exactly, instead of
// joining them by a thicker band.  Two coplanar lattices 7 apart (a gap
// along one surface) are still rebuilt thicker (ThinBandThatBreaksIsRebuiltThicker).
TEST(Fast_marching_oracle, CloseSheetsAreSeparateSurfaces) {
  auto check = [](const Point_vector<3>& pts, std::size_t first, const char* what) {
    Parallel_oracle<3> o;
    try {
      o.reset(pts);
      ADD_FAILURE() << what << ": accepted as one surface";
    } catch (const Separate_surfaces& e) {
      std::cout << what << ": " << e.what() << "\n";
      ASSERT_EQ(e.part().size(), pts.size());
      EXPECT_EQ(e.number_of_surfaces(), 2u);
      for (std::size_t i = 0; i < pts.size(); ++i) ASSERT_EQ(e.part()[i], i < first ? 0u : 1u) << what << ", point " << i;
    }
  };
  Point_vector<3> nested = regular_sphere_points<3>(2144, 2);
  for (const auto& p : regular_sphere_points<3>(2144, 3)) nested.push_back(1.15 * p);
  check(nested, 2144, "nested spheres 0.15 apart");
  Point_vector<3> planes = sheet(30, 0.1, 0.);
  for (const auto& p : sheet(30, 0.1, 0.3)) planes.push_back(p + Vector<3>(0.05, 0.05, 0.));
  check(planes, 900, "parallel lattices 0.3 apart");
}

namespace {
// the distances from the centroids of natural neighbourhoods of the 2144
// sphere (a point's, and the joint one of a pair, with non-uniform
// weights) to the exact weighted Karcher mean of the same points: max, mean
template <class Oracle>
std::array<double, 2> centroid_errors(const Oracle& o) {
  const Point_vector<3>& pts = sphere_2144();
  Exact_sphere_oracle<3> exact;
  exact.reset(pts);
  double worst = 0., mean = 0.;
  int count = 0;
  for (std::size_t p = 0; p < pts.size(); p += 13) {
    const auto& np = o.natural_neighbors(p);
    const std::size_t q = np[p % np.size()];
    const auto& nq = o.natural_neighbors(q);
    std::vector<std::size_t> joint;
    std::set_union(np.begin(), np.end(), nq.begin(), nq.end(), std::back_inserter(joint));
    std::vector<std::size_t> with_p = np;  // the averaging mask {p} with N_p
    with_p.insert(with_p.begin(), p);
    const std::vector<std::size_t>* sets[] = {&np, &with_p, &joint};
    for (const std::vector<std::size_t>* set : sets) {
      std::vector<double> w(set->size());
      double sum = 0.;
      for (std::size_t k = 0; k < w.size(); ++k) sum += w[k] = 1. + 0.5 * double(k % 3);  // non-uniform
      for (double& x : w) x /= sum;
      const double e = (o.weighted_centroid(*set, w) - exact.weighted_centroid(*set, w)).norm();
      worst = std::max(worst, e);
      mean += e;
      ++count;
    }
  }
  return {worst, mean / count};
}
}  // namespace

// The centroids of the default oracle (on the local chart) of natural
// neighbourhoods (averaging and refinement masks) are within 2e-4 (max) and
// 5e-5 (mean) of the exact weighted Karcher mean on the 2144-point sphere,
// every one on the chart (the sphere's neighbourhoods bend by about 0.08).
TEST(Fast_marching_oracle, CentroidsMatchTheKarcherMean) {
  const auto& o = oracle_2144();
  const std::size_t before = o.statistics().chart_centroids;
  const std::array<double, 2> e = centroid_errors(o);
  std::cout << "chart centroids on sphere 2144: max distance to the Karcher mean " << e[0] << " (mean " << e[1]
            << "); " << o.statistics().chart_centroids - before << " on the chart, "
            << o.statistics().chart_fallbacks << " by the descent\n";
  EXPECT_LE(e[0], 2e-4);
  EXPECT_LE(e[1], 5e-5);
  EXPECT_GT(o.statistics().chart_centroids, before + 400);
  EXPECT_EQ(o.statistics().chart_fallbacks, 0u);
}

// The paper's descent on the local distance maps (the chart's fallback)
// comes within 2.5e-3 (max) and 1e-3 (mean) of the exact Karcher mean with
// the default grid (dx = 0.0166): the maps err by 1-2% (up to 8%) at the
// 3-6 dx of a neighbourhood, which moves the descent's minimiser by a few
// 1e-3 (the mean spacing is 0.075).
TEST(Fast_marching_oracle, DescentCentroidsMatchTheKarcherMean) {
  const auto& o = descent_oracle_2144();
  const std::array<double, 2> e = centroid_errors(o);
  std::cout << "descent centroids on sphere 2144: max distance to the Karcher mean " << e[0] << " (mean " << e[1]
            << "); descent failures " << o.statistics().descent_failures << "\n";
  EXPECT_LE(e[0], 2.5e-3);
  EXPECT_LE(e[1], 1e-3);
  EXPECT_EQ(o.statistics().chart_centroids, 0u);
}

// On a torus (curvatures of both signs, up to 1/r = 2.9), the chart
// centroids of every point's averaging masks agree with the descent on the
// distance maps (an independent path: fast marching in the band) within the
// descent's own error on the sphere (2.5e-3 max, 1e-3 mean), and every
// mask is on the chart.
TEST(Fast_marching_oracle, ChartAndDescentCentroidsAgreeOnATorus) {
  const Point_vector<3> pts = torus_points(3000, 1., 0.35);
  Parallel_oracle<3> chart;
  Descent_oracle<3> descent;
  chart.reset(pts);
  descent.reset(pts);
  double worst = 0., mean = 0.;
  std::size_t count = 0;
  for (std::size_t p = 0; p < pts.size(); p += 3) {
    ASSERT_EQ(chart.natural_neighbors(p), descent.natural_neighbors(p));
    std::vector<std::size_t> mask = chart.natural_neighbors(p);
    mask.insert(mask.begin(), p);
    std::vector<double> w(mask.size(), 0.4 / double(mask.size() - 1));
    w[0] = 0.6;
    const double e = (chart.weighted_centroid(mask, w) - descent.weighted_centroid(mask, w)).norm();
    worst = std::max(worst, e);
    mean += e;
    ++count;
  }
  mean /= double(count);
  std::cout << "torus, " << count << " masks: chart against descent centroids max " << worst << ", mean " << mean
            << " (dx " << chart.statistics().grid_spacing << "); " << chart.statistics().chart_fallbacks
            << " chart fallbacks\n";
  EXPECT_LE(worst, 2.5e-3);
  EXPECT_LE(mean, 1e-3);
  EXPECT_EQ(chart.statistics().chart_centroids, count);
  EXPECT_EQ(chart.statistics().chart_fallbacks, 0u);
}

// Across a sharp crease (two square lattices meeting at a right angle) the
// mask of a point on the crease bends far away from any tangent space: the
// chart is not trusted, and the centroid is the descent's on the maps, bit
// for bit.  A mask on one face, away from the crease, stays on the chart,
// on the plane, and agrees with the descent.
TEST(Fast_marching_oracle, ChartFallsBackToTheDescentAcrossACrease) {
  Point_vector<3> pts;
  const double s = 0.05;
  for (int i = -14; i <= 0; ++i)
    for (int j = 0; j < 20; ++j) pts.push_back(Vector<3>(s * i, s * j, 0.));
  for (int k = 1; k <= 14; ++k)
    for (int j = 0; j < 20; ++j) pts.push_back(Vector<3>(0., s * j, s * k));
  Parallel_oracle<3> chart;
  Descent_oracle<3> descent;
  chart.reset(pts);
  descent.reset(pts);
  const std::size_t on_crease = 14 * 20 + 10, on_face = 4 * 20 + 10;  // (0, 0.5, 0) and (-0.5, 0.5, 0)
  std::vector<std::size_t> mask = chart.natural_neighbors(on_crease);
  mask.insert(mask.begin(), on_crease);
  std::size_t up = 0;
  for (std::size_t k : mask) up += pts[k].z() > 1e-9;
  ASSERT_GT(up, 0u);  // the mask has points on both faces
  const std::vector<double> w(mask.size(), 1. / double(mask.size()));
  const Vector<3> a = chart.weighted_centroid(mask, w), b = descent.weighted_centroid(mask, w);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * 3), 0) << a.transpose() << " / " << b.transpose();
  EXPECT_EQ(chart.statistics().chart_fallbacks, 1u);
  EXPECT_EQ(chart.statistics().chart_centroids, 0u);
  std::vector<std::size_t> flat = chart.natural_neighbors(on_face);
  flat.insert(flat.begin(), on_face);
  std::vector<double> u(flat.size(), 0.4 / double(flat.size() - 1));
  u[0] = 0.6;
  const Vector<3> c = chart.weighted_centroid(flat, u), d = descent.weighted_centroid(flat, u);
  std::cout << "crease: centroid of the crease mask " << a.transpose() << "; on a face, chart " << c.transpose()
            << ", descent " << d.transpose() << "\n";
  EXPECT_EQ(chart.statistics().chart_centroids, 1u);
  EXPECT_LT((c - d).norm(), 2e-3);
  EXPECT_LT(std::abs(c.z()), 1e-9);
  // the weighted centroid of a planar mask is its weighted Euclidean centroid
  Vector<3> e = Vector<3>::Zero();
  for (std::size_t k = 0; k < flat.size(); ++k) e += u[k] * pts[flat[k]];
  EXPECT_LT((c - e).norm(), 1e-9);
}

// reset(points, Centroid_use::averaging) keeps the natural neighbours and
// computes shorter local maps, which still reach every averaging centroid:
// the averaging centroids (the paper's N_p, and {p} ∪ N_p with 0.6 on p) are
// exactly those of the full maps (a shorter map has the same values where it
// reaches), no descent step leaves a map and no map is extended.  The
// refinement centroids, which these maps are not meant for, do leave them
// (the maps are indeed shorter): the maps they leave are extended, and they
// too come out exactly as with the full maps.
TEST(Fast_marching_oracle, AveragingMapsReachTheAveragingCentroids) {
  const Point_vector<3>& pts = sphere_2144();
  const auto& full = descent_oracle_2144();
  Fast_marching_oracle_parameters same_grid;  // (the grid of a reset for any centroid)
  same_grid.averaging_grid_spacing_factor = 0.;
  same_grid.chart_neighbors = 0;  // (the neighbours from the band, as descent_oracle_2144()'s)
  Descent_oracle<3> avg(same_grid);
  avg.reset(pts, Centroid_use::averaging);
  std::cout << "local map vertices: " << full.statistics().local_map_vertices << " for any centroid, "
            << avg.statistics().local_map_vertices << " for the averaging\n";
  EXPECT_LT(double(avg.statistics().local_map_vertices), 0.8 * double(full.statistics().local_map_vertices));
  double worst = 0.;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    ASSERT_EQ(avg.natural_neighbors(p), full.natural_neighbors(p));
    std::vector<std::size_t> one_ring = full.natural_neighbors(p);
    std::vector<double> uniform(one_ring.size(), 1. / double(one_ring.size()));
    worst = std::max(worst, (avg.weighted_centroid(one_ring, uniform) - full.weighted_centroid(one_ring, uniform)).norm());
    std::vector<double> w(1, 0.6);
    for (std::size_t k = 0; k < one_ring.size(); ++k) w.push_back(0.4 / double(one_ring.size()));
    one_ring.insert(one_ring.begin(), p);
    worst = std::max(worst, (avg.weighted_centroid(one_ring, w) - full.weighted_centroid(one_ring, w)).norm());
  }
  const std::size_t misses = avg.statistics().map_misses, failures = avg.statistics().descent_failures,
                    extensions = avg.statistics().map_extensions;
  std::cout << "averaging centroids, shorter maps against full maps: max difference " << worst << " (dx "
            << full.statistics().grid_spacing << "), map misses " << misses << ", extensions " << extensions << "\n";
  EXPECT_EQ(worst, 0.);
  EXPECT_EQ(misses, 0u);
  EXPECT_EQ(failures, 0u);
  EXPECT_EQ(extensions, 0u);
  double worst_refinement = 0.;
  for (std::size_t p = 0; p < pts.size(); ++p)
    for (std::size_t q : full.natural_neighbors(p)) {
      if (q < p) continue;
      std::vector<std::size_t> joint;
      std::set_union(full.natural_neighbors(p).begin(), full.natural_neighbors(p).end(),
                     full.natural_neighbors(q).begin(), full.natural_neighbors(q).end(), std::back_inserter(joint));
      const std::vector<double> w(joint.size(), 1. / double(joint.size()));
      worst_refinement =
          std::max(worst_refinement, (avg.weighted_centroid(joint, w) - full.weighted_centroid(joint, w)).norm());
    }
  // (the counters add up since the reset)
  const std::size_t extended = avg.statistics().map_extensions - extensions;
  std::cout << "refinement centroids on the averaging maps: " << extended
            << " maps extended, max difference to the full maps' " << worst_refinement << ", map misses "
            << avg.statistics().map_misses - misses << ", descent failures "
            << avg.statistics().descent_failures - failures << "\n";
  EXPECT_GT(extended, 0u);
  EXPECT_EQ(worst_refinement, 0.);
  EXPECT_EQ(avg.statistics().map_misses, misses);
  EXPECT_EQ(avg.statistics().descent_failures, failures);
  // the geodesic distances (for weights that need them) too: to the
  // neighbours, which the shortened maps reach, and across the 2-ring, which
  // they need not (extended maps, or the path through a common neighbour)
  const std::size_t before = avg.statistics().map_extensions;
  std::size_t pairs = 0, differ = 0;
  for (std::size_t p = 0; p < pts.size(); p += 7) {
    std::set<std::size_t> ring;  // the 1- and 2-ring of p, each point once
    for (std::size_t q : full.natural_neighbors(p)) {
      ring.insert(q);
      for (std::size_t r : full.natural_neighbors(q))
        if (r != p) ring.insert(r);
    }
    for (std::size_t x : ring) {
      ++pairs;
      if (avg.geodesic_distance(p, x) != full.geodesic_distance(p, x)) ++differ;
    }
  }
  std::cout << "geodesic distances on the averaging maps: " << pairs << " pairs (1- and 2-ring), " << differ
            << " differ from the full maps', " << avg.statistics().map_extensions - before << " maps extended\n";
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(avg.statistics().map_extensions, before);
}

// A mask whose Euclidean centroid lies beyond the projector's reach (points
// on opposite sides of the sphere: their centroid is its centre) gives a
// point on the sphere, started from the mask point nearest to that centroid,
// in both oracles; each such start is counted.
TEST(Fast_marching_oracle, CentroidOfAMaskAroundAThinPart) {
  const Point_vector<3>& pts = sphere_2144();
  Parallel_oracle<3> o;
  o.reset(pts);
  // p, its antipode q, and a neighbour of each
  std::size_t q = 1;
  for (std::size_t j = 0; j < pts.size(); ++j)
    if (pts[j].dot(pts[0]) < pts[q].dot(pts[0])) q = j;
  ASSERT_LT(pts[q].dot(pts[0]), -0.99);
  const std::vector<std::size_t> mask = {0, o.natural_neighbors(0).front(), q, o.natural_neighbors(q).front()};
  const std::vector<double> w = {0.35, 0.2, 0.25, 0.2};  // (p's side weighs 0.55)
  Vector<3> e = Vector<3>::Zero();
  for (std::size_t k = 0; k < mask.size(); ++k) e += w[k] * pts[mask[k]];
  ASSERT_LT(e.norm(), 0.2);  // far inside: beyond the projector's reach
  EXPECT_THROW(o.projector().project(e), std::runtime_error);
  EXPECT_EQ(o.statistics().far_starts, 0u);
  const Vector<3> g = o.weighted_centroid(mask, w);
  EXPECT_EQ(o.statistics().far_starts, 1u);
  EXPECT_NEAR(g.norm(), 1., 2e-3);
  // the nearest mask point to e is on p's side (weights 0.55 against 0.45): g stays on that side
  EXPECT_GT(g.dot(pts[0]), 0.9);
  Extrinsic_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> x;
  x.reset(pts);
  const Vector<3> gx = x.weighted_centroid(mask, w);
  EXPECT_NEAR(gx.norm(), 1., 2e-3);
  EXPECT_GT(gx.dot(pts[0]), 0.9);
  o.reset(pts);
  EXPECT_EQ(o.statistics().far_starts, 0u);
}

// The projector's noise estimate: 0 (the default bandwidth, 1.5 s) on clean
// spheres and a torus; on the 2144-point sphere with
// Gaussian radial noise of deviation sigma (0.007, 0.022), between 0.4 and
// 0.8 sigma, and the bandwidth 3 s; a refinement of the noisy points (its
// first points) keeps the estimate, the set alone would not look noisy.
TEST(Alexa_adamson_projector, NoiseEstimateChoosesTheBandwidth) {
  auto factor = [](const Alexa_adamson_projector<3>& p) { return p.bandwidth() / p.spacing(); };
  for (const Point_vector<3>& clean : {sphere_2144(), regular_sphere_points<3>(300, 4), torus_points(3000, 1., 0.35)}) {
    Alexa_adamson_projector<3> p;
    p.reset(clean);
    EXPECT_EQ(p.noise_level(), 0.);
    EXPECT_NEAR(factor(p), 1.5, 1e-12);
  }
  for (double sigma : {0.007, 0.022}) {
    internal::Portable_normal normal(77);
    Point_vector<3> noisy = sphere_2144();
    for (auto& q : noisy) q *= 1. + sigma * normal();
    Alexa_adamson_projector<3> p;
    p.reset(noisy);
    std::cout << "noise " << sigma << ": estimate " << p.noise_level() << ", bandwidth " << factor(p) << " s\n";
    EXPECT_GT(p.noise_level(), 0.4 * sigma);
    EXPECT_LT(p.noise_level(), 0.8 * sigma);
    EXPECT_NEAR(factor(p), 3., 1e-12);
    // a refinement: the noisy points, then as many points on the sphere
    Point_vector<3> refined = noisy;
    for (const auto& q : regular_sphere_points<3>(noisy.size(), 9)) refined.push_back(q);
    const double estimate = p.noise_level();
    p.reset(refined);
    EXPECT_EQ(p.noise_level(), estimate);
    EXPECT_NEAR(factor(p), 3., 1e-12);
  }
  // no bandwidth growth when noisy_bandwidth_factor is not above bandwidth_factor
  Alexa_adamson_parameters fixed;
  fixed.noisy_bandwidth_factor = fixed.bandwidth_factor;
  internal::Portable_normal normal(78);
  Point_vector<3> noisy = sphere_2144();
  for (auto& q : noisy) q *= 1. + 0.011 * normal();
  Alexa_adamson_projector<3> p(fixed);
  p.reset(noisy);
  EXPECT_NEAR(factor(p), 1.5, 1e-12);
}

// The Alexa-Adamson projection of points near the sphere lands within 1e-3 of it.
// A Euclidean centroid the projector reaches is projected; the fallback
// start of a far centroid skips stray points (beyond the projector's
// support): it projects the nearest point that projects, and returns the
// nearest point itself when none does; each fallback is counted.
TEST(Alexa_adamson_projector, ProjectOrNearestOfAMask) {
  Point_vector<3> pts = sphere_2144();
  Alexa_adamson_projector<3> proj;
  proj.reset(pts);
  const Vector<3> stray = 1.6 * pts[0], stray2 = 1.7 * pts[5];
  pts.push_back(stray);   // index 2144: not in the projector's cloud
  pts.push_back(stray2);  // index 2145
  EXPECT_THROW(proj.project(stray), std::runtime_error);
  std::size_t far = 0;
  const Vector<3> near = internal::project_or_nearest_of(proj, pts, {0, 1000}, Vector<3>(0.98 * pts[0]), &far);
  EXPECT_EQ(far, 0u);
  EXPECT_NEAR(near.norm(), 1., 1e-3);
  EXPECT_LT((near - pts[0]).norm(), 0.02);
  const Vector<3> e = 1.55 * pts[0];  // nearest to the stray point
  ASSERT_THROW(proj.project(e), std::runtime_error);
  const Vector<3> g = internal::project_or_nearest_of(proj, pts, {2144, 0, 1000}, e, &far);
  EXPECT_EQ(far, 1u);
  EXPECT_NEAR(g.norm(), 1., 1e-3);
  EXPECT_LT((g - pts[0]).norm(), 0.02);  // the projection of point 0, the next nearest
  const Vector<3> s = internal::project_or_nearest_of(proj, pts, {2145, 2144}, e, &far);
  EXPECT_EQ(far, 2u);
  EXPECT_EQ(s, stray);  // none projects: the nearest itself
  EXPECT_THROW(internal::project_or_nearest_of(proj, pts, {}, e), std::runtime_error);
}

// A connected cloud whose thin band breaks: two 8 x 8 lattices of spacing 1
// in one plane, 7 apart, with balls of radius 4 that join them.  The
// implicit surface (Gaussian width 1) is undefined in the middle of the gap,
// so the thin band splits the Voronoi graph into the two lattices; with
// expect_connected the band is built again twice as thick, twice, then as
// the whole union of balls, which connects them, with one warning each.
TEST(Fast_marching_oracle, ThinBandThatBreaksIsRebuiltThicker) {
  Point_vector<3> pts = sheet(8, 1., 0.);
  const std::size_t half = pts.size();
  for (const auto& p : sheet(8, 1., 0.)) pts.push_back(p + Vector<3>(14., 0., 0.));
  Fast_marching_oracle_parameters prm;
  prm.point_radii.assign(pts.size(), 4.);
  prm.grid_spacing = 0.35;
  prm.expect_connected = false;
  Parallel_oracle<3> apart(prm);
  apart.reset(pts);
  auto across = [&](const Parallel_oracle<3>& o) {
    std::size_t c = 0;
    for (std::size_t i = 0; i < half; ++i)
      for (std::size_t j : o.natural_neighbors(i)) c += j >= half;
    return c;
  };
  auto rebuilt = [](const Parallel_oracle<3>& o) {
    std::vector<std::string> w;
    for (const auto& s : o.warnings())
      if (s.find("the band is built again") != std::string::npos) w.push_back(s);
    return w;
  };
  EXPECT_EQ(across(apart), 0u);  // the thin band keeps the two lattices apart
  EXPECT_TRUE(rebuilt(apart).empty());
  EXPECT_GT(apart.statistics().surface_band_half_width, 0.);

  prm.expect_connected = true;
  Parallel_oracle<3> joined(prm);
  joined.reset(pts);
  const std::vector<std::string> w = rebuilt(joined);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("into 2 parts"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("dx thick"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("dx thick"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("whole union of balls"), std::string::npos) << w[2];
  EXPECT_EQ(joined.statistics().surface_band_half_width, 0.);
  // the facing columns of the two lattices are neighbours across the gap
  EXPECT_GE(across(joined), 8u);
  // the next reset starts again from the thin band of the parameters
  joined.reset(pts);
  EXPECT_EQ(rebuilt(joined), w);
}

TEST(Alexa_adamson_projector, ProjectsOntoTheSphere) {
  const Point_vector<3>& pts = sphere_2144();
  Alexa_adamson_projector<3> proj;
  proj.reset(pts);
  const Point_vector<3> dirs = random_sphere_points<3>(500, 11);
  double worst = 0., worst_angle = 0.;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Vector<3> x = dirs[i] * (1. + 0.03 * (double(i % 7) / 3. - 1.));  // within 0.03 of the sphere
    const Vector<3> y = proj.project(x);
    worst = std::max(worst, std::abs(y.norm() - 1.));
    worst_angle = std::max(worst_angle, (y / y.norm() - dirs[i]).norm());  // almost orthogonal
  }
  std::cout << "Alexa-Adamson on sphere 2144 (h " << proj.bandwidth() << "): max distance to the sphere " << worst
            << ", max tangential drift " << worst_angle << "\n";
  EXPECT_LE(worst, 1e-3);
  EXPECT_LE(worst_angle, 1e-2);
}

// The same surface in R^3 and, with a fourth coordinate 0, in R^4: the
// quadric fit of a surface in R^3 has its own code with the sizes fixed at
// compile time (6 monomials, 1 normal coordinate); in R^4 (2 normal
// coordinates, one of them 0 at every point) the general one runs.  The
// projections must agree to rounding: they differ by the frames' eigenvectors
// only, which the fit does not depend on.
TEST(Alexa_adamson_projector, SurfaceInR3AndInR4ProjectAlike) {
  const Point_vector<3>& pts = sphere_2144();
  Point_vector<4> pts4;
  for (const auto& p : pts) pts4.push_back(Vector<4>(p[0], p[1], p[2], 0.));
  Alexa_adamson_projector<3> proj;
  Alexa_adamson_projector<4> proj4;
  proj.reset(pts);
  proj4.reset(pts4);
  EXPECT_EQ(proj.bandwidth(), proj4.bandwidth());
  const Point_vector<3> dirs = random_sphere_points<3>(300, 17);
  double worst = 0., worst_fourth = 0., moved = 0.;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Vector<3> x = dirs[i] * (1. + 0.03 * (double(i % 7) / 3. - 1.));
    const Vector<3> y = proj.project(x);
    const Vector<4> y4 = proj4.project(Vector<4>(x[0], x[1], x[2], 0.));
    worst = std::max(worst, (y4.head<3>() - y).norm());
    worst_fourth = std::max(worst_fourth, std::abs(y4[3]));
    moved = std::max(moved, (y - x).norm());
  }
  std::cout << "sphere 2144 in R^3 and in R^4: projections apart by at most " << worst << " (moved up to " << moved
            << "), fourth coordinate up to " << worst_fourth << "\n";
  EXPECT_GT(moved, 0.02);  // the points did move onto the surface
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(worst_fourth, 1e-12);
}

// A thin tube (radius R = 2 spacings, 12 points around, h = 0.72 R), and
// points outside it at D = 0.5 R, R and 1.5 R from its surface.  With the
// nearest-point step (`Projection_step::nearest_point_on_quadric`, without the reach check)
// each lands on the tube (within 0.05 R) at the foot of its normal (within
// 0.05 rad).  The default step, to the quadric's point above x's tangent
// coordinates, moves the iterate by a factor -D/R: without the reach check
// it does not contract at D = R (a point measured 0.91 R off the tube) and
// beyond R it diverges out of the cloud's support, which this test checks
// as well.  With the defaults, the reach check sees those ends far from
// every point and projects again (first with the nearest-point step): all
// land within 0.05 R, the drift along the tube up to 0.20 rad measured at
// D = R (iterations that oscillated onto the tube, within reach).
TEST(Alexa_adamson_projector, ProjectsOntoAThinTubeFromFarOutside) {
  const double R = 2.;
  Point_vector<3> pts;
  for (int ring = -12; ring <= 12; ++ring)
    for (int k = 0; k < 12; ++k) {
      const double t = 2. * M_PI * (k + 0.5 * (ring & 1)) / 12.;
      pts.push_back(Vector<3>(R * std::cos(t), 0.8 * ring, R * std::sin(t)));
    }
  enum Setting { nearest_step, default_step, defaults };
  for (Setting setting : {nearest_step, default_step, defaults}) {
    Alexa_adamson_parameters prm;
    prm.step = setting == nearest_step ? Projection_step::nearest_point_on_quadric : Projection_step::quadric;
    if (setting != defaults) prm.reach = 0.;
    Alexa_adamson_projector<3> proj(prm);
    proj.reset(pts);
    for (double D : {0.5, 1., 1.5}) {
      double worst = 0., worst_angle = 0.;
      for (double y = 0.; y < 1.6; y += 0.2)
        for (double phi = 0.; phi < 2. * M_PI; phi += 0.2) {
          const Vector<3> x((R + D * R) * std::cos(phi), y, (R + D * R) * std::sin(phi));
          Vector<3> g;
          try {
            g = proj.project(x);
          } catch (const std::runtime_error&) {
            worst = std::numeric_limits<double>::infinity();
            continue;
          }
          worst = std::max(worst, std::abs(std::hypot(g.x(), g.z()) - R) / R);
          double da = std::abs(std::atan2(g.z(), g.x()) - std::atan2(std::sin(phi), std::cos(phi)));
          worst_angle = std::max(worst_angle, std::min(da, 2. * M_PI - da));
        }
      const char* name[] = {"nearest-point step", "default step without reach check", "defaults"};
      std::cout << "tube, h/R " << proj.bandwidth() / R << ", " << name[setting] << ", D/R " << D
                << ": worst |r - R|/R " << worst << ", worst angle " << worst_angle << "\n";
      if (setting == nearest_step) {
        EXPECT_LE(worst, 0.05) << "D/R " << D;
        EXPECT_LE(worst_angle, 0.05) << "D/R " << D;
      } else if (setting == default_step) {
        if (D >= 1.) EXPECT_GT(worst, 0.5) << "D/R " << D;
      } else {
        EXPECT_LE(worst, 0.05) << "D/R " << D;
        EXPECT_LE(worst_angle, 0.3) << "D/R " << D;
      }
    }
  }
}

TEST(Fast_marching_oracle, BadInput) {
  const Point_vector<3>& pts = sphere_2144();
  {  // a band too thin to connect the points names a radius
    Fast_marching_oracle_parameters prm;
    prm.band_radius = 0.01;
    Fast_marching_oracle<3> o(prm);
    try {
      o.reset(pts);
      ADD_FAILURE() << "a band of radius 0.01 accepted";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("band radius of about"), std::string::npos) << msg;
    }
  }
  {  // a too-fine grid is refused before allocating, with the estimate
    Fast_marching_oracle_parameters prm;
    prm.grid_spacing = 1e-4;
    Fast_marching_oracle<3> o(prm);
    try {
      o.reset(pts);
      ADD_FAILURE() << "a grid of spacing 1e-4 accepted";
    } catch (const std::length_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("GiB, more than the budget"), std::string::npos) << msg;
    }
  }
  Fast_marching_oracle<3> o;
  Point_vector<3> few(pts.begin(), pts.begin() + 3);
  EXPECT_THROW(o.reset(few), std::invalid_argument);
  Point_vector<3> nan(pts.begin(), pts.begin() + 100);
  nan[17][1] = std::nan("");
  EXPECT_THROW(o.reset(nan), std::invalid_argument);
  Point_vector<3> dup(pts.begin(), pts.begin() + 100);
  dup[50] = dup[3];
  try {
    o.reset(dup);
    ADD_FAILURE() << "duplicates accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points 3 and 50"), std::string::npos) << e.what();
  }
}

// A large band's Voronoi diagram is marched by regions (cubes of blocks
// with a halo, on the threads): on 20000 points of the sphere and of a
// torus, the same contacts (pairs and their counts) as one march over the
// whole band, on one thread or on TBB's; the regions' cores cover every
// block once.
TEST(Fast_marching_oracle, VoronoiByRegionsIsTheWholeMarch) {
  for (int shape = 0; shape < 2; ++shape) {
    const Point_vector<3> pts =
        shape == 0 ? random_sphere_points<3>(20000, 17) : torus_points(20000, 1., 0.4);
    Fast_marching_oracle_parameters prm;
    internal::Offset_band<3, CGAL::Parallel_tag> band(prm);
    band.build(pts);
    const double sr = prm.source_radius * band.dx();
    const internal::Voronoi_regions<3> regions =
        internal::make_voronoi_regions<3>(band.grid(), pts, band.radius(), sr);
    ASSERT_GE(regions.size(), 2u) << "shape " << shape;
    std::vector<int> covered(band.grid().number_of_blocks(), 0);
    for (const auto& core : regions.core)
      for (std::uint32_t b : core) ++covered[b];
    EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), std::ptrdiff_t(covered.size()));
    internal::Fast_marching<3> whole(band.grid(), true);
    whole.run(pts, sr);
    const auto expected = internal::label_contacts<3, CGAL::Parallel_tag>(whole);
    const auto sequential =
        internal::voronoi_contacts_by_regions<3, CGAL::Sequential_tag>(band.grid(), pts, sr, regions);
    const auto parallel = internal::voronoi_contacts_by_regions<3, CGAL::Parallel_tag>(band.grid(), pts, sr, regions);
    std::cout << (shape == 0 ? "sphere" : "torus") << ": " << regions.size() << " regions of side "
              << regions.side << " blocks, halo " << regions.halo << ", " << expected.size() << " contacts\n";
    EXPECT_EQ(sequential, expected);
    EXPECT_EQ(parallel, expected);
  }
}

// The band's cost per point grows as (spacing / dx)^m: a grid of a tenth
// of the spacing for 400 random points of S^3 in R^4 (27000 band vertices
// per point) is refused at once by a limit of 20000 per point, naming both
// remedies, where the default grid (about 1600) passes.
// A cloud that does not resolve its surface (the rim of the ellipsoid of
// axes (1, 1, 0.1), whose radius of curvature 0.01 is below the spacing
// 0.04) and the sphere with the paper's noise H get a warning, the sphere
// it comes from none.
TEST(Fast_marching_oracle, RefusesCostlyBandsAndWarnsOfUnresolvedParts) {
  const Point_vector<4> s3 = random_sphere_points<4>(400, 3);
  Fast_marching_oracle_parameters prm;
  prm.manifold_dimension = 3;
  prm.max_band_vertices_per_point = 20000.;  // (the default, 1e5, lets a 4-manifold in R^5 through)
  {
    Fast_marching_oracle<4> o(prm);
    o.reset(s3);
    EXPECT_GT(o.statistics().band_vertices, 0u);
  }
  prm.grid_spacing_factor = 0.1;
  {
    Fast_marching_oracle<4> o(prm);
    const auto t = std::chrono::steady_clock::now();
    try {
      o.reset(s3);
      ADD_FAILURE() << "a band of " << o.statistics().band_vertices << " vertices for 400 points accepted";
    } catch (const std::length_error& e) {
      const std::string msg = e.what();
      std::cout << "refused in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count()
                << " s: " << msg.substr(0, 200) << "\n";
      EXPECT_NE(msg.find("max_band_vertices_per_point"), std::string::npos) << msg;
      EXPECT_NE(msg.find("grid_spacing_factor 0.1"), std::string::npos) << msg;
    }
  }
  auto warns = [](const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings)
      if (w.find("common tangent") != std::string::npos && w.find("not reliable") != std::string::npos) return true;
    return false;
  };
  Point_vector<3> ellipsoid = sphere_2144();
  for (auto& p : ellipsoid) p[2] *= 0.1;
  {
    Fast_marching_oracle<3> o;
    o.reset(ellipsoid);
    EXPECT_TRUE(warns(o.warnings()));
  }
  for (const std::string& w : oracle_2144().warnings())
    EXPECT_EQ(w.find("common tangent"), std::string::npos) << w;
  // radial noise of 0.022 (the paper's level H, 0.3 spacings) raises the
  // ratio at a third of the points
  Point_vector<3> noisy = sphere_2144();
  internal::Portable_normal normal(1001);
  for (auto& p : noisy) p *= 1. + 0.022 * normal();
  Fast_marching_oracle<3> o;
  o.reset(noisy);
  EXPECT_TRUE(warns(o.warnings()));
}

// An oracle on CGAL::Sequential_tag runs reset() on this thread: the same
// band, neighbours, distances and centroids as on TBB's threads, bit for
// bit, with the default chart centroids and with the descent (whose reset
// marches every local map: the same maps).
template <class Policy>
void check_sequential_and_parallel_agree() {
  const Point_vector<3> pts = regular_sphere_points<3>(600, 11);
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Sequential_tag, Policy> sequential;
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag, Policy> parallel;
  sequential.reset(pts);
  parallel.reset(pts, Centroid_use::averaging);
  sequential.reset(pts, Centroid_use::averaging);  // (a second reset of the same oracle)
  ASSERT_EQ(sequential.statistics().band_vertices, parallel.statistics().band_vertices);
  EXPECT_EQ(sequential.statistics().local_map_vertices, parallel.statistics().local_map_vertices);
  EXPECT_EQ(sequential.statistics().local_map_bytes, parallel.statistics().local_map_bytes);
  if (Policy::local_maps_on_reset) EXPECT_GT(parallel.statistics().local_map_vertices, 0u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(sequential.natural_neighbors(i), parallel.natural_neighbors(i));
    std::vector<std::size_t> mask = parallel.natural_neighbors(i);
    const std::vector<double> w(mask.size(), 1. / double(mask.size()));
    const Vector<3> a = sequential.weighted_centroid(mask, w), b = parallel.weighted_centroid(mask, w);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * 3), 0) << "point " << i;
    EXPECT_EQ(sequential.geodesic_distance(i, mask[0]), parallel.geodesic_distance(i, mask[0]));
  }
}

TEST(Fast_marching_oracle, SequentialAndParallelAgree) {
  check_sequential_and_parallel_agree<Chart_centroids>();
  check_sequential_and_parallel_agree<Geodesic_centroids>();
}

// The output is covariant with the cloud's position and scale: a cloud moved
// to UTM-like coordinates and scaled by 50, or scaled by 1e-4, gives the moved
// and scaled output of the original, up to rounding (the band's lattice is
// anchored at the cloud, every tolerance is relative to its spacing).
TEST(Fast_marching_oracle, TranslatedAndScaledCloudsGiveTheTransformedOutput) {
  const Point_vector<3> base = regular_sphere_points<3>(1000, 5);
  auto run = [&](double s, const Vector<3>& t) {
    Point_vector<3> pts = base;
    for (auto& p : pts) p = p * s + t;
    Fast_marching_oracle<3> oracle;
    subdivide<CGAL::Sequential_tag>(pts, oracle, Natural_neighbour_masks<Uniform_weights>(),
                                    CGAL::parameters::number_of_iterations(2));
    for (auto& p : pts) p = (p - t) / s;
    return pts;
  };
  const Point_vector<3> reference = run(1., Vector<3>::Zero());
  ASSERT_GT(reference.size(), 15000u);
  const double size = 2.;  // the unit sphere's diameter
  for (const auto& [s, t] : {std::pair<double, Vector<3>>{50., Vector<3>(500000., 4000000., 100.)},
                             std::pair<double, Vector<3>>{1e-4, Vector<3>::Zero()}}) {
    const Point_vector<3> out = run(s, t);
    ASSERT_EQ(out.size(), reference.size()) << "scale " << s;
    double worst = 0.;
    for (std::size_t i = 0; i < out.size(); ++i) worst = std::max(worst, (out[i] - reference[i]).norm());
    EXPECT_LE(worst, 1e-6 * size) << "scale " << s;
  }
}

namespace {

// n random points of the unit sphere (mt19937_64 of `seed`), 12 times
// denser at the north pole than at the south: density exp(c (z - 1)),
// c = ln(12) / 2, by rejection
Point_vector<3> graded_sphere_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  const double c = 0.5 * std::log(12.);
  Point_vector<3> pts;
  while (pts.size() < n) {
    const double z = 2. * u(rng) - 1., t = 2. * M_PI * u(rng);
    if (u(rng) >= std::exp(c * (z - 1.))) continue;
    const double r = std::sqrt(1. - z * z);
    pts.push_back(Vector<3>(r * std::cos(t), r * std::sin(t), z));
  }
  return pts;
}

}  // namespace

// A sphere sampled 12 times more densely at one pole than at the other
// (3000 random points, density proportional to exp(c z)), with the
// defaults: the sparse pole's points, up to 3.7 times the mean spacing apart
// on average around them, with holes twice as wide, widen the Gaussians of
// the thin band's implicit surface and of the projector (see
// sparse_spacing_ratio), and a projection's support holds 10 points within
// 2 h.  Measured: 11821 points, max distance to the sphere 0.0016, mean
// 6.3e-6; with one width everywhere (sparse_spacing_ratio 0) 0.017, on
// holes of the sampling at the sparse pole.  No point is left away from
// its neighbours: the largest nearest-neighbour distance of the output is
// 0.102 against the input's 0.150.
TEST(Fast_marching_oracle, SphereOfVaryingDensity) {
  const Point_vector<3> pts = graded_sphere_points(3000, 11);
  auto largest_gap = [](const Point_vector<3>& p) {
    internal::K_nearest_neighbors<3> knn;
    knn.compute(p, 1);
    return *std::max_element(knn.distance.begin(), knn.distance.end());
  };
  auto run = [&](double ratio) {
    Fast_marching_oracle_parameters fp;
    fp.sparse_spacing_ratio = ratio;
    Alexa_adamson_parameters ap;
    ap.sparse_spacing_ratio = ratio;
    Parallel_oracle<3> oracle(fp, Alexa_adamson_projector<3>(ap));
    Point_vector<3> out = pts;
    subdivide<CGAL::Parallel_if_available_tag>(out, oracle, Natural_neighbour_masks<Uniform_weights>());
    return out;
  };
  auto distances = [](const Point_vector<3>& p) {
    double worst = 0., mean = 0.;
    for (const auto& x : p) {
      worst = std::max(worst, std::abs(x.norm() - 1.));
      mean += std::abs(x.norm() - 1.);
    }
    return std::make_pair(worst, mean / double(p.size()));
  };
  const Point_vector<3> out = run(Fast_marching_oracle_parameters().sparse_spacing_ratio);
  const auto [worst, mean] = distances(out);
  const double gap_in = largest_gap(pts), gap_out = largest_gap(out);
  const Point_vector<3> even = run(0.);
  const double worst_even = distances(even).first;
  std::cout << "sphere of varying density: " << out.size() << " points, distance to the sphere max " << worst
            << " mean " << mean << " (one width: max " << worst_even << "); largest nearest-neighbour distance "
            << gap_out << " (input " << gap_in << ")\n";
  EXPECT_NEAR(double(out.size()), 4. * 3000 - 6, 0.03 * (4. * 3000 - 6));
  EXPECT_LE(worst, 0.01);
  EXPECT_LE(mean, 1e-4);
  EXPECT_LE(gap_out, 0.75 * gap_in);
  EXPECT_GT(worst_even, 2. * worst);  // the local widths are what holds the sparse pole on the sphere
}

// The projector's widths follow the density: on 800 random points of the
// sphere, 12 times denser at the north pole, the width near the south pole
// is wider than h and than the width near the north pole, the sparse
// pole's widths grow with the local spacing, and points pushed 0.02 off the
// sphere at random project back within 0.01 of it (0.0066 measured; one width,
// sparse_spacing_ratio 0, leaves some out of reach); an even sampling of the
// sphere keeps one width.
TEST(Alexa_adamson_projector, WidthsFollowTheDensity) {
  const Point_vector<3> pts = graded_sphere_points(800, 5);
  auto worst_projection = [&](const Alexa_adamson_projector<3>& proj) {
    std::mt19937_64 g(9);
    std::normal_distribution<double> n(0., 1.);
    std::uniform_real_distribution<double> u(0., 1.);
    double worst = 0.;
    for (int i = 0; i < 300; ++i) {
      Vector<3> x(n(g), n(g), n(g));
      x = x.normalized() * (1. + 0.02 * (2. * u(g) - 1.));
      try {
        worst = std::max(worst, std::abs(proj.project(x).norm() - 1.));
      } catch (const std::runtime_error&) {  // out of reach: a hole wider than the support
        worst = std::max(worst, 1.);
      }
    }
    return worst;
  };
  Alexa_adamson_projector<3> proj;
  proj.reset(pts);
  ASSERT_TRUE(proj.has_local_bandwidths());
  const double south = proj.bandwidth_at(Vector<3>(0., 0., -1.)), north = proj.bandwidth_at(Vector<3>(0., 0., 1.));
  EXPECT_GT(south, 1.5 * proj.bandwidth());
  EXPECT_GT(south, 1.5 * north);
  EXPECT_DOUBLE_EQ(north, proj.bandwidth());
  const double worst = worst_projection(proj);
  Alexa_adamson_parameters one;
  one.sparse_spacing_ratio = 0.;
  Alexa_adamson_projector<3> even(one);
  even.reset(pts);
  EXPECT_FALSE(even.has_local_bandwidths());
  const double worst_even = worst_projection(even);
  std::cout << "widths: h " << proj.bandwidth() << ", south pole " << south << ", north pole " << north
            << "; projections within " << worst << " of the sphere (one width: " << worst_even << ")\n";
  EXPECT_LE(worst, 0.01);
  EXPECT_LT(worst, worst_even);
  Alexa_adamson_projector<3> regular;
  regular.reset(regular_sphere_points<3>(2144, 1));
  EXPECT_FALSE(regular.has_local_bandwidths());
}

// The outliers of a scan: 1% of the points scattered 10 to 100 radii away
// from the 2144-point sphere, and a group of 5 points far from it, are found
// exactly; the sphere alone, a torus, a flat torus in R^4 and a two-part cloud
// have none; moving and scaling the cloud changes nothing.  Two spheres
// far apart are two parts, in the order of their first points.
TEST(Isolated_points, FindsTheOutliersAndNothingElse) {
  const Point_vector<3> sphere = regular_sphere_points<3>(2144, 1);
  EXPECT_TRUE(find_isolated_points<3>(sphere).empty());
  Point_vector<3> dirty;
  std::vector<std::size_t> truth;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> radius(10., 100.);
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    dirty.push_back(sphere[i]);
    if (i % 100 == 50) {
      truth.push_back(dirty.size());
      const Vector<3> v(normal(rng), normal(rng), normal(rng));
      dirty.push_back(radius(rng) * v.normalized());
    }
  }
  for (int k = 0; k < 5; ++k) {  // a small group: linked to each other, too few for a neighbourhood
    truth.push_back(dirty.size());
    dirty.push_back(Vector<3>(30. + 0.01 * k, 0., 0.));
  }
  EXPECT_EQ(find_isolated_points<3>(dirty), truth);
  Point_vector<3> moved = dirty;
  for (auto& p : moved) p = 1e-3 * p + Vector<3>(500000., 4000000., 100.);
  EXPECT_EQ(find_isolated_points<3>(moved), truth);
  // a part of 18 points is kept: the fewest the oracle fits its tangent spaces to
  Isolated_points_parameters smaller;
  smaller.minimum_part_size = 5;
  EXPECT_EQ(find_isolated_points<3>(dirty, smaller).size(), truth.size() - 5);
  // two parts of the same spacing far apart: no outlier
  Point_vector<3> two = sphere;
  for (const auto& p : sphere) two.push_back(p + Vector<3>(10., 0., 0.));
  EXPECT_TRUE(find_isolated_points<3>(two).empty());
  const Point_parts parts = find_point_parts<3>(two);
  ASSERT_EQ(parts.size, (std::vector<std::size_t>{sphere.size(), sphere.size()}));
  for (std::size_t i = 0; i < two.size(); ++i) EXPECT_EQ(parts.part[i], i < sphere.size() ? 0u : 1u);
  EXPECT_EQ(find_point_parts<3>(sphere).size, std::vector<std::size_t>{sphere.size()});
  EXPECT_EQ(find_point_parts<3>(dirty).size.size(), 1u + 21u + 1u);  // the sphere, 21 outliers, the group of 5
  EXPECT_TRUE(find_isolated_points<3>(torus_points(3000, 1., 0.35)).empty());
  Point_vector<4> flat;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double a = 2. * M_PI * (i + 0.5 * (j % 2)) / 40, b = 2. * M_PI * j / 40;
      flat.push_back(Vector<4>(std::cos(a), std::sin(a), std::cos(b), std::sin(b)));
    }
  EXPECT_TRUE(find_isolated_points<4>(flat).empty());
  Isolated_points_parameters bad;
  bad.link_factor = 0.5;
  EXPECT_THROW(find_isolated_points<3>(sphere, bad), std::invalid_argument);
}

// The extrinsic oracle computes no local map on reset; its geodesic
// distances, from maps marched when asked, are those of the oracle whose
// reset marches every map bit for bit, for a reset for any centroid and one
// for the averaging.
TEST(Fast_marching_oracle, ExtrinsicOracleMarchesMapsWhenAsked) {
  const Point_vector<3> pts = regular_sphere_points<3>(600, 11);
  for (Centroid_use use : {Centroid_use::any, Centroid_use::averaging}) {
    Descent_oracle<3> o;
    Extrinsic_oracle<3> x;
    o.reset(pts, use);
    x.reset(pts, use);
    EXPECT_GT(o.statistics().local_map_bytes, 0u);
    EXPECT_EQ(x.statistics().local_map_bytes, 0u);
    EXPECT_EQ(x.statistics().local_map_vertices, 0u);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < pts.size(); i += 7) {
      ASSERT_EQ(o.natural_neighbors(i), x.natural_neighbors(i));
      for (std::size_t j : o.natural_neighbors(i))
        for (std::size_t k : o.natural_neighbors(j)) {
          ASSERT_EQ(o.geodesic_distance(i, k), x.geodesic_distance(i, k)) << i << " " << k;
          ++compared;
        }
    }
    EXPECT_GT(compared, 2000u);
  }
}

// Noise larger than the thin band is reported.
TEST(Fast_marching_oracle, NoiseWarning) {
  // clean points: no warning
  Point_vector<3> pts = regular_sphere_points<3>(1000, 3);
  Parallel_oracle<3> clean;
  clean.reset(pts);
  EXPECT_TRUE(clean.warnings().empty());
  // radial noise of 0.08 in a band of radius 0.13 (it still connects the
  // points, spaced about 0.11): the noise reaches 2 to 3 sigma, beyond the band
  internal::Portable_normal normal(5);
  for (auto& p : pts) p *= 1. + 0.08 * normal();
  Fast_marching_oracle_parameters prm;
  prm.band_radius = 0.13;
  Parallel_oracle<3> o(prm);
  o.reset(pts);
  std::cout << "noisy sphere: noise amplitude " << o.statistics().noise_amplitude << ", band radius "
            << o.statistics().band_radius
            << ", band half-width " << o.statistics().surface_band_half_width << "\n";
  EXPECT_GT(o.statistics().noise_amplitude, o.statistics().band_radius);
  ASSERT_FALSE(o.warnings().empty());
  EXPECT_NE(o.warnings()[0].find("noise"), std::string::npos);
}

// The neighbour phase (the oracle's reset) reports its progress through the
// engine's callback, more than 10 times on the 2144-point sphere, in order
// from 0 to 1; a callback that returns false there cancels at once (no call
// after it), leaves the points unchanged, and the oracle resets again as new.
TEST(Fast_marching_oracle, NeighbourPhaseReportsProgressAndCancels) {
  using Clock = std::chrono::steady_clock;
  const Point_vector<3>& pts = sphere_2144();
  for (int step : {0, 2}) {  // the reset on the input, and the one before the averaging
    std::vector<double> seen;
    auto watch = [&](const Progress& p) {
      if (std::string(p.phase) == "neighbours" && p.step == step) seen.push_back(p.fraction);
      return true;
    };
    Point_vector<3> a = pts;
    Parallel_oracle<3> oracle;
    ASSERT_FALSE(subdivide<CGAL::Parallel_tag>(a, oracle, CGAL::parameters::callback(watch)).cancelled);
    ASSERT_GE(seen.size(), 10u) << "step " << step;
    EXPECT_EQ(seen.front(), 0.);
    EXPECT_EQ(seen.back(), 1.);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << "step " << step;

    // cancelled at the middle call of the phase
    const std::size_t stop_at = seen.size() / 2;
    std::size_t calls = 0, after = 0;
    bool stopped = false;
    Clock::time_point when;
    auto cancel = [&](const Progress& p) {
      if (stopped) {
        ++after;
        return false;
      }
      if (std::string(p.phase) == "neighbours" && p.step == step && calls++ == stop_at) {
        stopped = true;
        when = Clock::now();
        return false;
      }
      return true;
    };
    Point_vector<3> b = pts;
    Parallel_oracle<3> cancelled_oracle;
    EXPECT_TRUE(subdivide<CGAL::Parallel_tag>(b, cancelled_oracle, CGAL::parameters::callback(cancel)).cancelled);
    const double latency = std::chrono::duration<double>(Clock::now() - when).count();
    ASSERT_TRUE(stopped);
    EXPECT_EQ(after, 0u);
    EXPECT_EQ(b, pts);
    std::cout << "step " << step << ": " << seen.size() << " progress calls in the neighbour phase; cancelled at call "
              << stop_at << ", returned " << latency << " s later\n";

    // the cancelled oracle resets again as a new one (no progress left set)
    cancelled_oracle.reset(pts);
    for (std::size_t i = 0; i < pts.size(); ++i)
      ASSERT_EQ(cancelled_oracle.natural_neighbors(i), oracle_2144().natural_neighbors(i));
  }
}
