// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The measures of the paper's Sec. 6.1: k-th nearest-neighbour distances and
// the density uniformity rho_hat(k) (Table 1, Fig. 4), the height function h
// and the norm of its discrete gradient ||Dh|| (Tables 2 and 3, Fig. 8),
// histograms, and duplicate detection.

#ifndef CGAL_MESHLESS_SUBDIVISION_METRICS_H
#define CGAL_MESHLESS_SUBDIVISION_METRICS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Neighbor_search.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionMetrics
/// The mean and the population standard deviation of a set of values.
struct Mean_std {
  double mean;  ///< the mean
  double std;   ///< the population standard deviation
};

/// \ingroup PkgMeshlessSubdivisionMetrics
/// Counts of values in `counts.size()` equal bins over [lo, hi].
struct Histogram {
  /// the lower end of the first bin
  double lo, hi;  ///< the upper end of the last bin
  std::vector<std::size_t> counts;   ///< the number of values in each bin
};

namespace internal {

/// returns the points divided by their norms; throws if one is zero or not finite.
template <int m>
Point_vector<m> normalized_points(const Point_vector<m>& pts) {
  Point_vector<m> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = pts[i].norm();
    if (!(r > 0.) || !std::isfinite(r))
      throw std::invalid_argument("spherical distances: point " + std::to_string(i) +
                                  " is at the origin or not finite and cannot be projected onto the sphere");
    out[i] = pts[i] / r;
  }
  return out;
}

