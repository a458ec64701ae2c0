// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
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

#include "tool_support.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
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

namespace {

// The default oracle.
const char* const default_oracle = "fast-marching";

/// The distance oracles the tool knows, available in this build or not.
struct Oracle_entry {
  const char* name;
  bool available;
  const char* description;
};
const Oracle_entry oracle_table[] = {
    {"sphere", true, "the exact geometry of the unit sphere S^{m-1} of R^m (the points must lie on it)"},
    {"fast-marching", true,
     "any point cloud sampling a d-manifold of R^m (d = --manifold-dimension): natural neighbours and geodesic "
     "centroids by fast marching in an offset band of the points (the paper's method)"},
    {"extrinsic", true,
     "the natural neighbours of fast-marching, but each centroid is the projected weighted Euclidean centroid, "
     "without the descent to the geodesic one (the paper's Isis run): faster, close on dense samples, a baseline"},
};

struct Options {
  std::string input, output;
  int iterations = 1;
  std::string oracle = default_oracle;
  std::string weights = "uniform";
  std::string rule = "paper";
  int averaging_steps = 1;
  int dimension = 3;
  bool ascii = false;
  int threads = 0;  // 0: as many as TBB likes
  bool project_to_sphere = false;
  bool merge_duplicates = false;
  bool quiet = false;
  // the fast-marching and extrinsic oracles (0: chosen from the data of each level)
  Band_options band;
  // the intrinsic farthest point simplification run first (0: none)
  std::size_t simplify = 0;
};

/// Reports the phases of the subdivision on a progress bar, unless quiet; warnings always.
class Reporter {
 public:
  explicit Reporter(bool quiet) : bar_(quiet) {}

  void say(const std::string& line) { bar_.say(line); }
  void warn(const std::string& line) { bar_.warn(line); }

  /// the subdivision's progress callback
  bool progress(const MS::Progress& p) {
    if (!bar_.active() || p.iteration != iteration_ || phase_ != p.phase) {
      iteration_ = p.iteration;
      iterations_ = p.iterations;
      phase_ = p.phase;
      const std::string name = phase_ == "neighbours" ? "natural neighbours" : phase_;
      bar_.start("  iteration " + std::to_string(iteration_) + "/" + std::to_string(iterations_) + ": " + name,
                 phase_ != "neighbours");
    }
    bar_.update(p.fraction);
    return true;
  }
  /// a phase outside the subdivision (the simplification)
  Progress_bar& bar() { return bar_; }

  /// closes the phase under way, if any.
  void end_phase() { bar_.finish(); }

  /// describes the phase under way, for a failure message.
  std::string where() const {
    if (iteration_ == 0) return "before the first iteration";
    return "in iteration " + std::to_string(iteration_) + " (" + phase_ + ")";
  }

 private:
  Progress_bar bar_;
  int iteration_ = 0, iterations_ = 0;
  std::string phase_;
};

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
             "simplification for its natural neighbours.",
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
      ("threads", po::value<std::string>()->value_name("T"), "use at most T threads, T >= 1; 1 runs sequentially (default: all)")
      ("project-to-sphere", "sphere: project points off the unit sphere onto it (with a warning) instead of refusing them")
      ("merge-duplicates", "merge repeated points (keeping the first, with a warning) instead of refusing them")
      ("quiet,q", "do not report the phases on stderr")
      ("help,h", "print this help and exit");
  Band_options::add_to(visible, "fast-marching, extrinsic: ");
  const po::variables_map vm =
      parse_arguments(join_negative_values(argc, argv,
                                           {"--iterations", "--averaging-steps", "--dimension", "--threads",
                                            "--grid-spacing", "--grid-spacing-factor", "--band-radius",
                                            "--memory-budget", "--manifold-dimension", "--simplify"}),
                      visible);
  if (vm.count("help")) {
    print_help(std::cout, visible);
    return false;
  }
  if (!vm.count("input") || !vm.count("output"))
    throw Bad_input(std::string("missing ") + (vm.count("input") ? "OUTPUT" : "INPUT and OUTPUT") +
                    "; usage: " + program + " INPUT OUTPUT [options] (see --help)");
  o.input = vm["input"].as<std::string>();
  o.output = vm["output"].as<std::string>();
  if (vm.count("iterations"))
    o.iterations = parse_int("iterations", vm["iterations"].as<std::string>(), 0, 1000000, "a whole number >= 0");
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
  o.quiet = vm.count("quiet") > 0;
  return true;
}

