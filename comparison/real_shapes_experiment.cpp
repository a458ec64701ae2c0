// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The real-shape experiment (after the paper's Sec. 6, Figs. 9-12): for each
// mesh of CGAL's data set, the dense cloud is the mesh's vertex set and the
// original surface is the mesh.  The cloud is simplified to a base set P0 by
// intrinsic farthest point simplification; P0 is subdivided twice by meshless
// subdivision (fast-marching oracle, the paper's rule, uniform weights; the
// first iteration reuses the simplification's geodesic Voronoi diagram) and
// twice by Loop subdivision of its advancing front mesh.  The table compares
// sizes, times, the distance of the points to the original surface (in % of
// its bounding-box diagonal) and the uniformity rho_hat of the Euclidean
// nearest-neighbour distances; pictures show P0, the meshless P2 and the
// Loop P2 from one view, and the nearest-neighbour distance histograms.
//
//   real_shapes_experiment [--data DIR] [--output DIR] [--shapes a,b,c] [--base-size N] [--threads T]
//                          [--memory-budget GIB] [--quiet]
//
// Everything is written atomically into the output directory: the table
// (real_shapes.md, also printed on stdout), the point sets (PLY), the base
// meshes (OFF) and the pictures (PNG).
//
// Exit codes: 0 success; 2 bad usage or bad input (an unknown option, a
// missing mesh); 3 a failure while computing or writing (the table then says
// which shape failed and why; the other shapes are still run).

#include "real_shapes_experiment.h"

#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/duplicate_points.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/metrics.h>
#include <CGAL/Meshless_subdivision/pictures.h>
#include <CGAL/Meshless_subdivision/subdivide.h>
#include <CGAL/Meshless_subdivision/surface_distance.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <functional>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
using namespace tool;

namespace real_shapes {

Set_measures measure(const MS::Point_vector<3>& pts, const MS::Surface_distance& surface, double seconds) {
  Set_measures m;
  m.size = pts.size();
  m.seconds = seconds;
  const std::vector<double> d = surface.distances<CGAL::Parallel_tag>(pts);
  m.distance = surface.statistics_of(d);
  if (!d.empty()) m.farthest = pts[std::size_t(std::max_element(d.begin(), d.end()) - d.begin())];
  const std::vector<double> rho = MS::rho_hat_up_to<3>(pts, 10, false);
  m.rho1 = rho[0];
  m.rho_mean = 0.;
  for (double r : rho) m.rho_mean += r / double(rho.size());
  return m;
}

/// returns the path of the mesh `name` under `dir` (DIR/name.off or DIR/meshes/name.off).

}  // namespace real_shapes

