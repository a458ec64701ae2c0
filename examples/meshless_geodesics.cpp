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

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const char* const program = "meshless_geodesics";
constexpr int exit_success = 0;
constexpr int exit_bad_input = 2;
constexpr int exit_failure = 3;

/// Bad usage or bad input: exit 2.
struct Bad_input : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A failure while computing or writing: exit 3.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string input, output;
  long long source = -1;
  int dimension = 3;
  int manifold_dimension = 2;
  double grid_spacing = 0.;  // 0: chosen from the data
  double band_radius = 0.;   // 0: chosen from the data
  double memory_budget_gib = MS::Fast_marching_oracle_parameters().memory_budget_gib;
  bool quiet = false;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.1f s", s);
  return buf;
}

std::string format_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

/// prints `line` on stderr unless quiet.
struct Reporter {
  bool quiet;
  void say(const std::string& line) const {
    if (!quiet) std::cerr << line << std::endl;
  }
  void warn(const std::string& line) const { std::cerr << program << ": warning: " << line << std::endl; }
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
     << "By default the grid spacing is dx = " << MS::Fast_marching_oracle_parameters().grid_spacing_factor
     << " times the mean nearest-neighbour distance and the band radius\n"
     << "r = the largest distance to a third nearest neighbour plus 2 dx; both are reported on stderr.  A\n"
     << "band that does not connect the points is refused with a radius that would connect them, so every\n"
     << "point gets a finite distance.  The oracle's warnings (such as noise larger than the band) are\n"
     << "printed even with --quiet.\n\n"
     << "Accuracy: the band's geodesics hug its inner side and come out shorter than the true ones on a\n"
     << "curved manifold, the more so the farther and the sparser: on the unit sphere, the mean relative\n"
     << "error beyond 0.3 was 3.6% with 400 well-spread points and 2.0% with 800 (a finer --grid-spacing\n"
     << "helps little; a denser sample does).\n"
     << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
}

/// returns `text` as a whole number in [lo, hi], or throws Bad_input naming the option.
long long parse_integer(const std::string& option, const std::string& text, long long lo, long long hi,
                        const std::string& what) {
  std::size_t used = 0;
  long long v = 0;
  bool ok = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == '+');
  if (ok) {
    try {
      v = std::stoll(text, &used);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || used != text.size() || v < lo || v > hi)
    throw Bad_input("--" + option + " must be " + what + "; got '" + text + "'");
  return v;
}

/// returns `text` as a finite number > 0, or throws Bad_input naming the option.
double parse_positive(const std::string& option, const std::string& text, const std::string& what) {
  double v = 0.;
  if (MS::internal::parse_double(text, v) != MS::internal::Number_status::ok || !(v > 0.))
    throw Bad_input("--" + option + " must be " + what + " > 0; got '" + text + "'");
  return v;
}

/// joins "--option -1" into "--option=-1", so that a negative value reaches
/// the value check instead of being taken for an option.
std::vector<std::string> join_negative_values(int argc, char** argv) {
  const char* valued[] = {"--source",       "--dimension",   "--manifold-dimension",
                          "--grid-spacing", "--band-radius", "--memory-budget"};
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    bool takes_value = false;
    for (const char* v : valued) takes_value = takes_value || a == v;
    if (takes_value && i + 1 < argc && argv[i + 1][0] == '-' &&
        (std::isdigit(static_cast<unsigned char>(argv[i + 1][1])) || argv[i + 1][1] == '.')) {
      args.push_back(a + "=" + argv[i + 1]);
      ++i;
    } else {
      args.push_back(a);
    }
  }
  return args;
}

/// parses the command line; returns false if only the help was asked for.
bool parse_command_line(int argc, char** argv, Options& o) {
  po::options_description visible("Options", 100, 50);
  visible.add_options()
      ("source", po::value<std::string>()->value_name("I"),
       "the index of the source point, from 0 to n-1 in input order (required)")
      ("dimension", po::value<std::string>()->value_name("m"), "ambient dimension of the points, 3 to 6 (default 3)")
      ("manifold-dimension", po::value<std::string>()->value_name("d"),
       "dimension of the sampled manifold, 1 to m-1 (default 2, a surface; 3 for S^3 in R^4)")
      ("grid-spacing", po::value<std::string>()->value_name("DX"),
       "grid spacing of the band, > 0 (default: from the data, see below)")
      ("band-radius", po::value<std::string>()->value_name("R"),
       "radius of the balls around the points that make the band, > 0 (default: from the data)")
      ("memory-budget", po::value<std::string>()->value_name("GIB"),
       (std::string("memory for the band grid, in GiB, > 0 (default ") +
        format_number(MS::Fast_marching_oracle_parameters().memory_budget_gib) + ")").c_str())
      ("quiet,q", "do not report the parameters and phases on stderr")
      ("help,h", "print this help and exit");
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>())("output", po::value<std::string>());
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(join_negative_values(argc, argv))
                  .options(all)
                  .positional(positional)
                  .style(po::command_line_style::unix_style ^ po::command_line_style::allow_guessing)
                  .run(),
              vm);
    po::notify(vm);
  } catch (const po::too_many_positional_options_error&) {
    throw Bad_input("too many arguments: give exactly INPUT and OUTPUT, then options (see --help)");
  } catch (const po::error& e) {
    throw Bad_input(std::string(e.what()) + "; run '" + program + " --help' for the options");
  }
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
  if (vm.count("manifold-dimension"))
    o.manifold_dimension = static_cast<int>(
        parse_integer("manifold-dimension", vm["manifold-dimension"].as<std::string>(), 1, o.dimension - 1,
                      "a whole number from 1 to " + std::to_string(o.dimension - 1) +
                          " (below the ambient dimension " + std::to_string(o.dimension) + " of --dimension)"));
  if (vm.count("grid-spacing"))
    o.grid_spacing = parse_positive("grid-spacing", vm["grid-spacing"].as<std::string>(), "a length");
  if (vm.count("band-radius"))
    o.band_radius = parse_positive("band-radius", vm["band-radius"].as<std::string>(), "a length");
  if (vm.count("memory-budget"))
    o.memory_budget_gib = parse_positive("memory-budget", vm["memory-budget"].as<std::string>(), "a number of GiB");
  o.quiet = vm.count("quiet") > 0;
  return true;
}

