// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// What the point-file readers of point_file_readers.h share (the tokens, the
// numbers, the input file, the messages that name the file, the line and the
// token), and the readers of the text formats: columns and OFF (with the
// rules of CGAL's reader).

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_PARSING_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_PARSING_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>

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

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_PARSING_H
