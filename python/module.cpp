// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The Python module meshless_subdivision (pybind11): subdivide(),
// simplify() and geodesic_distances() on NumPy arrays of shape (n, m),
// m = 3 to 6.  This unit converts the arrays and checks the arguments; the
// library runs in the units of bindings.h, with the GIL released.  The
// library's exceptions reach Python with their messages, through pybind11's
// translation: std::invalid_argument and std::length_error (a band beyond
// the memory budget) become ValueError, std::bad_alloc MemoryError, other
// std::exception RuntimeError.

#include "bindings.h"
#include "parts.h"
#include "take_out.h"

#include <CGAL/Meshless_subdivision/duplicate_points.h>
#include <CGAL/Meshless_subdivision/Separate_surfaces.h>
#include <CGAL/Meshless_subdivision/isolated_points.h>
#include <CGAL/Meshless_subdivision/version.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace meshless_python;

namespace {

/// the arrays the module takes: converted to C-contiguous float64 if need be
typedef py::array_t<double, py::array::c_style | py::array::forcecast> Array;

std::string format_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

/// returns the ambient dimension m of `points`, an array of shape (n, m)
/// with m from 3 to 6, or throws std::invalid_argument.
int dimension_of(const Array& points) {
  if (points.ndim() != 2 || points.shape(1) < 3 || points.shape(1) > 6) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < points.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(points.shape(i));
    shape += points.ndim() == 1 ? ",)" : ")";
    throw std::invalid_argument("points must be an array of shape (n, m), one point of R^m a row, m from 3 to 6; "
                                "got shape " + shape);
  }
  return static_cast<int>(points.shape(1));
}

