// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// A cloud in separate parts, as the front ends (the tool and the Python
// module) subdivide it: each part on its own, the base points and the
// output size shared among the parts in proportion to their points.  Not
// part of the library's interface.

#ifndef MESHLESS_SUBDIVISION_RUNS_PARTS_H
#define MESHLESS_SUBDIVISION_RUNS_PARTS_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace meshless_runs {

/// renumbers the parts of the points, `part`, from 0 in the order of their
/// first points, and returns the number of points of each.
inline std::vector<std::size_t> renumber_parts(std::vector<std::size_t>& part) {
  std::vector<std::size_t> number, size;
  for (std::size_t& k : part) {
    if (k >= number.size()) number.resize(k + 1, std::size_t(-1));
    if (number[k] == std::size_t(-1)) {
      number[k] = size.size();
      size.push_back(0);
    }
    k = number[k];
    ++size[k];
  }
  return size;
}

/// What one part is given of the cloud's totals.
struct Part_share {
  std::size_t simplify = 0;     ///< its base points (0: no simplification)
  std::size_t output_size = 0;  ///< its output points (0: whole iterations)
};

/// shares `simplify` base points and `output_size` output points (0: none)
/// among the parts of sizes `size`, in proportion to their points (the last
/// part taking the rest): a part keeps at least 3 base points and no more
/// than it has, and at least as many output points as it has input points.
inline std::vector<Part_share> part_shares(const std::vector<std::size_t>& size, std::size_t simplify,
                                           std::size_t output_size) {
  std::size_t n = 0;
  for (std::size_t s : size) n += s;
  std::vector<Part_share> shares(size.size());
  std::size_t done = 0, simplified = 0, output = 0;
  for (std::size_t k = 0; k < size.size(); ++k) {
    done += size[k];
    const bool last = k + 1 == size.size();
    if (simplify) {
      const std::size_t share = last ? simplify - std::min(simplify, simplified)
                                     : std::size_t(double(simplify) * double(done) / double(n)) - simplified;
      shares[k].simplify = std::min(size[k], std::max<std::size_t>(share, 3));
      simplified += share;
    }
    if (output_size) {
      const std::size_t share = last ? output_size - std::min(output_size, output)
                                     : std::size_t(double(output_size) * double(done) / double(n)) - output;
      shares[k].output_size = std::max(share, shares[k].simplify ? shares[k].simplify : size[k]);
      output += share;
    }
  }
  return shares;
}

/// returns the values of `values` whose part in `part` is `k`, in order.
template <class T, class A>
std::vector<T, A> part_of(const std::vector<T, A>& values, const std::vector<std::size_t>& part, std::size_t k) {
  std::vector<T, A> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (part[i] == k) out.push_back(values[i]);
  return out;
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_PARTS_H
