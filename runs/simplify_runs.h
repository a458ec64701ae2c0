// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The intrinsic farthest point simplification and the outlier search of
// meshless_runs.h, included by the translation units that instantiate them,
// one per ambient dimension
// (runs/simplify_instance.cpp.in).

#ifndef MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
#define MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H

#include "meshless_runs.h"

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/base_set_gap.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/isolated_points.h>

#include <CGAL/tags.h>

#include <cmath>
#include <exception>
#include <sstream>
#include <string>

namespace meshless_runs {

template <int m>
MS::Farthest_point_simplification_result simplify_points(const MS::Point_vector<m>& points,
                                                         const MS::Farthest_point_simplification_parameters& parameters) {
  return MS::farthest_point_simplification<m, CGAL::Parallel_tag>(points, parameters);
}

template <int m>
std::string coarse_base_set_warning(const MS::Point_vector<m>& input, const MS::Point_vector<m>& base,
                                    const MS::Alexa_adamson_parameters& projection, const std::string& what,
                                    const std::string& option) {
  if (input.empty() || base.empty()) return "";
  MS::Vector<m> lo = input[0], hi = input[0];
  for (const MS::Vector<m>& p : input) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  // the 99% quantile of the gap of the first k base points, relative to the diagonal (< 0: not measured)
  auto gap_of_first = [&](std::size_t k, MS::Base_set_gap* whole) {
    try {
      const MS::Point_vector<m> first(base.begin(), base.begin() + std::ptrdiff_t(k));
      const MS::Base_set_gap g =
          MS::base_set_gap<m, CGAL::Parallel_tag>(input, first, MS::Alexa_adamson_projector<m>(projection));
      if (whole) *whole = g;
      return g.quantile_99 / diagonal;
    } catch (const std::exception&) {
      return -1.;  // (a base set the projector refuses is refused, with its message, by the oracle's reset)
    }
  };
  MS::Base_set_gap gap;
  const double q = gap_of_first(base.size(), &gap);
  if (!(q > max_base_set_gap)) return "";
  std::ostringstream os;
  os.precision(3);
  os << "the base set of " << base.size() << " points is too coarse for the shape of " << what
     << ": 1% of the input's points lie more than " << 100. * q
     << "% of its bounding-box diagonal from the base set's surface (mean " << 100. * gap.mean / diagonal
     << "%, the farthest input point " << gap.farthest
     << "), and the subdivision follows that surface, not the input; ";
  // the gap's fall from the first half of the base set (itself a farthest
  // point sampling) to the whole: gap ~ size^-s
  const double q_half = gap_of_first(base.size() / 2, nullptr);
  const double s = q_half > 0. ? std::log(q_half / q) / std::log(2.) : -1.;
  if (!(s >= 0.25)) {
    os << "the gap hardly falls from the first " << base.size() / 2 << " of its points to all of them ("
       << (q_half > 0. ? std::to_string(100. * q_half).substr(0, 4) + "%" : std::string("not measured"))
       << "): a part of the shape is thinner than the base set's spacing, and only a base set fine enough to hold "
          "it will follow it; give a larger "
       << option << "N (several times larger), or subdivide the input without simplifying it";
    return os.str();
  }
  const double wanted = double(base.size()) * std::pow(q / max_base_set_gap, 1. / std::min(s, 1.));
  const std::size_t rounded = std::size_t(std::ceil(wanted / 100.) * 100.);
  os << "the gap falls as size^-" << std::to_string(s).substr(0, 4) << " from the first " << base.size() / 2
     << " of its points (" << std::to_string(100. * q_half).substr(0, 4) << "%) to all of them, so ";
  if (wanted < double(input.size()))
    os << "a base set of about " << rounded << " points would bring 99% of the input within "
       << 100. * max_base_set_gap << "%: give " << option << rounded;
  else
    os << "no base set smaller than the input would bring 99% of it within " << 100. * max_base_set_gap
       << "% (about " << rounded << " points would): subdivide the input without simplifying it";
  return os.str();
}

template <int m>
std::vector<std::size_t> point_parts(const MS::Point_vector<m>& points) {
  return MS::find_point_parts<m>(points).part;
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_SIMPLIFY_RUNS_H
