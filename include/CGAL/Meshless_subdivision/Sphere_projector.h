// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The exact projector of the unit sphere, the projector of the exact sphere
// oracle and of tests that compare an oracle with exact geometry.

#ifndef CGAL_MESHLESS_SUBDIVISION_SPHERE_PROJECTOR_H
#define CGAL_MESHLESS_SUBDIVISION_SPHERE_PROJECTOR_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionProjectors
/// Model of `Projector`: the orthogonal projection onto the unit sphere
/// S^{m-1} of R^m (normalisation).  It never fails: every point but the
/// origin is within its reach.
/// \cgalModels `Projector`
/// \tparam m the ambient dimension.
template <int m>
struct Sphere_projector {
  /// the ambient dimension m
  static constexpr int dimension = m;
  /// does nothing: the sphere does not depend on the points.
  void reset(const Point_vector<m>&) {}
  /// returns `x / |x|`.
  /// \pre `x` is not the origin.
  Vector<m> project(const Vector<m>& x) const { return x / x.norm(); }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SPHERE_PROJECTOR_H
