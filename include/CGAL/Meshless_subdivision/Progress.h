// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The progress that the engine and the simplification report to their
// callbacks: one type for both.

#ifndef CGAL_MESHLESS_SUBDIVISION_PROGRESS_H
#define CGAL_MESHLESS_SUBDIVISION_PROGRESS_H

#include <stdexcept>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionEngine
/// Where a subdivision or a simplification is, as the engine tells its
/// `callback` and its visitor, and `farthest_point_simplification()` its
/// `progress`.  It converts to `double`, the fraction of the whole subdivision
/// done, so that a CGAL-style callback taking a `double` works as it is.
struct Progress {
  int iteration = 0;          ///< the iteration under way, from 1
  int iterations = 0;         ///< the iterations asked for
  const char* phase = "";     ///< "neighbours", "refinement", "averaging" or "simplification"
  int step = 0;               ///< the phase's place in the iteration, from 0
  int steps = 1;              ///< the phases of an iteration
  double fraction = 0.;       ///< the fraction of the phase done, in [0, 1]

  /// the fraction of the whole subdivision done, in [0, 1]
  double overall() const {
    if (iterations <= 0) return 1.;
    return (double(iteration - 1) + (double(step) + fraction) / double(steps)) / double(iterations);
  }
  /// the same as `overall()`
  operator double() const { return overall(); }
};

/// \ingroup PkgMeshlessSubdivisionEngine
/// Thrown by an oracle's `reset()` when the progress function given to its
/// `set_progress()` returned false.  The oracle must then be reset again
/// before any query.  The engine catches it: `subdivide()` then returns a
/// report with `cancelled` set and the points unchanged.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled by the progress function") {}
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_PROGRESS_H