// ---------------------------------------------------------------------------
// The run

/// refuses a run whose result cannot fit in the memory of the machine.
template <int m>
void check_memory(const Options& o, std::size_t n) {
  double points = static_cast<double>(n);
  for (int i = 0; i < o.iterations; ++i) points *= 4.;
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

/// A `DistanceOracle` that reports on stderr, after each reset, the band its
/// fast-marching `Oracle` chose (unless quiet) and its warnings (always).
/// A band beyond the memory budget, at any level, and bad input at the first
/// reset (the input points) become `Bad_input`.
template <class Oracle>
class Reporting_oracle {
 public:
  static constexpr int dimension = Oracle::dimension;
  Reporting_oracle(Oracle& oracle, Reporter& report, const Options& options)
      : oracle_(oracle), report_(report), options_(options) {}
  void reset(const MS::Point_vector<dimension>& points, MS::Centroid_use use = MS::Centroid_use::any) {
    reset(points, nullptr, use);
  }
  /// resets with the natural neighbours `pairs` when given.
  void reset(const MS::Point_vector<dimension>& points, const std::vector<std::array<std::size_t, 2>>* pairs,
             MS::Centroid_use use = MS::Centroid_use::any) {
    const auto start = Clock::now();
    const bool input = resets_++ == 0;
    const std::string where = input ? "'" + options_.input + "'" +
                                          (options_.simplify ? " simplified to " + std::to_string(points.size()) +
                                                                   " points"
                                                             : std::string()) +
                                          ": "
                                    : "the band of the " + std::to_string(points.size()) +
                                          " points of a level of the subdivision: ";
    try {
      if (pairs)
        oracle_.reset(points, *pairs);
      else
        oracle_.reset(points, use);
    } catch (const std::length_error& e) {
      throw Bad_input(where + e.what() + options_.band.memory_hint(oracle_.statistics().grid_spacing));
    } catch (const std::invalid_argument& e) {
      if (input) throw Bad_input(where + e.what());
      throw;  // the subdivision made points the oracle refuses: a failure while computing
    }
    describe(seconds_since(start));
  }
  /// reports the band of the last reset, which took `seconds`.
  void describe(double seconds) const {
    report_.say("  " + options_.oracle + " oracle on " + std::to_string(oracle_.number_of_points()) +
                " points: " + describe_band(oracle_) + " (" + format_seconds(seconds) + ")");
    for (const std::string& w : oracle_.warnings()) report_.warn(w);
  }
  std::size_t number_of_points() const { return oracle_.number_of_points(); }
  const MS::Point_vector<dimension>& points() const { return oracle_.points(); }
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const { return oracle_.natural_neighbors(i); }
  double geodesic_distance(std::size_t i, std::size_t j) const { return oracle_.geodesic_distance(i, j); }
  MS::Vector<dimension> weighted_centroid(const std::vector<std::size_t>& indices,
                                          const std::vector<double>& weights) const {
    return oracle_.weighted_centroid(indices, weights);
  }

 private:
  Oracle& oracle_;
  Reporter& report_;
  const Options& options_;
  int resets_ = 0;
};

template <class ConcurrencyTag, int m, class Oracle, class Weights>
bool run_engine(MS::Point_vector<m>& points, Oracle& oracle, const Weights& weights,
                const MS::Subdivision_options& so) {
  return MS::subdivide<ConcurrencyTag>(points, oracle, weights, so);
}

/// subdivides `points`, whose natural neighbours `oracle` holds already.
template <int m, class Oracle, class Weights>
void subdivide_points(const Options& o, Reporter& report, MS::Point_vector<m>& points, Oracle& oracle,
                      const Weights& weights) {
  MS::Subdivision_options so;
  so.iterations = o.iterations;
  so.averaging_steps = o.averaging_steps;
  so.oracle_is_reset = true;
  so.callback = [&report](const MS::Progress& p) { return report.progress(p); };
  const std::size_t n = points.size();
  const auto start = Clock::now();
  report.say("subdividing: " + std::to_string(o.iterations) + " iteration(s), " + (o.rule == "midpoint" ? std::string("midpoint rule") : o.weights + " weights") + ", " +
             std::to_string(o.averaging_steps) + " averaging step(s), " + o.oracle + " oracle");
  try {
#ifdef CGAL_LINKED_WITH_TBB
    // (run() limits the threads of TBB to --threads)
    if (o.threads == 1)
      run_engine<CGAL::Sequential_tag, m>(points, oracle, weights, so);
    else
      run_engine<CGAL::Parallel_tag, m>(points, oracle, weights, so);
#else
    if (o.threads > 1) report.warn("this build has no TBB: running on one thread");
    run_engine<CGAL::Sequential_tag, m>(points, oracle, weights, so);
#endif
  } catch (const std::bad_alloc&) {
    report.end_phase();
    throw Failure("ran out of memory " + report.where() +
                  "; use fewer iterations or fewer input points (each iteration multiplies the points by about 4)");
  } catch (const Bad_input&) {
    // a band beyond the memory budget, refused before allocating (Reporting_oracle)
    report.end_phase();
    throw;
  } catch (const std::exception& e) {
    report.end_phase();
    throw Failure("the subdivision failed " + report.where() + ": " + e.what() +
                  "; check the input points, or try fewer iterations");
  }
  report.end_phase();
  report.say("subdivided " + std::to_string(n) + " -> " + std::to_string(points.size()) + " points (" +
             format_seconds(seconds_since(start)) + ")");
}

template <int m, class Oracle>
void subdivide_with_weights(const Options& o, Reporter& report, MS::Point_vector<m>& points, Oracle& oracle) {
  if (o.rule == "midpoint")
    subdivide_points<m>(o, report, points, oracle, MS::Midpoint_masks());
  else if (o.weights == "reciprocal")
    subdivide_points<m>(o, report, points, oracle, MS::Reciprocal_distance_weights());
  else
    subdivide_points<m>(o, report, points, oracle, MS::Uniform_weights());
}

/// finds the repeated points: refuses them, or merges them with --merge-duplicates.
template <int m>
void handle_duplicates(const Options& o, Reporter& report, MS::Point_vector<m>& points,
                       const std::string& after) {
  const auto d = MS::find_duplicate_points<m>(points);
  if (!d) return;
  if (!o.merge_duplicates)
    throw Bad_input("points " + std::to_string((*d)[0]) + " and " + std::to_string((*d)[1]) +
                    " (counting from 0) of '" + o.input + "' are the same point " + describe<m>(points[(*d)[0]]) +
                    after + "; remove the duplicate points, or pass --merge-duplicates to keep the first of each");
  const std::size_t before = points.size();
  const std::size_t removed = MS::merge_duplicate_points<m>(points);
  report.warn("merged " + std::to_string(removed) + " duplicate point" + (removed == 1 ? "" : "s") + after +
              " (kept the first of each): " + std::to_string(before) + " -> " + std::to_string(points.size()) +
              " points");
}

/// with --simplify N: replaces `points` by N of them chosen by intrinsic
/// farthest point simplification and returns the natural-neighbour pairs of
/// its geodesic Voronoi diagram (empty without --simplify).
template <int m>
std::vector<std::array<std::size_t, 2>> simplify_input(const Options& o, Reporter& report, MS::Point_vector<m>& points) {
  if (o.simplify == 0) return {};
  if (o.simplify > points.size())
    throw Bad_input("--simplify " + std::to_string(o.simplify) + " asks for more points than the " +
                    std::to_string(points.size()) + " of '" + o.input + "': give N below " +
                    std::to_string(points.size()) + ", or drop --simplify");
  MS::Farthest_point_simplification_parameters sp;
  sp.size = o.simplify;
  const MS::Farthest_point_simplification_result r =
      simplify_points<m>(points, sp, o.input, o.band, report.bar(),
                         "simplifying " + std::to_string(points.size()) + " -> " + std::to_string(o.simplify) +
                             " points");
  std::ostringstream os;
  os.precision(4);
  os << "  band of the input: grid spacing dx = " << r.grid_spacing << ", band radius r = " << r.band_radius << ", "
     << r.band_vertices << " band vertices; covering radius " << r.covering_radius << ", "
     << r.natural_neighbor_pairs.size() << " natural-neighbour pairs";
  report.say(os.str());
  MS::Point_vector<m> base;
  base.reserve(r.indices.size());
  for (std::size_t i : r.indices) base.push_back(points[i]);
  points.swap(base);
  return r.natural_neighbor_pairs;
}

/// the sphere oracle: puts the points on the unit sphere, or refuses them.
template <int m>
void run_sphere(const Options& o, Reporter& report, MS::Point_vector<m>& points) {
  const double tolerance = 1e-9;  // the oracle's default
  std::size_t projected = 0;
  if (o.project_to_sphere) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double r = points[i].norm();
      if (std::abs(r - 1.) <= tolerance) continue;
      if (r == 0. || !std::isfinite(r))
        throw Bad_input("point " + std::to_string(i) + " (counting from 0) of '" + o.input +
                        "' is at the origin: it cannot be projected onto the sphere; remove it");
      points[i] /= r;
      ++projected;
    }
    if (projected > 0)
      report.warn("projected " + std::to_string(projected) + " of " + std::to_string(points.size()) +
                  " points onto the unit sphere (--project-to-sphere)");
  }
  handle_duplicates<m>(o, report, points, projected > 0 ? " after the projection onto the sphere" : "");
  simplify_input<m>(o, report, points);  // (the exact oracle computes its own neighbours)

  const auto start = Clock::now();
  MS::Exact_sphere_oracle<m> oracle(MS::Off_sphere_policy::refuse, tolerance);
  try {
    oracle.reset(points);
  } catch (const std::invalid_argument& e) {
    std::string message = std::string("'") + o.input + "': " + e.what();
    if (message.find("not on the unit sphere") != std::string::npos)
      message += " (--project-to-sphere does so radially)";
    throw Bad_input(message);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory computing the natural neighbours of the input; use fewer input points");
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the natural neighbours of the input failed: ") + e.what());
  }
  report.say("natural neighbours of the input, sphere oracle (" + format_seconds(seconds_since(start)) + ")");
  subdivide_with_weights<m>(o, report, points, oracle);
}

