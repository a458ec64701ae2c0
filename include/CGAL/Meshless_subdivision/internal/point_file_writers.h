// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The writers behind `write_points()` and `write_values()` (IO.h): a
// temporary file beside the target, flushed to the disk and renamed over it,
// and the PLY and column formats.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_WRITERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_WRITERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/file_names.h>

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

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

// the PLY file of `points`, with the normals `normals` (properties nx, ny,
// nz for m = 3, nx0 .. nx{m-1} otherwise) when given
template <int m>
void write_ply(std::ostream& os, const Point_vector<m>& points, bool ascii, const Point_vector<m>* normals = nullptr) {
  std::ostringstream header;
  header << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment written by CGAL Meshless_subdivision\n"
         << "element vertex " << points.size() << "\n";
  for (int i = 0; i < m; ++i)
    header << "property double " << (m == 3 ? std::string(1, "xyz"[i]) : "x" + std::to_string(i)) << "\n";
  if (normals)
    for (int i = 0; i < m; ++i)
      header << "property double " << (m == 3 ? "n" + std::string(1, "xyz"[i]) : "nx" + std::to_string(i)) << "\n";
  header << "end_header\n";
  os << header.str();
  std::string chunk;
  auto append = [&](const Vector<m>& v, bool first) {
    for (int i = 0; i < m; ++i) {
      if (ascii) {
        if (i > 0 || !first) chunk += ' ';
        append_double(chunk, v[i]);
      } else {
        append_little_endian(chunk, v[i]);
      }
    }
  };
  for (std::size_t k = 0; k < points.size(); ++k) {
    append(points[k], true);
    if (normals) append((*normals)[k], false);
    if (ascii) chunk += '\n';
    if (chunk.size() > (1u << 16)) {
      os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
  os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
}

// the columns of `points`, followed by those of `normals` when given
template <int m>
void write_columns(std::ostream& os, const Point_vector<m>& points, const Point_vector<m>* normals = nullptr) {
  std::string chunk;
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int i = 0; i < m; ++i) {
      if (i > 0) chunk += ' ';
      append_double(chunk, points[k][i]);
    }
    if (normals)
      for (int i = 0; i < m; ++i) {
        chunk += ' ';
        append_double(chunk, (*normals)[k][i]);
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
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_WRITERS_H
