// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_geodesics: the geodesic distances from one point of a point cloud
// to all its points, by fast marching in an offset band of the points (the
// fast-marching oracle of meshless subdivision, paper Sec. 4 and 6.2.1).
//
//   meshless_geodesics INPUT OUTPUT --source I [options]     (see --help)
//
// OUTPUT gets one number a line, the distance from point I to point j on
// line j + 1 (input order, counting from 0; line I + 1 is 0), written whole
// or not at all.  A band that does not connect the points is refused (exit
// 2, with a band radius that would connect them), so every point is reached;
// should a point still not be (it would be a defect), its line is `inf` and
// a warning says how many.
//
// Exit codes:
//   0  success
//   2  bad usage or bad input: an unknown option, missing arguments, a bad
//      value, a source index out of range, an input that cannot be read or is
//      refused (missing, empty, not numbers, NaN, too few points, duplicates,
//      a band that does not connect the points, ...), a grid beyond the
//      memory budget, an output that cannot be created (missing or read-only
//      directory, the same file as the input)
//   3  a failure while computing (running out of memory, an exception of the
//      oracle) or while writing the result
// Every non-zero exit prints on stderr what is wrong and what to change.

#include "tool_support.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
using namespace tool;

namespace {

struct Options {
  std::string input, output;
  long long source = -1;
  int dimension = 3;
  Band_options band;
  bool quiet = false;
};

// ---------------------------------------------------------------------------
// Command line

void print_help(std::ostream& os, const po::options_description& visible) {
  os << "usage: " << program << " INPUT OUTPUT --source I [options]\n\n"
     << "Computes the geodesic distance from point I of the point cloud INPUT to each of its points, by\n"
     << "fast marching in an offset band of the points (no mesh), and writes them to OUTPUT.\n\n"
     << "INPUT   .ply, .off, .xyz, .pwn (3D) or a column file (.xyz, .txt, .csv: the first m numbers\n"
     << "        of each line that is not blank and does not start with '#'); points are numbered from 0\n"
     << "OUTPUT  one number a line: line j+1 holds the distance from point I to point j (line I+1 is 0);\n"
     << "        any extension; written whole or not at all, never over INPUT\n\n"
     << visible << "\n"
     << Band_options::help() << "\n"
     << "Accuracy: the band's geodesics hug its inner side and come out shorter than the true ones on a\n"
     << "curved manifold, the more so the farther and the sparser: on the unit sphere, the mean relative\n"
     << "error beyond 0.3 was 3.6% with 400 well-spread points and 2.0% with 800 (a finer --grid-spacing\n"
     << "helps little; a denser sample does).\n"
     << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
}

/// parses the command line; returns false if only the help was asked for.
bool parse_command_line(int argc, char** argv, Options& o) {
  po::options_description visible("Options", 100, 50);
  visible.add_options()
      ("source", po::value<std::string>()->value_name("I"),
       "the index of the source point, from 0 to n-1 in input order (required)")
      ("dimension", po::value<std::string>()->value_name("m"), "ambient dimension of the points, 3 to 6 (default 3)")
      ("quiet,q", "do not report the parameters and phases on stderr")
      ("help,h", "print this help and exit");
  Band_options::add_to(visible);
  const po::variables_map vm = parse_arguments(
      join_negative_values(argc, argv,
                           {"--source", "--dimension", "--manifold-dimension", "--grid-spacing",
                            "--grid-spacing-factor", "--band-radius", "--memory-budget"}),
      visible);
  if (vm.count("help")) {
    print_help(std::cout, visible);
    return false;
  }
  if (!vm.count("input") || !vm.count("output"))
    throw Bad_input(std::string("missing ") + (vm.count("input") ? "OUTPUT" : "INPUT and OUTPUT") +
                    "; usage: " + program + " INPUT OUTPUT --source I [options] (see --help)");
  o.input = vm["input"].as<std::string>();
  o.output = vm["output"].as<std::string>();
  if (!vm.count("source"))
    throw Bad_input("missing --source I: give the index of the source point (from 0, in input order)");
  o.source = parse_integer("source", vm["source"].as<std::string>(), 0, std::numeric_limits<long long>::max(),
                           "a whole number >= 0 (the index of a point, from 0)");
  if (vm.count("dimension"))
    o.dimension = static_cast<int>(parse_integer("dimension", vm["dimension"].as<std::string>(), 3, 6,
                                                 "3, 4, 5 or 6 (the ambient dimension m of the points)"));
  o.band.read(vm, o.dimension);
  o.quiet = vm.count("quiet") > 0;
  return true;
}

// ---------------------------------------------------------------------------
// The run

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Progress_bar report(o.quiet);

