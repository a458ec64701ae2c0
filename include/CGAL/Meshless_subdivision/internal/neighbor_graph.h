// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The natural-neighbour relation of a point set: symmetric, without loops,
/// each list sorted.
class Neighbor_graph {
 public:
  /// builds the graph of `n` points from undirected edges (any order, repeats allowed).
  void assign(std::size_t n, const std::vector<std::array<std::size_t, 2>>& edges) {
    adj_.assign(n, {});
    for (const auto& e : edges) {
      if (e[0] == e[1]) continue;
      adj_[e[0]].push_back(e[1]);
      adj_[e[1]].push_back(e[0]);
    }
    for (auto& l : adj_) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
  }
  std::size_t size() const { return adj_.size(); }
  const std::vector<std::size_t>& neighbors(std::size_t i) const { return adj_[i]; }

 private:
  std::vector<std::vector<std::size_t>> adj_;
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H
