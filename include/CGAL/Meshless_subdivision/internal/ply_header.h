// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The header of a PLY file for the PLY reader of point_file_readers.h: read
// and checked line by line, its element counts held against the size of the
// file, and the coordinates of its vertices checked, before any data is read.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_HEADER_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_HEADER_H

#include <CGAL/Meshless_subdivision/internal/file_names.h>
#include <CGAL/Meshless_subdivision/internal/point_file_parsing.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <ios>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// returns the size in bytes of the PLY scalar type `type` (char ... double,
/// int8 ... float64), or 0 if PLY defines no such type.
inline std::size_t ply_type_size(const std::string& type) {
  static const std::pair<const char*, std::size_t> types[] = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},  {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},   {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, size] : types)
    if (type == name) return size;
  return 0;
}

/// An element of a PLY header: its name, its count, and, for each property,
/// the smallest number of bytes it takes in the data (its size in a binary
/// file, the size of its count for a list; 2 in an ASCII file: a digit and a
/// separator).
struct Ply_property {
  std::string line;            // as in the header
  bool list = false;
  std::size_t size = 0;        // of the value, or of a list's items
  std::size_t count_size = 0;  // of a list's count
};
struct Ply_element {
  std::string name;
  unsigned long long count = 0;
  std::size_t line = 0;
  std::size_t smallest_entry = 0;
  std::size_t properties = 0;
  std::vector<Ply_property> property_list;
};

/// What `read_points` needs of a PLY header.
struct Ply_header {
  std::string format;
  bool has_vertex = false;
  unsigned long long vertex_count = 0;
  std::vector<std::pair<std::string, std::string>> vertex_properties;  // (type, name); lists as "list"
  std::vector<Ply_element> elements;
  std::uintmax_t header_bytes = 0;
  std::size_t header_lines = 0;
};

/// reads and checks the header of the PLY file `input`, leaving the stream after it.
inline Ply_header read_ply_header(Input_file& input) {
  const std::string& path = input.path();
  std::istream& in = input.stream();
  Ply_header h;
  std::string line;
  std::vector<std::string> t;
  std::size_t line_number = 0;
  bool in_vertex = false, ended = false;
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument("line " + std::to_string(line_number) + " of the PLY header of " + file_name(path) +
                                ": " + what + "; the file is not a valid PLY file");
  };
  auto known_type = [&](const std::string& type, const std::string& property) {
    const std::size_t size = ply_type_size(type);
    if (size == 0)
      bad("the property '" + printable(property) + "' has the type '" + printable(type) +
          "', which PLY does not define (the types are char, uchar, short, ushort, int, uint, float, double, or "
          "int8 ... float64); write the file with one of them");
    return size;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      if (line != "ply")
        throw std::invalid_argument(file_name(path) +
                                    " is not a PLY file: its first line is not 'ply'; give the file the "
                                    "extension of its format (.xyz for columns of numbers)");
      if (in.eof()) break;
      continue;
    }
    if (in.eof() && line != "end_header") break;  // an unfinished last line: the header is cut
    std::istringstream is(line);
    t.clear();
    for (std::string w; is >> w;) t.push_back(w);
    if (t.empty()) continue;
    if (t[0] == "end_header") {
      ended = true;
      h.header_lines = line_number;
      break;
    }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2 || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        bad("unknown format '" + printable(line) + "' (expected ascii, binary_little_endian or binary_big_endian)");
      h.format = t[1];
    } else if (t[0] == "element") {
      if (t.size() < 3) bad("an element line needs a name and a count");
      if (!is_count(t[2])) bad("the count '" + printable(t[2]) + "' of the element '" + printable(t[1]) +
                               "' is not a whole number");
      errno = 0;
      Ply_element e;
      e.name = t[1];
      e.line = line_number;
      e.count = std::strtoull(t[2].c_str(), nullptr, 10);
      if (errno == ERANGE) bad("the count of the element '" + printable(t[1]) + "' is too large");
      in_vertex = (t[1] == "vertex" || t[1] == "vertices");
      if (in_vertex) {
        if (h.has_vertex) bad("a second vertex element");
        h.vertex_count = e.count;
        h.has_vertex = true;
      }
      h.elements.push_back(e);
    } else if (t[0] == "property") {
      if (t.size() < 3 || (t[1] == "list" && t.size() < 5)) bad("an incomplete property line");
      if (h.elements.empty()) bad("a property before any element");
      std::size_t size = 0;
      Ply_property property;
      property.line = line;
      if (t[1] == "list") {
        size = known_type(t[2], t[4]);
        property.list = true;
        property.count_size = size;
        property.size = known_type(t[3], t[4]);
      } else {
        size = known_type(t[1], t[2]);
        property.size = size;
      }
      Ply_element& e = h.elements.back();
      e.property_list.push_back(property);
      e.smallest_entry += size;
      ++e.properties;
      if (in_vertex) h.vertex_properties.emplace_back(t[1] == "list" ? "list" : t[1], t.back());
    } else {
      bad("unexpected '" + printable(t[0]) + "'");
    }
  }
  if (!ended)
    throw std::invalid_argument(file_name(path) +
                                " is a truncated PLY file: its header has no end_header line; write the file "
                                "again completely");
  if (h.format.empty()) throw std::invalid_argument("the PLY header of " + file_name(path) + " has no format line");
  if (!h.has_vertex)
    throw std::invalid_argument("the PLY file " + file_name(path) + " has no vertex element: it contains no points");
  const std::streamoff end = in.tellg();
  h.header_bytes = end > 0 ? static_cast<std::uintmax_t>(end) : 0;
  if (h.format == "ascii")
    for (Ply_element& e : h.elements) e.smallest_entry = 2 * e.properties;
  return h;
}

