// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <utility>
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

/// Drops, in every 4-clique {p, q, a, b} of the neighbour graph `graph`
/// of the points `points`, the weaker diagonal of its weakest split into
/// opposite pairs, `contact(a, b)` giving the number of band edges across
/// which the cells of a and b meet (the rule of
/// `Fast_marching_oracle_parameters::resolve_crossing_pairs`; the oracle and
/// the farthest point simplification share it).  One pass over the graph
/// leaves no 4-clique: each one found loses one of its own edges, and
/// dropping edges makes no new one.  Deterministic.
template <int m, class Contact>
void resolve_crossing_pairs(const Point_vector<m>& points, Neighbor_graph& graph, const Contact& contact) {
  const std::size_t n = points.size();
  std::vector<std::array<std::size_t, 2>> drop;
  std::vector<std::size_t> common;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q : graph.neighbors(p)) {
      if (q < p) continue;
      const auto& np = graph.neighbors(p);
      const auto& nq = graph.neighbors(q);
      common.clear();
      std::set_intersection(np.begin(), np.end(), nq.begin(), nq.end(), std::back_inserter(common));
      for (std::size_t x = 0; x < common.size(); ++x)
        for (std::size_t y = x + 1; y < common.size(); ++y) {
          const std::size_t a = common[x], b = common[y];
          const auto& na = graph.neighbors(a);
          if (!std::binary_search(na.begin(), na.end(), b)) continue;
          const std::array<std::array<std::size_t, 4>, 3> splits{{{p, q, a, b}, {p, a, q, b}, {p, b, q, a}}};
          std::size_t best = 0, best_sum = std::numeric_limits<std::size_t>::max();
          for (std::size_t k = 0; k < 3; ++k) {
            const auto& sp = splits[k];
            const std::size_t sum = contact(sp[0], sp[1]) + contact(sp[2], sp[3]);
            if (sum < best_sum) {
              best_sum = sum;
              best = k;
            }
          }
          const auto& sp = splits[best];
          const std::size_t c1 = contact(sp[0], sp[1]), c2 = contact(sp[2], sp[3]);
          if (c1 < c2 || (c1 == c2 && (points[sp[0]] - points[sp[1]]).squaredNorm() >
                                         (points[sp[2]] - points[sp[3]]).squaredNorm()))
            drop.push_back({std::min(sp[0], sp[1]), std::max(sp[0], sp[1])});
          else
            drop.push_back({std::min(sp[2], sp[3]), std::max(sp[2], sp[3])});
        }
    }
  if (drop.empty()) return;
  std::sort(drop.begin(), drop.end());
  drop.erase(std::unique(drop.begin(), drop.end()), drop.end());
  std::vector<std::array<std::size_t, 2>> edges;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q : graph.neighbors(p))
      if (q > p && !std::binary_search(drop.begin(), drop.end(), std::array<std::size_t, 2>{p, q}))
        edges.push_back({p, q});
  graph.assign(n, edges);
}

/// returns the number of band edges across which the cells of `a` and `b`
/// meet, from contacts sorted by key (see `label_contacts()`); 0 if they do not.
inline std::size_t contact_count(const std::vector<std::pair<std::uint64_t, std::size_t>>& contacts, std::size_t a,
                                 std::size_t b) {
  const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  auto it = std::lower_bound(contacts.begin(), contacts.end(), std::make_pair(key, std::size_t(0)));
  return (it != contacts.end() && it->first == key) ? it->second : 0;
}

/// builds the natural-neighbour graph of `points` from the contacts of their
/// Voronoi cells: the pairs whose contact is at least `min_contact_fraction`
/// of the median contact (where four cells meet nearly at one Voronoi
/// vertex, the grid lets two opposite cells touch over a few edges, a
/// discretisation artefact), then, if `resolve_crossing`, without the weaker
/// diagonal of every 4-clique (`resolve_crossing_pairs()`).
template <int m>
void natural_neighbor_graph(const Point_vector<m>& points,
                            const std::vector<std::pair<std::uint64_t, std::size_t>>& contacts,
                            double min_contact_fraction, bool resolve_crossing, Neighbor_graph& graph) {
  std::vector<std::size_t> counts;
  counts.reserve(contacts.size());
  for (const auto& c : contacts) counts.push_back(c.second);
  std::size_t median = 0;
  if (!counts.empty()) {
    std::nth_element(counts.begin(), counts.begin() + std::ptrdiff_t(counts.size() / 2), counts.end());
    median = counts[counts.size() / 2];
  }
  const double min_contact = min_contact_fraction * double(median);
  std::vector<std::array<std::size_t, 2>> edges;
  edges.reserve(contacts.size());
  for (const auto& c : contacts)
    if (double(c.second) >= min_contact)
      edges.push_back({std::size_t(c.first >> 32), std::size_t(c.first & 0xffffffffu)});
  graph.assign(points.size(), edges);
  if (resolve_crossing)
    resolve_crossing_pairs<m>(points, graph,
                              [&](std::size_t a, std::size_t b) { return contact_count(contacts, a, b); });
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_NEIGHBOR_GRAPH_H
