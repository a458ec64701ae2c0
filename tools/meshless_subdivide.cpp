// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_subdivide: meshless subdivision of a point set from the command line.
//
//   meshless_subdivide INPUT OUTPUT [options]     (see --help)
//
// Exit codes:
//   0  success
//   2  bad usage or bad input: an unknown option, missing arguments, a bad
//      value, an option that does not apply to the oracle, an input that
//      cannot be read or is refused (missing, empty, not numbers, NaN,
//      truncated, too few points, off the sphere, duplicates, a band that
//      does not connect the points, ...), a grid beyond the memory budget,
//      an output that cannot be created (unsupported extension, missing or
//      read-only directory, the same file as the input)
//   3  a failure while computing (an exception of the engine or the oracle,
//      running out of memory) or while writing the result
// Every non-zero exit prints on stderr what is wrong and what to change.  The
// tool never writes over its input and never leaves a partial output file.
#include "meshless_subdivide.h"
#include "meshless_subdivide_run.h"
#include "meshless_subdivide_simplify.h"
#include "tool_version.h"

#include <CGAL/Meshless_subdivision/IO.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
using namespace tool;
using namespace tool::subdivide_tool;

namespace {

// ---------------------------------------------------------------------------
// Command line

void print_help(std::ostream& os, const po::options_description& visible) {
  os << "usage: " << program << " INPUT OUTPUT [options]\n\n"
     << "Subdivides the point set INPUT by meshless subdivision (Moenning et al., Graphical Models 2007)\n"
     << "and writes the result to OUTPUT.  Each iteration maps n points on a closed surface to about 4n.\n\n"
     << "INPUT   .ply, .off, .xyz, .pwn (3D) or a column file (.xyz, .txt, .csv: the first m numbers\n"
     << "        of each line that is not blank and does not start with '#')\n"
     << "OUTPUT  .ply (binary, or ASCII with --ascii) or .xyz / .txt (columns, full precision);\n"
     << "        written whole or not at all, never over INPUT\n\n"
     << visible << "\n"
     << "Oracles:\n";
  for (const Oracle_entry& o : oracle_table)
    os << wrap(std::string(o.name) + (std::string(o.name) == default_oracle ? " (default)" : "") + ": " +
                   o.description + (o.available ? "" : " [not available in this build yet]"),
               "  ", "      ");
  os << "\n"
     << wrap("With --simplify N, the input is first reduced to N of its points by intrinsic farthest point "
             "simplification (each point chosen the farthest, in geodesic distance in the band of the input, "
             "from those chosen before); the first iteration reuses the geodesic Voronoi diagram of that "
             "simplification for its natural neighbours. The tool warns when 1% of the input's points lie more "
             "than 1% of its bounding-box diagonal from the surface of the base set (the subdivision follows that "
             "surface), and names the base size that would do.",
             "", "")
     << "\n"
     << wrap("The fast-marching and extrinsic oracles choose their band on the points of each level:", "", "")
     << Band_options::help()
     << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
}

/// parses the command line; returns false if only the help was asked for.
bool parse_command_line(int argc, char** argv, Options& o) {
  po::options_description visible("Options", 100, 50);
  visible.add_options()
      ("iterations", po::value<std::string>()->value_name("N"), "iterations of subdivision, N >= 0 (default 1)")
      ("output-size", po::value<std::string>()->value_name("N"),
       "subdivide to N points instead: whole iterations while they stay under N, then a last refinement "
       "that inserts only the points needed, at the longest natural-neighbour pairs spread over the surface, "
       "then the averaging (N >= the input points; not with --iterations)")
      ("oracle", po::value<std::string>()->value_name("NAME"),
       (std::string("distance oracle: sphere, fast-marching or extrinsic (default ") + default_oracle + ")").c_str())
      ("weights", po::value<std::string>()->value_name("W"), "weights of the rules: uniform or reciprocal (default uniform)")
      ("rule", po::value<std::string>()->value_name("R"),
       "subdivision rule: paper (centroids of natural neighbourhoods, the paper's Sec. 5.2) or midpoint "
       "(geodesic midpoints, then a partial averaging; beyond the paper, more regular) (default paper)")
      ("averaging-steps", po::value<std::string>()->value_name("K"), "averaging steps after each refinement, K >= 0 (default 1)")
      ("dimension", po::value<std::string>()->value_name("m"), "ambient dimension of the points, 3 to 6 (default 3)")
      ("simplify", po::value<std::string>()->value_name("N"),
       "first reduce the input to N of its points by intrinsic farthest point simplification, N >= 3 "
       "(default: no simplification)")
      ("ascii", "write a PLY OUTPUT as ASCII instead of binary")
      ("no-normals", "write the points alone: without it, a PLY OUTPUT of a surface in R^3 holds the unit normal "
       "of each point (nx ny nz, from the oracle's frame of the surface, oriented outward)")
      ("threads", po::value<std::string>()->value_name("T"), "use at most T threads, T >= 1; 1 runs sequentially (default: all)")
      ("project-to-sphere", "sphere: project points off the unit sphere onto it (with a warning) instead of refusing them")
      ("merge-duplicates", "merge repeated points (keeping the first, with a warning) instead of refusing them")
      ("drop-outliers", "fast-marching, extrinsic: leave the isolated points (outliers) out of OUTPUT; without it "
       "they are set aside before the band is built (with a warning) and copied to the end of OUTPUT unchanged")
      ("keep-outliers", "fast-marching, extrinsic: subdivide the isolated points with the rest instead of setting "
       "them aside (the band then reaches them)")
      ("expect-connected", "fast-marching, extrinsic: refuse a cloud of several separate parts; without it each "
       "part is subdivided on its own and the outputs follow each other in OUTPUT")
      ("quiet,q", "do not report the phases on stderr")
      ("version", "print the version and the licence, and exit")
      ("help,h", "print this help and exit");
  Band_options::add_to(visible, "fast-marching, extrinsic: ");
  const po::variables_map vm =
      parse_arguments(join_negative_values(argc, argv,
                                           {"--iterations", "--output-size", "--averaging-steps", "--dimension", "--threads",
                                            "--grid-spacing", "--grid-spacing-factor", "--band-radius",
                                            "--memory-budget", "--manifold-dimension", "--simplify",
                                            "--max-band-vertices-per-point", "--chart-neighbors"}),
                      visible);
  if (vm.count("help")) {
    print_help(std::cout, visible);
    return false;
  }
  if (vm.count("version")) {
    print_version(std::cout, program);
    return false;
  }
  if (!vm.count("input") || !vm.count("output"))
    throw Bad_input(std::string("missing ") + (vm.count("input") ? "OUTPUT" : "INPUT and OUTPUT") +
                    "; usage: " + program + " INPUT OUTPUT [options] (see --help)");
  o.input = vm["input"].as<std::string>();
  o.output = vm["output"].as<std::string>();
  if (vm.count("iterations"))
    o.iterations = parse_int("iterations", vm["iterations"].as<std::string>(), 0, 1000000, "a whole number >= 0");
  if (vm.count("output-size")) {
    if (vm.count("iterations"))
      throw Bad_input("give --iterations or --output-size, not both: --output-size N chooses the iterations "
                      "that reach N points");
    o.output_size = static_cast<std::size_t>(parse_integer("output-size", vm["output-size"].as<std::string>(), 1,
                                                           1000000000000, "a whole number >= 1 (the points wanted)"));
  }
  if (vm.count("averaging-steps"))
    o.averaging_steps =
        parse_int("averaging-steps", vm["averaging-steps"].as<std::string>(), 0, 1000000, "a whole number >= 0");
  if (vm.count("dimension"))
    o.dimension = parse_int("dimension", vm["dimension"].as<std::string>(), 3, 6,
                            "3, 4, 5 or 6 (the ambient dimension m of the points)");
  if (vm.count("threads"))
    o.threads = parse_int("threads", vm["threads"].as<std::string>(), 1, 4096,
                          "a whole number >= 1 (1 runs sequentially)");
  if (vm.count("weights")) {
    o.weights = vm["weights"].as<std::string>();
    if (o.weights != "uniform" && o.weights != "reciprocal")
      throw Bad_input("unknown weights '" + o.weights + "'; choose --weights uniform or --weights reciprocal");
  }
  if (vm.count("rule")) {
    o.rule = vm["rule"].as<std::string>();
    if (o.rule != "paper" && o.rule != "midpoint")
      throw Bad_input("unknown rule '" + o.rule + "'; choose --rule paper or --rule midpoint");
    if (o.rule == "midpoint" && vm.count("weights"))
      throw Bad_input("--weights applies to --rule paper only; the midpoint rule has its own weights");
  }
  if (vm.count("oracle")) o.oracle = vm["oracle"].as<std::string>();
  const Oracle_entry* chosen = nullptr;
  for (const Oracle_entry& e : oracle_table)
    if (o.oracle == e.name) chosen = &e;
  if (!chosen) throw Bad_input("unknown oracle '" + o.oracle + "'; choose sphere, fast-marching or extrinsic");
  if (!chosen->available)
    throw Bad_input("the " + o.oracle +
                    " oracle is not available in this build yet; use --oracle sphere for points on the unit sphere");
  if (o.oracle == "sphere") {
    for (const char* band_option :
         {"manifold-dimension", "grid-spacing", "grid-spacing-factor", "band-radius", "memory-budget"})
      if (vm.count(band_option))
        throw Bad_input(std::string("--") + band_option +
                        " applies to the fast-marching and extrinsic oracles only; the sphere oracle is exact "
                        "and has no band: drop the option, or choose --oracle fast-marching");
  } else if (vm.count("project-to-sphere")) {
    throw Bad_input("--project-to-sphere applies to --oracle sphere only; the " + o.oracle +
                    " oracle takes the points as they are, on any manifold: drop the option, or add --oracle sphere");
  }
  o.band.read(vm, o.dimension);
  if (vm.count("simplify"))
    o.simplify = static_cast<std::size_t>(parse_integer("simplify", vm["simplify"].as<std::string>(), 3,
                                                        1000000000, "a whole number >= 3 (the number of base points)"));
  o.ascii = vm.count("ascii") > 0;
  o.project_to_sphere = vm.count("project-to-sphere") > 0;
  o.merge_duplicates = vm.count("merge-duplicates") > 0;
  if (vm.count("drop-outliers") && vm.count("keep-outliers"))
    throw Bad_input("--drop-outliers and --keep-outliers contradict each other: pass one of them");
  if ((vm.count("drop-outliers") || vm.count("keep-outliers")) && o.oracle == "sphere")
    throw Bad_input("the sphere oracle sets no point aside: drop --drop-outliers and --keep-outliers, or choose "
                    "--oracle fast-marching");
  o.outliers = vm.count("drop-outliers") ? Outliers::drop : vm.count("keep-outliers") ? Outliers::keep : Outliers::copy;
  o.expect_connected = vm.count("expect-connected") > 0;
  if (o.expect_connected && o.oracle == "sphere")
    throw Bad_input("the sphere oracle has no band and no parts: drop --expect-connected, or choose --oracle "
                    "fast-marching");
  o.quiet = vm.count("quiet") > 0;
  o.normals = o.dimension == 3 && MS::internal::lower_extension(o.output) == ".ply" && !vm.count("no-normals") &&
              (o.oracle == "sphere" || o.band.manifold_dimension == 2);
  return true;
}
// ---------------------------------------------------------------------------
// The run

/// refuses a run whose result cannot fit in the memory of the machine.
template <int m>
void check_memory(const Options& o, std::size_t n) {
  double points = static_cast<double>(n);
  for (int i = 0; i < o.iterations; ++i) points *= 4.;
  if (o.output_size) {
    if (o.output_size < n)
      throw Bad_input("--output-size " + std::to_string(o.output_size) + " is below the " + std::to_string(n) +
                      " input points; the subdivision only adds points: ask for at least " + std::to_string(n));
    points = static_cast<double>(o.output_size);
  }
  const double bytes = points * m * sizeof(double) * 2.;  // a lower bound: the result and one copy
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return;
  const double memory = static_cast<double>(pages) * static_cast<double>(page);
  if (bytes > memory) {
    std::ostringstream os;
    os.precision(3);
    os << o.iterations << " iterations on " << n << " points would make about " << points
       << " points, needing more than " << format_bytes(bytes) << " of memory; this machine has "
       << format_bytes(memory) << ": use fewer iterations (each multiplies the points by about 4)";
    throw Bad_input(os.str());
  }
}

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Reporter report(o.quiet);
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(o.threads));
#endif

  // the output first, so that no work is done for a result that cannot be written
  try {
    MS::check_output_path<m>(o.output);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
  check_not_input(o.input, o.output);

  auto t = Clock::now();
  MS::Point_vector<m> points = read_input<m>(o.input);
  report.say("read " + std::to_string(points.size()) + " points of R^" + std::to_string(m) + " from '" + o.input +
             "' (" + format_seconds(seconds_since(t)) + ")");
  check_memory<m>(o, o.simplify ? std::min(o.simplify, points.size()) : points.size());
  // the input's per-point properties (PLY: colours, intensities, ...), carried to a PLY output
  Options with = o;
  Property_store store;
  MS::Point_properties properties;
  try {
    properties = MS::read_point_properties<m>(o.input);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
  if (properties.size() > 0 && MS::internal::lower_extension(o.output) != ".ply") {
    std::string names;
    for (const std::string& name : properties.names) names += (names.empty() ? "" : ", ") + name;
    report.warn("the per-point properties of '" + o.input + "' (" + names + ") are not written to '" + o.output +
                "', whose format holds coordinates and normals only; write a .ply to keep them");
  } else {
    if (!properties.not_read.empty()) {
      std::string names;
      for (const std::string& name : properties.not_read) names += (names.empty() ? "'" : ", '") + name + "'";
      report.warn("the vertex propert" + std::string(properties.not_read.size() == 1 ? "y " : "ies ") + names +
                  " of '" + o.input + "' " + (properties.not_read.size() == 1 ? "is a list" : "are lists") +
                  ", which cannot be averaged: left out of the output");
    }
    if (properties.size() > 0) {
      std::string names;
      for (const std::string& name : properties.names) names += (names.empty() ? "" : ", ") + name;
      report.say("carrying " + std::to_string(properties.size()) + " propert" +
                 (properties.size() == 1 ? "y" : "ies") + " of the input to the output (" + names +
                 "): each new point takes the weighted average of its neighbourhood's, with the centroid's weights");
      store = Property_store(points, std::move(properties));
      with.properties = &store;
    }
  }

  // Each oracle prepares the points its own way, then subdivides them.
  MS::Point_vector<m> normals;
  if (o.oracle == "sphere") {
    run_sphere<m>(with, report, points, normals);
  } else if (o.oracle == "fast-marching") {
    run_fast_marching<m>(with, report, points, normals);
  } else if (o.oracle == "extrinsic") {
    run_extrinsic<m>(with, report, points, normals);
  } else {
    throw Bad_input("unknown oracle '" + o.oracle + "'; choose sphere, fast-marching or extrinsic");
  }

  t = Clock::now();
  try {
    if (!store.empty())
      MS::write_points_with_properties<m>(o.output, points, o.normals ? normals : MS::Point_vector<m>(),
                                          store.output<m>(points), o.ascii);
    else if (o.normals)
      MS::write_points_with_normals<m>(o.output, points, normals, o.ascii);
    else
      MS::write_points<m>(o.output, points, o.ascii);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'; nothing was written");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  std::error_code ec;
  const auto size = fs::file_size(o.output, ec);
  report.say("wrote " + std::to_string(points.size()) + " points" + (o.normals ? " with normals" : "") +
             (store.empty() ? "" : std::string(o.normals ? " and " : " with ") + "properties") + " to '" +
             o.output + "'" +
             (ec ? std::string() : ", " + format_bytes(static_cast<double>(size))) + " (" +
             format_seconds(seconds_since(t)) + ")");
  report.say("done in " + format_seconds(seconds_since(start)));
  return exit_success;
}
}  // namespace

int main(int argc, char** argv) {
  return run_main("meshless_subdivide", "use fewer iterations or fewer input points", [&] {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    return dispatch_dimension(o.dimension, [&](auto m) { return run<decltype(m)::value>(o); });
  });
}