template <int m>
MS::Point_vector<m> to_points(const Array& a) {
  const auto r = a.unchecked<2>();
  MS::Point_vector<m> points(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    for (int k = 0; k < m; ++k) points[static_cast<std::size_t>(i)][k] = r(i, k);
  return points;
}

template <int m>
py::array_t<double> to_array(const MS::Point_vector<m>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(m)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < m; ++k) w(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

#ifndef MESHLESS_MAX_DIMENSION
#define MESHLESS_MAX_DIMENSION 6
#endif

/// calls `f(std::integral_constant<int, m>())` for m = `dimension` (3 to 6,
/// checked by dimension_of(); up to the build's MESHLESS_MAX_DIMENSION).
template <class F>
py::object dispatch_dimension(int dimension, F f) {
  if (dimension > MESHLESS_MAX_DIMENSION)
    throw std::invalid_argument("this build handles points of R^3 to R^" + std::to_string(MESHLESS_MAX_DIMENSION) +
                                " only (configured with MESHLESS_MAX_DIMENSION=" +
                                std::to_string(MESHLESS_MAX_DIMENSION) + ")");
  switch (dimension) {
#if MESHLESS_MAX_DIMENSION >= 4
    case 4: return f(std::integral_constant<int, 4>());
#endif
#if MESHLESS_MAX_DIMENSION >= 5
    case 5: return f(std::integral_constant<int, 5>());
#endif
#if MESHLESS_MAX_DIMENSION >= 6
    case 6: return f(std::integral_constant<int, 6>());
#endif
    default: return f(std::integral_constant<int, 3>());
  }
}

/// refuses `index` (the argument `name`) unless it is that of one of `n` points.
void check_index(const char* name, long long index, long long n) {
  if (index >= 0 && index < n) return;
  throw std::invalid_argument(std::string(name) + " " + std::to_string(index) + " is out of range: " +
                              (n == 0 ? std::string("there are no points")
                                      : "the " + std::to_string(n) + " points are numbered 0 to " +
                                            std::to_string(n - 1)));
}

/// issues each of `warnings` as a Python UserWarning (with the GIL held).
void warn(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

/// limits TBB to `threads` threads while it lives (0: no limit).
class Thread_limit {
 public:
  explicit Thread_limit(int threads) {
    if (threads < 0)
      throw std::invalid_argument("threads must be a whole number >= 0 (0: all, 1 runs sequentially); got " +
                                  std::to_string(threads));
#ifdef CGAL_LINKED_WITH_TBB
    if (threads > 0)
      limit_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                     static_cast<std::size_t>(threads));
#endif
  }

 private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit_;
#endif
};

/// The band's arguments as given (None: the library's default).
struct Band_arguments {
  std::optional<int> manifold_dimension;
  std::optional<double> grid_spacing, grid_spacing_factor, band_radius, memory_budget_gib;

  /// the name of the first argument given, or nullptr.
  const char* first_given() const {
    if (manifold_dimension) return "manifold_dimension";
    if (grid_spacing) return "grid_spacing";
    if (grid_spacing_factor) return "grid_spacing_factor";
    if (band_radius) return "band_radius";
    if (memory_budget_gib) return "memory_budget_gib";
    return nullptr;
  }

  /// checks the arguments for points of R^m.
  Band_settings settings(int m) const {
    Band_settings b;
    if (manifold_dimension) {
      if (*manifold_dimension < 1 || *manifold_dimension > m - 1)
        throw std::invalid_argument("manifold_dimension must be a whole number from 1 to " + std::to_string(m - 1) +
                                    " (below the ambient dimension " + std::to_string(m) +
                                    " of the points); got " + std::to_string(*manifold_dimension));
      b.manifold_dimension = *manifold_dimension;
    }
    auto positive = [](const char* name, const std::optional<double>& v, const char* what) {
      if (!v) return 0.;
      if (!(*v > 0.) || !std::isfinite(*v))
        throw std::invalid_argument(std::string(name) + " must be " + what + " > 0; got " + format_number(*v));
      return *v;
    };
    if (grid_spacing && grid_spacing_factor)
      throw std::invalid_argument("give grid_spacing (a length) or grid_spacing_factor (relative to the spacing of "
                                  "the points), not both");
    b.grid_spacing = positive("grid_spacing", grid_spacing, "a length");
    b.grid_spacing_factor = positive("grid_spacing_factor", grid_spacing_factor, "a number");
    b.band_radius = positive("band_radius", band_radius, "a length");
    b.memory_budget_gib = positive("memory_budget_gib", memory_budget_gib, "a number of GiB");
    return b;
  }
};

// ---------------------------------------------------------------------------
// subdivide()

py::object subdivide(const Array& input, int iterations, const std::string& oracle, const std::string& rule,
                     const std::optional<std::string>& weights, int averaging_steps, const Band_arguments& band,
                     long long simplify, bool project_to_sphere, bool merge_duplicates, int threads,
                     long long output_size, bool normals, const std::string& outliers) {
  const int m = dimension_of(input);
  if (outliers != "copy" && outliers != "drop" && outliers != "keep")
    throw std::invalid_argument("unknown outliers '" + outliers +
                                "'; choose outliers=\"copy\", \"drop\" or \"keep\"");
  if (oracle != "sphere" && oracle != "fast-marching" && oracle != "extrinsic")
    throw std::invalid_argument("unknown oracle '" + oracle +
                                "'; choose oracle=\"fast-marching\", \"extrinsic\" or \"sphere\"");
  if (rule != "paper" && rule != "midpoint")
    throw std::invalid_argument("unknown rule '" + rule + "'; choose rule=\"paper\" or rule=\"midpoint\"");
  if (weights && *weights != "uniform" && *weights != "reciprocal")
    throw std::invalid_argument("unknown weights '" + *weights +
                                "'; choose weights=\"uniform\" or weights=\"reciprocal\"");
  if (weights && rule == "midpoint")
    throw std::invalid_argument("weights applies to rule=\"paper\" only; the midpoint rule has its own weights");
  Subdivide_settings s;
  if (oracle == "sphere") {
    if (const char* given = band.first_given())
      throw std::invalid_argument(std::string(given) +
                                  " applies to the fast-marching and extrinsic oracles only; the sphere oracle is "
                                  "exact and has no band: drop the argument, or choose oracle=\"fast-marching\"");
    s.band.manifold_dimension = m - 1;  // (the band of a simplification: S^{m-1} in R^m)
  } else {
    if (project_to_sphere)
      throw std::invalid_argument("project_to_sphere applies to oracle=\"sphere\" only; the " + oracle +
                                  " oracle takes the points as they are, on any manifold");
    s.band = band.settings(m);
  }
  if (simplify < 0 || simplify == 1 || simplify == 2)
    throw std::invalid_argument("simplify must be a whole number >= 3 (the number of base points), or 0 for no "
                                "simplification; got " + std::to_string(simplify));
  if (output_size < 0)
    throw std::invalid_argument("output_size must be a whole number >= 0 (0: `iterations` whole iterations); got " +
                                std::to_string(output_size));
  if (normals && s.band.manifold_dimension != m - 1)
    throw std::invalid_argument("normals are defined on hypersurfaces only (manifold_dimension " +
                                std::to_string(m - 1) + " in R^" + std::to_string(m) + "); got manifold_dimension " +
                                std::to_string(s.band.manifold_dimension) + ": drop normals=True");
  s.output_size = static_cast<std::size_t>(output_size);
  s.normals = normals;
  s.iterations = iterations;
  s.rule = rule;
  s.weights = weights.value_or("uniform");
  s.averaging_steps = averaging_steps;
  const Thread_limit limit(threads);

  return dispatch_dimension(m, [&](auto dimension) -> py::object {
    constexpr int M = decltype(dimension)::value;
    MS::Point_vector<M> points = to_points<M>(input);
    MS::Point_vector<M> point_normals;
    std::vector<std::string> warnings;
    {
      py::gil_scoped_release release;
      if (project_to_sphere) {
        const double tolerance = 1e-9;  // the oracle's default
        std::size_t projected = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
          const double r = points[i].norm();
          if (std::abs(r - 1.) <= tolerance || !std::isfinite(r)) continue;  // (the oracle refuses NaN)
          if (r == 0.)
            throw std::invalid_argument("point " + std::to_string(i) +
                                        " (counting from 0) is at the origin: it cannot be projected onto the "
                                        "sphere; remove it");
          points[i] /= r;
          ++projected;
        }
        if (projected > 0)
          warnings.push_back("projected " + std::to_string(projected) + " of " + std::to_string(points.size()) +
                             " points onto the unit sphere (project_to_sphere)");
      }
      if (merge_duplicates) {
        const std::size_t before = points.size();
        const std::size_t removed = MS::merge_duplicate_points<M>(points);
        if (removed > 0)
          warnings.push_back("merged " + std::to_string(removed) + " duplicate point" + (removed == 1 ? "" : "s") +
                             " (kept the first of each): " + std::to_string(before) + " -> " +
                             std::to_string(points.size()) + " points");
      }
      // the isolated points set aside (oracles with a band), copied to the end of the output unchanged
      MS::Point_vector<M> isolated;
      std::vector<std::size_t> part;  // (the separate parts, each subdivided on its own; none: empty)
      if (oracle != "sphere" && outliers != "keep") {
        const std::size_t smallest =
            2 * (std::size_t(std::max(MS::Fast_marching_oracle_parameters().pca_neighbors, 3)) + 1);
        part = meshless_runs::point_parts<M>(points);
        const std::vector<std::size_t> size = meshless_runs::renumber_parts(part);
        const std::vector<std::size_t> found = MS::isolated_points_of_parts(part, size, smallest);
        if (!found.empty()) {
          isolated = meshless_runs::take_out(points, found);
          meshless_runs::take_out(part, found);
          warnings.push_back("set aside " + std::to_string(found.size()) + " isolated point" +
                             (found.size() == 1 ? "" : "s") + " (outliers; the first is point " +
                             std::to_string(found[0]) + ", counting from 0" +
                             (merge_duplicates ? " after merging the duplicates" : "") +
                             "): no chain of points each within 4 typical spacings joins them to a group of " +
                             std::to_string(smallest) + " points or more; " +
                             (outliers == "drop" ? "they are left out of the output (outliers=\"drop\")"
                                                 : "they are copied to the end of the output unchanged") +
                             "; outliers=\"keep\" subdivides them with the rest");
          if (outliers == "drop") isolated.clear();
          if (s.output_size) s.output_size -= std::min(s.output_size, isolated.size());
        }
      }
      if (simplify > 0 && static_cast<std::size_t>(simplify) > points.size())
        throw std::invalid_argument("simplify=" + std::to_string(simplify) + " asks for more points than the " +
                                    std::to_string(points.size()) + " given: give fewer, or drop simplify");
      // one part (or the whole cloud): simplified when asked, then subdivided
      auto subdivide_part = [&](MS::Point_vector<M>& pts, const Subdivide_settings& settings, std::size_t base,
                                MS::Point_vector<M>& pts_normals) {
        Pairs pairs;
        if (base > 0) {
          Simplification r = meshless_python::simplify<M>(pts, base, 0., 0, settings.band);
          for (std::string& w : r.warnings) warnings.push_back(std::move(w));
          meshless_runs::throw_if_separate_surfaces(r.result);  // (close sheets: subdivide_surfaces() below)
          MS::Point_vector<M> chosen;
          chosen.reserve(r.indices.size());
          for (std::size_t i : r.indices) chosen.push_back(pts[i]);
          if (oracle != "sphere") {  // (the exact sphere is its own surface)
            MS::Alexa_adamson_parameters projection;
            projection.manifold_dimension = settings.band.manifold_dimension;
            std::string coarse =
                meshless_runs::coarse_base_set_warning<M>(pts, chosen, projection, "the points", "simplify=");
            if (!coarse.empty()) warnings.push_back(std::move(coarse));
          }
          pts.swap(chosen);
          pairs = std::move(r.natural_neighbor_pairs);
        }
        if (settings.output_size && settings.output_size < pts.size())
          throw std::invalid_argument("output_size=" + std::to_string(settings.output_size) + " is below the " +
                                      std::to_string(pts.size()) +
                                      " input points: subdivision only adds points (simplify reduces them)");
        if (oracle == "sphere")
          subdivide_sphere<M>(pts, settings, warnings, pts_normals);
        else if (oracle == "fast-marching")
          subdivide_fast_marching<M>(pts, settings, pairs, warnings, pts_normals);
        else
          subdivide_extrinsic<M>(pts, settings, pairs, warnings, pts_normals);
      };
      // (a part that the thin band separates into surfaces each sampled on
      // their own, close sheets, is subdivided surface by surface, as the
      // tool does)
      std::function<void(MS::Point_vector<M>&, const Subdivide_settings&, std::size_t, MS::Point_vector<M>&)>
          subdivide_surfaces;
      // each piece `of` the points `pts` (`sizes` points each) subdivided on
      // its own, simplify and output_size shared in proportion, one after the other
      auto subdivide_pieces = [&](MS::Point_vector<M>& pts, const std::vector<std::size_t>& of,
                                  const std::vector<std::size_t>& sizes, const Subdivide_settings& settings,
                                  std::size_t base, MS::Point_vector<M>& pts_normals) {
        const std::vector<meshless_runs::Part_share> shares =
            meshless_runs::part_shares(sizes, base, settings.output_size);
        MS::Point_vector<M> all, all_normals;
        for (std::size_t k = 0; k < sizes.size(); ++k) {
          MS::Point_vector<M> piece = meshless_runs::part_of(pts, of, k), piece_normals;
          Subdivide_settings one = settings;
          one.output_size = shares[k].output_size;
          subdivide_surfaces(piece, one, shares[k].simplify, piece_normals);
          all.insert(all.end(), piece.begin(), piece.end());
          all_normals.insert(all_normals.end(), piece_normals.begin(), piece_normals.end());
        }
        pts.swap(all);
        pts_normals.swap(all_normals);
      };
      subdivide_surfaces = [&](MS::Point_vector<M>& pts, const Subdivide_settings& settings, std::size_t base,
                                   MS::Point_vector<M>& pts_normals) {
            const MS::Point_vector<M> input = pts;
            try {
              subdivide_part(pts, settings, base, pts_normals);
            } catch (const MS::Separate_surfaces& e) {
              if (e.part().size() != input.size()) throw;
              std::vector<std::size_t> surface = e.part();
              const std::vector<std::size_t> sizes = meshless_runs::renumber_parts(surface);
              warnings.push_back(std::string(e.what()) + ": each is subdivided on its own");
              pts = input;
              subdivide_pieces(pts, surface, sizes, settings, base, pts_normals);
            }
          };
      const std::vector<std::size_t> size = part.empty() ? std::vector<std::size_t>() : meshless_runs::renumber_parts(part);
      if (size.size() <= 1) {
        subdivide_surfaces(points, s, static_cast<std::size_t>(simplify), point_normals);
      } else {
        warnings.push_back("the cloud has " + std::to_string(size.size()) +
                           " separate parts: each is subdivided on its own");
        subdivide_pieces(points, part, size, s, static_cast<std::size_t>(simplify), point_normals);
      }
      points.insert(points.end(), isolated.begin(), isolated.end());
      if (normals) point_normals.resize(points.size(), MS::Vector<M>::Zero());
    }
    warn(warnings);
    if (!normals) return to_array<M>(points);
    return py::make_tuple(to_array<M>(points), to_array<M>(point_normals));
  });
}

// ---------------------------------------------------------------------------
// simplify()

py::object simplify(const Array& input, long long size, double spacing, long long first, const Band_arguments& band,
                    int threads, bool return_indices) {
  const int m = dimension_of(input);
  const Band_settings b = band.settings(m);
  if (size < 0)
    throw std::invalid_argument("size must be a whole number >= 0 (0: stop by spacing alone); got " +
                                std::to_string(size));
  check_index("first", first, static_cast<long long>(input.shape(0)));
  const Thread_limit limit(threads);
  return dispatch_dimension(m, [&](auto dimension) -> py::object {
    constexpr int M = decltype(dimension)::value;
    const MS::Point_vector<M> points = to_points<M>(input);
    Simplification r;
    {
      py::gil_scoped_release release;
      r = meshless_python::simplify<M>(points, static_cast<std::size_t>(size), spacing,
                                       static_cast<std::size_t>(first), b);
    }
    warn(r.warnings);
    MS::Point_vector<M> chosen;
    chosen.reserve(r.indices.size());
    for (std::size_t i : r.indices) chosen.push_back(points[i]);
    py::array_t<double> out = to_array<M>(chosen);
    if (!return_indices) return std::move(out);
    py::array_t<py::ssize_t> indices(static_cast<py::ssize_t>(r.indices.size()));
    auto w = indices.mutable_unchecked<1>();
    for (std::size_t k = 0; k < r.indices.size(); ++k)
      w(static_cast<py::ssize_t>(k)) = static_cast<py::ssize_t>(r.indices[k]);
    return py::make_tuple(out, indices);
  });
}

// ---------------------------------------------------------------------------
// geodesic_distances()

py::object geodesic_distances(const Array& input, long long source, const Band_arguments& band, int threads) {
  const int m = dimension_of(input);
  const Band_settings b = band.settings(m);
  check_index("source", source, static_cast<long long>(input.shape(0)));
  const Thread_limit limit(threads);
  return dispatch_dimension(m, [&](auto dimension) -> py::object {
    constexpr int M = decltype(dimension)::value;
    const MS::Point_vector<M> points = to_points<M>(input);
    std::vector<double> distances;
    std::vector<std::string> warnings;
    {
      py::gil_scoped_release release;
      distances = meshless_python::geodesic_distances<M>(points, static_cast<std::size_t>(source), b, warnings);
    }
    warn(warnings);
    py::array_t<double> out(static_cast<py::ssize_t>(distances.size()));
    auto w = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < distances.size(); ++i) w(static_cast<py::ssize_t>(i)) = distances[i];
    return std::move(out);
  });
}

