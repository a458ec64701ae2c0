// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The tools' --version: the package's version (version.h) and its licence.

#ifndef MESHLESS_TOOLS_TOOL_VERSION_H
#define MESHLESS_TOOLS_TOOL_VERSION_H

#include <CGAL/Meshless_subdivision/version.h>

#include <CGAL/version.h>

#include <ostream>

namespace tool {

/// prints "PROGRAM VERSION", the CGAL version it was built with, and the licence.
inline void print_version(std::ostream& out, const char* program) {
  out << program << " " << CGAL_MESHLESS_SUBDIVISION_VERSION << " (Meshless subdivision, built with CGAL "
      << CGAL_VERSION_STR << ")\n"
      << "Licence: GPL-3.0-or-later (the CGAL packages it uses are GPL); see package_info/Meshless_subdivision/license.txt in the sources.\n";
}

}  // namespace tool

#endif  // MESHLESS_TOOLS_TOOL_VERSION_H
