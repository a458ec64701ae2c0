// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_subdivide: the runs of the three oracles (see meshless_subdivide.h).
// The subdivision itself, its normals and the simplification are those of
// the shared library Meshless_subdivision_runs (runs/meshless_runs.h),
// compiled once for the tools and the Python module; this header holds what
// is the tool's own: its messages on stderr, from the library's hooks, and
// the mapping of the library's exceptions to its errors and exit codes.

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H

#include "meshless_subdivide.h"

#include "meshless_runs.h"
#include "parts.h"
#include "take_out.h"

#include <CGAL/Meshless_subdivision/Separate_surfaces.h>
#include <CGAL/Meshless_subdivision/isolated_points.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace tool {
namespace subdivide_tool {

/// The tool's hooks of a reset of the oracle: reports on stderr, after each
/// reset, the band it chose (fast-marching and extrinsic oracles, unless
/// quiet) and its warnings (always), and knows which reset is under way, so
/// that a refusal of the input becomes `Bad_input`.
class Reporting_visitor {
 public:
  Reporting_visitor(Reporter& report, const Options& options) : report_(&report), options_(&options) {}

  void before_reset(const MS::Progress& at) {
    input_ = at.iteration == 1 && at.step == 0;
    start_ = Clock::now();
    in_reset_ = true;
  }
  void after_reset(const meshless_runs::Reset_summary& oracle) {
    in_reset_ = false;
    const std::string took = " (" + format_seconds(seconds_since(start_)) + ")";
    if (oracle.band) {
      report_->say("  " + options_->oracle + " oracle on " + std::to_string(oracle.points) +
                   " points: " + describe_band(oracle.statistics) + took);
      for (const std::string& w : oracle.warnings) report_->warn(w);
    } else if (input_) {
      report_->say("  natural neighbours of the input, " + options_->oracle + " oracle" + took);
    }
  }

  /// whether the reset of the input points was under way when the subdivision stopped
  bool failed_on_input() const { return in_reset_ && input_; }
  /// whether a reset was under way when the subdivision stopped
  bool failed_in_reset() const { return in_reset_; }
  /// names the points of the reset under way, for a message
  std::string where(std::size_t points) const {
    if (input_)
      return "'" + options_->input + "'" +
             (options_->simplify ? " simplified to " + std::to_string(points) + " points" : std::string()) + ": ";
    return "the band of the points of a level of the subdivision: ";
  }