/// the fast-marching and extrinsic oracles (`Oracle`): the band of the input,
/// then the subdivision.
template <int m, class Oracle>
void run_point_cloud(const Options& o, Reporter& report, MS::Point_vector<m>& points) {
  handle_duplicates<m>(o, report, points, "");
  std::unique_ptr<Oracle> oracle;
  try {
    oracle = std::make_unique<Oracle>(o.band.parameters(), o.band.template projector<m>());
  } catch (const std::invalid_argument& e) {
    throw Bad_input(e.what());
  }
  const std::vector<std::array<std::size_t, 2>> pairs = simplify_input<m>(o, report, points);
  Reporting_oracle<Oracle> reporting(*oracle, report, o);
  report.say("natural neighbours of the " + std::string(o.simplify ? "base points" : "input") + ", " + o.oracle +
             " oracle (manifold dimension " + std::to_string(o.band.manifold_dimension) + " in R^" +
             std::to_string(m) + ")" + (o.simplify ? ", from the simplification's Voronoi diagram" : ""));
  try {
    reporting.reset(points, o.simplify ? &pairs : nullptr);
  } catch (const Bad_input&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, lower "
                  "--memory-budget below the free memory, or use fewer input points");
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the natural neighbours of the input failed: ") + e.what());
  }
  subdivide_with_weights<m>(o, report, points, reporting);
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

  // Each oracle prepares the points its own way, then subdivides them.
  if (o.oracle == "sphere") {
    run_sphere<m>(o, report, points);
  } else if (o.oracle == "fast-marching") {
    run_point_cloud<m, MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag>>(
        o, report, points);
  } else if (o.oracle == "extrinsic") {
    run_point_cloud<m, MS::Extrinsic_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag>>(
        o, report, points);
  } else {
    throw Bad_input("unknown oracle '" + o.oracle + "'; choose sphere, fast-marching or extrinsic");
  }

  t = Clock::now();
  try {
    MS::write_points<m>(o.output, points, o.ascii);
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory writing '" + o.output + "'; nothing was written");
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  std::error_code ec;
  const auto size = fs::file_size(o.output, ec);
  report.say("wrote " + std::to_string(points.size()) + " points to '" + o.output + "'" +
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
