// The grid spacing trades speed for accuracy: one meshless iteration of the
// 2144-point sphere with the fast-marching oracle at dx = F times the mean
// nearest-neighbour distance, F = 0.25 (the default), 0.35, 0.5 and 0.7,
// timed beside CGAL's edge_aware_upsample_point_set to the same output size
// in the same run; then, outside the timings, what each F gives against the
// figures the oracle is held to:
// - the clean iteration: |P1| (8570 exact), mean h, rho_hat(k) against the
//   exact sphere oracle's on the same base set (k = 1..10), duplicates;
// - the natural neighbours of the base set against its spherical Delaunay
//   edges (found and extra pairs);
// - geodesic distances on an 8570-point sphere against great circles (points
//   at least 0.3 from the source, two sources);
// - the noise experiment (sigma 0.007, 0.011, 0.022; the projector's
//   bandwidth 3 s as in sphere_experiment): the output's h spread over the
//   input's, its ||Dh|| mean over Loop's, its mean h.
// The first row is the oracle's defaults (the natural neighbours from the
// local charts where every chart is certified, as on the clean sphere); the
// others take every natural neighbour from the band (chart_neighbors 0) and
// use the defaults but the grid spacing factor.
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/metrics.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <benchmark/benchmark.h>

#include "edge_aware_peer.h"
#include "ratio_reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace {

const int factors[] = {0, 25, 35, 50, 70};  // F x 100 (0: the defaults)

const Point_vector<3>& base_set() {
  static const Point_vector<3> base = regular_sphere_points<3>(2144, 2);
  return base;
}

Fast_marching_oracle_parameters parameters(int factor) {
  Fast_marching_oracle_parameters p;
  if (factor == 0) return p;  // the defaults: the charts' neighbours where certified, the band's grid where needed
  p.chart_neighbors = 0;       // (the other rows: every neighbour from the band, the trade-off of its grid)
  p.grid_spacing_factor = factor / 100.;
  p.averaging_grid_spacing_factor = factor / 100.;
  return p;
}

std::map<int, Point_vector<3>>& outputs() {
  static std::map<int, Point_vector<3>> out;
  return out;
}

void BM_meshless_iteration(benchmark::State& state) {
  const int factor = int(state.range(0));
  Point_vector<3> p;
  for (auto _ : state) {
    p = base_set();
    Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle(parameters(factor));
    subdivide<CGAL::Parallel_tag>(p, oracle);
  }
  state.counters["output"] = double(p.size());
  outputs()[factor] = std::move(p);
}

void BM_edge_aware_upsample(benchmark::State& state) {
  const std::vector<Point_with_normal> in = with_normals(base_set(), base_set());  // the exact normals
  std::size_t out = 0;
  for (auto _ : state) out = edge_aware_upsample(in, 4 * in.size() - 6);
  state.counters["output"] = double(in.size() + out);  // the input and the new points, as the meshless output
}

struct Accuracy {
  std::size_t size = 0, duplicates = 0;
  double mean_h = 0., rho_difference = 0., found = 0., extra = 0.;
  double distance_mean[2] = {0., 0.}, distance_max[2] = {0., 0.};
  double h_spread[3] = {0., 0., 0.}, dh_ratio[3] = {0., 0., 0.}, noisy_mean_h[3] = {0., 0., 0.};
};

