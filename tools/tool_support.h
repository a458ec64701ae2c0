// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the command-line tools (meshless_subdivide, meshless_simplify,
// meshless_geodesics) share: exit codes and the two kinds of errors, number
// parsing that names the option, the options of the fast-marching band, the
// checks of INPUT and OUTPUT, the progress bar, and main()'s mapping of
// exceptions to exit codes.  Not part of the library's interface.

#ifndef MESHLESS_SUBDIVISION_TOOL_SUPPORT_H
#define MESHLESS_SUBDIVISION_TOOL_SUPPORT_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_parameters.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Fast_marching_statistics.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/duplicate_points.h>

#include <boost/program_options.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <utility>
#include <cstring>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <limits>
#include <type_traits>
#include <vector>

namespace tool {

namespace MS = CGAL::Meshless_subdivision;
namespace po = boost::program_options;
namespace fs = std::filesystem;

/// returns the message `text` of the library with the parameters it names
/// (`band_radius`, `grid_spacing`, ...) replaced by the tools' options that
/// set them (`--band-radius`, `--grid-spacing`, ...).
inline std::string with_options(std::string text) {
  static const std::pair<const char*, const char*> names[] = {
      {"band_radius", "--band-radius"},
      {"grid_spacing_factor", "--grid-spacing-factor"},
      {"grid_spacing", "--grid-spacing"},
      {"memory_budget_gib", "--memory-budget"},
      {"max_band_vertices_per_point", "--max-band-vertices-per-point"},
      {"chart_neighbors", "--chart-neighbors"},
      {"manifold_dimension", "--manifold-dimension"},
      {"say so (its dimension m)", "say so (--dimension)"},
      {"read it as points of dimension 3", "read it with --dimension 3"},
      {"read it with that dimension m", "read it with --dimension m"},
      {"set expect_connected to false", "drop --expect-connected"},
  };
  auto is_name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const auto& [name, option] : names) {
    const std::string from = name;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
      const bool starts = at == 0 || !is_name_char(text[at - 1]);
      const bool ends = at + from.size() == text.size() || !is_name_char(text[at + from.size()]);
      if (starts && ends) {
        text.replace(at, from.size(), option);
        at += std::strlen(option);
      } else {
        at += from.size();
      }
    }
  }
  return text;
}

/// the name of the running tool, for messages (set by `run_main()`)
inline const char* program = "";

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

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

inline std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.1f s", s);
  return buf;
}

inline std::string format_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

