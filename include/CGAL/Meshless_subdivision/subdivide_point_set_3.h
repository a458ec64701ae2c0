// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Subdivision of a CGAL::Point_set_3 into another, its normals and its
// numeric properties (colours, intensities, labels of any arithmetic type)
// carried to the output.

#ifndef CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_POINT_SET_3_H
#define CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_POINT_SET_3_H

#include <CGAL/Meshless_subdivision/subdivide.h>

#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

// The numeric properties of a Point_set_3: read as doubles, written back in
// their own type (integers rounded to the nearest value of their range).
template <class Set>
struct Point_set_columns {
  typedef typename Set::Index Index;
  std::vector<std::string> names;
  std::vector<std::function<double(Index)>> read;
  std::vector<std::function<std::function<void(Index, double)>(Set&)>> writer;  // (adds the map to a set)
  std::vector<std::string> not_carried;

  template <class T>
  bool take(const Set& set, const std::string& name, const std::type_index& type) {
    if (type != std::type_index(typeid(T))) return false;
    const auto map = set.template property_map<T>(name).first;
    names.push_back(name);
    read.push_back([map](Index i) { return double(get(map, i)); });
    writer.push_back([name](Set& out) -> std::function<void(Index, double)> {
      const auto m = out.template add_property_map<T>(name, T()).first;
      return [m](Index i, double x) {
        if constexpr (std::is_integral<T>::value) {
          const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
          put(m, i, T(std::min(hi, std::max(lo, std::nearbyint(x)))));
        } else {
          put(m, i, T(x));
        }
      };
    });
    return true;
  }

  explicit Point_set_columns(const Set& set) {
    for (const auto& [name, type] : set.properties_and_types()) {
      if (name == "index" || name == "point" || name == "normal") continue;
      const bool taken = take<signed char>(set, name, type) || take<unsigned char>(set, name, type) ||
                         take<char>(set, name, type) || take<short>(set, name, type) ||
                         take<unsigned short>(set, name, type) || take<int>(set, name, type) ||
                         take<unsigned int>(set, name, type) || take<long>(set, name, type) ||
                         take<unsigned long>(set, name, type) || take<long long>(set, name, type) ||
                         take<unsigned long long>(set, name, type) || take<float>(set, name, type) ||
                         take<double>(set, name, type);
      if (!taken) not_carried.push_back(name);
    }
  }
};

}  // namespace internal

/// \ingroup PkgMeshlessSubdivisionEngine
/// subdivides the points of the point set `input` (Algorithm 1, see
/// `subdivide()`) into `output`, which it clears: the subdivided points,
/// their unit normals when `input` has a normal map (oriented by the input's
/// normals, as `subdivide_point_set_with_normals()` does), and every property
/// of `input` of an arithmetic type (colours `red`, `green`, `blue` as
/// `unsigned char`, an `intensity`, ...), carried by `subdivide_carrying()`:
/// each new point takes the weighted average of its neighbourhood's values
/// with the centroid's weights, rounded to the nearest value of an integer
/// type's range.  The names of the properties of other types, which cannot
/// be averaged and are not in `output`, go to `not_carried` when given.
/// \tparam Oracle a model of `DistanceOracle` of dimension 3.
/// \tparam Masks a model of `SubdivisionMasks`.
/// \param input the points, with their normals and properties.
/// \param oracle the oracle, reset on every level.
/// \param output where the subdivided points go (cleared first).
/// \param masks the rules' masks.
/// \param np CGAL named parameters: those of `subdivide()` (`point_map`
///   and `normal_map` are the set's own).
/// \param parameters the package's own settings.
/// \param not_carried when given, receives the names of the properties not
///   carried (not of an arithmetic type).
/// \returns the report of the levels; when cancelled, `cancelled` is set
///   and `output` is left empty.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Point, class Vector_3, class Oracle,
          class Masks = Natural_neighbour_masks<>, class NamedParameters = CGAL::parameters::Default_named_parameters>
Subdivision_report subdivide_point_set_3(const CGAL::Point_set_3<Point, Vector_3>& input, Oracle& oracle,
                                         CGAL::Point_set_3<Point, Vector_3>& output, const Masks& masks = Masks(),
                                         const NamedParameters& np = CGAL::parameters::default_values(),
                                         const Subdivision_parameters& parameters = Subdivision_parameters(),
                                         std::vector<std::string>* not_carried = nullptr) {
  typedef CGAL::Point_set_3<Point, Vector_3> Set;
  typedef internal::Point_range_access<Set, NamedParameters> Access;
  typedef typename Access::Traits Traits;
  static_assert(Traits::dimension == Oracle::dimension, "the oracle's dimension is not the points'");
  const internal::Point_set_columns<Set> columns(input);
  if (not_carried) *not_carried = columns.not_carried;
  const std::size_t k = columns.names.size();
  const Point_vector<Traits::dimension> in = Access::points(input, np);
  Point_vector<Traits::dimension> v = in;
  std::vector<double> values;
  values.reserve(v.size() * k);
  for (const auto i : input)
    for (std::size_t c = 0; c < k; ++c) values.push_back(columns.read[c](i));
  output.clear();
  Subdivision_report report = subdivide_carrying<ConcurrencyTag>(v, values, k, oracle, masks, np, parameters);
  if (report.cancelled) return report;
  const bool with_normals = input.has_normal_map();
  Point_vector<Traits::dimension> normals;
  if (with_normals) {
    Alexa_adamson_parameters own_frame;  // (where the oracle has no normal: the frame of the output points)
    own_frame.manifold_dimension = Traits::dimension - 1;
    normals = internal::output_normals(oracle, v, in, Access::normals(input, np),
                                       Alexa_adamson_projector<Traits::dimension>(own_frame));
    output.add_normal_map();
  }
  std::vector<std::function<void(typename Set::Index, double)>> write;
  for (std::size_t c = 0; c < k; ++c) write.push_back(columns.writer[c](output));
  output.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto it = output.insert(Traits::construct(v[i]));
    if (with_normals) output.normal(*it) = Vector_3(normals[i][0], normals[i][1], normals[i][2]);
    for (std::size_t c = 0; c < k; ++c) write[c](*it, values[i * k + c]);
  }
  return report;
}

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_SUBDIVIDE_POINT_SET_3_H
