// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Pictures of the experiments as PNG files (libpng): histograms as bar
// charts (Figs. 4 and 8) and splat renderings of point clouds, optionally
// coloured by a per-point value such as h or ||Dh|| (Fig. 8).  A single
// picture has no text (a label is stored as the PNG "Title"); compositions of
// several pictures side by side carry captions in a built-in 5 x 7 font.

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
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionPictures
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

/// \ingroup PkgMeshlessSubdivisionPictures
/// returns the rotation that turns the view by `yaw_degrees` about the
/// vertical axis y, then tilts it by `pitch_degrees` about the horizontal
/// axis x (for `render_points_png()`, which looks along -z).
inline Eigen::Matrix3d view_rotation(double yaw_degrees, double pitch_degrees) {
  const double d = 3.14159265358979323846 / 180.;
  return (Eigen::AngleAxisd(pitch_degrees * d, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(yaw_degrees * d, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

/// \ingroup PkgMeshlessSubdivisionPictures
/// returns the bar chart of `h`, `width` x `height` pixels: a bar per bin,
/// scaled to the fullest bin, over a baseline, each bar filled with the
/// blue-white-red colour of its position (the colours of `render_points_png()`
/// over the same range).
inline internal::Rgb_image histogram_image(const Histogram& h, int width = 640, int height = 360) {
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
  return img;
}

/// \ingroup PkgMeshlessSubdivisionPictures
/// writes the bar chart of `h` (see `histogram_image()`) to the PNG file
/// `path`, `width` x `height` pixels.  `label`, if any, is stored as the PNG
/// title.  The file appears complete or not at all; throws
/// `std::runtime_error` naming `path` on failure.
inline void write_histogram_png(const std::string& path, const Histogram& h, const std::string& label = std::string(),
                                int width = 640, int height = 360) {
  internal::write_png(path, histogram_image(h, width, height), label);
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

/// What a rendering shows: the rotation applied before looking along -z, and
/// the square of the (rotated) x-y plane of side `extent` centred on
/// `centre` (in rotated coordinates) that fills the picture.  Renderings of
/// several point sets with one view show them at the same place and scale.
/// \ingroup PkgMeshlessSubdivisionPictures
struct Point_view {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< applied to the points before looking along -z
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        ///< the centre of the square shown, rotated coordinates
  double extent = 1.;                                      ///< the side of the square shown
};

/// \ingroup PkgMeshlessSubdivisionPictures
/// returns the view of `pts` turned by `rotation` that frames their bounding
/// box (what `render_points_png()` shows by default).
inline Point_view point_view(const Point_vector<3>& pts, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Point_view v;
  v.rotation = rotation;
  Eigen::Vector3d bmin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), bmax = -bmin;
  for (const auto& p : pts) {
    const Eigen::Vector3d q = rotation * p;
    bmin = bmin.cwiseMin(q);
    bmax = bmax.cwiseMax(q);
  }
  if (pts.empty()) bmin = bmax = Eigen::Vector3d::Zero();
  v.centre = 0.5 * (bmin + bmax);
  v.extent = std::max({bmax.x() - bmin.x(), bmax.y() - bmin.y(), 1e-300});
  return v;
}

/// \ingroup PkgMeshlessSubdivisionPictures
/// returns an orthographic rendering of the points `pts`, `width` x `height`
/// pixels, through `view`: as `render_points_png()` draws it.
inline internal::Rgb_image render_points_image(const Point_vector<3>& pts, const Point_view& view,
                                               const std::vector<double>* colour_values = nullptr, int width = 800,
                                               int height = 800, double lo = std::numeric_limits<double>::quiet_NaN(),
                                               double hi = std::numeric_limits<double>::quiet_NaN(),
                                               double splat_scale = 0.7) {
  if (!(splat_scale > 0.)) throw std::invalid_argument("render_points_png: splat_scale must be positive");
  if (!(view.extent > 0.) || !std::isfinite(view.extent) || !view.centre.allFinite())
    throw std::invalid_argument("render_points_png: the view's extent must be positive and its centre finite");
  if (colour_values && colour_values->size() != pts.size())
    throw std::invalid_argument("render_points_png: " + std::to_string(colour_values->size()) +
                                " colour values for " + std::to_string(pts.size()) + " points");
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!pts[i].allFinite())
      throw std::invalid_argument("render_points_png: point " + std::to_string(i) + " is not finite");
  const Eigen::Matrix3d& rotation = view.rotation;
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
    for (std::size_t i = 0; i < pts.size(); ++i) q[i] = rotation * pts[i];
    const double scale = std::min(plot_w - 2 * margin, height - 2 * margin) / view.extent;
    const double cx = 0.5 * plot_w, cy = 0.5 * height;
    const Eigen::Vector3d& mid = view.centre;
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
      if (px < -rp - 2 || py < -rp - 2 || px > plot_w + rp + 2 || py > height + rp + 2) continue;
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
  return img;
}

/// \ingroup PkgMeshlessSubdivisionPictures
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
  internal::write_png(path,
                      render_points_image(pts, point_view(pts, rotation), colour_values, width, height, lo, hi,
                                          splat_scale),
                      label);
}

// ---------------------------------------------------------------------------
// Captions and compositions

namespace internal {

/// returns the 5 x 7 bitmap of `c` (upper case for lower case letters; '?'
/// for a character it does not know): 7 rows, top first, bit 4 the left column.
inline std::array<unsigned char, 7> glyph_5x7(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  struct G {
    char c;
    unsigned char rows[7];
  };
  static const G font[] = {
      {' ', {0, 0, 0, 0, 0, 0, 0}},
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'A', {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
      {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
      {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
      {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
      {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
      {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
      {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
      {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
      {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
      {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
      {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
      {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
      {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
      {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},                {',', {0, 0, 0, 0, 0x0C, 0x04, 0x08}},
      {':', {0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}},          {';', {0, 0x0C, 0x0C, 0, 0x0C, 0x04, 0x08}},
      {'-', {0, 0, 0, 0x1F, 0, 0, 0}},                   {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},
      {'=', {0, 0, 0x1F, 0, 0x1F, 0, 0}},                {'_', {0, 0, 0, 0, 0, 0, 0x1F}},
      {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}}, {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
      {'[', {0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}}, {']', {0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}},
      {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},       {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
      {'|', {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}}, {'#', {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},
      {'<', {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}}, {'>', {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},
      {'*', {0, 0x04, 0x15, 0x0E, 0x15, 0x04, 0}},       {'\'', {0x0C, 0x04, 0x08, 0, 0, 0, 0}},
      {'!', {0x04, 0x04, 0x04, 0x04, 0, 0, 0x04}},       {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04}},
  };
  for (const G& g : font)
    if (g.c == c) return {g.rows[0], g.rows[1], g.rows[2], g.rows[3], g.rows[4], g.rows[5], g.rows[6]};
  return glyph_5x7('?');
}

/// returns the width in pixels of `text` drawn by `draw_text()` at `scale`.
inline int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * 6 * scale; }

/// draws `text` on `img` with its top-left corner at (x, y), in the 5 x 7
/// font magnified `scale` times, in the colour (r, g, b); clipped to the image.
inline void draw_text(Rgb_image& img, int x, int y, const std::string& text, int scale = 2, unsigned char r = 0,
                      unsigned char g = 0, unsigned char b = 0) {
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto rows = glyph_5x7(text[k]);
    const int gx = x + static_cast<int>(k) * 6 * scale;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (rows[std::size_t(row)] & (0x10 >> col))
          img.fill(gx + col * scale, y + row * scale, gx + (col + 1) * scale, y + (row + 1) * scale, r, g, b);
  }
}

/// copies `src` into `dst` with its top-left corner at (x, y), clipped.
inline void blit(Rgb_image& dst, const Rgb_image& src, int x, int y) {
  for (int j = 0; j < src.height; ++j)
    for (int i = 0; i < src.width; ++i) {
      const unsigned char* p = &src.rgb[3 * (std::size_t(j) * std::size_t(src.width) + std::size_t(i))];
      dst.set(x + i, y + j, p[0], p[1], p[2]);
    }
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionPictures
/// returns the images `images` side by side, `columns` to a row (0: all in
/// one row), each under its caption (`captions[i]`, may be empty or fewer
/// than the images), the whole under the line `title` if not empty.
/// Captions are drawn in a 5 x 7 pixel font magnified `text_scale` times
/// (letters in upper case; digits and . , : ; - + = _ ( ) [ ] / % | # < > * ' ! ?).
inline internal::Rgb_image compose_images(const std::vector<internal::Rgb_image>& images,
                                          const std::vector<std::string>& captions,
                                          const std::string& title = std::string(), int columns = 0,
                                          int text_scale = 2) {
  if (images.empty()) throw std::invalid_argument("compose_images: no image");
  if (text_scale < 1) throw std::invalid_argument("compose_images: text_scale must be at least 1");
  const int n = static_cast<int>(images.size());
  const int cols = columns <= 0 ? n : std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  int cw = 0, ch = 0;
  for (const auto& im : images) cw = std::max(cw, im.width), ch = std::max(ch, im.height);
  const int line = 7 * text_scale, pad = 2 * text_scale + 2;
  const int caption_h = line + 2 * pad, title_h = title.empty() ? 0 : line + 2 * pad, gap = 4;
  const int W = cols * cw + (cols + 1) * gap, H = title_h + rows * (caption_h + ch + gap) + gap;
  internal::Rgb_image out(W, H, 255, 255, 255);
  if (!title.empty()) internal::draw_text(out, gap + pad, pad, title, text_scale);
  for (int k = 0; k < n; ++k) {
    const int x = gap + (k % cols) * (cw + gap), y = title_h + (k / cols) * (caption_h + ch + gap) + gap;
    if (std::size_t(k) < captions.size()) {
      // a caption wider than its cell is cut at the cell
      std::string c = captions[std::size_t(k)];
      const int room = std::max(1, (cw - 2 * pad) / (6 * text_scale));
      if (static_cast<int>(c.size()) > room) c.resize(std::size_t(room));
      internal::draw_text(out, x + pad, y + pad, c, text_scale);
    }
    const auto& im = images[std::size_t(k)];
    internal::blit(out, im, x + (cw - im.width) / 2, y + caption_h);
  }
  return out;
}

/// \ingroup PkgMeshlessSubdivisionPictures
/// writes `compose_images(images, captions, title, columns, text_scale)` to
/// the PNG file `path` (title also stored as the PNG title).  The file appears
/// complete or not at all; throws `std::runtime_error` naming `path` on failure.
inline void write_composition_png(const std::string& path, const std::vector<internal::Rgb_image>& images,
                                  const std::vector<std::string>& captions, const std::string& title = std::string(),
                                  int columns = 0, int text_scale = 2) {
  internal::write_png(path, compose_images(images, captions, title, columns, text_scale), title);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_PICTURES_H
