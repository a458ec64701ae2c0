// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The readers behind `read_points()` (IO.h): columns, PLY (through CGAL's
// reader) and OFF (through CGAL's reader), each refusing bad input with a
// message that names the file, the line and the token.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>

#include <CGAL/IO/read_off_points.h>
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

/// returns a token as it may be shown in a message: at most 40 characters,
/// unprintable bytes as \xNN.
inline std::string printable(const std::string& token) {
  std::string out;
  const std::size_t n = std::min<std::size_t>(token.size(), 40);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(c));
      out += buf;
    }
  }
  if (token.size() > n) out += "...";
  return out;
}

/// The result of reading one number.
enum class Number_status { ok, not_a_number, nan, infinite };

/// parses the whole of `token` as a double, independently of the locale.
inline Number_status parse_double(const std::string& token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  if (first == last || *first == '+') return Number_status::not_a_number;
  auto r = std::from_chars(first, last, value, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range && r.ptr == last) {
    value = std::strtod(std::string(first, last).c_str(), nullptr);  // overflow to inf, underflow to 0
  } else if (r.ec != std::errc() || r.ptr != last) {
    return Number_status::not_a_number;
  }
  if (std::isnan(value)) return Number_status::nan;
  if (std::isinf(value)) return Number_status::infinite;
  return Number_status::ok;
}

/// splits `line` into tokens separated by whitespace, ',' or ';'.
inline void split_columns(const std::string& line, std::vector<std::string>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  auto separator = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f' || c == ',' || c == ';';
  };
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !separator(line[i])) ++i;
    if (i > b) tokens.emplace_back(line, b, i - b);
  }
}

/// returns true if `line` is blank or a comment ('#' as its first non-blank character).
inline bool is_blank_or_comment(const std::string& line) {
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') continue;
    return c == '#';
  }
  return true;
}

/// returns true if `token` is a whole non-negative number (a point count).
inline bool is_count(const std::string& token) {
  return !token.empty() && std::all_of(token.begin(), token.end(),
                                       [](char c) { return c >= '0' && c <= '9'; });
}

/// throws `std::invalid_argument` for a coordinate that is not a finite number.
inline void refuse_coordinate(Number_status s, const std::string& path, std::size_t line, std::size_t point,
                              int coordinate, const std::string& token, int m) {
  std::ostringstream os;
  os << "line " << line << " of " << file_name(path);
  if (s == Number_status::not_a_number) {
    os << ": '" << printable(token) << "' is not a number (coordinate " << coordinate << " of point " << point
       << "); each line must start with " << m
       << " numbers separated by spaces, and comment lines must start with '#'";
  } else {
    os << ": coordinate " << coordinate << " of point " << point << " is "
       << (s == Number_status::nan ? "NaN" : "infinite") << " ('" << printable(token)
       << "'); every coordinate must be a finite number: fix or remove that point";
  }
  throw std::invalid_argument(os.str());
}

/// Opens `path` for reading, or throws `std::invalid_argument` saying why it cannot.
inline void open_input(const std::string& path, std::ifstream& in) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st))
    throw std::invalid_argument("cannot open " + file_name(path) + ": there is no such file; check the path");
  if (fs::is_directory(st))
    throw std::invalid_argument("cannot open " + file_name(path) + ": it is a directory, not a point file");
  errno = 0;
  in.open(path, std::ios::binary);
  if (!in) {
    const int e = errno;
    throw std::invalid_argument("cannot open " + file_name(path) + ": " +
                                (e ? std::strerror(e) : "the file cannot be read") +
                                "; check its permissions");
  }
  if (in.peek() == std::char_traits<char>::eof())
    throw std::invalid_argument(file_name(path) + " is empty: it contains no points");
  in.clear();
}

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

/// reads a column file (see the top of this file).
template <int m>
Point_vector<m> read_columns(const std::string& path) {
  std::ifstream in;
  open_input(path, in);
  Point_vector<m> points;
  std::string line;
  std::vector<std::string> tokens;
  std::size_t line_number = 0;
  bool first_data_line = true;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank_or_comment(line)) continue;
    split_columns(line, tokens);
    if (first_data_line && m > 1 && tokens.size() == 1 && is_count(tokens[0])) {
      first_data_line = false;  // a point count, as in CGAL's XYZ files
      continue;
    }
    first_data_line = false;
    Vector<m> p;
    const std::size_t k = std::min<std::size_t>(tokens.size(), static_cast<std::size_t>(m));
    for (std::size_t i = 0; i < k; ++i) {
      double x = 0.;
      const Number_status s = parse_double(tokens[i], x);
      if (s != Number_status::ok)
        refuse_coordinate(s, path, line_number, points.size(), static_cast<int>(i), tokens[i], m);
      p[static_cast<int>(i)] = x;
    }
    if (tokens.size() < static_cast<std::size_t>(m)) {
      std::ostringstream os;
      os << "line " << line_number << " of " << file_name(path) << " has " << tokens.size()
         << (tokens.size() == 1 ? " number" : " numbers") << ", but a point of R^" << m << " needs " << m
         << "; fix that line, or, if the file holds points of another dimension, say so (its dimension m)";
      throw std::invalid_argument(os.str());
    }
    points.push_back(p);
  }
  if (in.bad()) throw std::runtime_error("reading " + file_name(path) + " failed: " + std::strerror(errno));
  return points;
}

