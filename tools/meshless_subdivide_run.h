// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_subdivide: the runs of the three oracles (see meshless_subdivide.h),
// included by the translation units that instantiate them.

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H

#include "meshless_subdivide.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>

#include <array>
#include <functional>
#include <cmath>
#include <memory>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace tool {
namespace subdivide_tool {

/// The `SubdivisionVisitor` of the tool: reports on stderr, after each reset
/// of the oracle, the band it chose (fast-marching and extrinsic oracles,
/// unless quiet) and its warnings (always), and knows which reset is under
/// way, so that a refusal of the input becomes `Bad_input`.
template <class Oracle>
class Reporting_visitor {
 public:
  Reporting_visitor(Reporter& report, const Options& options) : report_(&report), options_(&options) {}

  void before_reset(const Oracle&, const MS::Progress& at) {
    input_ = at.iteration == 1 && at.step == 0;
    start_ = Clock::now();
    in_reset_ = true;
  }
  void after_reset(const Oracle& oracle, const MS::Progress&) {
    in_reset_ = false;
    const std::string took = " (" + format_seconds(seconds_since(start_)) + ")";
    if constexpr (is_band_oracle) {
      report_->say("  " + options_->oracle + " oracle on " + std::to_string(oracle.number_of_points()) +
                   " points: " + describe_band(oracle) + took);
      for (const std::string& w : oracle.warnings()) report_->warn(w);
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
  static constexpr bool is_band_oracle = !std::is_same<Oracle, MS::Exact_sphere_oracle<Oracle::dimension>>::value;
  Reporter* report_;
  const Options* options_;
  bool input_ = false, in_reset_ = false;
  Clock::time_point start_;
};

/// subdivides `points` with `masks`: the first iteration resets `oracle`
/// with the natural-neighbour `pairs` of `points` when given.
template <int m, class Oracle, class Masks>
void subdivide_points(const Options& o, Reporter& report, MS::Point_vector<m>& points, Oracle& oracle,
                      const Masks& masks, const std::vector<std::array<std::size_t, 2>>& pairs) {
  MS::Subdivision_parameters sp;
  sp.averaging_steps = o.averaging_steps;
  sp.natural_neighbor_pairs = pairs;
  Reporting_visitor<Oracle> visitor(report, o);
  // (--output-size: at most as many iterations as the target needs)
  const auto np = CGAL::parameters::number_of_iterations(o.output_size ? 1000000 : o.iterations)
                      .number_of_output_points(o.output_size)
                      .callback([&report](const MS::Progress& p) { return report.progress(p); })
                      .visitor(std::ref(visitor));
  const std::size_t n = points.size();
  const auto start = Clock::now();
  report.say("subdividing: " +
             (o.output_size ? "to " + std::to_string(o.output_size) + " points"
                            : std::to_string(o.iterations) + " iteration(s)") +
             ", " +
             (o.rule == "midpoint" ? std::string("midpoint rule") : o.weights + " weights") + ", " +
             std::to_string(o.averaging_steps) + " averaging step(s), " + o.oracle + " oracle");
  try {
#ifdef CGAL_LINKED_WITH_TBB
    // (run() limits the threads of TBB to --threads: one instantiation
    // serves every number of threads, the output being the same)
    MS::subdivide<CGAL::Parallel_tag>(points, oracle, masks, np, sp);
#else
    if (o.threads > 1) report.warn("this build has no TBB: running on one thread");
    MS::subdivide<CGAL::Sequential_tag>(points, oracle, masks, np, sp);
#endif
  } catch (const std::bad_alloc&) {
    report.end_phase();
    if (visitor.failed_on_input())
      throw Failure("ran out of memory computing the band of the input; increase --grid-spacing, lower "
                    "--memory-budget below the free memory, or use fewer input points");
    throw Failure("ran out of memory " + report.where() +
                  "; use fewer iterations or fewer input points (each iteration multiplies the points by about 4)");
  } catch (const std::length_error& e) {
    // a band beyond the memory budget, refused before allocating
    report.end_phase();
    if (!visitor.failed_in_reset()) throw Failure(std::string("the subdivision failed: ") + e.what());
    double dx = 0.;
    if constexpr (!std::is_same<Oracle, MS::Exact_sphere_oracle<m>>::value) dx = oracle.statistics().grid_spacing;
    throw Bad_input(visitor.where(n) + e.what() + o.band.memory_hint(dx));
  } catch (const std::invalid_argument& e) {
    report.end_phase();
    if (visitor.failed_on_input()) {
      std::string message = visitor.where(n) + e.what();
      if (message.find("not on the unit sphere") != std::string::npos)
        message += " (--project-to-sphere does so radially)";
      throw Bad_input(message);
    }
    throw Failure("the subdivision failed " + report.where() + ": " + e.what() +
                  "; check the input points, or try fewer iterations");
  } catch (const std::exception& e) {
    report.end_phase();
    if (visitor.failed_on_input())
      throw Failure(std::string("computing the natural neighbours of the input failed: ") + e.what());
    throw Failure("the subdivision failed " + report.where() + ": " + e.what() +
                  "; check the input points, or try fewer iterations");
  }
  report.end_phase();
  report.say("subdivided " + std::to_string(n) + " -> " + std::to_string(points.size()) + " points (" +
             format_seconds(seconds_since(start)) + ")");
}

/// subdivides `points` with the masks of the rule and weights of `o`.
template <int m, class Oracle>
void subdivide_with_masks(const Options& o, Reporter& report, MS::Point_vector<m>& points, Oracle& oracle,
                          const std::vector<std::array<std::size_t, 2>>& pairs) {
  if (o.rule == "midpoint")
    subdivide_points<m>(o, report, points, oracle, MS::Midpoint_masks(), pairs);
  else if (o.weights == "reciprocal")
    subdivide_points<m>(o, report, points, oracle, MS::Natural_neighbour_masks<MS::Reciprocal_distance_weights>(),
                        pairs);
  else
    subdivide_points<m>(o, report, points, oracle, MS::Natural_neighbour_masks<MS::Uniform_weights>(), pairs);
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

/// the unit normals of the subdivided `points`, from `oracle` (its last
/// level), oriented outward, when the options ask for them.
template <int m, class Oracle>
void compute_normals(const Options& o, Reporter& report, const Oracle& oracle, const MS::Point_vector<m>& points,
                     MS::Point_vector<m>& normals) {
  if (!o.normals) return;
  const auto start = Clock::now();
  try {
    normals = MS::internal::output_normals(oracle, points, MS::Point_vector<m>(), MS::Point_vector<m>());
  } catch (const std::exception& e) {
    throw Failure(std::string("computing the normals of the output failed: ") + e.what() +
                  "; pass --no-normals to write the points alone");
  }
  report.say("normals of the " + std::to_string(points.size()) + " points, oriented outward (" +
             format_seconds(seconds_since(start)) + ")");
}

/// the sphere oracle: puts the points on the unit sphere, or refuses them.
template <int m>
void run_sphere(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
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

  MS::Exact_sphere_oracle<m> oracle(MS::Off_sphere_policy::refuse, tolerance);
  subdivide_with_masks<m>(o, report, points, oracle, {});
  compute_normals<m>(o, report, oracle, points, normals);
}

/// the fast-marching and extrinsic oracles (`Oracle`): the band of the input,
/// then the subdivision.
template <int m, class Oracle>
void run_point_cloud(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  handle_duplicates<m>(o, report, points, "");
  std::unique_ptr<Oracle> oracle;
  try {
    oracle = std::make_unique<Oracle>(o.band.parameters(), o.band.template projector<m>());
  } catch (const std::invalid_argument& e) {
    throw Bad_input(e.what());
  }
  const std::vector<std::array<std::size_t, 2>> pairs = simplify_input<m>(o, report, points);
  report.say("natural neighbours of the " + std::string(o.simplify ? "base points" : "input") + ", " + o.oracle +
             " oracle (manifold dimension " + std::to_string(o.band.manifold_dimension) + " in R^" +
             std::to_string(m) + ")" + (o.simplify ? ", from the simplification's Voronoi diagram" : ""));
  subdivide_with_masks<m>(o, report, points, *oracle, pairs);
  compute_normals<m>(o, report, *oracle, points, normals);
}

template <int m>
void run_fast_marching(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  typedef MS::Fast_marching_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> Oracle;
  run_point_cloud<m, Oracle>(o, report, points, normals);
}

template <int m>
void run_extrinsic(const Options& o, Reporter& report, MS::Point_vector<m>& points, MS::Point_vector<m>& normals) {
  typedef MS::Extrinsic_oracle<m, MS::Alexa_adamson_projector<m>, CGAL::Parallel_tag> Oracle;
  run_point_cloud<m, Oracle>(o, report, points, normals);
}

}  // namespace subdivide_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SUBDIVIDE_RUN_H