namespace {

using namespace real_shapes;


const Shape_entry shape_table[] = {
    // the default five.  The base sizes make the covering radius of P0 about
    // 0.6-0.8% of the bounding-box diagonal: both methods round sharp edges
    // and pull thin tips in by about that much (1.1-1.4 covering radii at
    // the worst point), so the largest distance stays under 1%.  (camel at
    // 7000, with --memory-budget 16: 46 min on one thread, peak 6.4 GB
    // resident, meshless P2 max 1.07%, Loop 0.94%; the worst meshless point
    // is still midway between two legs.)
    {"armadillo", "scanned organic, 26002 points", 6000, 180, 0},
    {"fandisk_large", "CAD part, sharp edges", 8000, 160, 30},
    {"camel", "thin legs and neck", 5000, 90, 0},
    {"knot1", "genus 1, nearby tubes", 1600, 0, 0},
    {"refined_elephant", "organic, genus 3, thin trunk, 44460 points", 6000, 0, 0},
    // others, on demand (--shapes).  fandisk and elephant: coarser meshes of
    // the same shapes (6475 and 2775 vertices), with the base sizes of the
    // first version of the experiment (covering radius 1.6% and 1.9%: the
    // largest distances pass 1%); anchor_dense: meshless P2 (2000-point
    // base) has points 2.2% off the surface, Loop's 1.4%; bunny00: a vertex
    // in its filled bottom lies 7 mean spacings from the others, the
    // simplification picks it second and the oracle finds it no natural
    // neighbour; rotor_small: its vertices lie on the edges of long thin CAD
    // triangles, not a sample of the surface
    {"fandisk", "CAD part, sharp edges", 2000, 160, 30},
    {"elephant", "organic, genus 3, thin trunk", 1500, 0, 0},
    {"anchor_dense", "CAD part, genus 4, sharp edges", 2000, 20, 35},
    {"bunny00", "scanned organic, 37706 points", 3000, 0, 0},
    {"diplodocus", "thin neck, tail and legs", 3000, 0, 0},
    {"rotor_small", "CAD, genus 1, vertices on the blade edges only", 1500, 90, 30},
};
const char* const default_shapes = "armadillo,fandisk_large,camel,knot1,refined_elephant";

const Shape_entry* find_shape(const std::string& name) {
  for (const Shape_entry& s : shape_table)
    if (name == s.name) return &s;
  return nullptr;
}

// ---------------------------------------------------------------------------
// One shape

std::string mesh_path(const std::string& dir, const std::string& name) {
  for (const std::string& p : {dir + "/" + name + ".off", dir + "/meshes/" + name + ".off",
                               dir + "/data/meshes/" + name + ".off"})
    if (fs::is_regular_file(p)) return p;
  throw Bad_input("no mesh '" + name + ".off' in '" + dir + "' (nor in its meshes/ or data/meshes/): give --data the "
                  "directory of CGAL's meshes (scripts/real_shapes.sh unpacks them from libcgal-demo's data.tar.gz)");
}

void run_shape(const Options& o, const Reporter& report, const Shape_entry& entry, const std::string& path,
               Shape_result& r) {
  const std::string out = o.output + "/" + entry.name;
  auto t = Clock::now();
  // 1. the mesh: the original surface, and its vertices, the dense cloud
  MS::Surface_distance::Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.number_of_faces() == 0)
    throw std::runtime_error("CGAL cannot read '" + path + "' as a polygon mesh (or it has no face)");
  r.mesh_faces = mesh.number_of_faces();
  r.closed = CGAL::is_closed(mesh);
  r.euler = long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) + long(mesh.number_of_faces());
  MS::Point_vector<3> dense;
  dense.reserve(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    dense.push_back(MS::Vector<3>(p.x(), p.y(), p.z()));
  }
  r.dense = dense.size();
  r.duplicates = MS::merge_duplicate_points<3>(dense);
  if (r.duplicates > 0)
    r.notes.push_back(std::to_string(r.duplicates) + " repeated vertices merged before the simplification");
  if (!r.closed) r.notes.push_back("the mesh is not closed");
  const MS::Surface_distance surface(mesh);
  r.diagonal = surface.bbox_diagonal();
  report.say(std::string(entry.name) + ": " + std::to_string(r.dense) + " vertices, " + std::to_string(r.mesh_faces) +
             " faces, " + (r.closed ? "closed" : "with border") + ", Euler characteristic " +
             std::to_string(r.euler) + " (" + fmt("%.2f", seconds_since(t)) + " s)");

  // 2. the base set and 3. meshless subdivision, two iterations
  const std::vector<MS::Point_vector<3>> meshless = meshless_levels(o, report, entry, dense, surface, out, r);
  const MS::Point_vector<3>& base = meshless[0];

  // 4. Loop subdivision of the advancing front mesh of P0, two iterations
  const std::vector<MS::Point_vector<3>> loop = loop_levels(report, base, surface, out, r);

  // where each method's P2 is farthest from the surface
  for (const auto& [method, set] : {std::pair<const char*, const Set_measures*>{"meshless", &r.meshless[1]},
                                    std::pair<const char*, const Set_measures*>{"Loop", &r.loop[1]}}) {
    const MS::Vector<3>& x = set->farthest;
    const MS::Vector<3> c = surface.closest_point(x);
    r.notes.push_back(std::string(method) + " P2: farthest from the surface at (" + fmt("%.4g", x[0]) + ", " +
                      fmt("%.4g", x[1]) + ", " + fmt("%.4g", x[2]) + "), " + pct(set->distance.max_percent()) +
                      "% of the diagonal from the surface point (" + fmt("%.4g", c[0]) + ", " + fmt("%.4g", c[1]) +
                      ", " + fmt("%.4g", c[2]) + "); 99% of its points within " + pct(set->distance.p99_percent()) +
                      "%");
  }

  // 5. pictures: one view for P0, meshless P2 and Loop P2; then coloured by
  //    the distance to the surface over [0, 1% of the diagonal]; and the
  //    nearest-neighbour distance histograms over one range
  t = Clock::now();
  const MS::Point_view view = MS::point_view(dense, MS::view_rotation(entry.yaw, entry.pitch));
  const int W = 560, H = 560;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double splat = 0.45;
  const auto render = [&](const MS::Point_vector<3>& p, const std::vector<double>* colour, double hi) {
    return MS::render_points_image(p, view, colour, W, H, colour ? 0. : nan, colour ? hi : nan, splat);
  };
  const MS::Point_vector<3>& mp2 = meshless[2];
  const MS::Point_vector<3>& lp2 = loop[2];
  const std::vector<MS::internal::Rgb_image> plain = {render(base, nullptr, 0.), render(mp2, nullptr, 0.),
                                                      render(lp2, nullptr, 0.)};
  MS::internal::write_png(out + "_P0.png", plain[0], std::string(entry.name) + " P0");
  MS::internal::write_png(out + "_meshless_P2.png", plain[1], std::string(entry.name) + " meshless P2");
  MS::internal::write_png(out + "_loop_P2.png", plain[2], std::string(entry.name) + " Loop P2");
  const double hi = 0.01 * r.diagonal;
  const std::vector<double> dm = surface.distances<CGAL::Parallel_tag>(mp2), dl = surface.distances<CGAL::Parallel_tag>(lp2);
  const std::vector<MS::internal::Rgb_image> coloured = {render(mp2, &dm, hi), render(lp2, &dl, hi)};
  MS::write_composition_png(
      out + "_comparison.png", {plain[0], plain[1], plain[2], coloured[0], coloured[1]},
      {"P0: " + std::to_string(base.size()) + " points", "meshless P2: " + std::to_string(mp2.size()),
       "Loop P2: " + std::to_string(lp2.size()), "meshless P2: distance 0-1%", "Loop P2: distance 0-1%"},
      std::string(entry.name) + " - P0, meshless P2, Loop P2; distance to the surface, 0 (blue) to 1% of the diagonal (red)",
      3, 2);
  // Fig. 4: the Euclidean distance to the nearest neighbour, over [0, 2.5 x the meshless mean]
  const std::vector<double> nb = MS::kth_neighbor_distances<3>(base, 1, false),
                            nm = MS::kth_neighbor_distances<3>(mp2, 1, false),
                            nl = MS::kth_neighbor_distances<3>(lp2, 1, false);
  const double mean_m = MS::mean_std(nm).mean;
  const MS::Histogram hm = MS::histogram(nm, 40, 0., 2.5 * mean_m), hl = MS::histogram(nl, 40, 0., 2.5 * mean_m);
  const MS::Histogram hb = MS::histogram(nb, 40, 0., 2.5 * MS::mean_std(nb).mean);
  MS::write_histogram_png(out + "_nn_histogram_P0.png", hb, "nearest-neighbour distance, P0");
  MS::write_histogram_png(out + "_nn_histogram_meshless_P2.png", hm, "nearest-neighbour distance, meshless P2");
  MS::write_histogram_png(out + "_nn_histogram_loop_P2.png", hl, "nearest-neighbour distance, Loop P2");
  const std::string range = "0-" + fmt("%.3g", 2.5 * mean_m);
  MS::write_composition_png(out + "_nn_histograms.png",
                            {MS::histogram_image(hb, 480, 270), MS::histogram_image(hm, 480, 270),
                             MS::histogram_image(hl, 480, 270)},
                            {"P0: 0-" + fmt("%.3g", 2.5 * MS::mean_std(nb).mean), "meshless P2: " + range,
                             "Loop P2: " + range},
                            std::string(entry.name) + " - nearest-neighbour distance", 3, 2);
  report.say("  pictures (" + fmt("%.1f", seconds_since(t)) + " s)");
}