/// What `read_points` needs of a PLY header.
struct Ply_header {
  std::string format;
  bool has_vertex = false;
  unsigned long long vertex_count = 0;
  std::vector<std::pair<std::string, std::string>> vertex_properties;  // (type, name); lists as "list"
};

/// reads and checks the header of the PLY file `path`.
inline Ply_header read_ply_header(const std::string& path) {
  std::ifstream in;
  open_input(path, in);
  Ply_header h;
  std::string line;
  std::vector<std::string> t;
  std::size_t line_number = 0;
  bool in_vertex = false, ended = false;
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument("line " + std::to_string(line_number) + " of the PLY header of " + file_name(path) +
                                ": " + what + "; the file is not a valid PLY file");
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
      break;
    }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2 || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        bad("unknown format '" + printable(line) + "' (expected ascii, binary_little_endian or binary_big_endian)");
      h.format = t[1];
    } else if (t[0] == "element") {
      if (t.size() < 3) bad("an element line needs a name and a count");
      in_vertex = (t[1] == "vertex" || t[1] == "vertices");
      if (in_vertex) {
        if (h.has_vertex) bad("a second vertex element");
        if (!is_count(t[2])) bad("the vertex count '" + printable(t[2]) + "' is not a whole number");
        errno = 0;
        h.vertex_count = std::strtoull(t[2].c_str(), nullptr, 10);
        if (errno == ERANGE) bad("the vertex count is too large");
        h.has_vertex = true;
      }
    } else if (t[0] == "property") {
      if (t.size() < 3 || (t[1] == "list" && t.size() < 5)) bad("an incomplete property line");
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
  return h;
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

/// reads a PLY file (see the top of this file).
template <int m>
Point_vector<m> read_ply(const std::string& path) {
  const Ply_header h = read_ply_header(path);
  check_ply_coordinates<m>(path, h);
  std::ifstream in;
  open_input(path, in);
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
  return points;
}

/// reads an OFF file (m = 3) by CGAL's reader, after checking the file line by
/// line with the rules of that reader, so that a bad file is named precisely.
inline Point_vector<3> read_off(const std::string& path) {
  std::ifstream in;
  open_input(path, in);
  std::string line, signature;
  std::vector<std::string> t;
  std::size_t line_number = 0, significant = 0;
  unsigned long long count = 0, seen = 0;
  while (seen < count || significant < 2) {
    if (!std::getline(in, line)) break;
    ++line_number;
    if (line.empty() || line[0] == '#') continue;  // CGAL's rule
    ++significant;
    split_columns(line, t);
    if (significant == 1) {
      signature = t.empty() ? std::string() : t[0];
      if (signature != "OFF" && signature != "NOFF")
        throw std::invalid_argument("line " + std::to_string(line_number) + " of " + file_name(path) +
                                    ": expected the signature OFF or NOFF, found '" + printable(line) +
                                    "'; the file is not an OFF file of points");
      if (t.size() > 1)
        throw std::invalid_argument("line " + std::to_string(line_number) + " of " + file_name(path) +
                                    ": CGAL's OFF reader needs the counts on the line after the signature; "
                                    "put them on a line of their own");
    } else if (significant == 2) {
      if (t.size() < 3 || !is_count(t[0]) || !is_count(t[1]) || !is_count(t[2]))
        throw std::invalid_argument("line " + std::to_string(line_number) + " of " + file_name(path) +
                                    ": expected the three counts 'vertices faces edges' of an OFF header, found '" +
                                    printable(line) + "'");
      count = std::strtoull(t[0].c_str(), nullptr, 10);
    } else {
      if (t.empty()) continue;  // CGAL skips such lines
      const std::size_t need = signature == "NOFF" ? 6 : 3;
      for (std::size_t i = 0; i < std::min(need, t.size()); ++i) {
        double x;
        const Number_status s = parse_double(t[i], x);
        if (s != Number_status::ok)
          refuse_coordinate(s, path, line_number, static_cast<std::size_t>(seen), static_cast<int>(i), t[i], 3);
      }
      if (t.size() < need)
        throw std::invalid_argument("line " + std::to_string(line_number) + " of " + file_name(path) + " has " +
                                    std::to_string(t.size()) + " numbers; a vertex of a" +
                                    (need == 6 ? " NOFF file needs 6 (position and normal)" : "n OFF file needs 3"));
      ++seen;
    }
  }
  if (significant < 2)
    throw std::invalid_argument(file_name(path) + " is a truncated OFF file: its header is incomplete");
  if (seen < count)
    throw std::invalid_argument(file_name(path) + " is a truncated OFF file: its header announces " +
                                std::to_string(count) + " vertices, but it holds only " + std::to_string(seen) +
                                "; write the file again completely");
  in.close();
  open_input(path, in);
  typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;
  std::vector<Point_3> p3;
  bool ok;
  std::string messages;
  {
    Cerr_capture cgal_messages;
    ok = CGAL::IO::read_OFF(in, std::back_inserter(p3));
    messages = cgal_messages.text();
  }
  if (!ok || p3.size() != count)
    throw std::invalid_argument("CGAL's OFF reader could not read " + file_name(path) + messages +
                                "; convert the file to .ply or .xyz");
  Point_vector<3> points;
  points.reserve(p3.size());
  for (const Point_3& p : p3) points.push_back(Vector<3>(p.x(), p.y(), p.z()));
  return points;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
