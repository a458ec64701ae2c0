// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Fast-marching throughput (band vertices finalised per second, one thread,
// the thin band of the unit sphere in R^3), bytes per band vertex, and the
// reset time of the fast-marching oracle on the 2144- and 8570-point spheres,
// per phase (s_knn, s_band, s_voronoi, s_maps).

// the oracle prints the time of each phase of reset() to std::cerr: the
// benchmark captures and reports them
#define CGAL_MESHLESS_SUBDIVISION_VERBOSE
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/sampling.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace CGAL::Meshless_subdivision;

namespace {

// the vertices within 2 dx of the unit sphere, in the union of balls of
// radius 0.05 around 20000 random points
const internal::Sparse_band_grid<3>& sphere_band(double dx) {
  static std::vector<std::pair<double, internal::Sparse_band_grid<3>>> cache;
  for (auto& c : cache)
    if (c.first == dx) return c.second;
  const Point_vector<3> pts = random_sphere_points<3>(20000, 3);
  std::vector<double> radii(pts.size(), 0.05);
  internal::Sparse_band_grid<3> g;
  g.build<CGAL::Sequential_tag>(
      pts, radii, dx, 8e9, 1.,
      [](const Vector<3>&, double) {
        return [](const Vector<3>& x, bool = false) { return std::abs(x.norm() - 1.); };
      },
      2. * dx);
  cache.push_back({dx, std::move(g)});
  return cache.back().second;
}

void BM_fast_marching_single_source(benchmark::State& state) {
  const double dx = 1. / double(state.range(0));
  const auto& g = sphere_band(dx);
  internal::Fast_marching<3> fm(g, false, state.range(1) != 0);
  const Point_vector<3> src(1, Vector<3>(0., 0., 1.));
  std::size_t done = 0;
  for (auto _ : state) {
    fm.run(src, 2. * dx);
    done += fm.finalised_vertices().size();
  }
  state.counters["band_vertices"] = double(g.number_of_band_vertices());
  state.counters["vertices_per_second"] = benchmark::Counter(double(done), benchmark::Counter::kIsRate);
  state.counters["bytes_per_band_vertex"] = g.bytes_per_band_vertex();
}
// dx = 1/120 and 1/240; second order on and off
BENCHMARK(BM_fast_marching_single_source)->Args({120, 1})->Args({120, 0})->Args({240, 1})->Unit(benchmark::kMillisecond);

void BM_fast_marching_voronoi(benchmark::State& state) {
  const double dx = 1. / 120.;
  const auto& g = sphere_band(dx);
  const Point_vector<3> src = regular_sphere_points<3>(2144, 1);
  internal::Fast_marching<3> fm(g, true);
  std::size_t done = 0;
  for (auto _ : state) {
    fm.run(src, 2. * dx);
    done += fm.finalised_vertices().size();
  }
  state.counters["vertices_per_second"] = benchmark::Counter(double(done), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_fast_marching_voronoi)->Unit(benchmark::kMillisecond);

// many small maps, as the oracle's local maps (a ball of 4 dx, extent 0.125):
// the reset of the workspace by touched list and the sources' cost included
void BM_fast_marching_local_maps(benchmark::State& state) {
  const double dx = 1. / 120.;
  const auto& g = sphere_band(dx);
  const Point_vector<3> src = regular_sphere_points<3>(536, 1);
  internal::Fast_marching<3> fm(g, false);
  std::size_t done = 0;
  for (auto _ : state)
    for (const auto& p : src) {
      fm.run(Point_vector<3>(1, p), 4. * dx, 0.125);
      done += fm.finalised_vertices().size();
    }
  state.counters["vertices_per_second"] = benchmark::Counter(double(done), benchmark::Counter::kIsRate);
  state.counters["vertices_per_map"] = double(done) / double(state.iterations() * src.size());
}
BENCHMARK(BM_fast_marching_local_maps)->Unit(benchmark::kMillisecond);

void BM_oracle_reset(benchmark::State& state) {
  const Point_vector<3> pts = regular_sphere_points<3>(std::size_t(state.range(0)), 1);
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> o;
  std::map<std::string, double> phases;
  for (auto _ : state) {
    std::ostringstream log;
    std::streambuf* old = std::cerr.rdbuf(log.rdbuf());
    o.reset(pts);
    std::cerr.rdbuf(old);
    // lines "[Fast_marching_oracle] <phase>: <seconds> s"
    std::istringstream in(log.str());
    for (std::string line; std::getline(in, line);) {
      const std::size_t a = line.find("] "), b = line.rfind(": ");
      if (a == std::string::npos || b == std::string::npos || b < a) continue;
      phases[line.substr(a + 2, b - a - 2)] += std::atof(line.c_str() + b + 2);
    }
  }
  for (const auto& p : phases) state.counters["s_" + p.first] = p.second / double(state.iterations());
  state.counters["band_vertices"] = double(o.statistics().band_vertices);
  state.counters["grid_spacing"] = o.statistics().grid_spacing;
  state.counters["bytes_per_band_vertex"] = o.statistics().bytes_per_band_vertex;
  state.counters["local_map_MiB"] = double(o.statistics().local_map_bytes) / 1048576.;
  state.counters["local_map_vertices"] = double(o.statistics().local_map_vertices);
}
BENCHMARK(BM_oracle_reset)->Arg(2144)->Arg(8570)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
