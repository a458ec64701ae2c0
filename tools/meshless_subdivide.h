// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_subdivide's parts: the options, the progress reporter, and the
// runs of the three oracles (meshless_subdivide_run.h), whose subdivision is
// that of the shared library Meshless_subdivision_runs (runs/meshless_runs.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_H

#include "tool_properties.h"
#include "tool_support.h"

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Progress.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tool {
namespace subdivide_tool {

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

/// what becomes of the isolated points (outliers) of the input: copied to
/// the end of the output unchanged, dropped, or subdivided with the rest
enum class Outliers { copy, drop, keep };

struct Options {
  std::string input, output;
  int iterations = 1;
  // --output-size: the number of output points (0: --iterations whole iterations)
  std::size_t output_size = 0;
  std::string oracle = default_oracle;
  std::string weights = "uniform";
  std::string rule = "paper";
  int averaging_steps = 1;
  int dimension = 3;
  bool ascii = false;
  int threads = 0;  // 0: as many as TBB likes
  bool project_to_sphere = false;
  bool merge_duplicates = false;
  Outliers outliers = Outliers::copy;
  // refuse a cloud of several separate parts instead of subdividing each on its own
  bool expect_connected = false;
  bool quiet = false;
  // the unit normals of the output points go to OUTPUT (m = 3, a PLY OUTPUT of a surface, not --no-normals)
  bool normals = false;
  // the fast-marching and extrinsic oracles (0: chosen from the data of each level)
  Band_options band;
  // the intrinsic farthest point simplification run first (0: none)
  std::size_t simplify = 0;
  // the input's per-point properties, carried to the output (none: null)
  Property_store* properties = nullptr;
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
      bar_.start("  iteration " + std::to_string(iteration_) + "/" + std::to_string(iterations_) + ": " + name);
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

/// with --simplify N: replaces `points` by N of them chosen by intrinsic
/// farthest point simplification and returns the natural-neighbour pairs of
/// its geodesic Voronoi diagram (empty without --simplify;
/// meshless_subdivide_simplify.h).
template <int m>
std::vector<std::array<std::size_t, 2>> simplify_input(const Options& o, Reporter& report, MS::Point_vector<m>& points);

/// the exact sphere oracle: puts the points on the unit sphere or refuses
/// them, then subdivides them (meshless_subdivide_run.h).
template <int m>
void run_sphere(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals);
/// the fast-marching oracle: the band of the input, then the subdivision.
template <int m>
void run_fast_marching(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals);
/// the extrinsic oracle: the band of the input, then the subdivision.
template <int m>
void run_extrinsic(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals);

}  // namespace subdivide_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_H
