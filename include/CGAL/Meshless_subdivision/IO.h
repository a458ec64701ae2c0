// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Point-set input and output.  Reading refuses bad input with a message that
// says what is wrong and what to change; writing goes to a temporary file in
// the target's directory that is renamed over the target, so that an output
// file is either whole or absent.
//
// Formats (chosen by the file extension, case-insensitively):
//
//   reading  .ply   any m: binary (either byte order) or ASCII, through CGAL's
//                   PLY reader; the vertex properties x, y, z (m = 3) or
//                   x0 .. x{m-1} (m != 3), float or double; other properties
//                   and elements are ignored.
//            .off   m = 3 only, through `CGAL::IO::read_OFF` (OFF and NOFF).
//            .xyz .pwn .txt .csv .pts .asc .dat and no extension: columns.
//                   Each line that is not blank and does not start with '#'
//                   holds a point: its first m numbers, separated by
//                   whitespace, ',' or ';'; later columns (normals of a
//                   .pwn, colours, ...) are ignored, and a first line holding
//                   one whole number (a point count, as CGAL's XYZ reader
//                   allows) is skipped.  .pwn is for m = 3 only.  (This
//                   reader accepts what `CGAL::IO::read_XYZ` accepts for
//                   m = 3, for any m, and names the offending line and token
//                   when it refuses a file.)
//   writing  .ply   any m: binary little-endian by default, ASCII on request;
//                   the vertex properties x, y, z (m = 3) or x0 .. x{m-1}
//                   (m != 3), as doubles, so that binary files round-trip to
//                   the bit.  The files are read back by `read_points` and by
//                   CGAL's PLY reader.
//            .xyz .txt  one point a line, coordinates separated by a space,
//                   with max_digits10 significant digits (exact round trip).
//
// Errors: `std::invalid_argument` for input that is wrong (a missing file,
// text that is not numbers, too few points, an unsupported extension, ...),
// `std::runtime_error` for input/output that fails (a directory that does not
// exist or is not writable, a full disk, ...).  Every message names the file.
// Writing uses POSIX (mkstemp, fsync, rename).

#ifndef CGAL_MESHLESS_SUBDIVISION_IO_H
#define CGAL_MESHLESS_SUBDIVISION_IO_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/point_order.h>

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

/// returns `path` in quotes, for a message.
inline std::string file_name(const std::string& path) { return "'" + path + "'"; }

/// returns the extension of `path`, lower-case, with its dot ("" if none).
inline std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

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
         << "; fix that line, or, if the file holds points of another dimension, say so (--dimension)";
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
      if (m != 3 && has_x) hint = "; it holds 3D points (x, y, z): read it with dimension 3 (--dimension 3)";
      if (m == 3 && has_x0) hint = "; it holds points x0, x1, ... of another dimension: say which (--dimension)";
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

/// A slot that holds the name of the temporary file being written, so that a
/// signal handler can remove it (see `remove_unfinished_output()`).
struct Pending_temporary {
  static constexpr std::size_t capacity = 4096;
  char name[capacity] = {};
  std::atomic<int> state{0};  // 0 free, 1 being set, 2 holds a file
};
inline Pending_temporary& pending_temporary() {
  static Pending_temporary slot;
  return slot;
}

