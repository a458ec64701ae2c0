// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// How one iteration grows with the input: tori of 2K, 8K, 32K, 128K and
// 512K points (R = 1, r = 0.4), one meshless iteration on the fast-marching
// oracle with the defaults (TBB) beside CGAL's
// edge_aware_upsample_point_set, given the exact normals it needs and asked
// for the same output size.  Each run is a process of its own, so that its peak
// resident memory is its own: the wall time, the processor time of all its
// threads, the peak memory and the cost per output point; and the 131K
// iteration on one thread against all of them, with the same output.
// MESHLESS_GROWTH_MAX_POINTS caps the sizes (default 524288).
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <benchmark/benchmark.h>

#include "edge_aware_peer.h"
#include "ratio_reporter.h"

#include <tbb/global_control.h>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

using namespace CGAL::Meshless_subdivision;

namespace {

const long sizes[] = {2048, 8192, 32768, 131072, 524288};

struct Run {
  double wall = 0., cpu = 0., peak_gib = 0.;
  std::size_t output = 0;
  unsigned long long hash = 0;  // of the output's coordinates (FNV-1a of their bytes)
  bool ok = false;
};

// the thread-scaling row: this size, on one thread and on all
const long threads_size = 131072;

double process_cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_gib() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / (1024. * 1024.);  // (kilobytes on Linux)
}

// the child: one run of `what` ("meshless" or "peer") on n points; prints
// "output wall cpu peak"
int child(const std::string& what, long n) {
  Point_vector<3> normals;
  Point_vector<3> points = torus_points(std::size_t(n), 1., 0.4, &normals);
  std::size_t output = 0;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  unsigned long long hash = 1469598103934665603ull;
  if (what == "meshless" || what == "meshless-1-thread") {
    std::unique_ptr<tbb::global_control> one;
    if (what == "meshless-1-thread")
      one = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1);
    Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
    subdivide<CGAL::Parallel_tag>(points, oracle);
    output = points.size();
    for (const auto& p : points) {
      const unsigned char* bytes = reinterpret_cast<const unsigned char*>(p.data());
      for (std::size_t k = 0; k < sizeof(double) * 3; ++k) hash = (hash ^ bytes[k]) * 1099511628211ull;
    }
  } else {
    const std::vector<Point_with_normal> in = with_normals(points, normals);
    output = in.size() + edge_aware_upsample(in, 4 * in.size() - 6);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu %.6f %.6f %.4f %llx\n", output, wall, process_cpu_seconds() - cpu0, peak_gib(), hash);
  return 0;
}

Run run_child(const std::string& what, long n) {
  const std::string command = "MESHLESS_GROWTH_CHILD=" + what + " MESHLESS_GROWTH_N=" + std::to_string(n) +
                              " /proc/" + std::to_string(::getpid()) + "/exe";
  Run r;
  if (FILE* f = ::popen(command.c_str(), "r")) {
    r.ok = std::fscanf(f, "%zu %lf %lf %lf %llx", &r.output, &r.wall, &r.cpu, &r.peak_gib, &r.hash) == 5;
    r.ok = ::pclose(f) == 0 && r.ok;
  }
  return r;
}

std::map<std::string, Run>& runs() {
  static std::map<std::string, Run> r;
  return r;
}

void BM_growth(benchmark::State& state, const std::string& what) {
  const long n = state.range(0);
  Run r;
  for (auto _ : state) {
    r = run_child(what, n);
    state.SetIterationTime(r.wall);
  }
  if (!r.ok) state.SkipWithError("the run failed");
  state.counters["output"] = double(r.output);
  state.counters["cpu_s"] = r.cpu;
  state.counters["peak_GiB"] = r.peak_gib;
  runs()[what + "/" + std::to_string(n)] = r;
}

long max_points() {
  const char* cap = std::getenv("MESHLESS_GROWTH_MAX_POINTS");
  return cap ? std::atol(cap) : 524288;
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* what = std::getenv("MESHLESS_GROWTH_CHILD"))
    return child(what, std::atol(std::getenv("MESHLESS_GROWTH_N")));
  for (const char* what : {"meshless", "peer"}) {
    auto* b = benchmark::RegisterBenchmark((std::string("BM_growth_") + what).c_str(), BM_growth, std::string(what));
    for (long n : sizes)
      if (n <= max_points()) b->Arg(n);
    b->UseManualTime()->Unit(benchmark::kSecond)->Iterations(1);
  }
  if (threads_size <= max_points())
    benchmark::RegisterBenchmark("BM_growth_meshless-1-thread", BM_growth, std::string("meshless-1-thread"))
        ->Arg(threads_size)
        ->UseManualTime()
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  Ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nOne iteration of a torus (meshless: fast-marching oracle, defaults, TBB on %ld threads; peer: "
              "edge_aware_upsample_point_set to the same size, exact normals given), each run in a process of its "
              "own\n\n",
              sysconf(_SC_NPROCESSORS_ONLN));
  std::printf("| input | output | meshless wall (s) | CPU (s) | peak (GiB) | us CPU / output point | peer wall (s) | "
              "CPU (s) | peak (GiB) | us CPU / output point | wall ratio | CPU ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (long n : sizes) {
    auto a = runs().find("meshless/" + std::to_string(n)), b = runs().find("peer/" + std::to_string(n));
    if (a == runs().end() || b == runs().end() || !a->second.ok || !b->second.ok) continue;
    const Run &x = a->second, &y = b->second;
    std::printf("| %ld | %zu | %.2f | %.2f | %.2f | %.1f | %.2f | %.2f | %.2f | %.1f | %.2f | %.2f |\n", n, x.output,
                x.wall, x.cpu, x.peak_gib, 1e6 * x.cpu / double(x.output), y.wall, y.cpu, y.peak_gib,
                1e6 * y.cpu / double(y.output), x.wall / y.wall, x.cpu / y.cpu);
  }
  auto one = runs().find("meshless-1-thread/" + std::to_string(threads_size));
  auto all = runs().find("meshless/" + std::to_string(threads_size));
  if (one != runs().end() && all != runs().end() && one->second.ok && all->second.ok)
    std::printf("\nThreads, %ld input points: 1 thread %.2f s wall, %ld threads %.2f s wall: %.2fx the speed of one; "
                "the same output on both: %s\n",
                threads_size, one->second.wall, sysconf(_SC_NPROCESSORS_ONLN), all->second.wall,
                one->second.wall / all->second.wall,
                one->second.hash == all->second.hash && one->second.output == all->second.output ? "yes" : "NO");
  return 0;
}
