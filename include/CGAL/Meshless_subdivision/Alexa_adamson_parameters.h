// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The settings of the Alexa-Adamson projector (Alexa_adamson_projector.h).

#ifndef CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PARAMETERS_H
#define CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PARAMETERS_H

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionProjectors
/// Where each iteration of `Alexa_adamson_projector` steps, from the frame
/// (a(x'), the normal space) at the current point x'.
enum class Projection_step {
  /// onto the plane through a(x') (Algorithm 3 as written): the plane's
  /// surface lies about h^2 / (2R) inside a surface of curvature radius R
  /// (a(x) averages points that curve away)
  plane,
  /// onto the weighted least-squares quadric fitted to the points in the
  /// frame, above the tangent coordinates of x (an MLS step, without the
  /// plane's bias; the default).  That step moves x' around a surface of
  /// curvature radius R by a factor -D/R of its offset from the foot of x
  /// (D: the distance from x to the surface): it diverges, oscillating, when
  /// x is farther than R from the surface, as between two thin parts.
  quadric,
  /// onto the quadric's point nearest to x (a few Newton steps from the
  /// tangent coordinates of x'): no such limit on the convex side of the
  /// surface.  Not the default: on camel it made the result worse (see the
  /// design document), because the spurious sheets of the implicit surface
  /// inside legs of radius about h then catch more points.  With `quadric`
  /// and a `reach`, a projection that lands out of reach is tried again
  /// with this step.
  nearest_point_on_quadric
};

/// \ingroup PkgMeshlessSubdivisionProjectors
/// The settings of `Alexa_adamson_projector`.
struct Alexa_adamson_parameters {
  /// the Gaussian width h of theta(d) = exp(-d^2/h^2); 0 chooses
  /// `bandwidth_factor` times the mean distance from a point to its nearest neighbour
  double bandwidth = 0.;
  /// h relative to the mean nearest-neighbour distance when `bandwidth` is 0
  double bandwidth_factor = 1.5;
  /// the largest h relative to the mean nearest-neighbour distance s when
  /// `bandwidth` is 0 and the points look noisy (see
  /// `Alexa_adamson_projector::noise_level()`: an estimate sigma of the
  /// noise): h = min(noisy_bandwidth_factor, bandwidth_factor + 25 sigma / s) s,
  /// so that the projection averages the noise over more points (3 s
  /// halves the spread of the sphere's noisy heights of the paper's noise
  /// experiment where 1.5 s leaves 0.55 of it).  Not above `bandwidth_factor`:
  /// no change with noise.
  double noisy_bandwidth_factor = 3.;
  /// where the points are sparse, h grows with their spacing.  A point's
  /// local spacing l is the mean nearest-neighbour distance over the point
  /// and its 8 nearest neighbours; when some point has l above
  /// `sparse_spacing_ratio` times the mean nearest-neighbour distance s of
  /// the cloud, every point gets the width h f, with f = 1 up to
  /// l = `sparse_spacing_ratio` s, f = l / s from 4/3 of that on (the same
  /// width relative to the local spacing as elsewhere relative to s), linear
  /// between.  A projection of x then takes the width of the point of the
  /// cloud nearest to x, and at least half the distance from x to its 10th
  /// nearest point (a hole of the sampling), with a reach wider in
  /// proportion.  On an even sampling l stays below 1.5 s (at most 1.16 s
  /// on 2144 points of the sphere, 1.44 s on its second refinement), so
  /// nothing changes there.  When `bandwidth` is given, or with 0: one width
  /// everywhere.
  double sparse_spacing_ratio = 1.5;
  /// the points farther than `support` h from x are ignored (their weight is below exp(-9))
  double support = 3.;
  /// the dimension d of the sampled manifold: the normal space is spanned by
  /// the m-d eigenvectors of smallest eigenvalue of the weighted covariance
  int manifold_dimension = 2;
  /// the iteration stops when |N^T (a(x') - x')| (or, with the quadric, the
  /// step) is below tolerance * h.  The quadric steps contract by a factor
  /// of 1e-5 to 2e-3 an iteration on the sampled sphere, so the point is
  /// then within about 2e-10 h of the limit
  double tolerance = 1e-7;
  /// the most iterations of Algorithm 3
  int max_iterations = 100;
  /// where each iteration steps (see `Projection_step`)
  Projection_step step = Projection_step::quadric;
  /// whether the iteration starts at the point of the cloud nearest to x
  /// rather than at a(x) (Algorithm 3, line 1).  Between the two faces of a
  /// part thinner than about 2 h, a(x) averages both faces and lies midway,
  /// where the implicit surface has a spurious sheet (the plane through a(x)
  /// passes through x): Algorithm 3 leaves such an x inside the part.  From
  /// the nearest point, the frames average the nearest face and the
  /// iteration lands on it.  Near the surface both starts reach the same point.
  bool start_at_nearest_point = true;
  /// a projection should land within `reach` times the mean distance from a
  /// point to its nearest neighbour of a point of the cloud (0: no check).
  /// A sampled surface is within its covering radius (about 0.7 mean
  /// spacings for a farthest point sampling) of a sample, but the implicit
  /// surface has sheets away from every sample: across the gap between two
  /// thin parts, where the iteration does not contract (see
  /// `Projection_step::nearest_point_on_quadric`), and near the axis of a part whose radius
  /// is about h (a leg sampled by rings of 8 points), where the Gaussian
  /// sees the whole cross-section.  A projection that lands farther is done
  /// again with the nearest-point step, then from the foot of x on the
  /// tangent plane at the point nearest to x; the first that lands within
  /// reach is kept (when none does, the one nearest to a point of the cloud).
  double reach = 1.2;
};

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_ALEXA_ADAMSON_PARAMETERS_H