 private:
  Reporter* report_;
  const Options* options_;
  bool input_ = false, in_reset_ = false;
  Clock::time_point start_;
};

/// the settings of the library's run of the oracle `oracle` for the options `o`.
inline meshless_runs::Subdivision_settings subdivision_settings(const Options& o, meshless_runs::Oracle_kind oracle) {
  meshless_runs::Subdivision_settings s;
  s.oracle = oracle;
  s.masks = o.rule == "midpoint"          ? meshless_runs::Masks_kind::midpoint
            : o.weights == "reciprocal" ? meshless_runs::Masks_kind::paper_reciprocal
                                        : meshless_runs::Masks_kind::paper_uniform;
  s.band = o.band.parameters();
  s.projection = o.band.projection();
  // (--output-size: at most as many iterations as the target needs)
  s.iterations = o.output_size ? 1000000 : o.iterations;
  s.output_points = o.output_size;
  s.averaging_steps = o.averaging_steps;
  s.normals = o.normals;
  return s;
}

/// subdivides `points` with the oracle `oracle` and the masks of the rule and
/// weights of `o`: the first iteration resets the oracle with the
/// natural-neighbour `pairs` of `points` when given; then, when the options
/// ask for them, the unit normals of the subdivided points, from the
/// oracle's last level, oriented outward.
template <int m>
void subdivide_points(const Options& o, Reporter& report, MS::Point_vector<m>& points,
                      meshless_runs::Oracle_kind oracle, const std::vector<std::array<std::size_t, 2>>& pairs,
                      MS::Point_vector<m>& normals) {
  meshless_runs::Subdivision_settings settings = subdivision_settings(o, oracle);
  settings.natural_neighbor_pairs = pairs;
  std::vector<double> rows;  // (the properties of the points, carried along)
  if (o.properties && !o.properties->empty()) {
    rows = o.properties->rows_of<m>(points);
    settings.values = &rows;
    settings.channels = o.properties->channels();
  }
  Reporting_visitor visitor(report, o);
  const std::size_t n = points.size();
  const auto start = Clock::now();
  bool subdivided = false;
  double failed_dx = 0.;  // the grid spacing of the band under way when the subdivision failed
  Clock::time_point normals_start;
  meshless_runs::Subdivision_hooks hooks;
  hooks.progress = [&report](const MS::Progress& p) { return report.progress(p); };
  hooks.before_reset = [&visitor](const MS::Progress& at) { visitor.before_reset(at); };
  hooks.after_reset = [&visitor](const meshless_runs::Reset_summary& r, const MS::Progress&) {
    visitor.after_reset(r);
  };
  hooks.failed = [&failed_dx](const meshless_runs::Reset_summary& r) {
    if (r.band) failed_dx = r.statistics.grid_spacing;
  };
  hooks.subdivided = [&] {
    subdivided = true;
    report.end_phase();
    report.say("subdivided " + std::to_string(n) + " -> " + std::to_string(points.size()) + " points (" +
               format_seconds(seconds_since(start)) + ")");
    normals_start = Clock::now();
  };
  report.say("subdividing: " +
             (o.output_size ? "to " + std::to_string(o.output_size) + " points"
                            : std::to_string(o.iterations) + " iteration(s)") +
             ", " +
             (o.rule == "midpoint" ? std::string("midpoint rule") : o.weights + " weights") + ", " +
             std::to_string(o.averaging_steps) + " averaging step(s), " + o.oracle + " oracle");
  try {
#ifndef CGAL_LINKED_WITH_TBB
    // (run() limits the threads of TBB to --threads: one instantiation
    // serves every number of threads, the output being the same)
    if (o.threads > 1) report.warn("this build has no TBB: running on one thread");
#endif
    meshless_runs::subdivide_points<m>(points, settings, hooks, normals);
    if (settings.values) o.properties->record<m>(points, std::move(rows));
  } catch (const std::exception& e) {
    if (subdivided)
      throw Failure(std::string("computing the normals of the output failed: ") + e.what() +
                    "; pass --no-normals to write the points alone");
    report.end_phase();
    if (dynamic_cast<const std::bad_alloc*>(&e)) {
      if (visitor.failed_on_input())
        throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, lower "
                      "--memory-budget below the free memory, or use fewer input points");
      throw Failure("ran out of memory " + report.where() +
                    "; use fewer iterations or fewer input points (each iteration multiplies the points by about 4)");
    }
    if (dynamic_cast<const std::length_error*>(&e)) {
      // a band beyond the memory budget, refused before allocating
      if (!visitor.failed_in_reset()) throw Failure(std::string("the subdivision failed: ") + e.what());
      throw Bad_input(visitor.where(n) + e.what() + o.band.memory_hint(failed_dx, e.what()));
    }
    // (separate surfaces in the input: subdivide_surfaces() subdivides each)
    if (dynamic_cast<const MS::Separate_surfaces*>(&e) && visitor.failed_on_input()) throw;
    if (dynamic_cast<const std::invalid_argument*>(&e)) {
      if (visitor.failed_on_input()) {
        std::string message = visitor.where(n) + e.what();
        if (message.find("not on the unit sphere") != std::string::npos)
          message += " (--project-to-sphere does so radially)";
        throw Bad_input(message);
      }
      throw Failure("the subdivision failed " + report.where() + ": " + e.what() +
                    "; check the input points, or try fewer iterations");
    }
    if (visitor.failed_on_input())
      throw Failure(std::string("computing the natural neighbours of the input failed: ") + e.what());
    throw Failure("the subdivision failed " + report.where() + ": " + e.what() +
                  "; check the input points, or try fewer iterations");
  }
  if (o.normals)
    report.say("normals of the " + std::to_string(points.size()) + " points, oriented outward (" +
               format_seconds(seconds_since(normals_start)) + ")");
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

/// the sphere oracle: puts the points on the unit sphere, or refuses them.
template <int m>
void run_sphere(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  const double tolerance = 1e-9;  // the oracle's default
  std::size_t projected = 0;
  const MS::Point_vector<m> read = o.properties && !o.properties->empty() ? points : MS::Point_vector<m>();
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
    if (!read.empty()) o.properties->alias<m>(read, points);
  }
  handle_duplicates<m>(o, report, points, projected > 0 ? " after the projection onto the sphere" : "");
  simplify_input<m>(o, report, points);  // (the exact oracle computes its own neighbours)
  subdivide_points<m>(o, report, points, meshless_runs::Oracle_kind::sphere, {}, normals);
}

