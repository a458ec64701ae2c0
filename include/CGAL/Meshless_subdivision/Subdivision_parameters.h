// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The engine's settings, report and default visitor (subdivide.h).

#ifndef CGAL_MESHLESS_SUBDIVISION_SUBDIVISION_PARAMETERS_H
#define CGAL_MESHLESS_SUBDIVISION_SUBDIVISION_PARAMETERS_H

#include <CGAL/Meshless_subdivision/Progress.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionEngine
/// What `subdivide()` and `subdivide_point_set()` return: the sizes and
/// counts of every level, and whether the callback cancelled the run.
struct Subdivision_report {
  /// true when the callback cancelled the subdivision (the points are then unchanged)
  bool cancelled = false;
  /// the number of points before the first iteration and after each one
  std::vector<std::size_t> sizes;
  /// per iteration, the number of natural-neighbour pairs (= inserted points)
  std::vector<std::size_t> pairs;
  /// per iteration, the refinement points that coincided exactly with an
  /// earlier one and were merged into it.  The paper's rule with uniform
  /// weights gives two pairs the same point when their joint neighbourhoods
  /// N_p ∪ N_q are the same set (it happens around adjacent points of valence 4).
  /// Points that the averaging moves to the same spot (the same averaging
  /// neighbourhood, seen on unevenly sampled real shapes) are merged too and
  /// counted here.
  std::vector<std::size_t> merged;
};

/// \ingroup PkgMeshlessSubdivisionEngine
/// The package's own settings of the engine.  CGAL's named parameters
/// (`number_of_iterations`, `callback`, `visitor`, `point_map`,
/// `geom_traits`) carry the rest: CGAL's chain of named parameters has a
/// fixed set of tags that a package outside CGAL cannot extend.
struct Subdivision_parameters {
  /// how many times the averaging rule runs after each refinement (the paper
  /// runs it once; its Sec. 7 suggests more); each run recomputes the
  /// natural neighbours of the current positions first
  int averaging_steps = 1;
  /// the natural-neighbour pairs {a, b} of the input points, when a stage
  /// before the subdivision computed them (`farthest_point_simplification()`
  /// gives those of its base set); the first iteration then resets the oracle
  /// with them (`oracle.reset(points, pairs)`) instead of computing them.
  /// Empty (the default): the oracle computes them.
  std::vector<std::array<std::size_t, 2>> natural_neighbor_pairs;
};

/// \ingroup PkgMeshlessSubdivisionEngine
/// \cgalModels `SubdivisionVisitor`
/// The visitor that does nothing: the default of the named parameter `visitor`.
struct Default_subdivision_visitor {
  /// called before each reset of the oracle on the points of a level
  template <class Oracle>
  void before_reset(const Oracle&, const Progress&) {}
  /// called after each reset of the oracle, once its natural neighbours are known
  template <class Oracle>
  void after_reset(const Oracle&, const Progress&) {}
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SUBDIVISION_PARAMETERS_H
