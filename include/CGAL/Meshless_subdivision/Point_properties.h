// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The per-point properties of a point file that the IO functions carry
// besides the coordinates and the normals (IO.h).

#ifndef CGAL_MESHLESS_SUBDIVISION_POINT_PROPERTIES_H
#define CGAL_MESHLESS_SUBDIVISION_POINT_PROPERTIES_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionIO
/// The per-point properties of a point file besides its coordinates and
/// normals: the scalar vertex properties of a PLY file (colours `red`,
/// `green`, `blue`, `alpha`, an `intensity`, ...), as read by
/// `read_point_properties()` and written by `write_points_with_properties()`.
struct Point_properties {
  std::vector<std::string> names;     ///< the properties' names, as in the file
  std::vector<std::string> types;     ///< their PLY types (`uchar`, `float`, ...)
  std::vector<double> values;         ///< `names.size()` values per point, point after point
  std::vector<std::string> not_read;  ///< the vertex properties that are lists, not numbers: not read
  /// returns the number of properties per point.
  std::size_t size() const { return names.size(); }
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_POINT_PROPERTIES_H