template <int m>
void check_k(const Point_vector<m>& pts, int k, const char* what) {
  if (k < 1)
    throw std::invalid_argument(std::string(what) + ": k must be at least 1, got " + std::to_string(k));
  if (static_cast<std::size_t>(k) >= pts.size())
    throw std::invalid_argument(std::string(what) + ": the k = " + std::to_string(k) +
                                "-th nearest neighbour needs at least " + std::to_string(k + 1) +
                                " points, got " + std::to_string(pts.size()));
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the mean and the population standard deviation of `values`
/// (two passes); both are NaN for no values.
inline Mean_std mean_std(const std::vector<double>& values) {
  if (values.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.) / n;
  double s = 0.;
  for (double v : values) s += (v - mean) * (v - mean);
  return {mean, std::sqrt(s / n)};
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// computes, in one kd-tree pass, for k = 1..`k_max` and every point, the
/// distance to its k-th nearest other point: entry [k-1][i].  With
/// `spherical` the points are first normalised and the distance is the
/// great-circle distance on the unit sphere, 2 atan2(|p - q|, |p + q|)
/// (the chord orders neighbours as the arc does).
/// \pre 1 <= k_max < pts.size()
template <int m>
std::vector<std::vector<double>> kth_neighbor_distances_up_to(const Point_vector<m>& pts, int k_max,
                                                              bool spherical) {
  internal::check_k<m>(pts, k_max, "k-th neighbour distances");
  const Point_vector<m> unit = spherical ? internal::normalized_points<m>(pts) : Point_vector<m>();
  const Point_vector<m>& P = spherical ? unit : pts;
  internal::Point_kd_tree<m> tree(P);
  const std::size_t K = static_cast<std::size_t>(k_max);
  std::vector<std::vector<double>> out(K, std::vector<double>(P.size()));
  for (std::size_t i = 0; i < P.size(); ++i) {
    const std::vector<std::size_t> nb = tree.nearest_others(i, K);
    for (std::size_t k = 0; k < K; ++k) {
      const Vector<m>& q = P[nb[k]];
      out[k][i] = spherical ? 2. * std::atan2((P[i] - q).norm(), (P[i] + q).norm()) : (P[i] - q).norm();
    }
  }
  return out;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns, for every point, the distance to its `k`-th nearest other point
/// (k from 1): Euclidean, or with `spherical` great-circle on the unit sphere.
/// \pre 1 <= k < pts.size()
template <int m>
std::vector<double> kth_neighbor_distances(const Point_vector<m>& pts, int k, bool spherical) {
  return kth_neighbor_distances_up_to<m>(pts, k, spherical)[static_cast<std::size_t>(k - 1)];
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the density uniformity (mean(sd) - std(sd)) / (mean(sd) + std(sd))
/// of the distances `sd` (paper Sec. 6.1); 1 when all are equal, NaN when all are 0.
inline double rho_hat_of(const std::vector<double>& sd) {
  const Mean_std s = mean_std(sd);
  if (!(s.mean + s.std > 0.)) return std::numeric_limits<double>::quiet_NaN();
  return (s.mean - s.std) / (s.mean + s.std);
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns rho_hat(k) for k = 1..`k_max` (entry k-1) in one kd-tree pass.
/// \pre 1 <= k_max < pts.size()
template <int m>
std::vector<double> rho_hat_up_to(const Point_vector<m>& pts, int k_max, bool spherical) {
  const auto sd = kth_neighbor_distances_up_to<m>(pts, k_max, spherical);
  std::vector<double> out;
  for (const auto& d : sd) out.push_back(rho_hat_of(d));
  return out;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns rho_hat(k) for k = 1..10 (entry k-1), the paper's Table 1, with
/// spherical (great-circle) or Euclidean distances sd_k.
/// \pre at least 11 points
template <int m>
std::array<double, 10> rho_hat(const Point_vector<m>& pts, bool spherical) {
  const std::vector<double> r = rho_hat_up_to<m>(pts, 10, spherical);
  std::array<double, 10> out;
  std::copy(r.begin(), r.end(), out.begin());
  return out;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the height h(x) = |x|, the distance to the origin, of every point.
template <int m>
std::vector<double> height_values(const Point_vector<m>& pts) {
  std::vector<double> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(p.norm());
  return out;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the mean and standard deviation of h(x) = |x| (paper Table 2).
template <int m>
Mean_std height_statistics(const Point_vector<m>& pts) {
  return mean_std(height_values<m>(pts));
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns, for every point x, the discrete gradient norm of the height
/// ||Dh(x)|| = max_{j=1..k} |h(x) - h(x_j)| / |x - x_j| over its `k`
/// Euclidean nearest other points x_j (paper Sec. 6.1).  Neighbours at
/// distance 0 (duplicates) are skipped.
/// \pre 1 <= k < pts.size()
template <int m>
std::vector<double> gradient_norm_values(const Point_vector<m>& pts, int k = 10) {
  internal::check_k<m>(pts, k, "gradient norm of the height");
  internal::Point_kd_tree<m> tree(pts);
  std::vector<double> out(pts.size(), 0.);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double hi = pts[i].norm();
    for (std::size_t j : tree.nearest_others(i, static_cast<std::size_t>(k))) {
      const double d = (pts[i] - pts[j]).norm();
      if (d > 0.) out[i] = std::max(out[i], std::abs(hi - pts[j].norm()) / d);
    }
  }
  return out;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the mean and standard deviation of ||Dh|| over the `k` nearest
/// neighbours (paper Table 3, k = 10).
template <int m>
Mean_std gradient_norm_statistics(const Point_vector<m>& pts, int k = 10) {
  return mean_std(gradient_norm_values<m>(pts, k));
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the histogram of `values` in `bins` equal bins over [lo, hi]; bin b
/// holds [lo + b w, lo + (b+1) w), the last also hi; values outside [lo, hi]
/// are counted in the end bins.  Throws `std::invalid_argument` for bins < 1,
/// !(lo < hi), or a NaN value.
inline Histogram histogram(const std::vector<double>& values, int bins, double lo, double hi) {
  if (bins < 1) throw std::invalid_argument("histogram: the number of bins must be at least 1, got " + std::to_string(bins));
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    std::ostringstream os;
    os << "histogram: the range [" << lo << ", " << hi << "] is empty or not finite";
    throw std::invalid_argument(os.str());
  }
  Histogram h{lo, hi, std::vector<std::size_t>(static_cast<std::size_t>(bins), 0)};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) throw std::invalid_argument("histogram: value " + std::to_string(i) + " is NaN");
    const double t = (v - lo) / (hi - lo) * bins;
    const long b = t <= 0. ? 0L : (t >= bins ? long(bins) - 1 : static_cast<long>(std::floor(t)));
    ++h.counts[static_cast<std::size_t>(std::min<long>(b, bins - 1))];
  }
  return h;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the histogram of `values` in `bins` equal bins from their minimum
/// to their maximum (a range of width 1 around a single value).
inline Histogram histogram(const std::vector<double>& values, int bins) {
  if (values.empty()) return histogram(values, bins, 0., 1.);
  auto mm = std::minmax_element(values.begin(), values.end());
  double lo = *mm.first, hi = *mm.second;
  if (!(lo < hi)) {
    lo -= 0.5;
    hi += 0.5;
  }
  return histogram(values, bins, lo, hi);
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns a small ASCII bar chart of `h`: an optional `title` line, then a
/// line per bin "[lo, hi) count |####", the longest bar `bar_width` characters.
inline std::string histogram_text(const Histogram& h, const std::string& title = std::string(),
                                  int bar_width = 50) {
  std::ostringstream os;
  if (!title.empty()) os << title << '\n';
  const std::size_t bins = h.counts.size();
  const std::size_t most = bins ? *std::max_element(h.counts.begin(), h.counts.end()) : 0;
  const double w = bins ? (h.hi - h.lo) / static_cast<double>(bins) : 0.;
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t len =
        most ? static_cast<std::size_t>(std::llround(double(bar_width) * double(h.counts[b]) / double(most))) : 0;
    os << '[' << std::setw(11) << std::setprecision(5) << h.lo + w * double(b) << ", " << std::setw(11)
       << std::setprecision(5) << h.lo + w * double(b + 1) << (b + 1 == bins ? "] " : ") ") << std::setw(8)
       << h.counts[b] << " |" << std::string(len, '#') << '\n';
  }
  return os.str();
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the sorted indices of the points that coincide with a point of
/// lower index: exactly (`tolerance` = 0, by sorting) or within Euclidean
/// distance `tolerance` (by kd-tree range queries).  O(n log n) when few
/// points are within `tolerance` of each other.
template <int m>
std::vector<std::size_t> duplicate_point_indices(const Point_vector<m>& pts, double tolerance = 0.) {
  if (!(tolerance >= 0.)) throw std::invalid_argument("duplicate points: the tolerance must be at least 0");
  std::vector<std::size_t> dup;
  if (tolerance == 0.) {
    std::vector<std::size_t> order(pts.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    const auto less = [&pts](std::size_t a, std::size_t b) {
      for (int c = 0; c < m; ++c)
        if (pts[a][c] != pts[b][c]) return pts[a][c] < pts[b][c];
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t r = 1; r < order.size(); ++r)
      if (pts[order[r]] == pts[order[r - 1]]) dup.push_back(order[r]);  // the earlier index sorts first
  } else {
    internal::Point_kd_tree<m> tree(pts);
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j : tree.within(pts[i], tolerance))
        if (j < i) {
          dup.push_back(i);
          break;
        }
  }
  std::sort(dup.begin(), dup.end());
  return dup;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the number of points that coincide (exactly, or within
/// `tolerance`) with a point of lower index: n minus the number of distinct
/// points for exact duplicates.
template <int m>
std::size_t count_duplicate_points(const Point_vector<m>& pts, double tolerance = 0.) {
  return duplicate_point_indices<m>(pts, tolerance).size();
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns whether two points coincide exactly, or within `tolerance`.
template <int m>
bool has_duplicate_points(const Point_vector<m>& pts, double tolerance = 0.) {
  return count_duplicate_points<m>(pts, tolerance) > 0;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the symmetric Hausdorff distance between the point sets `a` and
/// `b`: the largest distance from a point of one to its nearest point in the
/// other (kd-tree).  Compares outputs whose vertex orders differ.
template <int m>
double point_set_distance(const Point_vector<m>& a, const Point_vector<m>& b) {
  if (a.empty() || b.empty())
    return (a.empty() && b.empty()) ? 0. : std::numeric_limits<double>::infinity();
  double d = 0.;
  {
    internal::Point_kd_tree<m> tb(b);
    for (const auto& p : a) d = std::max(d, (b[tb.nearest(p, 1).front()] - p).norm());
  }
  internal::Point_kd_tree<m> ta(a);
  for (const auto& p : b) d = std::max(d, (a[ta.nearest(p, 1).front()] - p).norm());
  return d;
}

/// \ingroup PkgMeshlessSubdivisionMetrics
/// returns the mean of rho_hat(k) over k = 1..`k_max` (one kd-tree pass): a
/// single figure of the density uniformity of a point set, 1 when every
/// point's k-th neighbour distances equal everyone's.  For a general surface
/// use Euclidean distances (`spherical` false).
/// \pre 1 <= k_max < pts.size()
template <int m>
double mean_rho_hat(const Point_vector<m>& pts, int k_max = 10, bool spherical = false) {
  const std::vector<double> r = rho_hat_up_to<m>(pts, k_max, spherical);
  return std::accumulate(r.begin(), r.end(), 0.) / double(r.size());
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_METRICS_H
