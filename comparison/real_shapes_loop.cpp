// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The real-shape experiment's Loop side: the advancing front mesh of the
// base set (CGAL's Advancing_front_surface_reconstruction), then two
// iterations of Loop subdivision (CGAL's Subdivision_method_3).

#include "real_shapes_experiment.h"

#include <CGAL/Meshless_subdivision/IO.h>
#include <CGAL/Meshless_subdivision/Loop_subdivision.h>

#include <string>
#include <vector>

namespace real_shapes {

/// writes the triangle mesh as OFF, atomically.
void write_off(const std::string& path, const MS::Point_vector<3>& points,
               const std::vector<std::array<std::size_t, 3>>& triangles) {
  MS::internal::write_atomically(path, [&](std::ostream& os) {
    os.precision(17);
    os << "OFF\n" << points.size() << ' ' << triangles.size() << " 0\n";
    for (const auto& p : points) os << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (const auto& t : triangles) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  });
}

std::vector<MS::Point_vector<3>> loop_levels(const Reporter& report, const MS::Point_vector<3>& base,
                                             const MS::Surface_distance& surface, const std::string& out,
                                             Shape_result& r) {
  auto t = Clock::now();
  // 4. Loop subdivision of the advancing front mesh of P0, two iterations
  std::vector<MS::Point_vector<3>> loop{base};
  {
    t = Clock::now();
    MS::Triangle_mesh_data m = MS::advancing_front_mesh(base, MS::Advancing_front_parameters(), &r.afsr);
    r.afsr_seconds = seconds_since(t);
    const auto& top = r.afsr.topology;
    report.say("  advancing front mesh of P0: " + std::to_string(m.triangles.size()) + " triangles, " +
               std::to_string(r.afsr.unreferenced_points) + " points left out, " + std::to_string(top.border_cycles) +
               " holes, Euler characteristic " + std::to_string(top.euler_characteristic) + " (" +
               fmt("%.2f", r.afsr_seconds) + " s)");
    if (r.afsr.long_triangles_removed > 0)
      r.notes.push_back("AFSR made " + std::to_string(r.afsr.long_triangles_removed) +
                        " triangles with an edge over the bound " + fmt("%.4g", r.afsr.max_edge_length) +
                        " (5 mean nearest-neighbour distances); removed");
    if (r.afsr.unreferenced_points > 0)
      r.notes.push_back("AFSR left " + std::to_string(r.afsr.unreferenced_points) +
                        " base points out of its mesh (dropped for Loop)");
    if (!top.closed())
      r.notes.push_back("AFSR mesh has " + std::to_string(top.border_cycles) + " hole(s), " +
                        std::to_string(top.border_edges) + " border edges (Loop's border rules apply)");
    if (top.euler_characteristic != r.euler)
      r.notes.push_back("AFSR mesh has Euler characteristic " + std::to_string(top.euler_characteristic) +
                        ", the original " + std::to_string(r.euler));
    write_off(out + "_afsr_P0.off", m.points, m.triangles);
    for (int level = 1; level <= 2; ++level) {
      t = Clock::now();
      m = MS::loop_subdivide(m.points, m.triangles, 1, MS::Loop_implementation::cgal);
      const double s = seconds_since(t);
      report.say("  Loop iteration " + std::to_string(level) + ": " + std::to_string(m.points.size()) + " points (" +
                 fmt("%.2f", s) + " s)");
      r.loop[level - 1] = measure(m.points, surface, s + (level == 1 ? r.afsr_seconds : 0.));
      MS::write_points<3>(out + "_loop_P" + std::to_string(level) + ".ply", m.points);
      loop.push_back(m.points);
    }
    write_off(out + "_loop_P2.off", m.points, m.triangles);
  }
  return loop;
}

}  // namespace real_shapes