// ---------------------------------------------------------------------------
// The table


std::string table(const std::vector<Shape_result>& results) {
  std::ostringstream os;
  os << "# Real-shape experiment\n\n"
     << "Dense cloud: the vertices of the mesh; original surface: the mesh.  P0: intrinsic farthest point "
        "simplification of the dense cloud.  Meshless: two iterations, fast-marching oracle (defaults), the paper's "
        "rule with uniform weights, the first iteration on the simplification's geodesic Voronoi diagram.  Loop: "
        "two iterations (CGAL) of the advancing front mesh of P0.  Distances: from the points to the mesh (AABB "
        "tree), in % of the mesh's bounding-box diagonal.  rho: rho_hat(1) of the Euclidean nearest-neighbour "
        "distances, and the mean of rho_hat(k) over k = 1..10.  Times: wall clock, 2 threads.\n\n";
  os << "## P2, side by side\n\n"
     << "| shape | kind | dense | P0 | simplification (s) | meshless P2 | time (s) | mean dist (%) | max dist (%) | "
        "rho(1) / mean rho | Loop P2 | time (s) | mean dist (%) | max dist (%) | rho(1) / mean rho |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) {
      os << "| " << r.name << " | " << r.kind << " | failed: " << r.error << " |||||||||||||\n";
      continue;
    }
    const Set_measures &m = r.meshless[1], &l = r.loop[1];
    os << "| " << r.name << " | " << r.kind << " | " << r.dense << " | " << r.base.size << " | "
       << fmt("%.1f", r.simplification_seconds) << " | " << m.size
       << " | "
       << fmt("%.1f", r.meshless[0].seconds + m.seconds) << " | " << pct(m.distance.mean_percent()) << " | "
       << pct(m.distance.max_percent()) << " | " << fmt("%.3f", m.rho1) << " / " << fmt("%.3f", m.rho_mean) << " | "
       << l.size << " | " << fmt("%.2f", r.loop[0].seconds + l.seconds) << " | " << pct(l.distance.mean_percent())
       << " | " << pct(l.distance.max_percent()) << " | " << fmt("%.3f", l.rho1) << " / " << fmt("%.3f", l.rho_mean)
       << " |\n";
  }
  os << "\n## Level by level\n\n"
     << "| shape | set | points | time (s) | mean dist (%) | rms dist (%) | 99th percentile (%) | max dist (%) | rho(1) "
        "| mean rho |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) continue;
    const auto row = [&](const char* set, const Set_measures& s) {
      os << "| " << r.name << " | " << set << " | " << s.size << " | " << fmt("%.2f", s.seconds) << " | "
         << pct(s.distance.mean_percent()) << " | " << pct(100. * s.distance.rms / s.distance.bbox_diagonal) << " | "
         << pct(s.distance.p99_percent()) << " | " << pct(s.distance.max_percent()) << " | " << fmt("%.3f", s.rho1) << " | " << fmt("%.3f", s.rho_mean)
         << " |\n";
    };
    row("P0", r.base);
    row("meshless P1", r.meshless[0]);
    row("meshless P2", r.meshless[1]);
    row("Loop P1", r.loop[0]);
    row("Loop P2", r.loop[1]);
  }
  os << "\n## Shapes and base meshes\n\n"
     << "| shape | faces | closed | Euler char. | bbox diagonal | P0 covering radius (%) | band vertices | "
        "AFSR triangles | AFSR left out | AFSR holes | AFSR Euler char. |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) continue;
    const auto& t = r.afsr.topology;
    os << "| " << r.name << " | " << r.mesh_faces << " | " << (r.closed ? "yes" : "no") << " | " << r.euler << " | "
       << fmt("%.4g", r.diagonal) << " | " << pct(100. * r.covering_radius / r.diagonal) << " | " << r.band_vertices
       << " | " << t.faces << " | " << r.afsr.unreferenced_points << " | " << t.border_cycles << " | "
       << t.euler_characteristic << " |\n";
  }
  bool any = false;
  for (const auto& r : results)
    for (const auto& n : r.notes) {
      if (!any) os << "\nNotes:\n\n";
      any = true;
      os << "- " << r.name << ": " << n << "\n";
    }
  os << "\nTargets: mean distance <= 0.2% and max distance <= 1% of the diagonal for the P2 of both methods.\n\n"
     << "| shape | meshless mean | meshless max | Loop mean | Loop max |\n|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) continue;
    const auto ok = [](double v, double target) { return std::string(v <= target ? "met" : "missed") + " (" + pct(v) + ")"; };
    os << "| " << r.name << " | " << ok(r.meshless[1].distance.mean_percent(), 0.2) << " | "
       << ok(r.meshless[1].distance.max_percent(), 1.) << " | " << ok(r.loop[1].distance.mean_percent(), 0.2) << " | "
       << ok(r.loop[1].distance.max_percent(), 1.) << " |\n";
  }
  return os.str();
}