/// returns true if `a` and `b` name the same file (or would).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec1, ec2;
  if (fs::exists(a, ec1) && fs::exists(b, ec2)) {
    const bool eq = fs::equivalent(a, b, ec1);
    if (!ec1) return eq;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec1), ec1);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec2), ec2);
  return !ec1 && !ec2 && ca == cb;
}

void on_signal(int sig) {
  MS::remove_unfinished_output();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// returns the hint that follows a grid of spacing `dx` refused for the memory budget.
std::string memory_hint(const Options& o, double dx) {
  return " (the budget is --memory-budget " + format_number(o.memory_budget_gib) +
         " GiB: raise it if the machine has the memory, or coarsen the grid, e.g. --grid-spacing " +
         format_number(2. * dx) + ", twice the spacing " + format_number(dx) + " of this band)";
}

// ---------------------------------------------------------------------------
// The run

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  const Reporter report{o.quiet};

  // the output first, so that no work is done for a result that cannot be written
  try {
    std::error_code ec;
    if (fs::is_directory(o.output, ec))
      throw std::invalid_argument("cannot write '" + o.output + "': it is a directory; give a file name");
    MS::internal::check_writable_location(o.output);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
  if (same_file(o.input, o.output))
    throw Bad_input("OUTPUT '" + o.output + "' is the same file as INPUT '" + o.input +
                    "'; the tool never writes over its input: choose another output path");

  auto t = Clock::now();
  MS::Point_vector<m> points;
  try {
    points = MS::read_points<m>(o.input, static_cast<std::size_t>(m + 1));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory reading '" + o.input + "'");
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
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

  MS::Fast_marching_oracle_parameters parameters;
  parameters.grid_spacing = o.grid_spacing;
  parameters.band_radius = o.band_radius;
  parameters.memory_budget_gib = o.memory_budget_gib;
  parameters.manifold_dimension = o.manifold_dimension;
  // distances_from() marches afresh over the whole band: the per-point local
  // distance maps of reset() (which serve the subdivision) are not used, so
  // they are kept to a dx around each point
  parameters.map_extent_factor = 0.;
  parameters.map_margin = 1.;
  MS::Alexa_adamson_parameters projection;
  projection.manifold_dimension = o.manifold_dimension;

  t = Clock::now();
  std::unique_ptr<MS::Fast_marching_oracle<m>> oracle;
  try {
    oracle = std::make_unique<MS::Fast_marching_oracle<m>>(parameters, MS::Alexa_adamson_projector<m>(projection));
    oracle->reset(points);
  } catch (const std::invalid_argument& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what());
  } catch (const std::length_error& e) {
    throw Bad_input(std::string("'") + o.input + "': " + e.what() + memory_hint(o, oracle->grid_spacing()));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, or lower "
                  "--memory-budget below the free memory");
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the band of the input failed: ") + e.what());
  }
  {
    std::ostringstream os;
    os.precision(4);
    os << "band (manifold dimension " << o.manifold_dimension << " in R^" << m
       << "): grid spacing dx = " << oracle->grid_spacing() << ", band radius r = " << oracle->band_radius()
       << ", band half-width " << oracle->surface_band_half_width() << ", " << oracle->number_of_band_vertices()
       << " band vertices (" << format_seconds(seconds_since(t)) << ")";
    report.say(os.str());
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
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);
  try {
    Options o;
    if (!parse_command_line(argc, argv, o)) return exit_success;
    switch (o.dimension) {
      case 3: return run<3>(o);
      case 4: return run<4>(o);
      case 5: return run<5>(o);
      case 6: return run<6>(o);
      default: throw Bad_input("--dimension must be 3, 4, 5 or 6");
    }
  } catch (const Bad_input& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return exit_bad_input;
  } catch (const Failure& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return exit_failure;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": error: ran out of memory; increase --grid-spacing or use fewer points" << std::endl;
    return exit_failure;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return exit_failure;
  } catch (...) {
    std::cerr << program << ": error: an unknown failure" << std::endl;
    return exit_failure;
  }
}