std::string band_doc() {
  const MS::Fast_marching_oracle_parameters defaults;
  return "The fast-marching band (None: the library's default, chosen from the data):\n"
    "  manifold_dimension: the dimension d of the sampled manifold, 1 to m-1 (default 2, a surface)\n"
    "  grid_spacing: the grid spacing dx of the band, > 0 (default: grid_spacing_factor times the mean\n"
    "    nearest-neighbour distance of the points)\n"
    "  grid_spacing_factor: dx relative to the mean nearest-neighbour distance, > 0 (default " +
         format_number(defaults.grid_spacing_factor) + ")\n"
    "  band_radius: the radius r of the balls around the points whose union is the band, > 0 (default:\n"
    "    the largest distance to a third nearest neighbour, plus 2 dx)\n"
    "  memory_budget_gib: the memory for the band grid and distance maps, in GiB, > 0 (default " +
         format_number(defaults.memory_budget_gib) + ")\n"
    "threads: at most this many threads, 1 runs sequentially (default 0: all); the result does not depend\n"
    "  on it (TBB's limit is the process's: concurrent calls share the smallest).  The GIL is released\n"
    "  while the library computes.\n";
}

}  // namespace

PYBIND11_MODULE(meshless_subdivision, mod) {
  mod.doc() =
      "Meshless subdivision of point clouds (Moenning, Memoli, Sapiro, Dyn, Dodgson, Graphical Models 2007):\n"
      "subdivide(), simplify() and geodesic_distances() on NumPy arrays of shape (n, m), float64, one point\n"
      "of R^m a row, m = 3 to 6.  Bad input raises ValueError with the library's message.";
  mod.attr("__version__") = CGAL_MESHLESS_SUBDIVISION_VERSION;

  mod.def(
      "subdivide",
      [](const Array& points, int iterations, const std::string& oracle, const std::string& rule,
         const std::optional<std::string>& weights, int averaging_steps, std::optional<int> manifold_dimension,
         std::optional<double> grid_spacing, std::optional<double> grid_spacing_factor,
         std::optional<double> band_radius, std::optional<double> memory_budget_gib, long long simplify,
         bool project_to_sphere, bool merge_duplicates, int threads, long long output_size, bool normals,
         const std::string& outliers) {
        return subdivide(points, iterations, oracle, rule, weights, averaging_steps,
                         Band_arguments{manifold_dimension, grid_spacing, grid_spacing_factor, band_radius,
                                        memory_budget_gib},
                         simplify, project_to_sphere, merge_duplicates, threads, output_size, normals, outliers);
      },
      py::arg("points"), py::arg("iterations") = 1, py::arg("oracle") = "fast-marching", py::kw_only(),
      py::arg("rule") = "paper", py::arg("weights") = py::none(), py::arg("averaging_steps") = 1,
      py::arg("manifold_dimension") = py::none(), py::arg("grid_spacing") = py::none(),
      py::arg("grid_spacing_factor") = py::none(), py::arg("band_radius") = py::none(),
      py::arg("memory_budget_gib") = py::none(), py::arg("simplify") = 0, py::arg("project_to_sphere") = false,
      py::arg("merge_duplicates") = false, py::arg("threads") = 0, py::arg("output_size") = 0,
      py::arg("normals") = false, py::arg("outliers") = "copy",
      (std::string("Subdivides the points (an array of shape (n, m)) and returns the subdivided points, an array\n"
                   "of shape (n', m), float64 (each iteration maps n points on a closed surface to about 4n).\n\n"
                   "iterations: iterations of subdivision, >= 0\n"
                   "oracle: \"fast-marching\" (any point cloud sampling a d-manifold of R^m: natural neighbours\n"
                   "  and geodesic centroids by fast marching in an offset band of the points, the paper's\n"
                   "  method), \"extrinsic\" (the same natural neighbours, projected Euclidean centroids: faster)\n"
                   "  or \"sphere\" (the exact geometry of the unit sphere S^{m-1}; the points must lie on it)\n"
                   "rule: \"paper\" (centroids of natural neighbourhoods) or \"midpoint\" (geodesic midpoints)\n"
                   "weights: \"uniform\" (the default) or \"reciprocal\", for rule \"paper\"\n"
                   "averaging_steps: averaging steps after each refinement, >= 0\n"
                   "simplify: first reduce the points to this many by intrinsic farthest point simplification\n"
                   "  (>= 3; 0: no simplification); the first iteration reuses its natural neighbours\n"
                   "project_to_sphere: oracle \"sphere\": project points off the unit sphere onto it (with a\n"
                   "  warning) instead of refusing them\n"
                   "merge_duplicates: merge repeated points (keeping the first, with a warning) instead of\n"
                   "  refusing them\n"
                   "output_size: subdivide to this many points instead of `iterations` iterations: whole\n"
                   "  iterations while they stay under it, then a last refinement of the pairs needed (0: none)\n"
                   "normals: also return the unit normals of the output points, oriented outward on closed\n"
                   "  surfaces, as a second array of the same shape: (points, normals) (hypersurfaces only)\n"
                   "outliers: the isolated points (groups too small for a neighbourhood, far from the rest):\n"
                   "  \"copy\" (the default) sets them aside, with a warning, and copies them to the end of the\n"
                   "  output unchanged (their normals 0); \"drop\" leaves them out; \"keep\" subdivides them with\n"
                   "  the rest (the band then reaches them); fast-marching and extrinsic oracles\n") +
       band_doc() + "The band arguments apply to the fast-marching and extrinsic oracles only.")
          .c_str());

  mod.def(
      "simplify",
      [](const Array& points, long long size, double spacing, long long first, std::optional<int> manifold_dimension,
         std::optional<double> grid_spacing, std::optional<double> grid_spacing_factor,
         std::optional<double> band_radius, std::optional<double> memory_budget_gib, int threads,
         bool return_indices) {
        return simplify(points, size, spacing, first,
                        Band_arguments{manifold_dimension, grid_spacing, grid_spacing_factor, band_radius,
                                       memory_budget_gib},
                        threads, return_indices);
      },
      py::arg("points"), py::arg("size") = 0, py::kw_only(), py::arg("spacing") = 0., py::arg("first") = 0,
      py::arg("manifold_dimension") = py::none(), py::arg("grid_spacing") = py::none(),
      py::arg("grid_spacing_factor") = py::none(), py::arg("band_radius") = py::none(),
      py::arg("memory_budget_gib") = py::none(), py::arg("threads") = 0, py::arg("return_indices") = false,
      (std::string("Intrinsic farthest point simplification (as meshless_simplify): chooses `size` of the points\n"
                   "(an array of shape (n, m)), each the farthest in geodesic distance (fast marching in the band\n"
                   "of the points) from those chosen before, starting from point `first`; with `spacing` > 0,\n"
                   "stops as soon as every point is within that geodesic distance of a chosen one.  Returns the\n"
                   "chosen points, an array of shape (size, m), in the order chosen; with return_indices=True,\n"
                   "the tuple (points, indices), indices into the input (an integer array of shape (size,)).\n\n"
                   "The band of a simplification keeps the library's defaults for a dense cloud.\n") +
       band_doc())
          .c_str());

  mod.def(
      "geodesic_distances",
      [](const Array& points, long long source, std::optional<int> manifold_dimension,
         std::optional<double> grid_spacing, std::optional<double> grid_spacing_factor,
         std::optional<double> band_radius, std::optional<double> memory_budget_gib, int threads) {
        return geodesic_distances(points, source,
                                  Band_arguments{manifold_dimension, grid_spacing, grid_spacing_factor, band_radius,
                                                 memory_budget_gib},
                                  threads);
      },
      py::arg("points"), py::arg("source"), py::kw_only(), py::arg("manifold_dimension") = py::none(),
      py::arg("grid_spacing") = py::none(), py::arg("grid_spacing_factor") = py::none(),
      py::arg("band_radius") = py::none(), py::arg("memory_budget_gib") = py::none(), py::arg("threads") = 0,
      (std::string("Geodesic distances (as meshless_geodesics): from point `source` (an index into the points,\n"
                   "an array of shape (n, m)) to every point, by fast marching in the offset band of the points.\n"
                   "Returns an array of shape (n,), float64; inf where the march does not reach.\n\n") +
       band_doc())
          .c_str());
}