// ---------------------------------------------------------------------------
// Command line

bool parse(int argc, char** argv, Options& o) {
  po::options_description desc("Options", 100, 50);
  desc.add_options()
      ("data", po::value<std::string>()->value_name("DIR"),
       "the directory of CGAL's meshes (NAME.off in DIR, DIR/meshes or DIR/data/meshes; default data/meshes)")
      ("output", po::value<std::string>()->value_name("DIR"), "the output directory (default out/real_shapes)")
      ("shapes", po::value<std::string>()->value_name("A,B,C"),
       (std::string("the shapes, comma-separated (default ") + default_shapes + ")").c_str())
      ("base-size", po::value<std::size_t>()->value_name("N"),
       "the size of every base set P0 (default: per shape, 1600 to 8000)")
      ("threads", po::value<int>()->value_name("T"), "use at most T threads (default: all)")
      ("memory-budget", po::value<double>()->value_name("GIB"),
       ("the memory budget of the bands and distance maps, in GiB (default " +
        fmt("%g", MS::Fast_marching_oracle_parameters().memory_budget_gib) + ")")
           .c_str())
      ("quiet,q", "do not report the phases on stderr")
      ("help,h", "print this help and exit");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv)
                  .options(desc)
                  .style(po::command_line_style::unix_style ^ po::command_line_style::allow_guessing)
                  .run(),
              vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw Bad_input(std::string(e.what()) + "; run '" + program + " --help' for the options");
  }
  if (vm.count("help")) {
    std::cout << "usage: " << program << " [options]\n\nThe real-shape experiment: intrinsic farthest point "
              << "simplification of the vertices of CGAL's meshes, two iterations of meshless and of Loop "
              << "subdivision, distances to the original mesh, uniformity, pictures.\n\n"
              << desc << "\nShapes known:";
    for (const Shape_entry& s : shape_table) std::cout << " " << s.name;
    std::cout << "\n";
    return false;
  }
  if (vm.count("data")) o.data = vm["data"].as<std::string>();
  if (vm.count("output")) o.output = vm["output"].as<std::string>();
  std::string list = vm.count("shapes") ? vm["shapes"].as<std::string>() : std::string(default_shapes);
  std::stringstream ss(list);
  for (std::string s; std::getline(ss, s, ',');)
    if (!s.empty()) {
      if (!find_shape(s)) {
        std::string known;
        for (const Shape_entry& e : shape_table) known += std::string(known.empty() ? "" : ", ") + e.name;
        throw Bad_input("unknown shape '" + s + "'; the shapes known are " + known);
      }
      o.shapes.push_back(s);
    }
  if (o.shapes.empty()) throw Bad_input("--shapes names no shape");
  if (vm.count("base-size")) {
    o.base_size = vm["base-size"].as<std::size_t>();
    if (o.base_size < 10) throw Bad_input("--base-size must be at least 10");
  }
  if (vm.count("threads")) {
    o.threads = vm["threads"].as<int>();
    if (o.threads < 1) throw Bad_input("--threads must be at least 1");
  }
  if (vm.count("memory-budget")) {
    o.memory_budget_gib = vm["memory-budget"].as<double>();
    if (!(o.memory_budget_gib > 0.)) throw Bad_input("--memory-budget must be positive");
  }
  o.quiet = vm.count("quiet") > 0;
  return true;
}