Accuracy accuracy(int factor, const std::array<double, 10>& exact_rho, const Exact_sphere_oracle<3>& exact_base,
                  const Point_vector<3>& sphere_8570) {
  Accuracy a;
  const Point_vector<3>& p = outputs()[factor];
  a.size = p.size();
  for (const auto& q : p) a.mean_h += q.norm();
  a.mean_h /= double(p.size());
  a.duplicates = count_duplicate_points<3>(p);
  const auto rho = rho_hat<3>(p, true);
  for (int k = 0; k < 10; ++k) a.rho_difference = std::max(a.rho_difference, std::abs(rho[k] - exact_rho[k]));

  const Point_vector<3>& base = base_set();
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> neighbours(parameters(factor));
  neighbours.reset(base);
  std::size_t common = 0, found = 0, truth = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const auto& f = neighbours.natural_neighbors(i);
    const auto& t = exact_base.natural_neighbors(i);
    std::vector<std::size_t> both;
    std::set_intersection(f.begin(), f.end(), t.begin(), t.end(), std::back_inserter(both));
    common += both.size();
    found += f.size();
    truth += t.size();
  }
  a.found = double(common) / double(truth);
  a.extra = double(found - common) / double(truth);

  Fast_marching_oracle_parameters full = parameters(factor);
  full.map_extent_factor = 0.;  // no maps: distances only
  full.map_margin = 1.;
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> distances(full);
  distances.reset(sphere_8570);
  const std::size_t sources[2] = {0, 4321};
  for (int s = 0; s < 2; ++s) {
    const std::vector<double> d = distances.distances_from(sources[s]);
    int count = 0;
    for (std::size_t j = 0; j < sphere_8570.size(); ++j) {
      const double g = internal::great_circle_distance<3>(sphere_8570[sources[s]], sphere_8570[j]);
      if (g < 0.3) continue;
      const double e = std::abs(d[j] - g) / g;
      a.distance_mean[s] += e;
      a.distance_max[s] = std::max(a.distance_max[s], e);
      ++count;
    }
    a.distance_mean[s] /= count;
  }

  const double sigmas[3] = {0.007, 0.011, 0.022};
  for (int l = 0; l < 3; ++l) {
    internal::Portable_normal normal(2 * 1000 + std::uint64_t(l) + 1);  // sphere_experiment's noise, seed 2
    Point_vector<3> noisy = base;
    for (auto& q : noisy) q *= 1. + sigmas[l] * normal();
    Exact_sphere_oracle<3> directions(Off_sphere_policy::project, 0.);
    directions.reset(noisy);
    const Point_vector<3> loop = loop_subdivide(noisy, directions.hull_triangles(), 1).points;
    // (the projector's defaults: its bandwidth grows with the noise it measures)
    Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle{parameters(factor)};
    Point_vector<3> q = noisy;
    subdivide<CGAL::Parallel_tag>(q, oracle);
    const Mean_std h_in = height_statistics<3>(noisy), h_out = height_statistics<3>(q);
    a.h_spread[l] = h_out.std / h_in.std;
    a.dh_ratio[l] = gradient_norm_statistics<3>(q, 10).mean / gradient_norm_statistics<3>(loop, 10).mean;
    a.noisy_mean_h[l] = h_out.mean;
  }
  return a;
}

}  // namespace

BENCHMARK(BM_edge_aware_upsample)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_meshless_iteration)
    ->Arg(factors[0])->Arg(factors[1])->Arg(factors[2])->Arg(factors[3])->Arg(factors[4])
    ->Unit(benchmark::kMillisecond)->Iterations(1);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double peer = reporter.seconds["BM_edge_aware_upsample/"];

  Point_vector<3> exact_p1 = base_set();
  Exact_sphere_oracle<3> exact;
  subdivide(exact_p1, exact);
  const std::array<double, 10> exact_rho = rho_hat<3>(exact_p1, true);
  Exact_sphere_oracle<3> exact_base;
  exact_base.reset(base_set());
  const Point_vector<3> sphere_8570 = regular_sphere_points<3>(8570, 7);

  std::printf("\nThe 2144-point sphere, one iteration, dx = F x the mean nearest-neighbour distance in both "
              "resets (F = default: %.2f for the refinement's, %.2f for the averaging's) "
              "(edge_aware_upsample_point_set: %.3f s)\n\n",
              Fast_marching_oracle_parameters().grid_spacing_factor,
              Fast_marching_oracle_parameters().averaging_grid_spacing_factor,
              peer);
  std::printf("| F | time (s) | / peer | \\|P1\\| | mean h | max rho_hat diff | dup | Delaunay found | extra | "
              "distance mean | distance max | h spread / input's (L, M, H) | \\|\\|Dh\\|\\| / Loop's (L, M, H) | "
              "noisy mean h (L, M, H) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int factor : factors) {
    if (!outputs().count(factor)) continue;  // filtered out
    const double t = reporter.seconds["BM_meshless_iteration/" + std::to_string(factor)];
    const Accuracy a = accuracy(factor, exact_rho, exact_base, sphere_8570);
    const std::string f = factor ? std::to_string(factor / 100.).substr(0, 4) : std::string("default");
    std::printf("| %s | %.2f | %.1f | %zu | %.5f | %.4f | %zu | %.2f%% | %.2f%% | %.2f%%, %.2f%% | %.2f%%, %.2f%% "
                "| %.2f, %.2f, %.2f | %.2f, %.2f, %.2f | %.4f, %.4f, %.4f |\n",
                f.c_str(), t, peer > 0. ? t / peer : 0., a.size, a.mean_h, a.rho_difference, a.duplicates,
                100. * a.found, 100. * a.extra, 100. * a.distance_mean[0], 100. * a.distance_mean[1],
                100. * a.distance_max[0], 100. * a.distance_max[1], a.h_spread[0], a.h_spread[1], a.h_spread[2],
                a.dh_ratio[0], a.dh_ratio[1], a.dh_ratio[2], a.noisy_mean_h[0], a.noisy_mean_h[1],
                a.noisy_mean_h[2]);
    std::fflush(stdout);
  }
  std::printf("\nHeld to: |P1| within 3%% of 8570, mean h within 0.002 of 1, rho_hat within 0.03, no duplicates; "
              ">= 97%% of the Delaunay edges, <= 5%% extra; distance mean <= 2%%, max <= 5%%; h spread <= 0.45, "
              "||Dh|| <= 0.6 of Loop's, noisy mean h within 0.01 of 1.\n");
  return 0;
}
