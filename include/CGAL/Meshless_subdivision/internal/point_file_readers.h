// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The readers behind `read_points()` (IO.h): columns, PLY (through CGAL's
// reader) and OFF (with the rules of CGAL's reader), each refusing bad input
// with a message that names the file, the line and the token.  The columns,
// OFF and what the readers share are in point_file_parsing.h; PLY is here.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>
#include <CGAL/Meshless_subdivision/internal/point_file_parsing.h>

#include <CGAL/IO/read_ply_points.h>
#include <CGAL/Simple_cartesian.h>
#include <boost/property_map/property_map.hpp>

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <locale>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// Sends what CGAL's readers print on std::cerr to a string for as long as it lives.
class Cerr_capture {
 public:
  Cerr_capture() : old_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~Cerr_capture() { std::cerr.rdbuf(old_); }
  Cerr_capture(const Cerr_capture&) = delete;
  Cerr_capture& operator=(const Cerr_capture&) = delete;
  /// returns what was printed, as " (CGAL: ...)", or "" if nothing was.
  std::string text() const {
    std::string s = buffer_.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
      if (c == '\n') c = ';';
    return s.empty() ? std::string() : " (CGAL: " + s + ")";
  }

 private:
  std::ostringstream buffer_;
  std::streambuf* old_;
};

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

/// A writable property map that stores a double as coordinate `i` of a `Vector<m>`.
template <int m>
struct Coordinate_map {
  typedef Vector<m> key_type;
  typedef double value_type;
  typedef double reference;
  typedef boost::writable_property_map_tag category;
  int i;
  friend void put(const Coordinate_map& map, key_type& k, double v) { k[map.i] = v; }
};

template <int m, std::size_t... I>
bool read_ply_coordinates(std::istream& is, Point_vector<m>& points, const std::vector<std::string>& names,
                          std::index_sequence<I...>) {
  return CGAL::IO::read_PLY_with_properties<Vector<m>>(
      is, std::back_inserter(points),
      std::make_pair(Coordinate_map<m>{static_cast<int>(I)}, CGAL::IO::PLY_property<double>(names[I].c_str()))...);
}

/// returns a PLY file of the vertex element of `input` alone (its header
/// line, its properties and its data), read from the stream after the header
/// `h`: the elements before it are skipped, those after it are not read.
/// Every list count met is checked against the bytes left in the file before
/// it is used (CGAL's reader sizes a list's buffer by the count it reads: a
/// count of 2^31 took a minute and 7 GB), and a file that ends early is
/// refused as truncated.
inline std::string ply_vertex_element(Input_file& input, const Ply_header& h) {
  const std::string& path = input.path();
  std::istream& in = input.stream();
  const bool ascii = h.format == "ascii";
  const bool big_endian = h.format == "binary_big_endian";
  const std::uintmax_t size = input.size();
  std::uintmax_t position = h.header_bytes;  // bytes read so far (binary)
  auto truncated = [&](const Ply_element& e, unsigned long long entry) {
    std::ostringstream os;
    os << file_name(path) << " is a truncated PLY file: its data ends in entry " << entry << " of the "
       << e.count << " of the element '" << printable(e.name) << "' (line " << e.line
       << " of its header); write the file again completely";
    throw std::invalid_argument(os.str());
  };
  auto huge_list = [&](const Ply_element& e, unsigned long long entry, unsigned long long count) {
    std::ostringstream os;
    os << file_name(path) << ": entry " << entry << " of the element '" << printable(e.name)
       << "' holds a list of " << count << " items, more than the rest of the file can hold; the file is "
       << "damaged: write it again completely";
    throw std::invalid_argument(os.str());
  };
  // binary: reads `n` bytes, appending them to `out` when given
  std::vector<char> buffer;
  auto read_bytes = [&](std::size_t n, std::string* out) {
    buffer.resize(n);
    in.read(buffer.data(), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) return false;
    position += n;
    if (out) out->append(buffer.data(), n);
    return true;
  };
  auto read_count = [&](std::size_t n, std::string* out, unsigned long long& count) {
    if (!read_bytes(n, out)) return false;
    unsigned long long c = 0;
    for (std::size_t b = 0; b < n; ++b)
      c |= static_cast<unsigned long long>(static_cast<unsigned char>(buffer[big_endian ? n - 1 - b : b]))
           << (8 * b);
    const bool negative = (c >> (8 * n - 1)) & 1;  // a signed count below 0 is no count
    count = negative && n < 8 ? std::numeric_limits<unsigned long long>::max() : c;
    return true;
  };
  // one entry of `e`, appended to `out` when given
  std::string word;
  auto entry = [&](const Ply_element& e, unsigned long long k, std::string* out) {
    for (const Ply_property& p : e.property_list) {
      if (ascii) {
        unsigned long long items = 0;
        if (!(in >> word)) truncated(e, k);
        if (out) *out += word + ' ';
        if (p.list) {
          if (!is_count(word)) return;  // (CGAL's reader refuses it)
          errno = 0;
          items = std::strtoull(word.c_str(), nullptr, 10);
          if (errno == ERANGE || items > size / 2) huge_list(e, k, items);
          for (unsigned long long i = 0; i < items; ++i) {
            if (!(in >> word)) truncated(e, k);
            if (out) *out += word + ' ';
          }
        }
      } else if (p.list) {
        unsigned long long items = 0;
        if (!read_count(p.count_size, out, items)) truncated(e, k);
        if (items > (size - std::min(size, position)) / p.size) huge_list(e, k, items);
        if (!read_bytes(static_cast<std::size_t>(items * p.size), out)) truncated(e, k);
      } else if (!read_bytes(p.size, out)) {
        truncated(e, k);
      }
    }
    if (ascii && out) out->back() = '\n';
  };
  std::string data;
  const Ply_element* vertex = nullptr;
  for (const Ply_element& e : h.elements) {
    const bool is_vertex = e.name == "vertex" || e.name == "vertices";
    const bool fixed = std::none_of(e.property_list.begin(), e.property_list.end(),
                                    [](const Ply_property& p) { return p.list; });
    if (!ascii && fixed) {  // in one piece
      const std::size_t bytes = static_cast<std::size_t>(e.count * e.smallest_entry);
      if (is_vertex) {
        data.resize(bytes);
        in.read(&data[0], static_cast<std::streamsize>(bytes));
        if (static_cast<std::size_t>(in.gcount()) != bytes) truncated(e, in.gcount() / e.smallest_entry);
      } else {
        in.ignore(static_cast<std::streamsize>(bytes));
        if (static_cast<std::size_t>(in.gcount()) != bytes) truncated(e, in.gcount() / e.smallest_entry);
      }
      position += bytes;
    } else {
      for (unsigned long long k = 0; k < e.count; ++k) entry(e, k, is_vertex ? &data : nullptr);
    }
    if (is_vertex) {
      vertex = &e;
      break;
    }
  }
  std::string file = "ply\nformat " + h.format + " 1.0\nelement vertex " + std::to_string(vertex->count) + "\n";
  for (const Ply_property& p : vertex->property_list) file += p.line + "\n";
  file += "end_header\n";
  return file + data;
}

