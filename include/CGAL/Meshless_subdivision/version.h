// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The version of the package (also the version of its CMake package, read
// from this file by the top-level CMakeLists.txt).

#ifndef CGAL_MESHLESS_SUBDIVISION_VERSION_H
#define CGAL_MESHLESS_SUBDIVISION_VERSION_H

/// \ingroup PkgMeshlessSubdivisionRef
/// The major version of the package.
#define CGAL_MESHLESS_SUBDIVISION_VERSION_MAJOR 0
/// \ingroup PkgMeshlessSubdivisionRef
/// The minor version of the package.
#define CGAL_MESHLESS_SUBDIVISION_VERSION_MINOR 9
/// \ingroup PkgMeshlessSubdivisionRef
/// The patch version of the package.
#define CGAL_MESHLESS_SUBDIVISION_VERSION_PATCH 0
/// \ingroup PkgMeshlessSubdivisionRef
/// The version of the package as a string, "major.minor.patch".
#define CGAL_MESHLESS_SUBDIVISION_VERSION "0.9.0"

#endif  // CGAL_MESHLESS_SUBDIVISION_VERSION_H
