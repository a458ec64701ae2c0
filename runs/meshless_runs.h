// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The runs of the library that the command-line tools (tools/) and the
// Python module (python/) share, compiled once in the static library
// Meshless_subdivision_runs: the subdivision with each oracle and masks, the
// normals of its output, the intrinsic farthest point simplification and
// the geodesic distances, each instantiated for every ambient dimension
// m = 3 to 6 in a translation unit of its own (runs/CMakeLists.txt), so that
// no unit compiles them all and no front end compiles them again.
//
// This header is light: what a front end needs to call the runs (settings,
// type-erased hooks, results), none of the engine's templates.  The front
// ends keep their own messages, errors and I/O.  Not part of the library's
// interface.

#ifndef MESHLESS_SUBDIVISION_RUNS_MESHLESS_RUNS_H
#define MESHLESS_SUBDIVISION_RUNS_MESHLESS_RUNS_H

#include <CGAL/Meshless_subdivision/Alexa_adamson_parameters.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle_parameters.h>
#include <CGAL/Meshless_subdivision/Fast_marching_statistics.h>
#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Progress.h>
#include <CGAL/Meshless_subdivision/Separate_surfaces.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace meshless_runs {

namespace MS = CGAL::Meshless_subdivision;

/// natural-neighbour pairs {a, b} of positions in a point vector
typedef std::vector<std::array<std::size_t, 2>> Pairs;

/// The distance oracles: `MS::Exact_sphere_oracle<m>` (refusing the points
/// off the unit sphere, default tolerance), and `MS::Fast_marching_oracle<m>`
/// and `MS::Extrinsic_oracle<m>` on `MS::Alexa_adamson_projector<m>`, with
/// `CGAL::Parallel_tag`.
enum class Oracle_kind { sphere, fast_marching, extrinsic };

/// The masks: the paper's rules with uniform or reciprocal-distance weights,
/// or the midpoint rule.
enum class Masks_kind { paper_uniform, paper_reciprocal, midpoint };

/// The settings of a subdivision.
struct Subdivision_settings {
  Oracle_kind oracle = Oracle_kind::fast_marching;
  Masks_kind masks = Masks_kind::paper_uniform;
  /// the band and the projector of the fast-marching and extrinsic oracles
  MS::Fast_marching_oracle_parameters band;
  MS::Alexa_adamson_parameters projection;
  /// `number_of_iterations` and `number_of_output_points` of `subdivide()`
  /// (0 output points: `iterations` whole iterations)
  int iterations = 1;
  std::size_t output_points = 0;
  /// `Subdivision_parameters`: the averaging steps, and the natural-neighbour
  /// pairs of the input when known (empty: the oracle computes them)
  int averaging_steps = 1;
  Pairs natural_neighbor_pairs;
  /// whether to compute the oriented unit normals of the output
  /// (`MS::internal::output_normals()` from the oracle's last level)
  bool normals = false;
  /// values carried along with the points (`MS::subdivide_carrying()`):
  /// `channels` per point, replaced by those of the output; none when null
  std::vector<double>* values = nullptr;
  std::size_t channels = 0;
};

/// What the hooks learn of a reset of the oracle.
struct Reset_summary {
  /// the reset of the input points (iteration 1, step 0)
  bool input = false;
  /// the oracle has a band (fast-marching, extrinsic): the fields below are set
  bool band = false;
  /// the points of the oracle
  std::size_t points = 0;
  /// the oracle's statistics and warnings
  MS::Fast_marching_statistics statistics;
  std::vector<std::string> warnings;
};

/// The hooks of a subdivision, each optional.
struct Subdivision_hooks {
  /// the engine's progress callback: returns false to cancel
  std::function<bool(const MS::Progress&)> progress;
  /// before each reset of the oracle on the points of a level
  std::function<void(const MS::Progress&)> before_reset;
  /// after each reset, once the natural neighbours are known
  std::function<void(const Reset_summary&, const MS::Progress&)> after_reset;
  /// when the subdivision throws, before the exception goes on: the
  /// oracle's state then (its statistics: the grid spacing it chose)
  std::function<void(const Reset_summary&)> failed;
  /// when the subdivision is done, before the normals are computed
  std::function<void()> subdivided;
};

/// throws what the constructor of the oracle `kind` throws on `band` and
/// `projection` (std::invalid_argument for a bad setting); nothing for the
/// sphere oracle.
template <int m>
void check_oracle(Oracle_kind kind, const MS::Fast_marching_oracle_parameters& band,
                  const MS::Alexa_adamson_parameters& projection);

/// subdivides `points` (`MS::subdivide()`, on TBB's threads when TBB is
/// linked) with the oracle and masks of `settings`; with `settings.normals`,
/// sets `normals` to the oriented unit normals of the output.  Returns false
/// when the progress hook cancelled it (the points are then unchanged).
/// The exceptions of the engine and the oracle go through.
template <int m>
bool subdivide_points(MS::Point_vector<m>& points, const Subdivision_settings& settings, Subdivision_hooks& hooks,
                      MS::Point_vector<m>& normals);

/// `MS::farthest_point_simplification<m, CGAL::Parallel_tag>(points, parameters)`.
template <int m>
MS::Farthest_point_simplification_result simplify_points(const MS::Point_vector<m>& points,
                                                         const MS::Farthest_point_simplification_parameters& parameters);

