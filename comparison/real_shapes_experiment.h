// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The real-shape experiment's parts shared by its translation units: the
// options, the measures of a shape, and its two subdivisions, meshless
// (real_shapes_meshless.cpp) and Loop (real_shapes_loop.cpp), each compiled
// apart from the rest of the experiment (real_shapes_experiment.cpp).

#ifndef MESHLESS_SUBDIVISION_COMPARISON_REAL_SHAPES_EXPERIMENT_H
#define MESHLESS_SUBDIVISION_COMPARISON_REAL_SHAPES_EXPERIMENT_H

#include "tool_support.h"

#include <CGAL/Meshless_subdivision/Loop_subdivision.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/surface_distance.h>

#include <array>
#include <cstddef>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace real_shapes {

namespace MS = CGAL::Meshless_subdivision;
using namespace tool;

/// formats `x` with the printf format `format`.
inline std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

/// a percentage with three significant digits or two decimals
inline std::string pct(double x) { return fmt(x < 0.0995 ? "%.3f" : "%.2f", x); }

/// What the experiment knows of a shape of CGAL's data set: why it is in
/// the experiment, its base-set size, and a view that shows it well.
struct Shape_entry {
  const char* name;
  const char* kind;
  std::size_t base_size;
  double yaw, pitch;
};
struct Options {
  std::string data = "data/meshes", output = "out/real_shapes";
  std::vector<std::string> shapes;
  std::size_t base_size = 0;  // 0: the shape's own
  int threads = 0;
  double memory_budget_gib = 0.;  // 0: the oracle's default
  bool quiet = false;
};

class Reporter {
 public:
  explicit Reporter(bool quiet) : quiet_(quiet) {}
  void say(const std::string& line) const {
    if (!quiet_) std::cerr << line << std::endl;
  }
  void warn(const std::string& line) const { std::cerr << program << ": warning: " << line << std::endl; }

 private:
  bool quiet_;
};

/// The measures of one point set.
struct Set_measures {
  std::size_t size = 0;
  double seconds = 0.;  // the time that made the set from the previous level
  MS::Surface_distance_statistics distance;
  double rho1 = 0., rho_mean = 0.;  // rho_hat(1), and the mean of rho_hat(1..10), Euclidean
  MS::Vector<3> farthest = MS::Vector<3>::Zero();  // the point farthest from the surface
};

struct Shape_result {
  std::string name, kind, error;
  std::size_t dense = 0, duplicates = 0, mesh_faces = 0;
  long euler = 0;
  bool closed = false;
  double diagonal = 0.;
  double simplification_seconds = 0., covering_radius = 0., band_seconds = 0.;
  std::size_t band_vertices = 0;
  double afsr_seconds = 0.;
  MS::Advancing_front_report afsr;
  Set_measures base, meshless[2], loop[2];
  std::vector<std::string> notes;
};

/// the measures of the points `pts` of a level, made in `seconds`, against `surface`.
Set_measures measure(const MS::Point_vector<3>& pts, const MS::Surface_distance& surface, double seconds);

/// writes the triangle mesh as OFF, atomically.
void write_off(const std::string& path, const MS::Point_vector<3>& points,
               const std::vector<std::array<std::size_t, 3>>& triangles);

/// the base set P0 of `dense` by intrinsic farthest point simplification,
/// then two meshless iterations: returns {P0, P1, P2}, fills `r`, writes
/// the point sets under the prefix `out`.
std::vector<MS::Point_vector<3>> meshless_levels(const Options& o, const Reporter& report, const Shape_entry& entry,
                                                 const MS::Point_vector<3>& dense,
                                                 const MS::Surface_distance& surface, const std::string& out,
                                                 Shape_result& r);

/// the advancing front mesh of `base` and two Loop iterations: returns
/// {P0, P1, P2}, fills `r`, writes the meshes and point sets under `out`.
std::vector<MS::Point_vector<3>> loop_levels(const Reporter& report, const MS::Point_vector<3>& base,
                                             const MS::Surface_distance& surface, const std::string& out,
                                             Shape_result& r);

}  // namespace real_shapes

#endif  // MESHLESS_SUBDIVISION_COMPARISON_REAL_SHAPES_EXPERIMENT_H