inline std::string format_bytes(double b) {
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

/// returns `text` broken into lines of at most 100 characters, the first
/// starting with `first`, the others with `indent`.
inline std::string wrap(const std::string& text, const std::string& first, const std::string& indent) {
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

/// returns `text` as a whole number in [lo, hi], or throws Bad_input naming the option.
inline long long parse_integer(const std::string& option, const std::string& text, long long lo, long long hi,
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

inline int parse_int(const std::string& option, const std::string& text, int lo, int hi, const std::string& what) {
  return static_cast<int>(parse_integer(option, text, lo, hi, what));
}

/// returns `text` as a finite number > 0, or throws Bad_input naming the option.
inline double parse_positive(const std::string& option, const std::string& text, const std::string& what) {
  double v = 0.;
  if (MS::internal::parse_double(text, v) != MS::internal::Number_status::ok || !(v > 0.))
    throw Bad_input("--" + option + " must be " + what + " > 0; got '" + text + "'");
  return v;
}

/// returns `text` as a finite number in [lo, hi], or throws Bad_input naming the option.
inline double parse_in_range(const std::string& option, const std::string& text, double lo, double hi,
                             const std::string& what) {
  double v = 0.;
  if (MS::internal::parse_double(text, v) != MS::internal::Number_status::ok || !(v >= lo && v <= hi))
    throw Bad_input("--" + option + " must be " + what + "; got '" + text + "'");
  return v;
}

/// joins "--option -1" into "--option=-1" for the options `valued`, so that a
/// negative value reaches the value check instead of being taken for an option.
inline std::vector<std::string> join_negative_values(int argc, char** argv, std::initializer_list<const char*> valued) {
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

/// parses `args` against `visible` options and the positional INPUT and
/// OUTPUT; unknown options and extra arguments become Bad_input.
inline po::variables_map parse_arguments(const std::vector<std::string>& args, const po::options_description& visible) {
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>())("output", po::value<std::string>());
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args)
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
  return vm;
}

/// The options of the fast-marching band, shared by the tools.
struct Band_options {
  int manifold_dimension = 2;
  double grid_spacing = 0.;         // 0: chosen from the data
  double grid_spacing_factor = 0.;  // 0: the oracle's default
  double band_radius = 0.;   // 0: chosen from the data
  double memory_budget_gib = MS::Fast_marching_oracle_parameters().memory_budget_gib;
  double max_band_vertices_per_point = MS::Fast_marching_oracle_parameters().max_band_vertices_per_point;
  int chart_neighbors = MS::Fast_marching_oracle_parameters().chart_neighbors;

  /// adds the options, each description starting with `prefix`.
  static void add_to(po::options_description& d, const std::string& prefix = std::string()) {
    d.add_options()
        ("manifold-dimension", po::value<std::string>()->value_name("d"),
         (prefix + "dimension of the sampled manifold, 1 to m-1 (default 2, a surface; 3 for S^3 in R^4)").c_str())
        ("grid-spacing", po::value<std::string>()->value_name("DX"),
         (prefix + "grid spacing of the band, > 0 and at most the mean nearest-neighbour distance (default: from the data, see below)").c_str())
        ("grid-spacing-factor", po::value<std::string>()->value_name("F"),
         (prefix + "grid spacing relative to each level's mean nearest-neighbour distance, > 0 and at most 1 (default " +
          format_number(MS::Fast_marching_oracle_parameters().grid_spacing_factor) +
          "; 0.5 is about 2.4 times faster and coarser, see below)").c_str())
        ("band-radius", po::value<std::string>()->value_name("R"),
         (prefix + "radius of the balls around the points that make the band, > 0 (default: from the data, see "
                   "below)").c_str())
        ("memory-budget", po::value<std::string>()->value_name("GIB"),
         (prefix + "memory for the band grid and distance maps, in GiB, > 0 (default " +
          format_number(MS::Fast_marching_oracle_parameters().memory_budget_gib) + ")").c_str())
        ("max-band-vertices-per-point", po::value<std::string>()->value_name("N"),
         (prefix + "refuse, before building it, a band of more than N grid vertices per point (and 2^22), >= 0, 0: no "
                   "limit (default " +
          format_number(MS::Fast_marching_oracle_parameters().max_band_vertices_per_point) +
          "; a surface in R^3 takes a few hundred)").c_str())
        ("chart-neighbors", po::value<std::string>()->value_name("K"),
         (prefix + "natural neighbours of a surface from the local charts of the K nearest points where every "
                   "chart is certified, else from the band, >= 0, 0: always from the band (default " +
          std::to_string(MS::Fast_marching_oracle_parameters().chart_neighbors) + ", see below)").c_str());
  }

  /// reads the options from `vm` for points of R^`dimension`.
  void read(const po::variables_map& vm, int dimension) {
    if (vm.count("manifold-dimension"))
      manifold_dimension =
          parse_int("manifold-dimension", vm["manifold-dimension"].as<std::string>(), 1, dimension - 1,
                    "a whole number from 1 to " + std::to_string(dimension - 1) + " (below the ambient dimension " +
                        std::to_string(dimension) + " of --dimension)");
    if (vm.count("grid-spacing"))
      grid_spacing = parse_positive("grid-spacing", vm["grid-spacing"].as<std::string>(), "a length");
    if (vm.count("grid-spacing-factor")) {
      if (vm.count("grid-spacing"))
        throw Bad_input("give --grid-spacing (a length) or --grid-spacing-factor (relative to the spacing of the "
                        "points), not both");
      grid_spacing_factor =
          parse_positive("grid-spacing-factor", vm["grid-spacing-factor"].as<std::string>(), "a number");
    }
    if (vm.count("band-radius"))
      band_radius = parse_positive("band-radius", vm["band-radius"].as<std::string>(), "a length");
    if (vm.count("memory-budget"))
      memory_budget_gib = parse_positive("memory-budget", vm["memory-budget"].as<std::string>(), "a number of GiB");
    if (vm.count("max-band-vertices-per-point"))
      max_band_vertices_per_point =
          parse_in_range("max-band-vertices-per-point", vm["max-band-vertices-per-point"].as<std::string>(), 0.,
                         std::numeric_limits<double>::max(), "a number >= 0 (0: no limit)");
    if (vm.count("chart-neighbors"))
      chart_neighbors = parse_int("chart-neighbors", vm["chart-neighbors"].as<std::string>(), 0, 1000,
                                  "a whole number from 0 to 1000 (0: the neighbours always from the band)");
  }

  /// the settings of the fast-marching oracle.
  MS::Fast_marching_oracle_parameters parameters() const {
    MS::Fast_marching_oracle_parameters p;
    apply(p);
    return p;
  }

  /// sets the settings of these options in `p`, leaving the others as they
  /// are (a simplification's band keeps its own defaults).
  void apply(MS::Fast_marching_oracle_parameters& p) const {
    p.grid_spacing = grid_spacing;
    if (grid_spacing_factor > 0.) p.grid_spacing_factor = grid_spacing_factor;
    p.band_radius = band_radius;
    p.memory_budget_gib = memory_budget_gib;
    p.max_band_vertices_per_point = max_band_vertices_per_point;
    p.chart_neighbors = chart_neighbors;
    p.manifold_dimension = manifold_dimension;
  }

  /// the settings of the Alexa-Adamson projector for a manifold of this dimension.
  MS::Alexa_adamson_parameters projection() const {
    MS::Alexa_adamson_parameters p;
    p.manifold_dimension = manifold_dimension;
    return p;
  }

  /// the hint that follows a grid of spacing `dx` refused for the memory
  /// budget (`dx` <= 0: the spacing is not known); empty when the refusal
  /// `what` is not the memory budget's (the band's vertex limit names its own remedies).
  std::string memory_hint(double dx, const std::string& what) const {
    if (what.find("GiB") == std::string::npos) return std::string();
    return " (the budget is --memory-budget " + format_number(memory_budget_gib) +
           " GiB: raise it if the machine has the memory, or coarsen the grid" +
           (dx > 0. ? ", e.g. --grid-spacing " + format_number(2. * dx) + ", twice the spacing " +
                          format_number(dx) + " of this band)"
                    : " with a larger --grid-spacing)");
  }

  /// the paragraph of --help on the defaults.
  static std::string help() {
    return wrap("The grid spacing is by default dx = " +
                    format_number(MS::Fast_marching_oracle_parameters().grid_spacing_factor) +
                    " times the mean nearest-neighbour distance of the points and the band radius r = the largest "
                    "distance to a third nearest neighbour plus 2 dx; --grid-spacing and --band-radius fix them "
                    "instead, and --grid-spacing-factor changes the factor: on the 2144-point sphere 0.5 makes "
                    "an iteration about 2.4 times faster, with 97.4% of the Delaunay edges found instead of 98.5% "
                    "and geodesic errors of 0.6% instead of 0.3% (see benchmark/bench_grid_spacing).  The chosen values (and the half-width of the thin band kept around the surface, "
                    "and the number of grid vertices in the band) are reported on stderr, and the oracle's "
                    "warnings (such as noise larger than the band) always.  A band that does not connect the "
                    "points is refused with a radius that would; a grid beyond --memory-budget, or a band of "
                    "more estimated vertices than --max-band-vertices-per-point times the points, is refused before "
                    "it is allocated; a grid spacing above the mean nearest-neighbour distance, a band radius above the "
                    "diameter of the points and fewer than 18 points are refused before any work.  The natural "
                    "neighbours of a surface come by default from the local chart of each point (its Delaunay "
                    "star among its --chart-neighbors nearest points, in its tangent plane) when every chart "
                    "is certified (no neighbour bends more than 14.5 degrees off the tangent plane, the star "
                    "is closed and no farther point can change it): the band is then built only if a "
                    "centroid or a distance needs it.  Noise, close sheets, thin parts, creases and open "
                    "boundaries leave the neighbours to the band's geodesic Voronoi diagram.",
                "", "");
  }
};

/// describes the band of an oracle, of statistics `s`, in one line.
inline std::string describe_band(const MS::Fast_marching_statistics& s) {
  std::ostringstream os;
  os.precision(4);
  if (s.chart_natural_neighbors && !s.band_built) {
    os << "natural neighbours from the local charts (every chart certified), no band built";
    return os.str();
  }
  if (!s.band_built) {
    // (the natural neighbours given: the simplification's)
    os << "natural neighbours given, no band built yet (it is built when a centroid or a distance needs it)";
    return os.str();
  }
  if (s.chart_natural_neighbors) os << "natural neighbours from the local charts; ";
  os << "grid spacing dx = " << s.grid_spacing << ", band radius r = " << s.band_radius << ", band half-width "
     << s.surface_band_half_width << ", " << s.band_vertices << " band vertices";
  return os.str();
}

/// returns true if `a` and `b` name the same file (or would).
inline bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec1, ec2;
  if (fs::exists(a, ec1) && fs::exists(b, ec2)) {
    const bool eq = fs::equivalent(a, b, ec1);
    if (!ec1) return eq;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec1), ec1);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec2), ec2);
  return !ec1 && !ec2 && ca == cb;
}

