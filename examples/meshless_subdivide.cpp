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
//      value, an oracle that is not available, an input that cannot be read
//      or is refused (missing, empty, not numbers, NaN, truncated, too few
//      points, off the sphere, duplicates, ...), an output that cannot be
//      created (unsupported extension, missing or read-only directory, the
//      same file as the input)
//   3  a failure while computing (an exception of the engine or the oracle,
//      running out of memory) or while writing the result
// Every non-zero exit prints on stderr what is wrong and what to change.  The
// tool never writes over its input and never leaves a partial output file.

#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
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

// The default oracle.  Switch it to "fast-marching" once that oracle is available.
const char* const default_oracle = "sphere";

/// The distance oracles the tool knows, available in this build or not.
struct Oracle_entry {
  const char* name;
  bool available;
  const char* description;
};
const Oracle_entry oracle_table[] = {
    {"sphere", true, "the exact geometry of the unit sphere S^{m-1} of R^m (the points must lie on it)"},
    {"fast-marching", false, "geodesics of a general point cloud by fast marching"},
    {"extrinsic", false, "Euclidean distances and natural neighbours of R^m"},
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
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.1f s", s);
  return buf;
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
    os << "  " << o.name << (std::string(o.name) == default_oracle ? " (default)" : "") << ": " << o.description
       << (o.available ? "" : " [not available in this build yet]") << "\n";
  os << "\nExit codes: 0 success; 2 bad usage or bad input; 3 a failure while computing or writing.\n";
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

/// joins "--option -1" into "--option=-1", so that a negative value reaches
/// the value check instead of being taken for an option.
std::vector<std::string> join_negative_values(int argc, char** argv) {
  const char* valued[] = {"--iterations", "--averaging-steps", "--dimension", "--threads"};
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
      ("ascii", "write a PLY OUTPUT as ASCII instead of binary")
      ("threads", po::value<std::string>()->value_name("T"), "use at most T threads, T >= 1; 1 runs sequentially (default: all)")
      ("project-to-sphere", "project points off the unit sphere onto it (with a warning) instead of refusing them")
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
                            "3, 4, 5 or 6 (points on the unit sphere S^{m-1} of R^m)");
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
    std::unique_ptr<tbb::global_control> limit;
    if (o.threads > 1)
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(o.threads));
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

template <int m>
int run(const Options& o) {
  const auto start = Clock::now();
  Reporter report(o.quiet);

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
  } else {
    throw Bad_input("the " + o.oracle + " oracle is not available in this build yet; use --oracle sphere");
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
