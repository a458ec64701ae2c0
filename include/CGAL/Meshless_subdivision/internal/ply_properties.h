// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The per-point properties of a PLY file besides the coordinates and the
// normals (colours, intensities, any scalar vertex property): read from the
// vertex element that point_file_readers.h isolates, and written back after
// the coordinates (and normals) by point_file_writers.h, each in its own type.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_PROPERTIES_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_PROPERTIES_H

#include <CGAL/Meshless_subdivision/Point_properties.h>
#include <CGAL/Meshless_subdivision/internal/point_file_readers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

namespace internal {

/// A PLY scalar type, read once from its name (char ... double, int8 ...
/// float64): its size, and what storing a double in it does.
struct Ply_scalar {
  std::size_t size = 0;
  bool floating = false, is_signed = false;
  double lo = 0., hi = 0.;  // (the integer types' range)
  explicit Ply_scalar(const std::string& type) : size(ply_type_size(type)) {
    floating = type == "float" || type == "float32" || type == "double" || type == "float64";
    is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
                type == "int32";
    const double span = std::ldexp(1., int(8 * size));
    lo = is_signed ? -span / 2. : 0.;
    hi = is_signed ? span / 2. - 1. : span - 1.;
  }
  /// returns `x` as the type stores it: rounded to the nearest integer and
  /// clamped to the range for the integer types, to single precision for float.
  double stored(double x) const {
    if (floating) return size == 4 ? double(float(x)) : x;
    return std::min(hi, std::max(lo, std::nearbyint(x)));
  }
  /// appends `x` to `out` in this type, little-endian
  void append_binary(std::string& out, double x) const {
    const double v = stored(x);
    char bytes[8];
    if (floating && size == 4) {
      const float f = float(v);
      std::memcpy(bytes, &f, 4);
    } else if (floating) {
      std::memcpy(bytes, &v, 8);
    } else {
      const std::uint64_t u = std::uint64_t(std::int64_t(v));
      for (std::size_t b = 0; b < size; ++b) bytes[b] = char((u >> (8 * b)) & 0xFF);
    }
    out.append(bytes, size);
  }
  /// the value of the `size` bytes at `p`
  double binary_value(const char* p, bool big_endian) const {
    unsigned char b[8];
    for (std::size_t k = 0; k < size; ++k) b[k] = static_cast<unsigned char>(p[big_endian ? size - 1 - k : k]);
    if (floating && size == 4) {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    if (floating) {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    std::uint64_t u = 0;
    for (std::size_t k = 0; k < size; ++k) u |= std::uint64_t(b[k]) << (8 * k);
    if (is_signed && (u >> (8 * size - 1)) & 1) return double(std::int64_t(u) - (std::int64_t(1) << (8 * size)));
    return double(u);
  }
};

/// returns `x` as the PLY type `type` would store it (see `Ply_scalar::stored()`).
inline double ply_stored_value(double x, const std::string& type) { return Ply_scalar(type).stored(x); }

/// reads the scalar vertex properties of the PLY file `path` other than the
/// coordinates (x, y, z for m = 3, x0 .. x{m-1} otherwise) and the normals
/// (nx, ny, nz; nx0 .. nx{m-1}); see `read_point_properties()` in IO.h.
template <int m>
Point_properties read_ply_properties(const std::string& path) {
  Point_properties r;
  Input_file input(path, 1);
  const Ply_header h = read_ply_header(input);
  const Ply_element* vertex = nullptr;
  for (const Ply_element& e : h.elements)
    if (e.name == "vertex" || e.name == "vertices") vertex = &e;
  if (vertex == nullptr) return r;
  std::vector<std::string> skipped;
  for (int i = 0; i < m; ++i) {
    skipped.push_back(m == 3 ? std::string(1, "xyz"[i]) : "x" + std::to_string(i));
    skipped.push_back(m == 3 ? "n" + std::string(1, "xyz"[i]) : "nx" + std::to_string(i));
  }
  // per property: its type and name, whether it is carried
  struct Column {
    std::string name;
    Ply_scalar scalar{""};
    bool list = false, carried = false;
    std::size_t size = 0, count_size = 0;
  };
  std::vector<Column> columns;
  for (const Ply_property& p : vertex->property_list) {
    std::istringstream words(p.line);
    std::string property, type, count_type, item_type, name;
    words >> property >> type;
    Column c;
    c.list = p.list;
    c.size = p.size;
    c.count_size = p.count_size;
    if (p.list) {
      words >> count_type >> item_type >> name;
      r.not_read.push_back(name);
    } else {
      words >> name;
      c.scalar = Ply_scalar(type);
      c.carried = std::find(skipped.begin(), skipped.end(), name) == skipped.end();
      if (c.carried) {
        r.names.push_back(name);
        r.types.push_back(type);
      }
    }
    c.name = name;
    columns.push_back(c);
  }
  if (r.names.empty()) return r;
  const std::string file = ply_vertex_element(input, h);
  const std::size_t start = file.find("end_header\n") + 11;
  const std::size_t n = static_cast<std::size_t>(vertex->count), k = r.names.size();
  r.values.reserve(n * k);
  if (h.format == "ascii") {
    std::istringstream in(file.substr(start));
    std::string word;
    for (std::size_t v = 0; v < n; ++v)
      for (const Column& c : columns) {
        in >> word;
        double x = 0.;
        if (parse_double(word, x) != Number_status::ok && c.carried)
          throw std::invalid_argument(file_name(path) + ": the property '" + c.name + "' of vertex " +
                                      std::to_string(v) + " is '" + printable(word) +
                                      "', not a number; correct the file");
        if (c.list)
          for (std::size_t items = std::size_t(x), i = 0; i < items; ++i) in >> word;
        else if (c.carried)
          r.values.push_back(x);
      }
  } else {
    const bool big_endian = h.format == "binary_big_endian";
    const char* p = file.data() + start;
    const char* end = file.data() + file.size();
    for (std::size_t v = 0; v < n; ++v)
      for (const Column& c : columns) {
        if (c.list) {
          std::uint64_t items = 0;
          for (std::size_t b = 0; b < c.count_size && p + b < end; ++b)
            items |= std::uint64_t(static_cast<unsigned char>(p[big_endian ? c.count_size - 1 - b : b])) << (8 * b);
          p += c.count_size + items * c.size;
        } else {
          if (c.carried) r.values.push_back(p + c.size <= end ? c.scalar.binary_value(p, big_endian) : 0.);
          p += c.size;
        }
      }
  }
  return r;
}

}  // namespace internal

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_PROPERTIES_H
