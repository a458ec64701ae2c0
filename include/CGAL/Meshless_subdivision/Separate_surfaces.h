// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The refusal of a cloud that is several surfaces close together.

#ifndef CGAL_MESHLESS_SUBDIVISION_SEPARATE_SURFACES_H
#define CGAL_MESHLESS_SUBDIVISION_SEPARATE_SURFACES_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionOracles
/// Thrown by `Fast_marching_oracle::reset()` when `expect_connected` holds
/// and the thin band separates the points into surfaces that are each
/// sampled on their own: close sheets (nested spheres, parallel planes a few
/// spacings apart), which the union of balls joins but no natural neighbour
/// crosses.  They are the geometry, not a band too thin: subdivide each
/// surface on its own (the tools do), `part()` telling which is which.
class Separate_surfaces : public std::invalid_argument {
 public:
  /// the refusal `what`, with the surface of each point, `part`, and their number, `surfaces`
  Separate_surfaces(const std::string& what, std::vector<std::size_t> part, std::size_t surfaces)
      : std::invalid_argument(what), part_(std::move(part)), surfaces_(surfaces) {}
  /// the surface of each point, numbered from 0 in the order of their first points
  const std::vector<std::size_t>& part() const { return part_; }
  /// the number of surfaces
  std::size_t number_of_surfaces() const { return surfaces_; }

 private:
  std::vector<std::size_t> part_;
  std::size_t surfaces_ = 0;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SEPARATE_SURFACES_H
