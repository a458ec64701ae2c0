// The sphere experiment of the paper (Sec. 6.1, Table 1, Figs. 4-7): a base set
// of 2144 points sampled relatively regularly uniformly on the unit sphere, two
// iterations of meshless subdivision on the exact sphere oracle and two of Loop
// subdivision of the base set's convex hull, side by side.
//
//   sphere_experiment [--output DIR] [--weights uniform|reciprocal] [--seed S] [--size N] [--no-noise]
//
// then the noise experiment (Tables 2 and 3, Fig. 8) on the fast-marching oracle.
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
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

// Tables 2 and 3 (Sec. 6.1, Fig. 8): the base set with Gaussian radial noise,
// one meshless iteration (fast-marching oracle: the noisy cloud is not on the
// sphere) and one Loop iteration of the convex hull of its directions (the
// points keep their noisy positions), side by side.
void noise_experiment(const Point_vector<3>& base, const std::string& out_dir, std::uint64_t seed) {
  const double sigmas[3] = {0.007, 0.011, 0.022};
  const char* level_names[3] = {"L", "M", "H"};
  const double paper_h[3][6] = {{1.001, 0.007, 0.983, 0.005, 1, 0.002},
                                {0.985, 0.011, 0.983, 0.007, 1, 0.002},
                                {1.002, 0.022, 0.996, 0.013, 0.99, 0.006}};
  const double paper_dh[3][6] = {{0.044, 0.018, 0.065, 0.024, 0.014, 0.006},
                                 {0.063, 0.026, 0.113, 0.043, 0.015, 0.006},
                                 {0.14, 0.058, 0.199, 0.079, 0.051, 0.029}};
  struct Row {
    Mean_std h[4], dh[4];
    std::size_t n[4];
    double seconds[4];
  };
  std::vector<Row> rows(3);
  for (int l = 0; l < 3; ++l) {
    internal::Portable_normal normal(seed * 1000 + std::uint64_t(l) + 1);
    Point_vector<3> noisy = base;
    for (auto& p : noisy) p *= 1. + sigmas[l] * normal();
    Point_vector<3> sets[4];
    sets[0] = noisy;
    // Loop: the hull of the directions, the noisy positions.
    auto t0 = std::chrono::steady_clock::now();
    Exact_sphere_oracle<3> directions(Off_sphere_policy::project, 0.);
    directions.reset(noisy);
    sets[1] = loop_subdivide(noisy, directions.hull_triangles(), 1).points;
    rows[l].seconds[1] = seconds_since(t0);
    // Meshless, the paper's rule, uniform weights, and the midpoint rule.
    t0 = std::chrono::steady_clock::now();
    // The defaults: noisy input makes the projector average over more points
    // (its bandwidth grows from 1.5 s towards 3 s with the noise it measures,
    // s the mean nearest-neighbour distance; at 1.5 s the h spread stays at
    // 0.55 of the input's).
    Fast_marching_oracle<3, Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle;
    sets[2] = noisy;
    subdivide<CGAL::Parallel_tag>(sets[2], oracle);
    rows[l].seconds[2] = seconds_since(t0);
    for (const auto& w : oracle.warnings()) std::fprintf(stderr, "noise level %s: %s\n", level_names[l], w.c_str());
    t0 = std::chrono::steady_clock::now();
    sets[3] = noisy;
    subdivide<CGAL::Parallel_tag>(sets[3], oracle, Midpoint_masks());
    rows[l].seconds[3] = seconds_since(t0);
    rows[l].seconds[0] = 0.;
    for (int k = 0; k < 4; ++k) {
      rows[l].h[k] = height_statistics<3>(sets[k]);
      rows[l].dh[k] = gradient_norm_statistics<3>(sets[k], 10);
      rows[l].n[k] = sets[k].size();
    }
    const std::string tag = std::string("_noise_") + level_names[l];
    write_points<3>(out_dir + "/input" + tag + ".ply", sets[0]);
    write_points<3>(out_dir + "/loop" + tag + ".ply", sets[1]);
    write_points<3>(out_dir + "/meshless" + tag + ".ply", sets[2]);
    write_points<3>(out_dir + "/midpoint" + tag + ".ply", sets[3]);
    // Fig. 8: coloured by h over the input's +-2 sigma, and by ||Dh||.
    const char* names[4] = {"input", "loop", "meshless", "midpoint"};
    for (int k = 0; k < 4; ++k) {
      const auto h = height_values<3>(sets[k]);
      const auto dh = gradient_norm_values<3>(sets[k], 10);
      render_points_png(out_dir + "/" + names[k] + tag + "_h.png", sets[k], &h, 500, 500, Eigen::Matrix3d::Identity(),
                        1. - 2 * sigmas[l], 1. + 2 * sigmas[l], "h");
      render_points_png(out_dir + "/" + names[k] + tag + "_dh.png", sets[k], &dh, 500, 500,
                        Eigen::Matrix3d::Identity(), 0., 4 * rows[l].dh[0].mean, "||Dh||");
      write_histogram_png(out_dir + "/" + names[k] + tag + "_h_histogram.png",
                          histogram(h, 40, 1. - 4 * sigmas[l], 1. + 4 * sigmas[l]), "h");
      write_histogram_png(out_dir + "/" + names[k] + tag + "_dh_histogram.png",
                          histogram(dh, 40, 0., 4 * rows[l].dh[0].mean), "||Dh||");
    }
  }
  auto table = [&](const char* title, bool dh, const double (&paper)[3][6]) {
    std::printf("\n## %s\n\n| noise | input mean | input std | Loop mean | Loop std | meshless mean | meshless std | "
                "midpoint mean | midpoint std | paper: input | paper: Loop | paper: meshless |\n",
                title);
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int l = 0; l < 3; ++l) {
      std::printf("| %s (sigma %.3f) |", level_names[l], sigmas[l]);
      for (int k = 0; k < 4; ++k) {
        const Mean_std& v = dh ? rows[l].dh[k] : rows[l].h[k];
        std::printf(" %.4f | %.4f |", v.mean, v.std);
      }
      std::printf(" %.3f / %.3f | %.3f / %.3f | %.3f / %.3f |\n", paper[l][0], paper[l][1], paper[l][2], paper[l][3],
                  paper[l][4], paper[l][5]);
    }
  };
  std::printf("\n# Noise experiment (Fig. 8): 2144 points with Gaussian radial noise, one iteration\n");
  std::printf("\nMeshless: fast-marching oracle, default parameters but the projector's bandwidth, 3 s instead of "
              "1.5 s; the paper's rule with uniform weights, and the midpoint rule.  Loop: CGAL, the convex hull of "
              "the directions.\n");
  table("Table 2: h = |x|, mean and standard deviation", false, paper_h);
  table("Table 3: ||Dh|| (k = 10), mean and standard deviation", true, paper_dh);
  std::printf("\n| noise | meshless h std / input's | meshless ||Dh|| mean / Loop's | midpoint h std / input's | "
              "midpoint ||Dh|| mean / Loop's | paper: h std / input's | paper: ||Dh|| / Loop's | meshless time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int l = 0; l < 3; ++l)
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", level_names[l],
                rows[l].h[2].std / rows[l].h[0].std, rows[l].dh[2].mean / rows[l].dh[1].mean,
                rows[l].h[3].std / rows[l].h[0].std, rows[l].dh[3].mean / rows[l].dh[1].mean,
                paper_h[l][5] / paper_h[l][1], paper_dh[l][4] / paper_dh[l][2], rows[l].seconds[2]);
}