/// refuses a PLY header whose elements cannot fit in the `size` bytes of the
/// file (`size` unknown: the largest value), before any data is read.
inline void check_ply_counts(const std::string& path, const Ply_header& h, std::uintmax_t size) {
  if (size == std::numeric_limits<std::uintmax_t>::max()) return;
  const std::uintmax_t data = size > h.header_bytes ? size - h.header_bytes : 0;
  std::uintmax_t left = data;
  for (const Ply_element& e : h.elements) {
    const bool vertex = e.name == "vertex" || e.name == "vertices";
    const std::string what = vertex ? std::string(" vertices") : " entries of the element '" + printable(e.name) + "'";
    std::ostringstream os;
    if (e.smallest_entry == 0) {
      // an element without properties takes no bytes, but reading it takes a step per entry
      if (e.count > data) {
        os << "line " << e.line << " of the PLY header of " << file_name(path) << " announces " << e.count << what
           << " without properties, more than the " << data
           << " bytes of data of the file; remove that element, or give it its true count";
        throw std::invalid_argument(os.str());
      }
      continue;
    }
    if (e.count > left / e.smallest_entry) {
      os << file_name(path) << " is a truncated PLY file, or its header is wrong: line " << e.line
         << " of its header announces " << e.count << what << " of at least " << e.smallest_entry
         << " bytes each, but the " << data << " bytes of data after the header hold at most "
         << left / e.smallest_entry << "; write the file again completely";
      throw std::invalid_argument(os.str());
    }
    left -= e.count * e.smallest_entry;
  }
}

/// checks that the vertices of a PLY header have the coordinates of points of R^m.
template <int m>
void check_ply_coordinates(const std::string& path, const Ply_header& h) {
  for (int i = 0; i < m; ++i) {
    const std::string name = (m == 3) ? std::string(1, "xyz"[i]) : "x" + std::to_string(i);
    auto it = std::find_if(h.vertex_properties.begin(), h.vertex_properties.end(),
                           [&](const std::pair<std::string, std::string>& p) { return p.second == name; });
    if (it == h.vertex_properties.end()) {
      std::string hint;
      const bool has_x = std::any_of(h.vertex_properties.begin(), h.vertex_properties.end(),
                                     [](const std::pair<std::string, std::string>& p) { return p.second == "x"; });
      const bool has_x0 = std::any_of(h.vertex_properties.begin(), h.vertex_properties.end(),
                                      [](const std::pair<std::string, std::string>& p) { return p.second == "x0"; });
      if (m != 3 && has_x) hint = "; it holds 3D points (x, y, z): read it as points of dimension 3";
      if (m == 3 && has_x0) hint = "; it holds points x0, x1, ... of another dimension: read it with that dimension m";
      throw std::invalid_argument("the PLY file " + file_name(path) + " has no vertex property '" + name +
                                  "': points of R^" + std::to_string(m) + " need the properties " +
                                  (m == 3 ? std::string("x, y, z") : "x0 .. x" + std::to_string(m - 1)) + hint);
    }
    const std::string& type = it->first;
    if (type != "float" && type != "float32" && type != "double" && type != "float64")
      throw std::invalid_argument("the vertex property '" + name + "' of the PLY file " + file_name(path) +
                                  " has the type " + type + "; coordinates must be float or double");
  }
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PLY_HEADER_H
