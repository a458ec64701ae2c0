// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The optional members of the `Projector` concept, detected at compile
// time: `reset(points, mean_spacing)`, `reset(points, mean_spacing,
// local_spacings)`, `tangent_basis(x, T)` and
// `project_nearby(x, y)`.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTOR_MEMBERS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTOR_MEMBERS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>

#include <Eigen/Core>

#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

// whether a projector has the optional `reset(points, mean_spacing)`
template <class Projector, int m, class = void>
struct Takes_mean_spacing : std::false_type {};
template <class Projector, int m>
struct Takes_mean_spacing<Projector, m,
                          std::void_t<decltype(std::declval<Projector&>().reset(std::declval<const Point_vector<m>&>(),
                                                                               0.))>> : std::true_type {};

// whether a projector has the optional `reset(points, mean_spacing, local_spacings)`
template <class Projector, int m, class = void>
struct Takes_local_spacings : std::false_type {};
template <class Projector, int m>
struct Takes_local_spacings<Projector, m,
                            std::void_t<decltype(std::declval<Projector&>().reset(
                                std::declval<const Point_vector<m>&>(), 0., std::declval<const std::vector<double>*>()))>>
    : std::true_type {};

// whether a projector has `project_nearby(x, y)` (see Alexa_adamson_projector)
template <class Projector, int m, class = void>
struct Has_project_nearby : std::false_type {};
template <class Projector, int m>
struct Has_project_nearby<Projector, m,
                          std::void_t<decltype(std::declval<const Projector&>().project_nearby(
                              std::declval<const Vector<m>&>(), std::declval<Vector<m>&>()))>> : std::true_type {};

// y = the projection of x, a point near the surface; false when it fails
template <int m, class Projector>
bool project_nearby(const Projector& projector, const Vector<m>& x, Vector<m>& y) {
  if constexpr (Has_project_nearby<Projector, m>::value) {
    return projector.project_nearby(x, y);
  } else {
    try {
      y = projector.project(x);
    } catch (const std::runtime_error&) {
      return false;
    }
    return true;
  }
}

// whether a projector has `project_nearby(x, y, T)` (see Alexa_adamson_projector)
template <class Projector, int m, class = void>
struct Has_project_nearby_with_tangent : std::false_type {};
template <class Projector, int m>
struct Has_project_nearby_with_tangent<
    Projector, m,
    std::void_t<decltype(std::declval<const Projector&>().project_nearby(
        std::declval<const Vector<m>&>(), std::declval<Vector<m>&>(),
        std::declval<Eigen::Matrix<double, m, Eigen::Dynamic>&>()))>> : std::true_type {};

// y = the projection of x, a point near the surface, and `tangent` a basis
// of the tangent space there (`tangent_basis(y, tangent)`); false when either fails
template <int m, class Projector>
bool project_nearby_with_tangent(const Projector& projector, const Vector<m>& x, Vector<m>& y,
                                 Eigen::Matrix<double, m, Eigen::Dynamic>& tangent) {
  if constexpr (Has_project_nearby_with_tangent<Projector, m>::value)
    return projector.project_nearby(x, y, tangent);
  else
    return project_nearby<m>(projector, x, y) && projector.tangent_basis(y, tangent);
}

// whether a projector has `tangent_basis(x, T)` (an optional member of the
// `Projector` concept, which the chart centroids need)
template <class Projector, int m, class = void>
struct Has_tangent_basis : std::false_type {};
template <class Projector, int m>
struct Has_tangent_basis<Projector, m,
                         std::void_t<decltype(std::declval<const Projector&>().tangent_basis(
                             std::declval<const Vector<m>&>(),
                             std::declval<Eigen::Matrix<double, m, Eigen::Dynamic>&>()))>> : std::true_type {};

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_PROJECTOR_MEMBERS_H