/// returns the permission bits of a new file: those of `existing` if it is a
/// regular file, else 0666 without the process's umask.
inline mode_t output_mode(const std::string& existing) {
  struct stat st;
  if (::stat(existing.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  mode_t mask = 022;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.compare(0, 6, "Umask:") == 0) mask = static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 0666 & ~mask;
}

/// returns the directory that holds `path` ("." for a bare name).
inline std::string parent_directory(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

/// checks that a file can be created at `path`: throws `std::invalid_argument`
/// if `path` is empty or a directory, `std::runtime_error` if its directory
/// does not exist or is not writable.
inline void check_writable_location(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::invalid_argument("the output path is empty; give a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::invalid_argument("cannot write " + file_name(path) + ": it is a directory; give a file name");
  const std::string dir = parent_directory(path);
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st))
    throw std::runtime_error("cannot write " + file_name(path) + ": the directory " + file_name(dir) +
                             " does not exist; create it first or choose another output path");
  if (!fs::is_directory(st))
    throw std::runtime_error("cannot write " + file_name(path) + ": " + file_name(dir) + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("cannot write " + file_name(path) + ": the directory " + file_name(dir) +
                             " is not writable (" + std::strerror(errno) + "); choose another output directory");
}

/// The failure of a write, after its temporary file was removed.
struct Write_failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// writes a file by `body(stream)` into a temporary file next to `path`,
/// flushes it to the disk and renames it over `path`.  On any failure the
/// temporary file is removed, `path` is left as it was, and
/// `std::runtime_error` is thrown with the path and the reason (an exception
/// of `body` is passed on, after the temporary file is removed).
inline void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  check_writable_location(path);
  std::string temp = path + ".tmp-XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  errno = 0;
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    const int e = errno;
    throw std::runtime_error("cannot write " + file_name(path) + ": cannot create a file in " +
                             file_name(parent_directory(path)) + " (" + std::strerror(e) +
                             "); choose another output directory");
  }
  ::close(fd);
  temp.assign(name.data());

  Pending_temporary& slot = pending_temporary();
  int expected = 0;
  const bool registered = temp.size() < Pending_temporary::capacity && slot.state.compare_exchange_strong(expected, 1);
  if (registered) {
    std::memcpy(slot.name, temp.c_str(), temp.size() + 1);
    slot.state.store(2);
  }
  auto discard = [&]() {
    if (registered) slot.state.store(0);
    std::remove(temp.c_str());
  };
  auto fail = [&](const std::string& why) {
    discard();
    throw Write_failure("cannot write " + file_name(path) + ": " + why + "; nothing was written");
  };
  try {
    std::ofstream os(temp, std::ios::binary | std::ios::trunc);
    if (!os) fail(std::string("cannot open the temporary file (") + std::strerror(errno) + ")");
    body(os);
    os.flush();
    if (!os) fail(std::string("writing failed (") + std::strerror(errno) + "); is the disk full?");
    os.close();
    if (!os) fail(std::string("closing the file failed (") + std::strerror(errno) + "); is the disk full?");
  } catch (const Write_failure&) {
    throw;
  } catch (...) {
    discard();
    throw;
  }
  const int sfd = ::open(temp.c_str(), O_RDONLY);
  if (sfd < 0 || ::fsync(sfd) != 0) {
    const int e = errno;
    if (sfd >= 0) ::close(sfd);
    fail(std::string("flushing the file to the disk failed (") + std::strerror(e) + ")");
  }
  ::close(sfd);
  ::chmod(temp.c_str(), output_mode(path));
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    fail(std::string("renaming the temporary file ") + file_name(temp) + " failed (" + std::strerror(e) + ")");
  }
  if (registered) slot.state.store(0);
}

/// appends `x` with max_digits10 significant digits to `out`.
inline void append_double(std::string& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general,
                         std::numeric_limits<double>::max_digits10);
  out.append(buf, r.ptr);
}

/// writes `x` as 8 little-endian bytes.
inline void append_little_endian(std::string& out, double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  for (int b = 0; b < 8; ++b) out += static_cast<char>((u >> (8 * b)) & 0xFF);
}

template <int m>
void write_ply(std::ostream& os, const Point_vector<m>& points, bool ascii) {
  std::ostringstream header;
  header << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment written by CGAL Meshless_subdivision\n"
         << "element vertex " << points.size() << "\n";
  for (int i = 0; i < m; ++i)
    header << "property double " << (m == 3 ? std::string(1, "xyz"[i]) : "x" + std::to_string(i)) << "\n";
  header << "end_header\n";
  os << header.str();
  std::string chunk;
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int i = 0; i < m; ++i) {
      if (ascii) {
        if (i > 0) chunk += ' ';
        append_double(chunk, points[k][i]);
      } else {
        append_little_endian(chunk, points[k][i]);
      }
    }
    if (ascii) chunk += '\n';
    if (chunk.size() > (1u << 16)) {
      os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
  os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
}