/// refuses an OUTPUT that is the same file as INPUT.
inline void check_not_input(const std::string& input, const std::string& output) {
  if (same_file(input, output))
    throw Bad_input("OUTPUT '" + output + "' is the same file as INPUT '" + input +
                    "'; the tool never writes over its input: choose another output path");
}

/// refuses an output file path that is a directory or cannot be created.
inline void check_output_file(const std::string& path) {
  try {
    std::error_code ec;
    if (fs::is_directory(path, ec))
      throw std::invalid_argument("cannot write '" + path + "': it is a directory; give a file name");
    MS::internal::check_writable_location(path);
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
}

/// reads the points of R^m of `path`, at least m + 1 of them.
template <int m>
MS::Point_vector<m> read_input(const std::string& path) {
  try {
    return MS::read_points<m>(path, static_cast<std::size_t>(m + 1));
  } catch (const std::bad_alloc&) {
    throw Failure("ran out of memory reading '" + path + "'");
  } catch (const std::exception& e) {
    throw Bad_input(e.what());
  }
}

template <int m>
std::string describe(const MS::Vector<m>& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(";
  for (int i = 0; i < m; ++i) os << (i ? ", " : "") << p[i];
  return os.str() + ")";
}

/// Messages on stderr and a progress bar for the phases of a long run: on a
/// terminal, one line redrawn in place (phase, bar, fraction, elapsed time);
/// otherwise plain lines, one when a phase ends and one every 10 s of a long
/// phase.  Warnings are printed even when quiet.
class Progress_bar {
 public:
  explicit Progress_bar(bool quiet) : quiet_(quiet), tty_(::isatty(2) != 0) {}
  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;
  ~Progress_bar() { finish(); }

  void say(const std::string& line) {
    if (quiet_) return;
    clear_line();
    std::cerr << line << std::endl;
  }
  void warn(const std::string& line) {
    clear_line();
    std::cerr << program << ": warning: " << with_options(line) << std::endl;
  }

  /// ends the phase under way, if any, and starts `phase`.
  void start(const std::string& phase, bool show_fraction = true) {
    finish();
    phase_ = phase;
    show_fraction_ = show_fraction;
    fraction_ = 0.;
    started_ = last_ = Clock::now();
    active_ = true;
  }
  /// the phase under way reached `fraction` (in [0, 1]).
  void update(double fraction) {
    if (!active_) return;
    fraction_ = std::min(1., std::max(0., fraction));
    if (quiet_) return;
    const double since = seconds_since(last_);
    if (tty_ ? since >= 0.2 : since >= 10.) {
      last_ = Clock::now();
      draw(false);
    }
  }
  /// ends the phase under way, if any, printing its time.
  void finish() {
    if (!active_) return;
    active_ = false;
    if (!quiet_) draw(true);
  }
  bool active() const { return active_; }
  const std::string& phase() const { return phase_; }
  double elapsed() const { return seconds_since(started_); }

 private:
  void draw(bool final) {
    const int percent = static_cast<int>(100. * fraction_ + 1e-9);
    if (tty_) {
      std::string bar;
      if (show_fraction_) {
        const int width = 24, full = static_cast<int>(width * fraction_ + 1e-9);
        bar = " [" + std::string(full, '#') + std::string(width - full, '.') + "] " + std::to_string(percent) + "%";
      }
      std::cerr << "\r\033[K" << phase_ << bar << "  " << format_seconds(elapsed()) << (final ? "\n" : "")
                << std::flush;
      drawn_ = !final;
    } else {
      std::cerr << phase_ << (show_fraction_ ? ": " + std::to_string(percent) + "%" : std::string()) << " ("
                << format_seconds(elapsed()) << ")" << std::endl;
    }
  }
  void clear_line() {
    if (drawn_) std::cerr << "\r\033[K";
    drawn_ = false;
    if (active_ && !quiet_ && tty_) last_ = Clock::now() - std::chrono::seconds(1);  // redraw at the next update
  }

  bool quiet_, tty_;
  std::string phase_;
  bool show_fraction_ = true, active_ = false, drawn_ = false;
  double fraction_ = 0.;
  Clock::time_point started_, last_;
};

/// the message written on stderr by `on_signal()` for the signal `sig`
/// (composed before any signal, as a handler may not allocate).
struct Signal_message {
  char text[256] = {};
  std::size_t size = 0;
};
inline Signal_message signal_messages[5];
inline constexpr int handled_signals[5] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};

/// removes the unfinished output, says so on stderr, and ends the process by
/// `sig` (SIGXFSZ: exit 3, without the core dump of its default action).
inline void on_signal(int sig) {
  MS::remove_unfinished_output();
  for (std::size_t k = 0; k < 5; ++k)
    if (handled_signals[k] == sig && signal_messages[k].size > 0) {
      const ssize_t written = ::write(2, signal_messages[k].text, signal_messages[k].size);
      (void)written;
    }
  if (sig == SIGXFSZ) ::_exit(exit_failure);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// installs `on_signal()` for SIGINT, SIGTERM, SIGHUP, SIGPIPE and SIGXFSZ,
/// except those that the process was started with ignored (by nohup, or a
/// shell's background job for SIGINT): they stay ignored (an ignored SIGPIPE
/// or SIGXFSZ makes the write fail instead, which removes the temporary file
/// as well).
inline void handle_signals() {
  const char* names[5] = {"SIGINT", "SIGTERM", "SIGHUP", "SIGPIPE", "SIGXFSZ"};
  const char* why[5] = {"interrupted", "terminated", "hung up", "its output pipe was closed",
                        "the file size limit (ulimit -f) was reached"};
  for (std::size_t k = 0; k < 5; ++k) {
    const std::string text = std::string("\n") + program + ": stopped by " + names[k] + " (" + why[k] +
                             "); an unfinished output, if any (a temporary file beside OUTPUT), was removed\n";
    const std::size_t n = std::min(text.size(), sizeof signal_messages[k].text);
    std::memcpy(signal_messages[k].text, text.data(), n);
    signal_messages[k].size = n;
    struct sigaction old_action;
    if (::sigaction(handled_signals[k], nullptr, &old_action) == 0 && old_action.sa_handler == SIG_IGN) continue;
    std::signal(handled_signals[k], on_signal);
  }
}

/// runs `body` (which returns an exit code) as the tool `name`: removes an
/// unfinished output on SIGINT, SIGTERM, SIGHUP, SIGPIPE and SIGXFSZ, and turns exceptions into
/// a message on stderr and exit code 2 (Bad_input) or 3 (anything else).
template <class Body>
int run_main(const char* name, const std::string& out_of_memory_hint, Body body) {
  program = name;
  handle_signals();
  try {
    return body();
  } catch (const Bad_input& e) {
    std::cerr << program << ": error: " << with_options(e.what()) << std::endl;
    return exit_bad_input;
  } catch (const Failure& e) {
    std::cerr << program << ": error: " << with_options(e.what()) << std::endl;
    return exit_failure;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": error: ran out of memory; " << out_of_memory_hint << std::endl;
    return exit_failure;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << with_options(e.what()) << std::endl;
    return exit_failure;
  } catch (...) {
    std::cerr << program << ": error: an unknown failure" << std::endl;
    return exit_failure;
  }
}

#ifndef MESHLESS_MAX_DIMENSION
#define MESHLESS_MAX_DIMENSION 6
#endif

/// calls `f(std::integral_constant<int, m>())` for the ambient dimension
/// `m` = `dimension` (3 to 6; up to the build's MESHLESS_MAX_DIMENSION) and
/// returns its exit code.
template <class F>
int dispatch_dimension(int dimension, F f) {
  if (dimension < 3 || dimension > 6) throw Bad_input("--dimension must be 3, 4, 5 or 6");
  if (dimension > MESHLESS_MAX_DIMENSION)
    throw Bad_input("this build handles --dimension 3 to " + std::to_string(MESHLESS_MAX_DIMENSION) +
                    " only (configured with MESHLESS_MAX_DIMENSION=" + std::to_string(MESHLESS_MAX_DIMENSION) +
                    "); rebuild with a higher MESHLESS_MAX_DIMENSION, up to 6");
  switch (dimension) {
    case 3: return f(std::integral_constant<int, 3>());
#if MESHLESS_MAX_DIMENSION >= 4
    case 4: return f(std::integral_constant<int, 4>());
#endif
#if MESHLESS_MAX_DIMENSION >= 5
    case 5: return f(std::integral_constant<int, 5>());
#endif
#if MESHLESS_MAX_DIMENSION >= 6
    case 6: return f(std::integral_constant<int, 6>());
#endif
    default: throw Bad_input("--dimension " + std::to_string(dimension) + " is not built");
  }
}

}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOL_SUPPORT_H
