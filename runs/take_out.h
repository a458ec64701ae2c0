// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The points set aside by the front ends (the isolated points): taken out of
// a vector by position, the rest kept in order.  Not part of the library's
// interface.

#ifndef MESHLESS_SUBDIVISION_RUNS_TAKE_OUT_H
#define MESHLESS_SUBDIVISION_RUNS_TAKE_OUT_H

#include <cstddef>
#include <vector>

namespace meshless_runs {

/// moves the values of `values` at the positions `chosen` (increasing) to
/// the returned vector, in order, and keeps the others in `values`, in order.
template <class T, class A>
std::vector<T, A> take_out(std::vector<T, A>& values, const std::vector<std::size_t>& chosen) {
  std::vector<T, A> out, rest;
  out.reserve(chosen.size());
  rest.reserve(values.size() - chosen.size());
  for (std::size_t i = 0, k = 0; i < values.size(); ++i) {
    if (k < chosen.size() && chosen[k] == i) {
      out.push_back(values[i]);
      ++k;
    } else {
      rest.push_back(values[i]);
    }
  }
  values.swap(rest);
  return out;
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_TAKE_OUT_H