  // the output first, so that no work is done for a result that cannot be written
  check_output_file(o.output);
  check_not_input(o.input, o.output);

  auto t = Clock::now();
  MS::Point_vector<m> points = read_input<m>(o.input);
  report.say("read " + std::to_string(points.size()) + " points of R^" + std::to_string(m) + " from '" + o.input +
             "' (" + format_seconds(seconds_since(t)) + ")");
  if (o.source >= static_cast<long long>(points.size()))
    throw Bad_input("--source " + std::to_string(o.source) + " is out of range: '" + o.input + "' holds " +
                    std::to_string(points.size()) + " points, numbered 0 to " + std::to_string(points.size() - 1));
  if (const auto d = MS::find_duplicate_points<m>(points))
    throw Bad_input("points " + std::to_string((*d)[0]) + " and " + std::to_string((*d)[1]) +
                    " (counting from 0) of '" + o.input +
                    "' are the same point; remove the duplicate points (the distances are written in input order, "
                    "one per point)");

  MS::Fast_marching_oracle_parameters parameters = o.band.parameters();
  // distances_from() marches afresh over the whole band: the per-point local
  // distance maps of reset() (which serve the subdivision) are not used, so
  // they are kept to a dx around each point
  parameters.map_extent_factor = 0.;
  parameters.map_margin = 1.;

  t = Clock::now();
  typedef MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> Oracle;
  std::unique_ptr<Oracle> oracle;
  try {
    oracle = std::make_unique<Oracle>(parameters, o.band.template projector<m>());
    oracle->reset(points);
  } catch (const std::invalid_argument& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what());
  } catch (const std::length_error& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what() +
                    o.band.memory_hint(oracle->statistics().grid_spacing));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, or lower "
                  "--memory-budget below the free memory");
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the band of the input failed: ") + e.what());
  }
  {
    report.say("band (manifold dimension " + std::to_string(o.band.manifold_dimension) + " in R^" +
               std::to_string(m) + "): " + describe_band(*oracle) + " (" + format_seconds(seconds_since(t)) + ")");
  }
  for (const std::string& w : oracle->warnings()) report.warn(w);

  t = Clock::now();
  std::vector<double> distances;
  try {
    distances = oracle->distances_from(static_cast<std::size_t>(o.source));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory marching from point " + std::to_string(o.source) +
                  "; increase --grid-spacing");
  } catch (const std::exception& e) {
    throw Failure("marching from point " + std::to_string(o.source) + " failed: " + e.what());
  }
  std::size_t unreached = 0;
  double farthest = 0.;
  for (double x : distances) {
    if (std::isfinite(x))
      farthest = std::max(farthest, x);
    else
      ++unreached;
  }
  {
    std::ostringstream os;
    os.precision(6);
    os << "distances from point " << o.source << ": the farthest point at " << farthest << " ("
       << format_seconds(seconds_since(t)) << ")";
    report.say(os.str());
  }
  if (unreached > 0)
    report.warn(std::to_string(unreached) + " point(s) were not reached from point " + std::to_string(o.source) +
                ": their lines are 'inf'; try a larger --band-radius or a smaller --grid-spacing");

  t = Clock::now();
  try {
    MS::write_values(o.output, distances);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'; nothing was written");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  report.say("wrote " + std::to_string(distances.size()) + " distances to '" + o.output + "' (" +
             format_seconds(seconds_since(t)) + ")");
  report.say("done in " + format_seconds(seconds_since(start)));
  return exit_success;
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("meshless_geodesics", "increase --grid-spacing or use fewer points", [&] {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    return dispatch_dimension(o.dimension, [&](auto m) { return run<decltype(m)::value>(o); });
  });
}
