// Times one full meshless iteration with the fast-marching oracle (the
// default, intrinsic path) beside CGAL's edge_aware_upsample_point_set
// asked for the same output size, in the same run: the 2144-point sphere and
// a 20K-point torus.  Then the peak memory of the oracle on a 200K-point
// torus.  The upsampling gets the exact normals it needs (the meshless
// iteration needs none).
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <benchmark/benchmark.h>

#include "edge_aware_peer.h"
#include "ratio_reporter.h"
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

using namespace CGAL::Meshless_subdivision;

namespace {

struct Cloud {
  Point_vector<3> points, normals;
};

const Cloud& cloud(int which) {
  static std::map<int, Cloud> clouds;
  auto it = clouds.find(which);
  if (it != clouds.end()) return it->second;
  Cloud c;
  if (which == 0) {
    c.points = regular_sphere_points<3>(2144, 2);
    c.normals = c.points;
  } else {
    c.points = torus_points(20000, 1., 0.4, &c.normals);
  }
  return clouds[which] = c;
}

void BM_meshless_iteration(benchmark::State& state) {
  const Cloud& c = cloud(int(state.range(0)));
  std::size_t out = 0;
  for (auto _ : state) {
    Point_vector<3> p = c.points;
    Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
    subdivide<CGAL::Parallel_tag>(p, oracle);
    out = p.size();
  }
  state.counters["input"] = double(c.points.size());
  state.counters["output"] = double(out);
}

void BM_edge_aware_upsample(benchmark::State& state) {
  const Cloud& c = cloud(int(state.range(0)));
  const std::vector<Point_with_normal> in = with_normals(c.points, c.normals);
  std::size_t out = 0;
  for (auto _ : state) out = edge_aware_upsample(in, 4 * c.points.size() - 6);
  state.counters["input"] = double(c.points.size());
  state.counters["output"] = double(in.size() + out);  // the input and the new points, as the meshless output
}

double peak_rss_gib() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / (1024. * 1024.);  // ru_maxrss is in KiB on Linux
}

}  // namespace

BENCHMARK(BM_meshless_iteration)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_edge_aware_upsample)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

// The memory of one reset of the oracle on a 200K-point torus, measured in a
// process of its own (the peak resident memory of a process never falls: the
// timed runs before it would count).
int memory_run() {
  const Point_vector<3> big = torus_points(200000, 1., 0.4);
  const double before = peak_rss_gib();
  Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
  oracle.reset(big);
  std::printf("\n200K-point torus (%zu points): oracle reset, peak resident memory %.2f GiB (%.2f GiB before the "
              "reset, the points), %zu band vertices, %.1f bytes per band vertex, local maps %.2f GiB\n",
              big.size(), peak_rss_gib(), before, oracle.statistics().band_vertices,
              oracle.statistics().bytes_per_band_vertex,
              double(oracle.statistics().local_map_bytes) / (1024. * 1024. * 1024.));
  return 0;
}

int main(int argc, char** argv) {
  if (std::getenv("MESHLESS_MEMORY_RUN")) return memory_run();
  benchmark::Initialize(&argc, argv);
  Ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n| cloud | meshless iteration (s) | edge_aware_upsample_point_set (s) | ratio |\n|---|---|---|---|\n");
  const char* names[2] = {"sphere, 2144 points", "torus, 20001 points"};
  for (int c = 0; c < 2; ++c) {
    const double a = reporter.seconds["BM_meshless_iteration/" + std::to_string(c)];
    const double b = reporter.seconds["BM_edge_aware_upsample/" + std::to_string(c)];
    std::printf("| %s | %.3f | %.3f | %.2f |\n", names[c], a, b, b > 0 ? a / b : 0.);
  }
  // Memory: one reset of the oracle on a 200K-point torus, in a process of
  // its own (minutes; skipped with MESHLESS_SKIP_200K=1).
  if (std::getenv("MESHLESS_SKIP_200K")) return 0;
  std::fflush(stdout);
  const std::string self = "MESHLESS_MEMORY_RUN=1 /proc/" + std::to_string(::getpid()) + "/exe";
  if (std::system(self.c_str()) != 0) std::printf("the 200K memory run failed\n");
  return 0;
}
