// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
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
//            .off   m = 3 only, OFF and NOFF, with the rules of
//                   `CGAL::IO::read_OFF` (a comment may follow blanks).
//                   A named pipe is read once, as a stream; PLY properties
//                   of a type PLY does not define, and header counts larger
//                   than the file can hold, are refused before the data is
//                   read; numbers are read in the classic locale.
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
#include <CGAL/Meshless_subdivision/internal/point_file_readers.h>
#include <CGAL/Meshless_subdivision/internal/point_file_writers.h>
#include <CGAL/Meshless_subdivision/internal/ply_properties.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// the file `path` of `points` for `write_all_atomically()`: PLY (binary, or
/// ASCII if `ascii`) for the extension .ply, else columns.  (`points` is
/// referred to, not copied.)
template <int m>
Output_file points_file(const std::string& path, const Point_vector<m>& points, bool ascii) {
  if (lower_extension(path) == ".ply")
    return Output_file{path, [&points, ascii](std::ostream& os) { write_ply<m>(os, points, ascii); }};
  return Output_file{path, [&points](std::ostream& os) { write_columns<m>(os, points); }};
}

/// the file `path` of `values`, one a line, for `write_all_atomically()`.
/// (`values` is referred to, not copied.)
inline Output_file values_file(const std::string& path, const std::vector<double>& values) {
  return Output_file{path, [&values](std::ostream& os) {
    std::string chunk;
    for (double x : values) {
      append_double(chunk, x);
      chunk += '\n';
      flush_when_full(os, chunk);
    }
    os.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  }};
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
/// checks, without writing anything, that `write_points<m>(path, ...)` can
/// create `path`: throws `std::invalid_argument` if the extension is not
/// supported, `path` is a directory, exists and is not a regular file (a
/// symbolic link, a named pipe, a device), or has a name too long for the
/// temporary file written beside it (the name followed by `.tmp-XXXXXX`);
/// `std::runtime_error` if its directory does not exist or is not writable.
template <int m>
void check_output_path(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": it is a directory; give a file name");
  internal::refuse_unless_regular(path);  // (before the extension: /dev/null has none)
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
  internal::write_atomically(path, internal::points_file<m>(path, points, ascii).body);
}

/// \ingroup PkgMeshlessSubdivisionIO
/// writes `points` with their normals `normals` (as many) to `path`, as
/// `write_points()` does: `.ply` with the properties nx, ny, nz after x, y,
/// z for m = 3 (nx0 .. nx{m-1} after x0 .. x{m-1} otherwise), as doubles,
/// which CGAL's `read_PLY()` reads into a `Point_set_3` with its normal map;
/// `.xyz` / `.txt` with the m columns of the normal after those of the point
/// (the layout of CGAL's XYZ files with normals).  Throws as `write_points()`
/// does, and `std::invalid_argument` when `normals` is not as long as `points`.
template <int m>
void write_points_with_normals(const std::string& path, const Point_vector<m>& points,
                               const Point_vector<m>& normals, bool ascii = false) {
  if (normals.size() != points.size())
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": " + std::to_string(points.size()) +
                                " points but " + std::to_string(normals.size()) + " normals");
  check_output_path<m>(path);
  const std::string ext = internal::lower_extension(path);
  if (ext == ".ply")
    internal::write_atomically(path, [&](std::ostream& os) { internal::write_ply<m>(os, points, ascii, &normals); });
  else
    internal::write_atomically(path, [&](std::ostream& os) { internal::write_columns<m>(os, points, &normals); });
}

/// \ingroup PkgMeshlessSubdivisionIO
/// reads the per-point properties of the point file `path` besides the
/// coordinates and the normals: for a regular `.ply` file, every scalar vertex
/// property other than x, y, z and nx, ny, nz (x0 .. x{m-1} and nx0 ..
/// nx{m-1} for m != 3), in the order of the file, as doubles; the list
/// properties are named in `not_read`.  Other formats, and a `.ply` that is
/// not a regular file (a pipe cannot be read twice), have none.  Call it
/// after `read_points()` has accepted the file; throws
/// `std::invalid_argument` for a property value that is not a number.
template <int m>
Point_properties read_point_properties(const std::string& path) {
  std::error_code ec;
  if (internal::lower_extension(path) != ".ply" || !std::filesystem::is_regular_file(path, ec))
    return Point_properties();
  return internal::read_ply_properties<m>(path);
}

/// \ingroup PkgMeshlessSubdivisionIO
/// writes `points`, their normals `normals` (as many, or none) and their
/// properties `properties` (`properties.size()` values per point) to `path`,
/// as `write_points_with_normals()` does; in a `.ply` file each property
/// follows the coordinates and normals in its own PLY type (integer types
/// rounded to the nearest value in their range: an averaged colour stays a
/// colour); `.xyz` / `.txt` files, which hold no properties, get the points
/// and normals alone.  Throws as `write_points_with_normals()` does, and
/// `std::invalid_argument` when the sizes do not match.
template <int m>
void write_points_with_properties(const std::string& path, const Point_vector<m>& points,
                                  const Point_vector<m>& normals, const Point_properties& properties,
                                  bool ascii = false) {
  if (!normals.empty() && normals.size() != points.size())
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": " + std::to_string(points.size()) +
                                " points but " + std::to_string(normals.size()) + " normals");
  if (properties.values.size() != properties.size() * points.size() ||
      properties.types.size() != properties.size())
    throw std::invalid_argument("cannot write " + internal::file_name(path) + ": " +
                                std::to_string(properties.values.size()) + " property values for " +
                                std::to_string(points.size()) + " points of " +
                                std::to_string(properties.size()) + " properties");
  for (std::size_t c = 0; c < properties.size(); ++c)
    if (internal::ply_type_size(properties.types[c]) == 0)
      throw std::invalid_argument("cannot write " + internal::file_name(path) + ": the property '" +
                                  properties.names[c] + "' has the type '" + properties.types[c] +
                                  "', which PLY does not define; use char, uchar, short, ushort, int, uint, float "
                                  "or double");
  check_output_path<m>(path);
  const Point_vector<m>* n = normals.empty() ? nullptr : &normals;
  if (internal::lower_extension(path) == ".ply")
    internal::write_atomically(path,
                               [&](std::ostream& os) { internal::write_ply<m>(os, points, ascii, n, &properties); });
  else
    internal::write_atomically(path, [&](std::ostream& os) { internal::write_columns<m>(os, points, n); });
}

/// \ingroup PkgMeshlessSubdivisionIO
/// writes `values` to `path`, one number a line with max_digits10 digits
/// (`nan` and `inf` as such), by the same temporary-file-and-rename scheme as
/// `write_points()`; any extension.  Throws `std::runtime_error` if writing fails.
inline void write_values(const std::string& path, const std::vector<double>& values) {
  internal::write_atomically(path, internal::values_file(path, values).body);
}

/// \ingroup PkgMeshlessSubdivisionIO
/// removes the temporary files of a `write_points()` or `write_values()` under
/// way, if any.  Async-signal-safe: meant for a signal handler, so that an
/// interrupted program leaves no temporary file behind.
inline void remove_unfinished_output() noexcept {
  internal::Pending_temporary& p = internal::pending_temporary();
  for (std::size_t s = 0; s < internal::Pending_temporary::slots; ++s)
    if (p.state[s].load() == 2) ::unlink(p.name[s]);
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_IO_H