template <int m>
void write_columns(std::ostream& os, const Point_vector<m>& points) {
  std::string chunk;
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int i = 0; i < m; ++i) {
      if (i > 0) chunk += ' ';
      append_double(chunk, points[k][i]);
    }
    chunk += '\n';
    if (chunk.size() > (1u << 16)) {
      os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
  os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
}

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionIO
/// reads the points of R^m in the file `path`, choosing the format by the
/// extension (see the top of this file).
///
/// Throws `std::invalid_argument`, with a message that names the file and, for
/// text, the line, if the file does not exist or cannot be opened, is empty,
/// holds text that is not a number, a line with fewer than m numbers, a NaN or
/// infinite coordinate, a truncated or malformed PLY or OFF file (fewer
/// vertices than its header announces), fewer than `min_points` points, or has
/// an extension that is not supported; `std::runtime_error` if reading fails.
/// \tparam m the ambient dimension.
template <int m>
Point_vector<m> read_points(const std::string& path, std::size_t min_points = static_cast<std::size_t>(m + 1)) {
  const std::string ext = internal::lower_extension(path);
  Point_vector<m> points;
  if (ext == ".ply") {
    points = internal::read_ply<m>(path);
  } else if (ext == ".off") {
    if constexpr (m == 3) {
      points = internal::read_off(path);
    } else {
      throw std::invalid_argument("cannot read " + internal::file_name(path) +
                                  ": OFF files hold 3D points, but points of R^" + std::to_string(m) +
                                  " are asked for; read it with dimension 3, or give the points as columns (.xyz)");
    }
  } else if (ext == ".pwn" && m != 3) {
    throw std::invalid_argument("cannot read " + internal::file_name(path) +
                                ": PWN files hold 3D points with normals, but points of R^" + std::to_string(m) +
                                " are asked for; read it with dimension 3, or rename it to .xyz");
  } else if (ext == ".xyz" || ext == ".pwn" || ext == ".txt" || ext == ".csv" || ext == ".pts" || ext == ".asc" ||
             ext == ".dat" || ext.empty()) {
    points = internal::read_columns<m>(path);
  } else {
    throw std::invalid_argument("cannot read " + internal::file_name(path) + ": the extension '" + ext +
                                "' is not supported; use .ply, " + (m == 3 ? ".off, .pwn, " : "") +
                                ".xyz, .txt or .csv (columns of numbers)");
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int c = 0; c < m; ++c)
      if (!std::isfinite(points[i][c]))
        throw std::invalid_argument("coordinate " + std::to_string(c) + " of point " + std::to_string(i) + " of " +
                                    internal::file_name(path) + " is " +
                                    (std::isnan(points[i][c]) ? "NaN" : "infinite") +
                                    "; every coordinate must be a finite number: fix or remove that point");
  if (points.empty())
    throw std::invalid_argument(internal::file_name(path) + " contains no points");
  if (points.size() < min_points)
    throw std::invalid_argument(internal::file_name(path) + " holds " + std::to_string(points.size()) +
                                (points.size() == 1 ? " point" : " points") + ", but at least " +
                                std::to_string(min_points) + " are needed" +
                                (min_points == static_cast<std::size_t>(m + 1)
                                     ? " (m + 1 for points of R^" + std::to_string(m) + ")"
                                     : std::string()) +
                                "; give more points");
  return points;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// returns the first repeated point of `points`: {i, j} with i < j and
/// points[i] == points[j] exactly, j as small as possible and i its first
/// occurrence; or nothing if all points are distinct.  O(n log n).
/// Throws `std::invalid_argument` if a coordinate is NaN or infinite.
template <int m>
std::optional<std::array<std::size_t, 2>> find_duplicate_points(const Point_vector<m>& points) {
  const std::vector<std::size_t> order = internal::lexicographic_order<m>(points);
  std::optional<std::array<std::size_t, 2>> best;
  for (std::size_t k = 1; k < order.size(); ++k) {
    // order[k-1] starts a run of equal points exactly when the run's second element follows it
    if (points[order[k]] == points[order[k - 1]] && (k < 2 || points[order[k - 1]] != points[order[k - 2]])) {
      if (!best || order[k] < (*best)[1]) best = std::array<std::size_t, 2>{order[k - 1], order[k]};
    }
  }
  return best;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// removes the exact duplicates from `points`, keeping the first occurrence of
/// each point and the order of the input; returns how many were removed.
/// O(n log n).  (0. and -0. are the same coordinate.)
/// Throws `std::invalid_argument` if a coordinate is NaN or infinite.
template <int m>
std::size_t merge_duplicate_points(Point_vector<m>& points) {
  const std::vector<std::size_t> order = internal::lexicographic_order<m>(points);
  std::vector<char> keep(points.size(), 1);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (points[order[k]] == points[order[k - 1]]) keep[order[k]] = 0;
  std::size_t out = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) points[out++] = points[i];
  const std::size_t removed = points.size() - out;
  points.resize(out);
  return removed;
}

/// \ingroup PkgMeshlessSubdivisionIO
/// checks, without writing anything, that `write_points<m>(path, ...)` can
/// create `path`: throws `std::invalid_argument` if the extension is not
/// supported or `path` is a directory, `std::runtime_error` if its directory
/// does not exist or is not writable.
template <int m>
void check_output_path(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": it is a directory; give a file name");
  const std::string ext = internal::lower_extension(path);
  if (ext != ".ply" && ext != ".xyz" && ext != ".txt")
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": the output extension '" + ext +
                                "' is not supported; use .ply (binary, or ASCII on request) or .xyz / .txt "
                                "(columns of numbers)");
  internal::check_writable_location(path);
}

