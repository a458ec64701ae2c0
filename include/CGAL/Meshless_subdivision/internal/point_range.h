// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Reading a user's range of points (and normals) through CGAL's named
// parameters `point_map` and `normal_map`, `CGAL::Point_set_3` included.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_RANGE_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_RANGE_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>

namespace CGAL {

template <class Point, class Vector>
class Point_set_3;

namespace Meshless_subdivision {
namespace internal {

// whether `NP` is a chain of CGAL named parameters
template <class NP>
struct is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type {};

// whether the named parameters `NP` hold the parameter `Tag`
template <class NP, class Tag>
struct has_named_parameter
    : std::integral_constant<bool, !std::is_same<typename internal_np::Get_param<typename NP::base, Tag>::type,
                                                 internal_np::Param_not_found>::value> {};

// the default property maps of a range: the identity for the points, none
// for the normals; for a Point_set_3, its point map and its normal map
template <class PointRange>
struct Default_range_maps {
  typedef typename std::iterator_traits<decltype(std::begin(std::declval<const PointRange&>()))>::value_type Record;
  typedef CGAL::Identity_property_map<Record> Point_map;
  typedef CGAL::Constant_property_map<Record, Vector<3>> Normal_map;  // (never read)
  static Point_map point_map(const PointRange&) { return Point_map(); }
  static Normal_map normal_map(const PointRange&) { return Normal_map(); }
  static bool has_normals(const PointRange&) { return false; }
};
template <class P, class V>
struct Default_range_maps<CGAL::Point_set_3<P, V>> {
  typedef CGAL::Point_set_3<P, V> Range;
  typedef typename Range::Index Record;
  typedef typename std::decay<decltype(std::declval<const Range&>().point_map())>::type Point_map;
  typedef typename std::decay<decltype(std::declval<const Range&>().normal_map())>::type Normal_map;
  static Point_map point_map(const Range& ps) { return ps.point_map(); }
  static Normal_map normal_map(const Range& ps) { return ps.has_normal_map() ? ps.normal_map() : Normal_map(); }
  static bool has_normals(const Range& ps) { return ps.has_normal_map(); }
};

// How the package reads a range of user records with named parameters: the
// point map (`point_map`, by default the identity, or the point set's own),
// the traits of the point type (`geom_traits`) and the normal map
// (`normal_map`, by default none, or the point set's normals when it has them).
template <class PointRange, class NP>
struct Point_range_access {
  typedef Default_range_maps<PointRange> Defaults;
  typedef typename Defaults::Record Record;
  typedef typename internal_np::Lookup_named_param_def<internal_np::point_t, NP, typename Defaults::Point_map>::type
      Point_map;
  typedef typename std::decay<typename boost::property_traits<Point_map>::value_type>::type Point;
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t, NP,
                                                       typename Default_point_traits<Point>::type>::type Traits;
  typedef typename internal_np::Lookup_named_param_def<internal_np::normal_t, NP, typename Defaults::Normal_map>::type
      Normal_map;
  static constexpr int dimension = Traits::dimension;

  static Point_map point_map(const PointRange& range, const NP& np) {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::point_map),
                                              Defaults::point_map(range));
  }
  static Normal_map normal_map(const PointRange& range, const NP& np) {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::normal_map),
                                              Defaults::normal_map(range));
  }
  static bool has_normals(const PointRange& range) {
    return has_named_parameter<NP, internal_np::normal_t>::value || Defaults::has_normals(range);
  }

  // the coordinates of the points of `range`, in its order
  static Point_vector<dimension> points(const PointRange& range, const NP& np) {
    const Point_map map = point_map(range, np);
    Point_vector<dimension> v;
    v.reserve(std::size_t(std::distance(std::begin(range), std::end(range))));
    for (const auto& record : range) {
      const Point& p = get(map, record);
      Vector<dimension> x;
      for (int i = 0; i < dimension; ++i) x[i] = Traits::coordinate(p, i);
      v.push_back(x);
    }
    return v;
  }

  // the coordinates of the normals of `range` (empty when it has none)
  static Point_vector<dimension> normals(const PointRange& range, const NP& np) {
    Point_vector<dimension> v;
    if (!has_normals(range)) return v;
    const Normal_map map = normal_map(range, np);
    v.reserve(std::size_t(std::distance(std::begin(range), std::end(range))));
    for (const auto& record : range) {
      const auto& n = get(map, record);
      Vector<dimension> x;
      for (int i = 0; i < dimension; ++i) x[i] = CGAL::to_double(n[i]);
      v.push_back(x);
    }
    return v;
  }
};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_POINT_RANGE_H
