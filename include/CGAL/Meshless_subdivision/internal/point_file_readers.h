// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The readers behind `read_points()` (IO.h): columns, PLY (through CGAL's
// reader) and OFF (with the rules of CGAL's reader), each refusing bad input
// with a message that names the file, the line and the token.  The columns,
// OFF and what the readers share are in point_file_parsing.h; PLY is here,
// its header in ply_header.h.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_READERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>
#include <CGAL/Meshless_subdivision/internal/ply_header.h>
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
