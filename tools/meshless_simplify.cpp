// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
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

#include "tool_support.h"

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

namespace {

struct Options {
  std::string input, output, indices;
  std::size_t size = 0;
  double spacing = 0.;
  long long first = 0;
  int dimension = 3;
  Band_options band;
  bool ascii = false;
  bool quiet = false;
};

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
      ("help,h", "print this help and exit");
  Band_options::add_to(visible);
  const po::variables_map vm = parse_arguments(
      join_negative_values(argc, argv,
                           {"--size", "--spacing", "--first", "--dimension", "--manifold-dimension",
                            "--grid-spacing", "--grid-spacing-factor", "--band-radius", "--memory-budget"}),
      visible);
  if (vm.count("help")) {
    print_help(std::cout, visible);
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

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Progress_bar report(o.quiet);
  try {
    MS::check_output_path<m>(o.output);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
  if (!o.indices.empty()) check_output_file(o.indices);
  check_not_input(o.input, o.output);
  if (!o.indices.empty()) {
    check_not_input(o.input, o.indices);
    if (same_file(o.output, o.indices))
      throw Bad_input("--indices '" + o.indices + "' is the same file as OUTPUT: choose another path");
  }

  auto t = Clock::now();
  const MS::Point_vector<m> points = read_input<m>(o.input);
  report.say("read " + std::to_string(points.size()) + " points of R^" + std::to_string(m) + " from '" + o.input +
             "' (" + format_seconds(seconds_since(t)) + ")");
  if (o.size > points.size())
    throw Bad_input("--size " + std::to_string(o.size) + " asks for more points than the " +
                    std::to_string(points.size()) + " of '" + o.input + "': give N <= " +
                    std::to_string(points.size()));
  if (o.first >= static_cast<long long>(points.size()))
    throw Bad_input("--first " + std::to_string(o.first) + " is out of range: '" + o.input + "' holds " +
                    std::to_string(points.size()) + " points, numbered 0 to " + std::to_string(points.size() - 1));
  if (const auto d = MS::find_duplicate_points<m>(points))
    throw Bad_input("points " + std::to_string((*d)[0]) + " and " + std::to_string((*d)[1]) +
                    " (counting from 0) of '" + o.input + "' are the same point " + describe<m>(points[(*d)[0]]) +
                    "; remove the duplicate points");

  MS::Farthest_point_simplification_parameters sp;
  sp.size = o.size;
  sp.spacing = o.spacing;
  sp.first = static_cast<std::size_t>(o.first);
  const MS::Farthest_point_simplification_result r = simplify_points<m>(
      points, sp, o.input, o.band, report,
      "simplifying " + std::to_string(points.size()) + " points" +
          (o.size ? " to " + std::to_string(o.size) : " to spacing " + format_number(o.spacing)));
  {
    std::ostringstream os;
    os.precision(4);
    os << "band (manifold dimension " << o.band.manifold_dimension << " in R^" << m
       << "): grid spacing dx = " << r.grid_spacing << ", band radius r = " << r.band_radius << ", "
       << r.band_vertices << " band vertices";
    report.say(os.str());
    std::ostringstream cs;
    cs.precision(6);
    cs << "chose " << r.indices.size() << " of " << points.size() << " points: covering radius " << r.covering_radius
       << " (every input point within that geodesic distance of a chosen one), "
       << r.natural_neighbor_pairs.size() << " natural-neighbour pairs (" << format_seconds(r.seconds) << ")";
    report.say(cs.str());
  }

  MS::Point_vector<m> chosen;
  chosen.reserve(r.indices.size());
  for (std::size_t i : r.indices) chosen.push_back(points[i]);
  t = Clock::now();
  try {
    MS::write_points<m>(o.output, chosen, o.ascii);
    if (!o.indices.empty()) {
      std::vector<double> values(r.indices.begin(), r.indices.end());
      MS::write_values(o.indices, values);
    }
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  report.say("wrote " + std::to_string(chosen.size()) + " points to '" + o.output + "'" +
             (o.indices.empty() ? std::string() : " and their indices to '" + o.indices + "'") + " (" +
             format_seconds(seconds_since(t)) + ")");
  report.say("done in " + format_seconds(seconds_since(start)));
  return exit_success;
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("meshless_simplify", "increase --grid-spacing or use fewer points", [&] {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    return dispatch_dimension(o.dimension, [&](auto m) { return run<decltype(m)::value>(o); });
  });
}
