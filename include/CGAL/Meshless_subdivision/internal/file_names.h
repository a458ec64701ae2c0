// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// File names in messages, and their extensions, for the readers and writers of IO.h.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_FILE_NAMES_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_FILE_NAMES_H

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// returns `path` in quotes, for a message.
inline std::string file_name(const std::string& path) { return "'" + path + "'"; }

/// returns the extension of `path`, lower-case, with its dot ("" if none).
inline std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_FILE_NAMES_H
