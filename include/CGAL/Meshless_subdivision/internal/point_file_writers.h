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
#include <CGAL/Meshless_subdivision/internal/ply_properties.h>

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
#include <locale>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The slots that hold the names of the temporary files being written, so
/// that a signal handler can remove them (see `remove_unfinished_output()`).
struct Pending_temporary {
  static constexpr std::size_t slots = 4;
  static constexpr std::size_t capacity = 4096;
  char name[slots][capacity] = {};
  std::atomic<int> state[slots] = {};  // 0 free, 1 being set, 2 holds a file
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

/// the suffix of the temporary file written beside an output (mkstemp's pattern)
constexpr const char* temporary_suffix = ".tmp-XXXXXX";

/// returns what `st` is, for a message ("a named pipe (FIFO)", ...).
inline std::string kind_of_file(const std::filesystem::file_status& st) {
  namespace fs = std::filesystem;
  if (fs::is_symlink(st)) return "a symbolic link";
  if (fs::is_fifo(st)) return "a named pipe (FIFO)";
  if (fs::is_character_file(st) || fs::is_block_file(st)) return "a device";
  if (fs::is_socket(st)) return "a socket";
  return "not a regular file";
}

/// throws `std::invalid_argument` if `path` exists and is not a regular file.
inline void refuse_unless_regular(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status own = fs::symlink_status(path, ec);
  if (fs::exists(own) && !fs::is_regular_file(own))
    throw std::invalid_argument("cannot write " + file_name(path) + ": it exists and is " + kind_of_file(own) +
                                "; the output is written only as a new regular file or over a regular file, "
                                "never through a link or into a pipe or device: give another path");
}

/// checks that a file can be created at `path`: throws `std::invalid_argument`
/// if `path` is empty, a directory, exists and is not a regular file (a
/// symbolic link, a named pipe, a device: the file is written beside it and
/// renamed over it, which would replace it by a regular file), or has a name
/// too long for its temporary file; `std::runtime_error` if its directory
/// does not exist or is not writable.
inline void check_writable_location(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::invalid_argument("the output path is empty; give a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::invalid_argument("cannot write " + file_name(path) + ": it is a directory; give a file name");
  refuse_unless_regular(path);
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
  const std::size_t suffix = std::strlen(temporary_suffix);
  const std::string name = fs::path(path).filename().string();
  long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = 255;
  if (name.size() + suffix > static_cast<std::size_t>(name_max))
    throw std::invalid_argument(
        "cannot write " + file_name(path) + ": its name is " + std::to_string(name.size()) +
        " characters long, and the temporary file written first beside it (the name followed by '" +
        temporary_suffix + "') would pass the limit of " + std::to_string(name_max) +
        " characters of a file name there; choose a name of at most " +
        std::to_string(static_cast<std::size_t>(name_max) - suffix) + " characters");
  if (path.size() + suffix >= Pending_temporary::capacity)
    throw std::invalid_argument("cannot write " + file_name(path.substr(0, 60) + "...") + ": the path is " +
                                std::to_string(path.size()) + " characters long; choose a path of at most " +
                                std::to_string(Pending_temporary::capacity - suffix - 1) + " characters");
}

/// The failure of a write, after its temporary file was removed.
struct Write_failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A file to write: its path, and what writes its contents.
struct Output_file {
  std::string path;
  std::function<void(std::ostream&)> body;
};

/// A temporary file beside a target, created by mkstemp and registered for
/// `remove_unfinished_output()`; removed when destroyed unless `keep()` was called.
class Temporary_file {
 public:
  explicit Temporary_file(const std::string& target) : target_(target) {
    std::string temp = target + temporary_suffix;
    std::vector<char> name(temp.begin(), temp.end());
    name.push_back('\0');
    errno = 0;
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
      const int e = errno;
      throw std::runtime_error("cannot write " + file_name(target) + ": cannot create a file in " +
                               file_name(parent_directory(target)) + " (" + std::strerror(e) +
                               "); choose another output directory; nothing was written");
    }
    ::close(fd);
    name_.assign(name.data());
    Pending_temporary& p = pending_temporary();
    if (name_.size() < Pending_temporary::capacity)
      for (std::size_t s = 0; s < Pending_temporary::slots && slot_ < 0; ++s) {
        int expected = 0;
        if (p.state[s].compare_exchange_strong(expected, 1)) {
          std::memcpy(p.name[s], name_.c_str(), name_.size() + 1);
          p.state[s].store(2);
          slot_ = static_cast<int>(s);
        }
      }
  }
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;
  ~Temporary_file() {
    release();
    if (!kept_) std::remove(name_.c_str());
  }
  const std::string& name() const { return name_; }
  const std::string& target() const { return target_; }
  /// the file was renamed to its target: nothing to remove any more.
  void keep() {
    release();
    kept_ = true;
  }

 private:
  void release() {
    if (slot_ >= 0) pending_temporary().state[slot_].store(0);
    slot_ = -1;
  }
  std::string target_, name_;
  int slot_ = -1;
  bool kept_ = false;
};

/// writes the contents of `file` into the temporary file `temp` and flushes it
/// to the disk; throws `Write_failure` (or what the body throws).
inline void write_temporary(const Output_file& file, const Temporary_file& temp) {
  auto fail = [&](const std::string& why) {
    throw Write_failure("cannot write " + file_name(file.path) + ": " + why + "; nothing was written");
  };
  {
    std::ofstream os(temp.name(), std::ios::binary | std::ios::trunc);
    if (!os) fail(std::string("cannot open the temporary file (") + std::strerror(errno) + ")");
    os.imbue(std::locale::classic());
    file.body(os);
    os.flush();
    if (!os) fail(std::string("writing failed (") + std::strerror(errno) + "); is the disk full?");
    os.close();
    if (!os) fail(std::string("closing the file failed (") + std::strerror(errno) + "); is the disk full?");
  }
  const int sfd = ::open(temp.name().c_str(), O_RDONLY);
  if (sfd < 0 || ::fsync(sfd) != 0) {
    const int e = errno;
    if (sfd >= 0) ::close(sfd);
    fail(std::string("flushing the file to the disk failed (") + std::strerror(e) + ")");
  }
  ::close(sfd);
  ::chmod(temp.name().c_str(), output_mode(file.path));
}

/// writes every file of `files` (at most `Pending_temporary::slots`) whole,
/// or none of them: each is written into a temporary file next to its path
/// and flushed to the disk, and only when all are written are they renamed
/// over their paths.  On a failure the temporary files are removed, the
/// paths are left as they were, and `std::runtime_error` is thrown with the
/// path and the reason (an exception of a body is passed on, after the
/// temporary files are removed).
inline void write_all_atomically(const std::vector<Output_file>& files) {
  for (const Output_file& f : files) check_writable_location(f.path);
  std::vector<std::unique_ptr<Temporary_file>> temps;
  for (const Output_file& f : files) {
    temps.push_back(std::make_unique<Temporary_file>(f.path));
    write_temporary(f, *temps.back());
  }
  for (std::size_t k = 0; k < temps.size(); ++k) {
    if (std::rename(temps[k]->name().c_str(), files[k].path.c_str()) != 0) {
      const int e = errno;
      std::string written;
      for (std::size_t j = 0; j < k; ++j) written += (j ? ", " : "") + file_name(files[j].path);
      throw Write_failure("cannot write " + file_name(files[k].path) + ": renaming the temporary file " +
                          file_name(temps[k]->name()) + " failed (" + std::strerror(e) + "); " +
                          (k == 0 ? std::string("nothing was written") : written + " was written all the same"));
    }
    temps[k]->keep();
  }
}

/// writes a file by `body(stream)` into a temporary file next to `path`,
/// flushes it to the disk and renames it over `path` (see `write_all_atomically()`).
inline void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  write_all_atomically({Output_file{path, body}});
}

