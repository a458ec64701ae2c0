// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// meshless_geodesics's options and its run in one ambient dimension (meshless_geodesics_run.h).

#ifndef MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_H
#define MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_H

#include "tool_support.h"

#include <cstddef>
#include <string>

namespace tool {
namespace geodesics_tool {

struct Options {
  std::string input, output;
  long long source = -1;
  int dimension = 3;
  Band_options band;
  bool quiet = false;
};

/// runs the tool on points of R^m; returns its exit code (meshless_geodesics_run.h).
template <int m>
int run(const Options& o);

}  // namespace geodesics_tool
}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_MESHLESS_GEODESICS_H
