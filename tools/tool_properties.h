// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The input's per-point properties (colours, intensities, ...) carried by
// meshless_subdivide to its output.

#ifndef MESHLESS_SUBDIVISION_TOOLS_TOOL_PROPERTIES_H
#define MESHLESS_SUBDIVISION_TOOLS_TOOL_PROPERTIES_H

#include <CGAL/Meshless_subdivision/Point_properties.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tool {

/// The per-point properties of the input, looked up by position.  Every
/// point that the tool subdivides is an input point (merging duplicates,
/// setting outliers aside, splitting into parts and simplifying only select
/// points; --project-to-sphere moves them, and says so with `alias()`), and
/// every output point is an output of one subdivision (`record()`) or an
/// input point copied: so the rows follow the points through those steps
/// without each step carrying them.
class Property_store {
 public:
  Property_store() = default;
  /// the properties `properties` of the points `points` (the first of equal points wins)
  template <int m>
  Property_store(const CGAL::Meshless_subdivision::Point_vector<m>& points,
                 CGAL::Meshless_subdivision::Point_properties properties)
      : properties_(std::move(properties)) {
    rows_.swap(properties_.values);
    for (std::size_t i = 0; i < points.size(); ++i) input_.emplace(key(points[i]), i);
  }

  /// returns the number of properties per point.
  std::size_t channels() const { return properties_.size(); }
  bool empty() const { return channels() == 0; }
  /// the names of the properties
  const std::vector<std::string>& names() const { return properties_.names; }

  /// the point `to[i]` has the properties of the input point `from[i]`
  template <int m>
  void alias(const CGAL::Meshless_subdivision::Point_vector<m>& from,
             const CGAL::Meshless_subdivision::Point_vector<m>& to) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      const auto it = input_.find(key(from[i]));
      if (it != input_.end()) input_.emplace(key(to[i]), it->second);
    }
  }

  /// returns the rows of the input points `points`, one after the other.
  template <int m>
  std::vector<double> rows_of(const CGAL::Meshless_subdivision::Point_vector<m>& points) const {
    std::vector<double> out;
    out.reserve(points.size() * channels());
    for (std::size_t i = 0; i < points.size(); ++i) append(out, input_row(points[i], i));
    return out;
  }

  /// the subdivided points `points` have the rows `rows`
  template <int m>
  void record(const CGAL::Meshless_subdivision::Point_vector<m>& points, std::vector<double> rows) {
    const std::size_t first = output_rows_.size() / std::max<std::size_t>(1, channels());
    output_rows_.insert(output_rows_.end(), rows.begin(), rows.end());
    for (std::size_t i = 0; i < points.size(); ++i) output_.emplace(key(points[i]), first + i);
  }

  /// returns the properties of the output points `points`: those recorded
  /// by the subdivisions, else those of the input points they are.
  template <int m>
  CGAL::Meshless_subdivision::Point_properties output(const CGAL::Meshless_subdivision::Point_vector<m>& points) const {
    CGAL::Meshless_subdivision::Point_properties r = properties_;
    r.values.clear();
    r.values.reserve(points.size() * channels());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto it = output_.find(key(points[i]));
      if (it != output_.end())
        r.values.insert(r.values.end(), output_rows_.begin() + std::ptrdiff_t(it->second * channels()),
                        output_rows_.begin() + std::ptrdiff_t((it->second + 1) * channels()));
      else
        append(r.values, input_row(points[i], i));
    }
    return r;
  }

 private:
  template <int m>
  static std::string key(const CGAL::Meshless_subdivision::Vector<m>& p) {
    std::string k(sizeof(double) * m, '\0');
    for (int c = 0; c < m; ++c) {
      const double x = p[c] == 0. ? 0. : p[c];  // (0 and -0 are the same position)
      std::memcpy(&k[sizeof(double) * std::size_t(c)], &x, sizeof(double));
    }
    return k;
  }
  template <int m>
  std::size_t input_row(const CGAL::Meshless_subdivision::Vector<m>& p, std::size_t i) const {
    const auto it = input_.find(key(p));
    if (it == input_.end())
      throw std::logic_error("the properties of point " + std::to_string(i) + " were lost on the way");
    return it->second;
  }
  void append(std::vector<double>& out, std::size_t row) const {
    out.insert(out.end(), rows_.begin() + std::ptrdiff_t(row * channels()),
               rows_.begin() + std::ptrdiff_t((row + 1) * channels()));
  }

  CGAL::Meshless_subdivision::Point_properties properties_;  // (names and types; the values moved to rows_)
  std::vector<double> rows_, output_rows_;
  std::unordered_map<std::string, std::size_t> input_, output_;
};

}  // namespace tool

#endif  // MESHLESS_SUBDIVISION_TOOLS_TOOL_PROPERTIES_H