/// throws `MS::Separate_surfaces`, with the surface of each input point,
/// when the simplification `r` found its input to be surfaces held apart
/// by its band (`r.number_of_surfaces` > 1): close sheets, which the base
/// points' spacing may join, to be simplified and subdivided each on its own.
inline void throw_if_separate_surfaces(const MS::Farthest_point_simplification_result& r) {
  if (r.number_of_surfaces < 2) return;
  std::vector<std::size_t> size(r.number_of_surfaces, 0);
  for (std::size_t s : r.surfaces) ++size[s];
  std::ostringstream os;
  os.precision(3);
  os << "the band of the input separates it into " << r.number_of_surfaces << " surfaces (";
  for (std::size_t s = 0; s < size.size() && s < 8; ++s) os << (s ? ", " : "") << size[s];
  os << (size.size() > 8 ? ", ..." : "") << " points), each sampled on its own and facing each other across a gap of "
     << "at least " << r.surface_gap
     << ": they are separate surfaces, such as close sheets, which the base points' spacing would join; "
        "simplify and subdivide each surface on its own";
  throw MS::Separate_surfaces(os.str(), r.surfaces, r.number_of_surfaces);
}

/// the largest gap, relative to the input's bounding-box diagonal, that
/// 99% of the input's points may keep from the surface of a base set chosen
/// among them before `coarse_base_set_warning()` warns
constexpr double max_base_set_gap = 0.01;

/// the warning that the base set `base`, chosen among `input` (`what`
/// names the input), is too coarse for the shape, or "" when it is not: when
/// 1% of the input's points lie more than `max_base_set_gap` of its
/// bounding-box diagonal from the surface of `base` (`MS::base_set_gap()`
/// with the projector's settings `projection`).  The subdivision follows
/// that surface, so its output cannot come nearer the shape.  `base` must
/// be in the order of its farthest point simplification: the gap of its
/// first half, a base set too, gives the gap's fall with the size, from
/// which the warning names the base size that would do (as `option`
/// followed by the size: "--simplify ", "simplify="), or says that a part
/// of the shape is thinner than the base set's spacing when the gap hardly
/// falls (size^-0.25 or slower).
template <int m>
std::string coarse_base_set_warning(const MS::Point_vector<m>& input, const MS::Point_vector<m>& base,
                                    const MS::Alexa_adamson_parameters& projection, const std::string& what,
                                    const std::string& option);

/// the part of each point of `points` (`MS::find_point_parts<m>(points)`
/// with the default criterion), numbered from 0 in the order of the parts'
/// first points.
template <int m>
std::vector<std::size_t> point_parts(const MS::Point_vector<m>& points);

/// The geodesic distances of a point cloud: a fast-marching oracle
/// (`MS::Fast_marching_oracle<m>` on `MS::Alexa_adamson_projector<m>`) whose
/// local distance maps are kept to a grid spacing around each point
/// (`map_extent_factor` 0, `map_margin` 1), as `distances_from()` marches
/// afresh over the whole band.
template <int m>
class Geodesic_distances {
 public:
  /// constructs the oracle (it throws what its constructor throws)
  Geodesic_distances(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection);
  ~Geodesic_distances();
  Geodesic_distances(const Geodesic_distances&) = delete;
  Geodesic_distances& operator=(const Geodesic_distances&) = delete;

  /// computes the band of `points`
  void reset(const MS::Point_vector<m>& points);
  MS::Fast_marching_statistics statistics() const;
  std::vector<std::string> warnings() const;
  /// the distances from point `source` to every point (infinity where the march does not reach)
  std::vector<double> distances_from(std::size_t source) const;

 private:
  struct Oracle;
  std::unique_ptr<Oracle> oracle_;
};

// the runs of each oracle (runs/subdivide_runs.h)
namespace detail {
template <int m>
bool subdivide_sphere(MS::Point_vector<m>& points, const Subdivision_settings& settings, Subdivision_hooks& hooks,
                      MS::Point_vector<m>& normals);
template <int m>
bool subdivide_fast_marching(MS::Point_vector<m>& points, const Subdivision_settings& settings,
                             Subdivision_hooks& hooks, MS::Point_vector<m>& normals);
template <int m>
bool subdivide_extrinsic(MS::Point_vector<m>& points, const Subdivision_settings& settings, Subdivision_hooks& hooks,
                         MS::Point_vector<m>& normals);
template <int m>
void check_fast_marching(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection);
template <int m>
void check_extrinsic(const MS::Fast_marching_oracle_parameters& band, const MS::Alexa_adamson_parameters& projection);
}  // namespace detail

template <int m>
void check_oracle(Oracle_kind kind, const MS::Fast_marching_oracle_parameters& band,
                  const MS::Alexa_adamson_parameters& projection) {
  if (kind == Oracle_kind::fast_marching) detail::check_fast_marching<m>(band, projection);
  if (kind == Oracle_kind::extrinsic) detail::check_extrinsic<m>(band, projection);
}

template <int m>
bool subdivide_points(MS::Point_vector<m>& points, const Subdivision_settings& settings, Subdivision_hooks& hooks,
                      MS::Point_vector<m>& normals) {
  switch (settings.oracle) {
    case Oracle_kind::sphere: return detail::subdivide_sphere<m>(points, settings, hooks, normals);
    case Oracle_kind::fast_marching: return detail::subdivide_fast_marching<m>(points, settings, hooks, normals);
    default: return detail::subdivide_extrinsic<m>(points, settings, hooks, normals);
  }
}

}  // namespace meshless_runs

#endif  // MESHLESS_SUBDIVISION_RUNS_MESHLESS_RUNS_H