/// the fewest points of a part the oracle can subdivide: 2 (pca_neighbors + 1)
inline std::size_t smallest_part(const Options& o) {
  return 2 * (std::size_t(std::max(o.band.parameters().pca_neighbors, 3)) + 1);
}

/// sets the isolated points of `points` aside (the points of its parts,
/// `part`, too small for the oracle's neighbourhoods), with a warning, and
/// returns them; none with --keep-outliers.  Removes them from `part` too.
/// `merged`: duplicates were merged before, so that the indices are those
/// after the merge.
template <int m>
MS::Point_vector<m> set_aside_outliers(const Options& o, Reporter& report, MS::Point_vector<m>& points,
                                       std::vector<std::size_t>& part, bool merged) {
  if (o.outliers == Outliers::keep) return {};
  const std::size_t smallest = smallest_part(o);
  const std::vector<std::size_t> size = meshless_runs::renumber_parts(part);
  const std::vector<std::size_t> isolated = MS::isolated_points_of_parts(part, size, smallest);
  if (isolated.empty()) return {};
  MS::Point_vector<m> outliers = meshless_runs::take_out(points, isolated);
  meshless_runs::take_out(part, isolated);
  report.warn("set aside " + std::to_string(isolated.size()) + " isolated point" +
              (isolated.size() == 1 ? "" : "s") + " (outliers; the first is point " + std::to_string(isolated[0]) +
              ", counting from 0" + (merged ? " after merging the duplicates" : "") +
              "): no chain of points each within 4 typical spacings joins them to a group of " +
              std::to_string(smallest) + " points or more; " +
              (o.outliers == Outliers::drop ? std::string("they are left out of the output (--drop-outliers)")
                                            : std::string("they are copied to the end of the output unchanged "
                                                          "(--drop-outliers leaves them out)")) +
              "; --keep-outliers subdivides them with the rest");
  return outliers;
}

/// subdivides the points of one part (or of the whole cloud) after its
/// simplification, when asked for.
template <int m>
void subdivide_part(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals,
                    meshless_runs::Oracle_kind oracle) {
  const std::vector<std::array<std::size_t, 2>> pairs = simplify_input<m>(o, report, points);
  report.say("natural neighbours of the " + std::string(o.simplify ? "base points" : "input") + ", " + o.oracle +
             " oracle (manifold dimension " + std::to_string(o.band.manifold_dimension) + " in R^" +
             std::to_string(m) + ")" + (o.simplify ? ", from the simplification's Voronoi diagram" : ""));
  subdivide_points<m>(o, report, points, oracle, pairs, normals);
}

template <int m>
void subdivide_surfaces(const Options& o, Reporter& report, MS::Point_vector<m>& points,
                        MS::Point_vector<m>& normals, meshless_runs::Oracle_kind oracle);

/// subdivides each of the pieces `part` of `points` (of `size` points each)
/// on its own (`subdivide_surfaces()`), `--simplify` and `--output-size`
/// shared in proportion to their points, into `points` and `normals`, one
/// piece after the other; `what` names a piece in the report.
template <int m>
void subdivide_pieces(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals,
                      const std::vector<std::size_t>& part, const std::vector<std::size_t>& size, const char* what,
                      meshless_runs::Oracle_kind oracle) {
  const std::vector<meshless_runs::Part_share> shares = meshless_runs::part_shares(size, o.simplify, o.output_size);
  MS::Point_vector<m> all, all_normals;
  for (std::size_t k = 0; k < size.size(); ++k) {
    MS::Point_vector<m> piece = meshless_runs::part_of(points, part, k), piece_normals;
    Options one = o;
    one.simplify = shares[k].simplify;
    one.output_size = shares[k].output_size;
    report.say(std::string(what) + " " + std::to_string(k + 1) + " of " + std::to_string(size.size()) + ": " +
               std::to_string(size[k]) + " points");
    subdivide_surfaces<m>(one, report, piece, piece_normals, oracle);
    all.insert(all.end(), piece.begin(), piece.end());
    all_normals.insert(all_normals.end(), piece_normals.begin(), piece_normals.end());
  }
  points.swap(all);
  normals.swap(all_normals);
}

