// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The readers behind `read_points()` (IO.h): columns, PLY (through CGAL's
// reader) and OFF (with the rules of CGAL's reader), each refusing bad input
// with a message that names the file, the line and the token.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>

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

/// returns the first word (between blanks) of `line` that holds a comma
/// between two digits, when the line also has blanks between its words and
/// no decimal point: "0,5 1,25 3,0" is three numbers with decimal commas, not
/// six columns (while "1,2,3" and "0.5, 1.5, 2" are columns separated by commas).
inline std::optional<std::string> decimal_comma(const std::string& line) {
  if (line.find('.') != std::string::npos) return std::nullopt;
  std::istringstream words(line);
  std::vector<std::string> w;
  for (std::string x; words >> x;) w.push_back(x);
  if (w.size() < 2) return std::nullopt;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  for (const std::string& x : w)
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
      if (x[i] == ',' && digit(x[i - 1]) && digit(x[i + 1])) return x;
  return std::nullopt;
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

/// An input file, opened once.  A regular file is read in place and rewound
/// between passes; anything else that can be read (a named pipe, a
/// /dev/fd/N of a pipe) is read as a stream: directly by a reader that makes
/// one pass, or once into memory for a reader that makes two.  Numbers are
/// read in the classic locale, whatever the global one.
class Input_file {
 public:
  /// opens `path`, or throws `std::invalid_argument` saying why it cannot;
  /// `passes` is the number of passes the reader makes over the file (1 or 2).
  Input_file(const std::string& path, int passes) : path_(path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st))
      throw std::invalid_argument("cannot open " + file_name(path) + ": there is no such file; check the path");
    if (fs::is_directory(st))
      throw std::invalid_argument("cannot open " + file_name(path) + ": it is a directory, not a point file");
    if (fs::is_character_file(st) || fs::is_block_file(st))
      throw std::invalid_argument("cannot read " + file_name(path) +
                                  ": it is a device, not a point file; give a regular file or a named pipe");
    regular_ = fs::is_regular_file(st);
    errno = 0;
    file_.imbue(std::locale::classic());
    file_.open(path, std::ios::binary);
    if (!file_) {
      const int e = errno;
      throw std::invalid_argument("cannot open " + file_name(path) + ": " +
                                  (e ? std::strerror(e) : "the file cannot be read") + "; check its permissions");
    }
    memory_.imbue(std::locale::classic());
    if (regular_) {
      size_ = fs::file_size(path, ec);
      if (ec) size_ = std::numeric_limits<std::uintmax_t>::max();
    } else if (passes > 1) {
      std::string text{std::istreambuf_iterator<char>(file_), std::istreambuf_iterator<char>()};
      if (file_.bad()) throw std::runtime_error("reading " + file_name(path) + " failed: " + std::strerror(errno));
      size_ = text.size();
      memory_.str(std::move(text));
      in_memory_ = true;
      file_.close();
    }
    if (stream().peek() == std::char_traits<char>::eof())
      throw std::invalid_argument(file_name(path) + " is empty: it contains no points");
    stream().clear();
  }
  Input_file(const Input_file&) = delete;
  Input_file& operator=(const Input_file&) = delete;

  std::istream& stream() { return in_memory_ ? static_cast<std::istream&>(memory_) : file_; }
  /// goes back to the start of the file for another pass (only for `passes` > 1).
  void rewind() {
    stream().clear();
    stream().seekg(0);
  }
  /// the size of the file in bytes (the largest value when it is not known yet: a stream read in one pass)
  std::uintmax_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream file_;
  std::istringstream memory_;
  bool regular_ = false, in_memory_ = false;
  std::uintmax_t size_ = std::numeric_limits<std::uintmax_t>::max();
};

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
  Input_file input(path, 1);
  std::istream& in = input.stream();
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
    if (const std::optional<std::string> word = decimal_comma(line)) {
      std::ostringstream os;
      os << "line " << line_number << " of " << file_name(path) << ": '" << printable(*word)
         << "' looks like a number written with a decimal comma, which would be read as two numbers; write "
            "numbers with a decimal point (0.5), and separate the columns by spaces, or by commas alone";
      throw std::invalid_argument(os.str());
    }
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

/// reads the vertices of an OFF file (m = 3) line by line, in one pass, with
/// the rules of CGAL's reader of OFF points (`CGAL::IO::read_OFF`: the
/// signature OFF or NOFF on a line of its own, the counts on the next, a
/// vertex a line, its first 3 numbers, or 6 for NOFF), except that a comment
/// starts with '#' after any blanks, as for CGAL's reader of OFF meshes, and
/// that the numbers are read independently of the locale; a bad file is
/// named precisely.
inline Point_vector<3> read_off(const std::string& path) {
  Input_file input(path, 1);
  Point_vector<3> points;
  std::istream& in = input.stream();
  std::string line, signature;
  std::vector<std::string> t;
  std::size_t line_number = 0, significant = 0;
  unsigned long long count = 0, seen = 0;
  while (seen < count || significant < 2) {
    if (!std::getline(in, line)) break;
    ++line_number;
    if (is_blank_or_comment(line)) continue;  // a comment: '#' after any blanks
    ++significant;
    if (significant > 2 && line.find('#') != std::string::npos) line.erase(line.find('#'));  // a trailing comment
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
      Vector<3> p;
      for (std::size_t i = 0; i < std::min(need, t.size()); ++i) {
        double x;
        const Number_status s = parse_double(t[i], x);
        if (s != Number_status::ok)
          refuse_coordinate(s, path, line_number, static_cast<std::size_t>(seen), static_cast<int>(i), t[i], 3);
        if (i < 3) p[static_cast<int>(i)] = x;
      }
      if (t.size() < need)
        throw std::invalid_argument("line " + std::to_string(line_number) + " of " + file_name(path) + " has " +
                                    std::to_string(t.size()) + " numbers; a vertex of a" +
                                    (need == 6 ? " NOFF file needs 6 (position and normal)" : "n OFF file needs 3"));
      points.push_back(p);
      ++seen;
    }
  }
  if (in.bad()) throw std::runtime_error("reading " + file_name(path) + " failed: " + std::strerror(errno));
  if (significant < 2)
    throw std::invalid_argument(file_name(path) + " is a truncated OFF file: its header is incomplete");
  if (seen < count)
    throw std::invalid_argument(file_name(path) + " is a truncated OFF file: its header announces " +
                                std::to_string(count) + " vertices, but it holds only " + std::to_string(seen) +
                                "; write the file again completely");
  return points;
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
