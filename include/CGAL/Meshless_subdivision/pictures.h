// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Pictures of the experiments as PNG files (libpng): histograms as bar
// charts (Figs. 4 and 8) and splat renderings of point clouds, optionally
// coloured by a per-point value such as h or ||Dh|| (Fig. 8).  No text is
// drawn (libpng has no fonts); a label is stored as the PNG "Title".

#ifndef CGAL_MESHLESS_SUBDIVISION_PICTURES_H
#define CGAL_MESHLESS_SUBDIVISION_PICTURES_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/png_writer.h>
#include <CGAL/Meshless_subdivision/metrics.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// returns the blue-white-red colour of `t` in [0, 1] (clamped): blue at 0,
/// white at 1/2, red at 1, as RGB in [0, 1].
inline std::array<double, 3> blue_white_red(double t) {
  if (!(t >= 0.)) t = 0.;  // also NaN
  if (t > 1.) t = 1.;
  const std::array<double, 3> blue{0.23, 0.30, 0.75}, red{0.71, 0.02, 0.15};
  const std::array<double, 3>& end = t < 0.5 ? blue : red;
  const double s = t < 0.5 ? 1. - 2. * t : 2. * t - 1.;  // 0 at white, 1 at the end colour
  return {1. + s * (end[0] - 1.), 1. + s * (end[1] - 1.), 1. + s * (end[2] - 1.)};
}

