// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_simplify: intrinsic farthest point simplification of a point
// cloud (Moenning and Dodgson; the base sets of the paper, Sec. 5.2): each
// point chosen is the input point farthest, in geodesic distance by fast
// marching in the offset band of the input, from those chosen before.
//
//   meshless_simplify INPUT OUTPUT (--size N | --spacing H) [options]     (see --help)
//
// OUTPUT gets the chosen input points, unchanged, in the order chosen
// (written whole or not at all); --indices FILE writes their indices in
// INPUT (from 0), one a line.
//
// Exit codes:
//   0  success
//   2  bad usage or bad input (an unknown option, a bad value, a size larger
//      than the input, an input that cannot be read or is refused, a band
//      that does not connect the points, a grid beyond the memory budget, an
//      output that cannot be created or is the input)
//   3  a failure while computing or writing
// Every non-zero exit prints on stderr what is wrong and what to change.

#include "meshless_simplify.h"
#include "meshless_simplify_run.h"
#include "tool_version.h"

#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
using namespace tool;
using namespace tool::simplify_tool;

namespace {


void print_help(std::ostream& os, const po::options_description& visible) {
  os << "usage: " << program << " INPUT OUTPUT (--size N | --spacing H) [options]\n\n"
     << "Chooses a base set among the points of INPUT by intrinsic farthest point simplification: each point\n"
     << "chosen is the input point farthest, in geodesic distance (fast marching in an offset band of the\n"
     << "points, no mesh), from those chosen before.  The points are selected, never moved.\n\n"
     << "INPUT   .ply, .off, .xyz, .pwn (3D) or a column file (.xyz, .txt, .csv: the first m numbers\n"
     << "        of each line that is not blank and does not start with '#')\n"
     << "OUTPUT  .ply (binary, or ASCII with --ascii) or .xyz / .txt: the chosen points in the order chosen;\n"
     << "        written whole or not at all, never over INPUT\n\n"
     << visible << "\n"
     << Band_options::help() << "\n"
     << wrap("The farthest-point guarantee: when the run stops with covering radius c (every input point within "
             "geodesic distance c of a chosen point), any two chosen points are at least c apart.  Both the "
             "covering radius and the time are reported on stderr.",
             "", "")
     << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
}

bool parse_command_line(int argc, char** argv, Options& o) {
  po::options_description visible("Options", 100, 50);
  visible.add_options()
      ("size", po::value<std::string>()->value_name("N"), "the number of points to choose, N >= 3")
      ("spacing", po::value<std::string>()->value_name("H"),
       "choose points until every input point is within geodesic distance H of one, H > 0")
      ("first", po::value<std::string>()->value_name("I"), "the index of the first point chosen (default 0)")
      ("indices", po::value<std::string>()->value_name("FILE"),
       "also write the indices in INPUT of the chosen points, one a line")
      ("dimension", po::value<std::string>()->value_name("m"), "ambient dimension of the points, 3 to 6 (default 3)")
      ("ascii", "write a PLY OUTPUT as ASCII instead of binary")
      ("quiet,q", "do not report the parameters and the progress on stderr")
      ("version", "print the version and the licence, and exit")
      ("help,h", "print this help and exit");
  Band_options::add_to(visible);
  const po::variables_map vm = parse_arguments(
      join_negative_values(argc, argv,
                           {"--size", "--spacing", "--first", "--dimension", "--manifold-dimension",
                            "--grid-spacing", "--grid-spacing-factor", "--band-radius", "--memory-budget", "--max-band-vertices-per-point", "--chart-neighbors"}),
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
                    "; usage: " + program + " INPUT OUTPUT (--size N | --spacing H) [options] (see --help)");
  o.input = vm["input"].as<std::string>();
  o.output = vm["output"].as<std::string>();
  if (vm.count("size") == vm.count("spacing"))
    throw Bad_input(vm.count("size") ? "give --size or --spacing, not both"
                                     : "missing --size N or --spacing H: say how many points to choose, or how "
                                       "close every input point must be to a chosen one");
  if (vm.count("size"))
    o.size = static_cast<std::size_t>(parse_integer("size", vm["size"].as<std::string>(), 3, 1000000000000LL,
                                                    "a whole number >= 3 (the number of points to choose)"));
  if (vm.count("spacing")) o.spacing = parse_positive("spacing", vm["spacing"].as<std::string>(), "a length");
  if (vm.count("first"))
    o.first = parse_integer("first", vm["first"].as<std::string>(), 0, std::numeric_limits<long long>::max(),
                            "a whole number >= 0 (the index of a point, from 0)");
  if (vm.count("indices")) o.indices = vm["indices"].as<std::string>();
  if (vm.count("dimension"))
    o.dimension = parse_int("dimension", vm["dimension"].as<std::string>(), 3, 6,
                            "3, 4, 5 or 6 (the ambient dimension m of the points)");
  o.band.read(vm, o.dimension);
  o.ascii = vm.count("ascii") > 0;
  o.quiet = vm.count("quiet") > 0;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("meshless_simplify", "increase --grid-spacing or use fewer points", [&] {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    return dispatch_dimension(o.dimension, [&](auto m) { return run<decltype(m)::value>(o); });
  });
}