/// subdivides one part (`subdivide_part()`); when the oracle finds that the
/// thin band separates it into surfaces each sampled on its own
/// (`MS::Separate_surfaces`: close sheets), subdivides each surface on its
/// own, unless --expect-connected (the refusal then stands).  The surfaces'
/// outputs follow each other in the order of their first points.
template <int m>
void subdivide_surfaces(const Options& o, Reporter& report, MS::Point_vector<m>& points,
                        MS::Point_vector<m>& normals, meshless_runs::Oracle_kind oracle) {
  const MS::Point_vector<m> input = points;
  try {
    subdivide_part<m>(o, report, points, normals, oracle);
  } catch (const MS::Separate_surfaces& e) {
    if (o.expect_connected) throw Bad_input("'" + o.input + "': " + e.what() + " (drop --expect-connected to do so)");
    // (with --simplify the surfaces are found among the base points: the
    // refusal stands, naming them)
    if (e.part().size() != input.size())
      throw Bad_input("'" + o.input + "' simplified to " + std::to_string(e.part().size()) + " points: " + e.what() +
                      " (without --simplify the tool does so)");
    std::vector<std::size_t> part = e.part();
    const std::vector<std::size_t> size = meshless_runs::renumber_parts(part);
    report.say(std::string(e.what()) + ": each is subdivided on its own (--expect-connected refuses them)");
    points = input;
    subdivide_pieces<m>(o, report, points, normals, part, size, "surface", oracle);
  }
}

/// the fast-marching and extrinsic oracles (`oracle`): the outliers set
/// aside; each separate part (`MS::find_point_parts()`) subdivided on its
/// own, unless --expect-connected or --keep-outliers (the band must then
/// join them); the outliers copied to the end of the output (their normals
/// 0).  The parts' outputs follow each other in the order of their first
/// points; --simplify and --output-size are shared among the parts in
/// proportion to their points.
template <int m>
void run_point_cloud(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals,
                     meshless_runs::Oracle_kind oracle) {
  const std::size_t read = points.size();
  handle_duplicates<m>(o, report, points, "");
  try {
    meshless_runs::check_oracle<m>(oracle, o.band.parameters(), o.band.projection());
  } catch (const std::invalid_argument& e) {
    throw Bad_input(e.what());
  }
  std::vector<std::size_t> part;
  if (o.outliers == Outliers::keep)
    part.assign(points.size(), 0);
  else
    part = meshless_runs::point_parts<m>(points);
  const MS::Point_vector<m> outliers = set_aside_outliers<m>(o, report, points, part, points.size() != read);
  Options local = o;  // (--output-size counts the outliers copied to the output)
  if (o.outliers == Outliers::copy && local.output_size) local.output_size -= outliers.size();

  const std::vector<std::size_t> size = meshless_runs::renumber_parts(part);  // (the parts left)
  if (size.size() <= 1 || o.expect_connected) {
    subdivide_surfaces<m>(local, report, points, normals, oracle);
  } else {
    std::string sizes;
    for (std::size_t k = 0; k < size.size() && k < 8; ++k) sizes += (k ? ", " : "") + std::to_string(size[k]);
    if (size.size() > 8) sizes += ", ...";
    report.say("the cloud has " + std::to_string(size.size()) + " separate parts (" + sizes +
               " points): each is subdivided on its own (--expect-connected refuses such a cloud)");
    subdivide_pieces<m>(local, report, points, normals, part, size, "part", oracle);
  }
  if (o.outliers == Outliers::copy && !outliers.empty()) {
    points.insert(points.end(), outliers.begin(), outliers.end());
    if (o.normals) normals.resize(points.size(), MS::Vector<m>::Zero());
  }
}

template <int m>
void run_fast_marching(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  run_point_cloud<m>(o, report, points, normals, meshless_runs::Oracle_kind::fast_marching);
}

template <int m>
void run_extrinsic(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  run_point_cloud<m>(o, report, points, normals, meshless_runs::Oracle_kind::extrinsic);
}

}  // namespace subdivide_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H