/// appends `x` with max_digits10 significant digits to `out`.
inline void append_double(std::string& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general,
                         std::numeric_limits<double>::max_digits10);
  out.append(buf, r.ptr);
}

/// writes `x` as 8 little-endian bytes.
// writes `chunk` to `os` and clears it once it holds more than 64 KiB
// (the writers build their text or bytes in chunks of that size)
inline void flush_when_full(std::ostream& os, std::string& chunk) {
  if (chunk.size() > (1u << 16)) {
    os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    chunk.clear();
  }
}

inline void append_little_endian(std::string& out, double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  for (int b = 0; b < 8; ++b) out += static_cast<char>((u >> (8 * b)) & 0xFF);
}

// the PLY file of `points`, with the normals `normals` (properties nx, ny,
// nz for m = 3, nx0 .. nx{m-1} otherwise) when given, then the properties
// `properties` when given, each in its PLY type (see `ply_stored_value()`)
template <int m>
void write_ply(std::ostream& os, const Point_vector<m>& points, bool ascii, const Point_vector<m>* normals = nullptr,
               const Point_properties* properties = nullptr) {
  std::ostringstream header;
  header.imbue(std::locale::classic());
  header << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment written by CGAL Meshless_subdivision\n"
         << "element vertex " << points.size() << "\n";
  for (int i = 0; i < m; ++i)
    header << "property double " << (m == 3 ? std::string(1, "xyz"[i]) : "x" + std::to_string(i)) << "\n";
  if (normals)
    for (int i = 0; i < m; ++i)
      header << "property double " << (m == 3 ? "n" + std::string(1, "xyz"[i]) : "nx" + std::to_string(i)) << "\n";
  const std::size_t channels = properties ? properties->size() : 0;
  std::vector<Ply_scalar> scalars;
  for (std::size_t c = 0; c < channels; ++c) {
    header << "property " << properties->types[c] << " " << properties->names[c] << "\n";
    scalars.emplace_back(properties->types[c]);
  }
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
    for (std::size_t c = 0; c < channels; ++c) {
      const double x = properties->values[k * channels + c];
      if (ascii) {
        chunk += ' ';
        append_double(chunk, scalars[c].stored(x));
      } else {
        scalars[c].append_binary(chunk, x);
      }
    }
    if (ascii) chunk += '\n';
    flush_when_full(os, chunk);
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
    flush_when_full(os, chunk);
  }
  os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_FILE_WRITERS_H