int usage(const char* msg) {
  std::fprintf(stderr,
               "sphere_experiment: %s\nusage: sphere_experiment [--output DIR] [--weights uniform|reciprocal] "
               "[--seed S] [--size N] [--no-noise]\n",
               msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/sphere", weights_name = "uniform";
  std::uint64_t seed = 2;
  std::size_t size = 2144;
  bool noise = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-noise") {
      noise = false;
      continue;
    }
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
        const auto start = std::chrono::steady_clock::now();
        const Subdivision_report report = subdivide<CGAL::Parallel_tag>(p, oracle, masks);
        times.push_back(seconds_since(start));
        merged += report.merged[0];
        levels.push_back(std::move(p));
      }
    };
    std::vector<Point_vector<3>> meshless, midpoint;
    std::vector<double> meshless_time, midpoint_time;
    std::size_t merged = 0, midpoint_merged = 0;
    if (weights_name == "uniform")
      run(Natural_neighbour_masks<Uniform_weights>(), meshless, meshless_time, merged);
    else
      run(Natural_neighbour_masks<Reciprocal_distance_weights>(), meshless, meshless_time, merged);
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
    if (noise) noise_experiment(base, out_dir, seed);
    std::printf("\nPoint sets (PLY) and pictures (PNG) written to %s/\n", out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphere_experiment: %s\n", e.what());
    return 3;
  }
  return 0;
}