/// reads a PLY file (see the top of this file).
template <int m>
Point_vector<m> read_ply(const std::string& path) {
  Input_file input(path, 2);
  const Ply_header h = read_ply_header(input);
  check_ply_counts(path, h, input.size());
  check_ply_coordinates<m>(path, h);
  // CGAL's reader reads the vertex element alone
  std::istringstream in(ply_vertex_element(input, h), std::ios::binary);
  in.imbue(std::locale::classic());
  Point_vector<m> points;
  bool ok;
  Cerr_capture cgal_messages;
  if constexpr (m == 3) {
    typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;
    std::vector<Point_3> p3;
    ok = CGAL::IO::read_PLY(in, std::back_inserter(p3));
    points.reserve(p3.size());
    for (const Point_3& p : p3) points.push_back(Vector<3>(p.x(), p.y(), p.z()));
  } else {
    std::vector<std::string> names;
    for (int i = 0; i < m; ++i) names.push_back("x" + std::to_string(i));
    ok = read_ply_coordinates<m>(in, points, names, std::make_index_sequence<static_cast<std::size_t>(m)>());
  }
  unsigned long long before = 0;  // the entries of the elements before the vertices
  for (const Ply_element& e : h.elements) {
    if (e.name == "vertex" || e.name == "vertices") break;
    before += e.count;
  }
  if ((!ok || points.size() != h.vertex_count) && h.format == "ascii" && points.size() < h.vertex_count) {
    // the line of the vertex that could not be read (an entry a line), and its bad token, if any
    const std::size_t bad_line = h.header_lines + before + points.size() + 1;
    input.rewind();
    std::istream& file = input.stream();
    std::string line;
    for (std::size_t l = 0; l < bad_line && std::getline(file, line); ++l) {
    }
    if (file) {
      std::vector<std::string> tokens;
      split_columns(line, tokens);
      for (std::size_t k = 0; k < tokens.size(); ++k) {
        double x;
        const Number_status st = parse_double(tokens[k], x);
        if (st != Number_status::ok)
          refuse_coordinate(st, path, bad_line, points.size(), static_cast<int>(k), tokens[k], m);
      }
    }
  }
  if (!ok || points.size() != h.vertex_count) {
    std::ostringstream os;
    os << file_name(path) << " is a truncated or malformed PLY file: its header announces " << h.vertex_count
       << " vertices, ";
    if (points.size() < h.vertex_count)
      os << "but only " << points.size() << " could be read";
    else
      os << "but reading the data failed";
    os << cgal_messages.text() << "; write the file again completely";
    throw std::invalid_argument(os.str());
  }
  // a NaN or infinite coordinate of an ASCII file: its line (one an entry)
  if (h.format == "ascii") {
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int c = 0; c < m; ++c)
        if (!std::isfinite(points[i][c])) {
          std::ostringstream os;
          os << "line " << h.header_lines + before + i + 1 << " of " << file_name(path) << ": coordinate " << c
             << " of point " << i << " is " << (std::isnan(points[i][c]) ? "NaN" : "infinite")
             << "; every coordinate must be a finite number: fix or remove that point";
          throw std::invalid_argument(os.str());
        }
  }
  return points;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