/// \ingroup PkgMeshlessSubdivisionIO
/// writes `points` to `path`: `.ply` (binary little-endian, or ASCII if
/// `ascii`; properties x, y, z for m = 3 and x0 .. x{m-1} otherwise, as
/// doubles) or `.xyz` / `.txt` (columns, max_digits10 digits).  The file is
/// written to a temporary file in the same directory and renamed over `path`,
/// so that `path` ends up whole or unchanged.  Throws `std::invalid_argument`
/// for an unsupported extension, `std::runtime_error` with the path and the
/// reason if writing fails (no temporary file is left behind).
template <int m>
void write_points(const std::string& path, const Point_vector<m>& points, bool ascii = false) {
  check_output_path<m>(path);
  const std::string ext = internal::lower_extension(path);
  if (ext == ".ply")
    internal::write_atomically(path, [&](std::ostream& os) { internal::write_ply<m>(os, points, ascii); });
  else
    internal::write_atomically(path, [&](std::ostream& os) { internal::write_columns<m>(os, points); });
}

/// \ingroup PkgMeshlessSubdivisionIO
/// writes `values` to `path`, one number a line with max_digits10 digits
/// (`nan` and `inf` as such), by the same temporary-file-and-rename scheme as
/// `write_points()`; any extension.  Throws `std::runtime_error` if writing fails.
inline void write_values(const std::string& path, const std::vector<double>& values) {
  internal::write_atomically(path, [&](std::ostream& os) {
    std::string chunk;
    for (double x : values) {
      internal::append_double(chunk, x);
      chunk += '\n';
      if (chunk.size() > (1u << 16)) {
        os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        chunk.clear();
      }
    }
    os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  });
}

/// \ingroup PkgMeshlessSubdivisionIO
/// removes the temporary file of a `write_points()` or `write_values()` under
/// way, if any.  Async-signal-safe: meant for a signal handler, so that an
/// interrupted program leaves no temporary file behind.
inline void remove_unfinished_output() noexcept {
  internal::Pending_temporary& slot = internal::pending_temporary();
  if (slot.state.load() == 2) ::unlink(slot.name);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_IO_H
