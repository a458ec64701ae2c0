// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The real-shape experiment's meshless side: the base set by intrinsic
// farthest point simplification, then two iterations of meshless
// subdivision (fast-marching oracle, the paper's rule, uniform weights; the
// first iteration reuses the simplification's geodesic Voronoi diagram).

#include "real_shapes_experiment.h"

#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/tags.h>

#include <functional>
#include <string>
#include <vector>

namespace real_shapes {

namespace {

/// A `SubdivisionVisitor` that calls `after` after each reset of the oracle.
struct Band_visitor {
  std::function<void(const MS::Progress&)> after;
  template <class Oracle>
  void before_reset(const Oracle&, const MS::Progress&) {}
  template <class Oracle>
  void after_reset(const Oracle&, const MS::Progress& at) {
    after(at);
  }
};

}  // namespace

std::vector<MS::Point_vector<3>> meshless_levels(const Options& o, const Reporter& report, const Shape_entry& entry,
                                                 const MS::Point_vector<3>& dense,
                                                 const MS::Surface_distance& surface, const std::string& out,
                                                 Shape_result& r) {
  auto t = Clock::now();
  // 2. the base set: intrinsic farthest point simplification
  const std::size_t size = o.base_size ? o.base_size : entry.base_size;
  if (size >= r.dense)
    throw Bad_input(std::string(entry.name) + ": --base-size " + std::to_string(size) + " is not below the " +
                    std::to_string(r.dense) + " points of the mesh");
  MS::Farthest_point_simplification_parameters fp;
  fp.size = size;
  if (o.memory_budget_gib > 0.) fp.band.memory_budget_gib = o.memory_budget_gib;
  MS::Farthest_point_simplification_result simp;
  const MS::Point_vector<3> base = MS::farthest_point_simplified<3, CGAL::Parallel_tag>(dense, fp, &simp);
  r.simplification_seconds = simp.seconds;
  r.band_seconds = simp.band_seconds;
  r.covering_radius = simp.covering_radius;
  r.band_vertices = simp.band_vertices;
  for (const auto& w : simp.warnings) r.notes.push_back("simplification band: " + w);
  report.say("  farthest point simplification to " + std::to_string(base.size()) + " points: covering radius " +
             fmt("%.4g", simp.covering_radius) + " (" + fmt("%.3f", 100. * simp.covering_radius / r.diagonal) +
             "% of the diagonal), " + std::to_string(simp.band_vertices) + " band vertices, " +
             std::to_string(simp.natural_neighbor_pairs.size()) + " natural-neighbour pairs (" +
             fmt("%.1f", simp.seconds) + " s)");
  r.base = measure(base, surface, simp.seconds);
  MS::write_points<3>(out + "_P0.ply", base);

  // 3. meshless subdivision, two iterations, level by level
  std::vector<MS::Point_vector<3>> meshless{base};
  {
    MS::Fast_marching_oracle_parameters op;
    if (o.memory_budget_gib > 0.) op.memory_budget_gib = o.memory_budget_gib;
    MS::Fast_marching_oracle<3, MS::Alexa_adamson_projector<3>, CGAL::Parallel_tag> oracle(op);
    t = Clock::now();
    const auto band = [&oracle]() {
      const MS::Fast_marching_statistics s = oracle.statistics();
      return "dx " + fmt("%.4g", s.grid_spacing) + ", r " + fmt("%.4g", s.band_radius) + ", " +
             std::to_string(s.band_vertices) + " band vertices";
    };
    for (int level = 1; level <= 2; ++level) {
      MS::Point_vector<3> p = meshless.back();
      // the first level reuses the simplification's Voronoi diagram
      MS::Subdivision_parameters sp;
      if (level == 1) sp.natural_neighbor_pairs = simp.natural_neighbor_pairs;
      Band_visitor visitor{[&](const MS::Progress& at) {
        if (level == 1 && at.step == 0) report.say("  oracle on P0: " + band() + " (" + fmt("%.1f", seconds_since(t)) + " s)");
      }};
      if (level > 1) t = Clock::now();
      const MS::Subdivision_report levels = MS::subdivide<CGAL::Parallel_tag>(
          p, oracle, MS::Natural_neighbour_masks<>(), CGAL::parameters::visitor(visitor), sp);
      const double s = seconds_since(t);
      for (const auto& w : oracle.warnings()) r.notes.push_back("meshless P" + std::to_string(level) + " band: " + w);
      if (!levels.merged.empty() && levels.merged[0] > 0)
        r.notes.push_back("meshless P" + std::to_string(level) + ": " + std::to_string(levels.merged[0]) +
                          " coinciding points merged");
      report.say("  meshless iteration " + std::to_string(level) + ": " + std::to_string(meshless.back().size()) +
                 " -> " + std::to_string(p.size()) + " points (" + fmt("%.1f", s) + " s; the last band: " + band() +
                 ")");
      r.meshless[level - 1] = measure(p, surface, s);
      MS::write_points<3>(out + "_meshless_P" + std::to_string(level) + ".ply", p);
      meshless.push_back(std::move(p));
    }
  }
  return meshless;
}

}  // namespace real_shapes
