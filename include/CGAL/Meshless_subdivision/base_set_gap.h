// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// How far a dense cloud lies from the surface of a base set chosen among
// its points: the check that a base set is fine enough for the shape before
// it is subdivided.

#ifndef CGAL_MESHLESS_SUBDIVISION_BASE_SET_GAP_H
#define CGAL_MESHLESS_SUBDIVISION_BASE_SET_GAP_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionSimplification
/// How far the points of a dense cloud lie from the implicit surface of a
/// base set (see `base_set_gap()`), in the units of the points.
struct Base_set_gap {
  /// the number of dense points measured
  std::size_t measured = 0;
  /// the mean distance
  double mean = 0.;
  /// the distance that 99% of the measured points are within
  double quantile_99 = 0.;
  /// the largest distance (infinity when a point is beyond the base set's
  /// support, `unprojected` > 0)
  double max = 0.;
  /// the dense point at the largest distance (an index into the dense cloud)
  std::size_t farthest = 0;
  /// the measured points beyond the base set's support: their projection
  /// failed, and their distance counts as infinite
  std::size_t unprojected = 0;
};

/// \ingroup PkgMeshlessSubdivisionSimplification
/// returns how far the points of `dense` lie from the implicit surface of
/// `base` (its projector, reset on `base`): the distance from each point to
/// its projection.  Subdivision refines the surface of its base set: its
/// output follows that surface, not the dense cloud, so this gap is a
/// lower bound of what the output can reach against the shape.  Measured
/// on CGAL's shapes (a quarter of their vertices chosen by
/// `farthest_point_simplification()`), the gap's 99% quantile comes within
/// about 25% of the largest distance of the second subdivision level from
/// the mesh (elephant, 694 points: 2.71% of the diagonal against 2.70%;
/// anchor, 948: 3.06% against 2.48%; fandisk, 1619: 1.60% against 2.04%;
/// armadillo and camel, 2000: 1.45% and 1.87% against 1.53% and 1.57%);
/// it falls about as 1 / sqrt(base size) there (a doubling of the base set
/// divides it by 1.3 to 1.9).
///
/// At most `max_measured` points are measured (0: all): every k-th point,
/// k the smallest step that keeps within the count, so the result does not
/// depend on the threads.  The projections run on `ConcurrencyTag`.  On
/// armadillo's 26002 vertices and 2000 base points: 0.62 s for every point
/// (99% quantile 1.450% of the diagonal), 0.11 s for the default 5000
/// (4334 measured, 1.432%).
/// Throws `std::invalid_argument` for an empty `dense` and the errors of the
/// projector's `reset()`.
/// \tparam m the ambient dimension.
/// \tparam Projector a model of `Projector` (default `Alexa_adamson_projector<m>`).
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
template <int m, class ConcurrencyTag = CGAL::Sequential_tag, class Projector = Alexa_adamson_projector<m>>
Base_set_gap base_set_gap(const Point_vector<m>& dense, const Point_vector<m>& base,
                          Projector projector = Projector(), std::size_t max_measured = 5000) {
  if (dense.empty()) throw std::invalid_argument("base_set_gap: the dense cloud is empty");
  projector.reset(base);
  const std::size_t step =
      max_measured == 0 ? 1 : std::max<std::size_t>(1, (dense.size() + max_measured - 1) / max_measured);
  const std::size_t count = (dense.size() + step - 1) / step;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> gap(count, infinity);
  internal::parallel_for<ConcurrencyTag>(std::size_t(0), count, [&](std::size_t k) {
    const Vector<m>& p = dense[k * step];
    try {
      gap[k] = (projector.project(p) - p).norm();
    } catch (const std::runtime_error&) {
      gap[k] = infinity;
    }
  });
  Base_set_gap g;
  g.measured = count;
  double sum = 0.;
  std::size_t finite = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (std::isfinite(gap[k])) {
      sum += gap[k];
      ++finite;
    } else {
      ++g.unprojected;
    }
    if (!(gap[k] <= g.max)) {
      g.max = gap[k];
      g.farthest = k * step;
    }
  }
  g.mean = finite ? sum / double(finite) : infinity;
  std::vector<double> sorted = gap;
  const std::size_t q = std::min(count - 1, std::size_t(std::ceil(0.99 * double(count))) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(q), sorted.end());
  g.quantile_99 = sorted[q];
  return g;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_BASE_SET_GAP_H
