// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_simplify's options and its run in one ambient dimension (meshless_simplify_run.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_H

#include "tool_support.h"

#include <cstddef>
#include <string>

namespace tool {
namespace simplify_tool {

struct Options {
  std::string input, output, indices;
  std::size_t size = 0;
  double spacing = 0.;
  long long first = 0;
  int dimension = 3;
  Band_options band;
  bool ascii = false;
  bool quiet = false;
};

/// runs the tool on points of R^m; returns its exit code (meshless_simplify_run.h).
template <int m>
int run(const Options& o);

}  // namespace simplify_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_SIMPLIFY_H
