// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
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

#include "meshless_geodesics.h"
#include "meshless_geodesics_run.h"
#include "tool_version.h"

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
using namespace tool::geodesics_tool;

namespace {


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
      ("version", "print the version and the licence, and exit")
      ("help,h", "print this help and exit");
  Band_options::add_to(visible);
  const po::variables_map vm = parse_arguments(
      join_negative_values(argc, argv,
                           {"--source", "--dimension", "--manifold-dimension", "--grid-spacing",
                            "--grid-spacing-factor", "--band-radius", "--memory-budget", "--max-band-vertices-per-point", "--chart-neighbors"}),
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

}  // namespace

int main(int argc, char** argv) {
  return run_main("meshless_geodesics", "increase --grid-spacing or use fewer points", [&] {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    return dispatch_dimension(o.dimension, [&](auto m) { return run<decltype(m)::value>(o); });
  });
}