int run(const Options& o) {
  const Reporter report(o.quiet);
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(o.threads));
#endif
  // every mesh first, so that a missing one stops the run before any work
  std::vector<std::string> paths;
  for (const std::string& s : o.shapes) paths.push_back(mesh_path(o.data, s));
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output))
    throw Bad_input("cannot create the output directory '" + o.output + "': " + ec.message());

  const auto start = Clock::now();
  std::vector<Shape_result> results;
  bool failed = false;
  for (std::size_t k = 0; k < o.shapes.size(); ++k) {
    const Shape_entry& e = *find_shape(o.shapes[k]);
    Shape_result r;
    r.name = e.name;
    r.kind = e.kind;
    const auto t = Clock::now();
    try {
      run_shape(o, report, e, paths[k], r);
    } catch (const Bad_input&) {
      throw;
    } catch (const std::exception& ex) {
      r.error = ex.what();
      failed = true;
      std::cerr << program << ": " << e.name << " failed: " << ex.what() << std::endl;
    }
    report.say("  " + std::string(e.name) + " done in " + fmt("%.1f", seconds_since(t)) + " s");
    results.push_back(std::move(r));
  }
  const std::string text = table(results) + "\nTotal time: " + fmt("%.1f", seconds_since(start)) + " s.\n";
  MS::internal::write_atomically(o.output + "/real_shapes.md", [&](std::ostream& os) { os << text; });
  std::cout << text << std::flush;
  report.say("table, point sets and pictures written to " + o.output + "/");
  return failed ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("real_shapes_experiment", "use smaller base sets (--base-size)", [&] {
    Options o;
    if (!parse(argc, argv, o)) return exit_success;
    return run(o);
  });
}
