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

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>
#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const char* const program = "meshless_subdivide";
constexpr int exit_success = 0;
constexpr int exit_bad_input = 2;
constexpr int exit_failure = 3;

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
  int manifold_dimension = 2;
  double grid_spacing = 0.;
  double band_radius = 0.;
  double memory_budget_gib = MS::Fast_marching_oracle_parameters().memory_budget_gib;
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

std::string format_bytes(double b) {
  const char* unit[] = {"B", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (b >= 1024 && u < 4) {
    b /= 1024;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : (b < 1e4 ? "%.1f %s" : "%.3g %s"), b, unit[u]);
  return buf;
}

/// Reports the phases on stderr, unless quiet; warnings always.
class Reporter {
 public:
  explicit Reporter(bool quiet) : quiet_(quiet), tty_(::isatty(2) != 0) {}

  void say(const std::string& line) const {
    if (!quiet_) std::cerr << line << std::endl;
  }
  void warn(const std::string& line) const { std::cerr << program << ": warning: " << line << std::endl; }

  /// the subdivision's progress callback
  bool progress(const MS::Progress& p) {
    if (p.iteration != iteration_ || phase_ != p.phase) {
      end_phase();
      iteration_ = p.iteration;
      iterations_ = p.iterations;
      phase_ = p.phase;
      phase_start_ = last_print_ = Clock::now();
      in_phase_ = true;
    }
    fraction_ = p.fraction;
    if (!quiet_ && tty_ && phase_ != "neighbours" && seconds_since(last_print_) > 0.25) {
      last_print_ = Clock::now();
      std::cerr << "\r" << label() << " " << static_cast<int>(100 * fraction_) << "%" << std::flush;
    }
    return true;
  }

  /// closes the phase under way, if any.
  void end_phase() {
    if (!in_phase_) return;
    in_phase_ = false;
    if (quiet_) return;
    std::cerr << (tty_ ? "\r" : "") << label();
    if (phase_ != "neighbours") std::cerr << " " << static_cast<int>(100 * fraction_) << "%";
    std::cerr << " (" << format_seconds(seconds_since(phase_start_)) << ")" << std::endl;
  }

  /// describes the phase under way, for a failure message.
  std::string where() const {
    if (iteration_ == 0) return "before the first iteration";
    return "in iteration " + std::to_string(iteration_) + " (" + phase_ + ")";
  }

 private:
  std::string label() const {
    std::string name = phase_ == "neighbours" ? "natural neighbours" : phase_;
    return "  iteration " + std::to_string(iteration_) + "/" + std::to_string(iterations_) + ": " + name;
  }

  bool quiet_, tty_;
  int iteration_ = 0, iterations_ = 0;
  std::string phase_;
  double fraction_ = 0.;
  bool in_phase_ = false;
  Clock::time_point phase_start_, last_print_;
};

// ---------------------------------------------------------------------------
// Command line

/// returns `text` broken into lines of at most 100 characters, the first
/// starting with `first`, the others with `indent`.
std::string wrap(const std::string& text, const std::string& first, const std::string& indent) {
  std::istringstream words(text);
  std::string out, line = first, word;
  bool empty = true;
  while (words >> word) {
    if (!empty && line.size() + 1 + word.size() > 100) {
      out += line + "\n";
      line = indent;
      empty = true;
    }
    line += (empty ? "" : " ") + word;
    empty = false;
  }
  return out + line + "\n";
}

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
     << wrap("The fast-marching and extrinsic oracles choose, on the points of each level, the grid spacing "
             "dx = " + format_number(MS::Fast_marching_oracle_parameters().grid_spacing_factor) +
                 " times the mean nearest-neighbour distance and the band radius r = the largest distance to a "
                 "third nearest neighbour plus 2 dx; --grid-spacing and --band-radius fix them for every level "
                 "instead.  The chosen values (and the half-width of the thin band kept around the surface, and "
                 "the number of grid vertices in the band) are reported on stderr, and the oracle's warnings "
                 "(such as noise larger than the band) always.  A band that does not connect the points is "
                 "refused with a radius that would; a grid beyond --memory-budget is refused before it is "
                 "allocated.",
             "", "")
     << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
}

