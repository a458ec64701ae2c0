// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Weight policies of the refinement and averaging rules (paper Sec. 6.1).

#ifndef CGAL_MESHLESS_SUBDIVISION_WEIGHTS_H
#define CGAL_MESHLESS_SUBDIVISION_WEIGHTS_H

#include <algorithm>
#include <limits>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionWeights
/// Model of `SubdivisionWeights`: every point of a neighbourhood counts the
/// same (the paper's choice for the sphere, Sec. 6.1).
/// \cgalModels `SubdivisionWeights`
struct Uniform_weights {
  /// the engine need not compute geodesic distances for these weights.
  static constexpr bool needs_distances = false;
  /// returns the (unnormalised) weight of a point at geodesic distance `d`
  /// from the rule's reference.
  double operator()(double /*d*/) const { return 1.; }
};

/// \ingroup PkgMeshlessSubdivisionWeights
/// Model of `SubdivisionWeights`: weight 1/d, where d is the geodesic distance
/// from the neighbour to the rule's reference (the paper's choice for the
/// Youthful data set, Sec. 6.1).  For the averaging rule at p the reference
/// distance is d(p, q); for the refinement rule of the pair {p, q} it is
/// (d(p, x) + d(q, x)) / 2, which is symmetric in p and q and never below
/// d(p, q) / 2, so that p and q themselves get finite weights.
/// \cgalModels `SubdivisionWeights`
struct Reciprocal_distance_weights {
  /// the engine computes the geodesic distances for these weights.
  static constexpr bool needs_distances = true;
  /// returns 1 / `d` (`d` clamped away from 0, so that the weight is finite).
  double operator()(double d) const {
    return 1. / std::max(d, std::numeric_limits<double>::min() * 1e10);
  }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_WEIGHTS_H
