// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Writing an RGB image as a PNG file with libpng, atomically: the image is
// written to a temporary file in the target's directory and renamed, so no
// partial file is ever left under the target's name.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PNG_WRITER_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PNG_WRITER_H

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// An 8-bit RGB raster, row-major from the top-left corner.
struct Rgb_image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 * width * height bytes

  Rgb_image(int w, int h, unsigned char r = 255, unsigned char g = 255, unsigned char b = 255)
      : width(w), height(h) {
    if (w < 1 || h < 1 || w > 1 << 15 || h > 1 << 15)
      throw std::invalid_argument("image size " + std::to_string(w) + " x " + std::to_string(h) +
                                  " is not between 1 and 32768 pixels per side");
    rgb.resize(3 * std::size_t(w) * std::size_t(h));
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = r;
      rgb[i + 1] = g;
      rgb[i + 2] = b;
    }
  }
  /// sets pixel (x, y) if it is inside the image.
  void set(int x, int y, unsigned char r, unsigned char g, unsigned char b) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    unsigned char* p = &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
  /// fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fill(int x0, int y0, int x1, int y1, unsigned char r, unsigned char g, unsigned char b) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) set(x, y, r, g, b);
  }
};

struct Png_error_state {
  char message[256];
};

extern "C" inline void meshless_png_error(png_structp png, png_const_charp msg) {
  Png_error_state* s = static_cast<Png_error_state*>(png_get_error_ptr(png));
  if (s) {
    std::strncpy(s->message, msg ? msg : "libpng error", sizeof(s->message) - 1);
    s->message[sizeof(s->message) - 1] = '\0';
  }
  png_longjmp(png, 1);
}
extern "C" inline void meshless_png_warning(png_structp, png_const_charp) {}

/// writes `img` as PNG to the open file `fp`, with an optional tEXt "Title";
/// returns false and sets `err` on a libpng error.  Only trivially
/// destructible objects live between setjmp and longjmp.
inline bool write_png_stream(std::FILE* fp, const Rgb_image& img, const std::string& title, std::string& err) {
  Png_error_state state;
  state.message[0] = '\0';
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y)
    rows[std::size_t(y)] = const_cast<png_bytep>(&img.rgb[3 * std::size_t(y) * std::size_t(img.width)]);
  std::vector<char> key(std::begin("Title"), std::end("Title"));
  std::vector<char> text(title.begin(), title.end());
  text.push_back('\0');

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, meshless_png_error, meshless_png_warning);
  if (!png) {
    err = "libpng cannot create a write structure";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    err = "libpng cannot create an info structure";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    err = state.message[0] ? state.message : "libpng error";
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!title.empty()) {
    png_text t;
    std::memset(&t, 0, sizeof(t));
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = key.data();
    t.text = text.data();
    t.text_length = title.size();
    png_set_text(png, info, &t, 1);
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

/// writes `img` to `path` as PNG through a temporary file in the same
/// directory that is renamed at the end; throws `std::runtime_error` naming
/// `path` on failure, leaving neither `path` (if it did not exist) nor the
/// temporary file behind.
inline void write_png(const std::string& path, const Rgb_image& img, const std::string& title = std::string()) {
  if (path.empty()) throw std::runtime_error("cannot write a PNG file: the path is empty");
  std::random_device rd;
  const std::string tmp = path + ".tmp-" + std::to_string(rd()) + std::to_string(rd() & 0xffff);
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp)
    throw std::runtime_error("cannot write the PNG file '" + path + "': " + std::strerror(errno) +
                             " (does the directory exist and is it writable?)");
  std::string err;
  bool ok = write_png_stream(fp, img, title, err);
  if (ok && std::fflush(fp) != 0) {
    ok = false;
    err = std::strerror(errno);
  }
  if (std::fclose(fp) != 0 && ok) {
    ok = false;
    err = std::strerror(errno);
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
#ifdef _WIN32
    // Windows does not rename onto an existing file
    std::remove(path.c_str());
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
#endif
    {
      ok = false;
      err = std::string("cannot rename the temporary file onto it: ") + std::strerror(errno);
    }
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write the PNG file '" + path + "': " + err);
  }
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PNG_WRITER_H