/// returns `text` as an int in [lo, hi], or throws Bad_input naming the option.
int parse_int(const std::string& option, const std::string& text, int lo, int hi, const std::string& what) {
  std::size_t used = 0;
  long v = 0;
  bool ok = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-' || text[0] == '+');
  if (ok) {
    try {
      v = std::stol(text, &used);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || used != text.size() || v < lo || v > hi)
    throw Bad_input("--" + option + " must be " + what + "; got '" + text + "'");
  return static_cast<int>(v);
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
  const char* valued[] = {"--iterations",   "--averaging-steps", "--dimension",     "--threads",
                          "--grid-spacing", "--band-radius",     "--memory-budget", "--manifold-dimension"};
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
      ("iterations", po::value<std::string>()->value_name("N"), "iterations of subdivision, N >= 0 (default 1)")
      ("oracle", po::value<std::string>()->value_name("NAME"),
       (std::string("distance oracle: sphere, fast-marching or extrinsic (default ") + default_oracle + ")").c_str())
      ("weights", po::value<std::string>()->value_name("W"), "weights of the rules: uniform or reciprocal (default uniform)")
      ("rule", po::value<std::string>()->value_name("R"),
       "subdivision rule: paper (centroids of natural neighbourhoods, the paper's Sec. 5.2) or midpoint "
       "(geodesic midpoints, then a partial averaging; beyond the paper, more regular) (default paper)")
      ("averaging-steps", po::value<std::string>()->value_name("K"), "averaging steps after each refinement, K >= 0 (default 1)")
      ("dimension", po::value<std::string>()->value_name("m"), "ambient dimension of the points, 3 to 6 (default 3)")
      ("manifold-dimension", po::value<std::string>()->value_name("d"),
       "fast-marching, extrinsic: dimension of the sampled manifold, 1 to m-1 (default 2, a surface; "
       "3 for S^3 in R^4)")
      ("grid-spacing", po::value<std::string>()->value_name("DX"),
       "fast-marching, extrinsic: grid spacing of the band, > 0 (default: from the data, see below)")
      ("band-radius", po::value<std::string>()->value_name("R"),
       "fast-marching, extrinsic: radius of the balls around the points that make the band, > 0 "
       "(default: from the data, see below)")
      ("memory-budget", po::value<std::string>()->value_name("GIB"),
       (std::string("fast-marching, extrinsic: memory for the band grid and distance maps, in GiB, > 0 "
                    "(default ") + format_number(MS::Fast_marching_oracle_parameters().memory_budget_gib) + ")").c_str())
      ("ascii", "write a PLY OUTPUT as ASCII instead of binary")
      ("threads", po::value<std::string>()->value_name("T"), "use at most T threads, T >= 1; 1 runs sequentially (default: all)")
      ("project-to-sphere", "sphere: project points off the unit sphere onto it (with a warning) instead of refusing them")
      ("merge-duplicates", "merge repeated points (keeping the first, with a warning) instead of refusing them")
      ("quiet,q", "do not report the phases on stderr")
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
    for (const char* band_option : {"manifold-dimension", "grid-spacing", "band-radius", "memory-budget"})
      if (vm.count(band_option))
        throw Bad_input(std::string("--") + band_option +
                        " applies to the fast-marching and extrinsic oracles only; the sphere oracle is exact "
                        "and has no band: drop the option, or choose --oracle fast-marching");
  } else if (vm.count("project-to-sphere")) {
    throw Bad_input("--project-to-sphere applies to --oracle sphere only; the " + o.oracle +
                    " oracle takes the points as they are, on any manifold: drop the option, or add --oracle sphere");
  }
  if (vm.count("manifold-dimension")) {
    const int m = o.dimension;
    o.manifold_dimension =
        parse_int("manifold-dimension", vm["manifold-dimension"].as<std::string>(), 1, m - 1,
                  "a whole number from 1 to " + std::to_string(m - 1) + " (below the ambient dimension " +
                      std::to_string(m) + " of --dimension)");
  }
  if (vm.count("grid-spacing"))
    o.grid_spacing = parse_positive("grid-spacing", vm["grid-spacing"].as<std::string>(), "a length");
  if (vm.count("band-radius"))
    o.band_radius = parse_positive("band-radius", vm["band-radius"].as<std::string>(), "a length");
  if (vm.count("memory-budget"))
    o.memory_budget_gib = parse_positive("memory-budget", vm["memory-budget"].as<std::string>(), "a number of GiB");
  o.ascii = vm.count("ascii") > 0;
  o.project_to_sphere = vm.count("project-to-sphere") > 0;
  o.merge_duplicates = vm.count("merge-duplicates") > 0;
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

// ---------------------------------------------------------------------------
// The run

template <int m>
std::string describe(const MS::Vector<m>& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(";
  for (int i = 0; i < m; ++i) os << (i ? ", " : "") << p[i];
  return os.str() + ")";
}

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

/// returns the hint that follows a grid of spacing `dx` refused for the memory budget.
std::string memory_hint(const Options& o, double dx) {
  return " (the budget is --memory-budget " + format_number(o.memory_budget_gib) +
         " GiB: raise it if the machine has the memory, or coarsen the grid, e.g. --grid-spacing " +
         format_number(2. * dx) + ", twice the spacing " + format_number(dx) + " of this band)";
}

/// A `DistanceOracle` that reports on stderr, after each reset, the band its
/// fast-marching `Oracle` chose (unless quiet) and its warnings (always).
/// A band beyond the memory budget, at any level, and bad input at the first
/// reset (the input points) become `Bad_input`.
template <class Oracle>
class Reporting_oracle {
 public:
  static constexpr int dimension = Oracle::dimension;
  Reporting_oracle(Oracle& oracle, const Reporter& report, const Options& options)
      : oracle_(oracle), report_(report), options_(options) {}
  void reset(const MS::Point_vector<dimension>& points) {
    const auto start = Clock::now();
    const bool input = resets_++ == 0;
    const std::string where = input ? "'" + options_.input + "': "
                                    : "the band of the " + std::to_string(points.size()) +
                                          " points of a level of the subdivision: ";
    try {
      oracle_.reset(points);
    } catch (const std::length_error& e) {
      throw Bad_input(where + e.what() + memory_hint(options_, oracle_.grid_spacing()));
    } catch (const std::invalid_argument& e) {
      if (input) throw Bad_input(where + e.what());
      throw;  // the subdivision made points the oracle refuses: a failure while computing
    }
    describe(seconds_since(start));
  }
  /// reports the band of the last reset, which took `seconds`.
  void describe(double seconds) const {
    std::ostringstream os;
    os.precision(4);
    os << "  " << options_.oracle << " oracle on " << oracle_.number_of_points() << " points: grid spacing dx = "
       << oracle_.grid_spacing() << ", band radius r = " << oracle_.band_radius() << ", band half-width "
       << oracle_.surface_band_half_width() << ", " << oracle_.number_of_band_vertices() << " band vertices ("
       << format_seconds(seconds) << ")";
    report_.say(os.str());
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
  const Reporter& report_;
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
void handle_duplicates(const Options& o, const Reporter& report, MS::Point_vector<m>& points,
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

/// the settings of the fast-marching oracle from the options.
inline MS::Fast_marching_oracle_parameters band_parameters(const Options& o) {
  MS::Fast_marching_oracle_parameters p;
  p.grid_spacing = o.grid_spacing;
  p.band_radius = o.band_radius;
  p.memory_budget_gib = o.memory_budget_gib;
  p.manifold_dimension = o.manifold_dimension;
  return p;
}

/// the Alexa-Adamson projector for a manifold of the dimension of the options.
template <int m>
MS::Alexa_adamson_projector<m> band_projector(const Options& o) {
  MS::Alexa_adamson_parameters p;
  p.manifold_dimension = o.manifold_dimension;
  return MS::Alexa_adamson_projector<m>(p);
}

/// the fast-marching and extrinsic oracles (`Oracle`): the band of the input,
/// then the subdivision.
template <int m, class Oracle>
void run_point_cloud(const Options& o, Reporter& report, MS::Point_vector<m>& points) {
  handle_duplicates<m>(o, report, points, "");
  std::unique_ptr<Oracle> oracle;
  try {
    oracle = std::make_unique<Oracle>(band_parameters(o), band_projector<m>(o));
  } catch (const std::invalid_argument& e) {
    throw Bad_input(e.what());
  }
  Reporting_oracle<Oracle> reporting(*oracle, report, o);
  report.say("natural neighbours of the input, " + o.oracle + " oracle (manifold dimension " +
             std::to_string(o.manifold_dimension) + " in R^" + std::to_string(m) + ")");
  try {
    reporting.reset(points);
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
  check_memory<m>(o, points.size());

  // Each oracle prepares the points its own way, then subdivides them.
  if (o.oracle == "sphere") {
    run_sphere<m>(o, report, points);
  } else if (o.oracle == "fast-marching") {
    run_point_cloud<m, MS::Fast_marching_oracle<m>>(o, report, points);
  } else if (o.oracle == "extrinsic") {
    run_point_cloud<m, MS::Extrinsic_oracle<m>>(o, report, points);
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
    std::cerr << program << ": error: ran out of memory; use fewer iterations or fewer input points" << std::endl;
    return exit_failure;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return exit_failure;
  } catch (...) {
    std::cerr << program << ": error: an unknown failure" << std::endl;
    return exit_failure;
  }
}