/// returns the rotation that turns the view by `yaw_degrees` about the
/// vertical axis y, then tilts it by `pitch_degrees` about the horizontal
/// axis x (for `render_points_png()`, which looks along -z).
inline Eigen::Matrix3d view_rotation(double yaw_degrees, double pitch_degrees) {
  const double d = 3.14159265358979323846 / 180.;
  return (Eigen::AngleAxisd(pitch_degrees * d, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(yaw_degrees * d, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

/// writes the bar chart of `h` to the PNG file `path`, `width` x `height`
/// pixels: a bar per bin, scaled to the fullest bin, over a baseline, each
/// bar filled with the blue-white-red colour of its position (the colours of
/// `render_points_png()` over the same range).  `label`, if any, is stored as
/// the PNG title.  The file appears complete or not at all; throws
/// `std::runtime_error` naming `path` on failure.
inline void write_histogram_png(const std::string& path, const Histogram& h, const std::string& label = std::string(),
                                int width = 640, int height = 360) {
  internal::Rgb_image img(width, height);
  const int margin = std::max(2, std::min(width, height) / 20);
  const int x0 = margin, x1 = width - margin, y_base = height - margin, y_top = margin;
  img.fill(x0 - 1, y_base, x1 + 1, y_base + 2, 0, 0, 0);                 // baseline
  img.fill(x0 - 2, y_top, x0 - 1, y_base + 2, 0, 0, 0);                  // left axis
  const std::size_t bins = h.counts.size();
  const std::size_t most = bins ? *std::max_element(h.counts.begin(), h.counts.end()) : 0;
  for (std::size_t b = 0; b < bins && most > 0; ++b) {
    const int bx0 = x0 + static_cast<int>(std::lround(double(x1 - x0) * double(b) / double(bins)));
    const int bx1 = x0 + static_cast<int>(std::lround(double(x1 - x0) * double(b + 1) / double(bins)));
    const int bh = static_cast<int>(std::lround(double(y_base - y_top) * double(h.counts[b]) / double(most)));
    if (bh == 0) continue;
    const auto c = blue_white_red((double(b) + 0.5) / double(bins));
    const auto u = [](double v) { return static_cast<unsigned char>(std::lround(255. * (0.85 * v))); };
    img.fill(bx0, y_base - bh, bx1, y_base, 40, 40, 40);  // outline
    img.fill(bx0 + 1, y_base - bh + 1, std::max(bx0 + 1, bx1 - 1), y_base, u(c[0]), u(c[1]), u(c[2]));
  }
  internal::write_png(path, img, label);
}

namespace internal {

/// returns unit normals of `pts` by PCA of each point's `k` nearest
/// neighbours (and itself), oriented away from the centroid of the cloud.
inline Point_vector<3> pca_normals(const Point_vector<3>& pts, int k = 10) {
  Point_vector<3> normals(pts.size(), Vector<3>::UnitZ());
  if (pts.size() < 3) return normals;
  Vector<3> centroid = Vector<3>::Zero();
  for (const auto& p : pts) centroid += p;
  centroid /= double(pts.size());
  Point_kd_tree<3> tree(pts);
  const std::size_t kk = std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 2)), pts.size() - 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<std::size_t> nb = tree.nearest_others(i, kk);
    nb.push_back(i);
    Vector<3> c = Vector<3>::Zero();
    for (std::size_t j : nb) c += pts[j];
    c /= double(nb.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t j : nb) cov += (pts[j] - c) * (pts[j] - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Vector<3> n = es.eigenvectors().col(0);  // smallest eigenvalue first
    if (!n.allFinite() || n.norm() == 0.) n = (pts[i] - centroid);
    if (n.norm() == 0.) n = Vector<3>::UnitZ();
    n.normalize();
    if (n.dot(pts[i] - centroid) < 0.) n = -n;
    normals[i] = n;
  }
  return normals;
}

}  // namespace internal

/// writes an orthographic rendering of the points `pts` to the PNG file
/// `path`, `width` x `height` pixels, looking along -z after applying
/// `rotation` (see `view_rotation()`).  Each point is a depth-buffered disc
/// in its tangent plane (normal by PCA of its 10 nearest neighbours, oriented
/// away from the centroid), of radius `splat_scale` (default 0.7: a closed
/// surface; about 0.3 shows the individual points) times the mean distance to
/// its 6 nearest neighbours, Lambert shaded.  With `colour_values` (one per point)
/// the discs are coloured blue-white-red over [`lo`, `hi`] (by default the
/// range of the values) and a colour bar is drawn at the right; otherwise
/// they are grey.  The file appears complete or not at all; throws
/// `std::runtime_error` naming `path` on failure, `std::invalid_argument` on
/// bad arguments.
inline void render_points_png(const std::string& path, const Point_vector<3>& pts,
                              const std::vector<double>* colour_values = nullptr, int width = 800,
                              int height = 800, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity(),
                              double lo = std::numeric_limits<double>::quiet_NaN(),
                              double hi = std::numeric_limits<double>::quiet_NaN(),
                              const std::string& label = std::string(), double splat_scale = 0.7) {
  if (!(splat_scale > 0.)) throw std::invalid_argument("render_points_png: splat_scale must be positive");
  if (colour_values && colour_values->size() != pts.size())
    throw std::invalid_argument("render_points_png: " + std::to_string(colour_values->size()) +
                                " colour values for " + std::to_string(pts.size()) + " points");
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!pts[i].allFinite())
      throw std::invalid_argument("render_points_png: point " + std::to_string(i) + " is not finite");
  internal::Rgb_image img(width, height, 250, 250, 250);
  const int bar_w = colour_values ? std::max(8, width / 25) : 0;
  const int margin = std::max(2, std::min(width, height) / 40);
  const int plot_w = width - (colour_values ? bar_w + 3 * margin : 0);

  if (colour_values && !(lo < hi)) {
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
    for (double v : *colour_values)
      if (std::isfinite(v)) vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    if (!std::isfinite(lo)) lo = vmin;
    if (!std::isfinite(hi)) hi = vmax;
    if (!(lo < hi)) lo -= 0.5, hi += 0.5;  // one value (or none): the middle of the map
  }

  if (pts.size() >= 3 && plot_w > 2 * margin) {
    const Point_vector<3> normals = internal::pca_normals(pts, 10);
    // radii from the neighbour distances
    const std::size_t kr = std::min<std::size_t>(6, pts.size() - 1);
    const auto sd = kth_neighbor_distances_up_to<3>(pts, static_cast<int>(kr), false);
    // view coordinates and scale
    Point_vector<3> q(pts.size());
    Eigen::Vector3d bmin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), bmax = -bmin;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      q[i] = rotation * pts[i];
      bmin = bmin.cwiseMin(q[i]);
      bmax = bmax.cwiseMax(q[i]);
    }
    const double ext = std::max({bmax.x() - bmin.x(), bmax.y() - bmin.y(), 1e-300});
    const double scale = std::min(plot_w - 2 * margin, height - 2 * margin) / ext;
    const double cx = 0.5 * plot_w, cy = 0.5 * height;
    const Eigen::Vector3d mid = 0.5 * (bmin + bmax);
    const Eigen::Vector3d light = Eigen::Vector3d(-0.35, 0.45, 1.).normalized();
    std::vector<double> depth(std::size_t(width) * std::size_t(height), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      double r = 0.;
      for (std::size_t k = 0; k < kr; ++k) r += sd[k][i];
      r = splat_scale * r / double(kr);
      const Eigen::Vector3d n = rotation * normals[i];
      const double nz = std::abs(n.z()) < 0.15 ? (n.z() < 0 ? -0.15 : 0.15) : n.z();
      const double rp = r * scale;  // radius in pixels
      const double px = cx + (q[i].x() - mid.x()) * scale, py = cy - (q[i].y() - mid.y()) * scale;
      const double shade = 0.25 + 0.75 * std::abs(n.dot(light));
      std::array<double, 3> c{0.8, 0.8, 0.8};
      if (colour_values) c = blue_white_red(((*colour_values)[i] - lo) / (hi - lo));
      const auto u = [shade](double v) {
        return static_cast<unsigned char>(std::lround(255. * std::min(1., std::max(0., shade * v))));
      };
      const int R = static_cast<int>(std::ceil(rp)) + 1;
      for (int y = static_cast<int>(py) - R; y <= static_cast<int>(py) + R; ++y) {
        if (y < 0 || y >= height) continue;
        for (int x = static_cast<int>(px) - R; x <= static_cast<int>(px) + R; ++x) {
          if (x < 0 || x >= plot_w) continue;
          // the pixel's point on the tangent plane, in world units
          const double dx = (x + 0.5 - px) / scale, dy = -(y + 0.5 - py) / scale;
          const double dz = -(n.x() * dx + n.y() * dy) / nz;
          if (dx * dx + dy * dy + dz * dz > r * r && dx * dx + dy * dy > 0.25 / (scale * scale)) continue;
          const double z = q[i].z() + std::max(-r, std::min(r, dz));
          double& d = depth[std::size_t(y) * std::size_t(width) + std::size_t(x)];
          if (z <= d) continue;
          d = z;
          img.set(x, y, u(c[0]), u(c[1]), u(c[2]));
        }
      }
    }
  }

  if (colour_values) {  // colour bar: lo at the bottom, hi at the top, framed
    const int bx0 = width - bar_w - margin, bx1 = width - margin, by0 = 2 * margin, by1 = height - 2 * margin;
    img.fill(bx0 - 1, by0 - 1, bx1 + 1, by1 + 1, 0, 0, 0);
    for (int y = by0; y < by1; ++y) {
      const auto c = blue_white_red(double(by1 - 1 - y) / double(std::max(1, by1 - by0 - 1)));
      img.fill(bx0, y, bx1, y + 1, static_cast<unsigned char>(std::lround(255 * c[0])),
               static_cast<unsigned char>(std::lround(255 * c[1])), static_cast<unsigned char>(std::lround(255 * c[2])));
    }
  }
  internal::write_png(path, img, label);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_PICTURES_H
