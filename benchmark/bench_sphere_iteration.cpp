// Times one meshless iteration on the exact sphere oracle (2144 -> 8570 and
// 8570 -> 34274) beside one CGAL Loop iteration of the same base set's convex
// hull, and prints their ratio.  Both run in the same process, one after the
// other, on one thread (Sequential_tag) and with TBB (Parallel_tag).
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <benchmark/benchmark.h>

#include "ratio_reporter.h"

#include <cstdio>
#include <map>
#include <string>

using namespace CGAL::Meshless_subdivision;

namespace {

const Point_vector<3>& level(int l) {
  static std::vector<Point_vector<3>> levels;
  if (levels.empty()) {
    levels.push_back(regular_sphere_points<3>(2144, 2));
    Point_vector<3> p = levels[0];
    Exact_sphere_oracle<3> oracle;
    subdivide(p, oracle);
    levels.push_back(p);
  }
  return levels[static_cast<std::size_t>(l)];
}

template <class Tag>
void BM_meshless(benchmark::State& state) {
  const Point_vector<3>& input = level(static_cast<int>(state.range(0)));
  std::size_t out = 0;
  for (auto _ : state) {
    Point_vector<3> p = input;
    Exact_sphere_oracle<3> oracle;
    subdivide<Tag>(p, oracle);
    out = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["input"] = double(input.size());
  state.counters["output"] = double(out);
}

void BM_cgal_loop(benchmark::State& state) {
  const Point_vector<3>& input = level(static_cast<int>(state.range(0)));
  Exact_sphere_oracle<3> oracle;
  oracle.reset(input);  // the base mesh: the convex hull, outside the timing
  const auto triangles = oracle.hull_triangles();
  std::size_t out = 0;
  for (auto _ : state) {
    Triangle_mesh_data m = loop_subdivide(input, triangles, 1, Loop_implementation::cgal);
    out = m.points.size();
    benchmark::DoNotOptimize(m.points.data());
  }
  state.counters["input"] = double(input.size());
  state.counters["output"] = double(out);
}


}  // namespace

BENCHMARK_TEMPLATE(BM_meshless, CGAL::Sequential_tag)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_meshless, CGAL::Parallel_tag)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_cgal_loop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n| iteration | meshless 1 thread (s) | meshless TBB (s) | CGAL Loop (s) | meshless/Loop (1 thread) |\n");
  std::printf("|---|---|---|---|---|\n");
  const char* names[2] = {"2144 -> 8570", "8570 -> 34274"};
  for (int l = 0; l < 2; ++l) {
    auto get = [&](const std::string& n) {
      auto it = reporter.seconds.find(n + "/" + std::to_string(l));
      return it == reporter.seconds.end() ? -1. : it->second;
    };
    const double s = get("BM_meshless<CGAL::Sequential_tag>"), p = get("BM_meshless<CGAL::Parallel_tag>"),
                 c = get("BM_cgal_loop");
    std::printf("| %s | %.4f | %.4f | %.4f | %.1f |\n", names[l], s, p, c, c > 0 ? s / c : 0.);
  }
  return 0;
}
