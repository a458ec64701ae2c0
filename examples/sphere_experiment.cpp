// The sphere experiment of the paper (Sec. 6.1, Table 1, Figs. 4-7): a base set
// of 2144 points sampled relatively regularly uniformly on the unit sphere, two
// iterations of meshless subdivision on the exact sphere oracle and two of Loop
// subdivision of the base set's convex hull, side by side.
//
//   sphere_experiment [--output DIR] [--weights uniform|reciprocal] [--seed S] [--size N]
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/metrics.h>
#include <CGAL/Meshless_subdivision/pictures.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <chrono>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>

using namespace CGAL::Meshless_subdivision;

namespace {

const double paper_table1[2][10] = {
    {0.807, 0.832, 0.832, 0.821, 0.788, 0.809, 0.8132, 0.786, 0.818, 0.828},
    {0.781, 0.815, 0.823, 0.804, 0.785, 0.799, 0.7980, 0.784, 0.810, 0.822}};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_rho_row(const char* name, const std::array<double, 10>& r) {
  std::printf("| %-22s |", name);
  for (double x : r) std::printf(" %.3f |", x);
  std::printf("\n");
}

int usage(const char* msg) {
  std::fprintf(stderr,
               "sphere_experiment: %s\nusage: sphere_experiment [--output DIR] [--weights uniform|reciprocal] "
               "[--seed S] [--size N]\n",
               msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/sphere", weights_name = "uniform";
  std::uint64_t seed = 2;
  std::size_t size = 2144;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    if (a == "--output") out_dir = argv[++i];
    else if (a == "--weights") weights_name = argv[++i];
    else if (a == "--seed") seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--size") size = std::strtoull(argv[++i], nullptr, 10);
    else return usage(("unknown option " + a).c_str());
  }
  if (weights_name != "uniform" && weights_name != "reciprocal")
    return usage("--weights must be uniform or reciprocal");
  if (size < 10) return usage("--size must be at least 10");

  try {
    std::filesystem::create_directories(out_dir);
    auto t0 = std::chrono::steady_clock::now();
    const Point_vector<3> base = regular_sphere_points<3>(size, seed);
    std::printf("# Sphere experiment\n\nBase set P0: %zu points, farthest point sampling of %zu seeded random "
                "points on the unit sphere (seed %llu), %.2f s.\n\n",
                base.size(), 20 * size, (unsigned long long)seed, seconds_since(t0));

    // Meshless subdivision, level by level so that every level is kept: the
    // paper's rule (the default) and the midpoint rule (beyond the paper).
    Exact_sphere_oracle<3> oracle;
    auto run = [&](auto masks, std::vector<Point_vector<3>>& levels, std::vector<double>& times,
                   std::size_t& merged) {
      levels.assign(1, base);
      for (int level = 1; level <= 2; ++level) {
        Point_vector<3> p = levels.back();
        Subdivision_report report;
        Subdivision_options options;
        options.report = &report;
        const auto start = std::chrono::steady_clock::now();
        subdivide<CGAL::Parallel_tag>(p, oracle, masks, options);
        times.push_back(seconds_since(start));
        merged += report.merged[0];
        levels.push_back(std::move(p));
      }
    };
    std::vector<Point_vector<3>> meshless, midpoint;
    std::vector<double> meshless_time, midpoint_time;
    std::size_t merged = 0, midpoint_merged = 0;
    if (weights_name == "uniform")
      run(Uniform_weights(), meshless, meshless_time, merged);
    else
      run(Reciprocal_distance_weights(), meshless, meshless_time, merged);
    run(Midpoint_masks(), midpoint, midpoint_time, midpoint_merged);

    // Loop subdivision of the convex hull of the base set (its points keep their positions).
    oracle.reset(base);
    std::vector<Point_vector<3>> loop{base};
    std::vector<double> loop_time;
    Triangle_mesh_data mesh{base, oracle.hull_triangles()};
    for (int level = 1; level <= 2; ++level) {
      t0 = std::chrono::steady_clock::now();
      mesh = loop_subdivide(mesh.points, mesh.triangles, 1, Loop_implementation::cgal);
      loop_time.push_back(seconds_since(t0));
      loop.push_back(mesh.points);
    }

    std::printf("## Sizes and times (%s weights, exact sphere oracle; CGAL Loop)\n\n", weights_name.c_str());
    std::printf("| level | meshless points | meshless time (s) | midpoint rule points | midpoint time (s) | Loop points | Loop time (s) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    auto t = [](const std::vector<double>& v, int l) { return l ? std::to_string(v[l - 1]) : std::string("-"); };
    for (int l = 0; l <= 2; ++l)
      std::printf("| P%d | %zu | %s | %zu | %s | %zu | %s |\n", l, meshless[l].size(), t(meshless_time, l).c_str(),
                  midpoint[l].size(), t(midpoint_time, l).c_str(), loop[l].size(), t(loop_time, l).c_str());
    double off = 0;
    for (const auto& p : meshless[2]) off = std::max(off, std::abs(p.norm() - 1.));
    std::printf("\nThe midpoint rule (beyond the paper): geodesic midpoints, then averaging with 1 - alpha = 0.6 on "
                "the point and the rest over its natural neighbours in proportion to d^2.\n");
    std::printf("\nmeshless P2: max | |p| - 1 | = %.2e, duplicate points: %zu, coinciding refinement points "
                "merged: %zu\n\n",
                off, count_duplicate_points<3>(meshless[2]), merged);

    std::printf("## Table 1: density uniformity rho_hat(k), spherical distances\n\n");
    std::printf("| set                    |");
    for (int k = 1; k <= 10; ++k) std::printf(" k=%-3d |", k);
    std::printf("\n|---|");
    for (int k = 1; k <= 10; ++k) std::printf("---|");
    std::printf("\n");
    print_rho_row("P0 (base)", rho_hat<3>(base, true));
    const char* names[2][4] = {{"P1 meshless", "P1 Loop", "P1 paper (meshless)", "P1 meshless, midpoint"},
                               {"P2 meshless", "P2 Loop", "P2 paper (meshless)", "P2 meshless, midpoint"}};
    for (int l = 1; l <= 2; ++l) {
      print_rho_row(names[l - 1][0], rho_hat<3>(meshless[l], true));
      print_rho_row(names[l - 1][3], rho_hat<3>(midpoint[l], true));
      print_rho_row(names[l - 1][1], rho_hat<3>(loop[l], true));
      std::array<double, 10> paper;
      std::copy(paper_table1[l - 1], paper_table1[l - 1] + 10, paper.begin());
      print_rho_row(names[l - 1][2], paper);
    }

    std::printf("\n## Fig. 4: spherical distance to the nearest neighbour\n\n");
    for (int l = 1; l <= 2; ++l) {
      const auto dm = kth_neighbor_distances<3>(meshless[l], 1, true);
      const auto dl = kth_neighbor_distances<3>(loop[l], 1, true);
      const double hi = 1.5 * *std::max_element(dm.begin(), dm.end());
      const Histogram hm = histogram(dm, 30, 0., hi), hl = histogram(dl, 30, 0., hi);
      std::printf("P%d meshless:\n%s\nP%d Loop:\n%s\n", l, histogram_text(hm).c_str(), l,
                  histogram_text(hl).c_str());
      write_histogram_png(out_dir + "/nn_histogram_P" + std::to_string(l) + "_meshless.png", hm);
      write_histogram_png(out_dir + "/nn_histogram_P" + std::to_string(l) + "_loop.png", hl);
    }

    for (int l = 0; l <= 2; ++l) {
      write_points<3>(out_dir + "/meshless_P" + std::to_string(l) + ".ply", meshless[l]);
      if (l > 0) write_points<3>(out_dir + "/loop_P" + std::to_string(l) + ".ply", loop[l]);
      if (l > 0) write_points<3>(out_dir + "/midpoint_P" + std::to_string(l) + ".ply", midpoint[l]);
    }
    // Figs. 5-7: the point distributions, a close view of the front.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto picture = [&](const std::string& name, const Point_vector<3>& pts, double scale) {
      render_points_png(out_dir + "/" + name + ".png", pts, nullptr, 600, 600, Eigen::Matrix3d::Identity(), nan,
                        nan, "", scale);
    };
    picture("base_P0", base, 0.3);
    for (int l = 1; l <= 2; ++l) {
      picture("meshless_P" + std::to_string(l), meshless[l], 0.3);
      picture("midpoint_P" + std::to_string(l), midpoint[l], 0.3);
      picture("loop_P" + std::to_string(l), loop[l], 0.3);
    }
    std::printf("Point sets (PLY) and pictures (PNG) written to %s/\n", out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphere_experiment: %s\n", e.what());
    return 3;
  }
  return 0;
}
