/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `Projector` maps a point of the ambient space R^m near the
manifold M onto M.  It is the template parameter `Projector` of
`CGAL::Meshless_subdivision::Fast_marching_oracle` and
`CGAL::Meshless_subdivision::Extrinsic_oracle`.

\cgalHeading{How the oracles use a model}

- The oracle holds a copy of the projector given to its constructor (a
  default-constructed one when none is given) and calls `reset()` on it with
  the oracle's points at the end of each of its own resets.
- The starting point g_0 of a centroid is the projection of the weighted
  Euclidean centroid e of the mask.  The extrinsic oracle returns g_0 itself
  as the centroid.
- The default centroid policy (`Chart_centroids`) computes the Karcher mean
  on the local chart when the projector has the optional `tangent_basis()`
  (else every centroid takes the descent), projecting each step with the
  optional `project_nearby()` when there is one (else `project()`), and
  takes the tangent space at the projection from its three-argument form
  when there is one (else from `tangent_basis()`).
- The descent of the fast-marching oracle projects each trial point
  g - t V(g) back onto M.
- `project()` is called concurrently from the threads of the engine
  (`CGAL::Parallel_tag`): it must be thread-safe and give the same result
  whatever the thread.

\cgalHeading{Out of reach}

A projector need not project every point of R^m.  When `x` is beyond its
reach (too far from M, or from the points it was reset on, to be projected
reliably), `project()` throws `std::runtime_error`, and the oracles recover:

- for g_0, they project instead the points of the mask in increasing
  distance to e, and take the first that projects (or, when none does, the
  nearest point itself); `Fast_marching_statistics::far_starts`
  counts these;
- in the descent, the trial step is refused and a shorter one tried.

Any other exception leaves the oracle, and the engine, at once.

\cgalHasModel `CGAL::Meshless_subdivision::Sphere_projector<m>`: normalisation, exact for S^{m-1}; never out of reach (but at the origin)
\cgalHasModel `CGAL::Meshless_subdivision::Alexa_adamson_projector<m>`: the almost orthogonal projection onto the point set surface (Algorithm 3, Gaussian weights), out of reach beyond its support from the points

`minimal::Plane_projector` of `test/test_concepts.cpp` has only what this
page lists (the orthogonal projection onto the plane z = 0, out of reach
farther than a given distance from it) and runs inside
`Fast_marching_oracle<3, minimal::Plane_projector>` on a planar patch.
*/
class Projector {
public:
  /// the ambient dimension m
  static constexpr int dimension;

  /// prepares the projection onto the manifold sampled by `points` (the
  /// oracle's points of its last reset).  A projector onto a fixed manifold
  /// (the sphere) may ignore them.
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points);

  /// optional: the same as `reset(points)`, given the mean distance from a
  /// point of `points` to its nearest neighbour (negative: not known).  The
  /// fast-marching oracle measures it while it builds its band and calls
  /// this overload when the projector has it, so that a projector whose
  /// bandwidth depends on the spacing runs no neighbour search of its own.
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points, double mean_spacing);

  /// returns the projection of `x` onto M.  Throws `std::runtime_error` when
  /// `x` is beyond the projector's reach.  Thread-safe.
  CGAL::Meshless_subdivision::Vector<dimension> project(const CGAL::Meshless_subdivision::Vector<dimension>& x) const;

  /// optional: sets the d columns of `tangent` to an orthonormal basis of the
  /// tangent space of M at `x`, a point of M (a projection); false when it
  /// cannot.  Thread-safe.  With it, the default centroid policy computes
  /// centroids on the local chart.
  bool tangent_basis(const CGAL::Meshless_subdivision::Vector<dimension>& x,
                     Eigen::Matrix<double, dimension, Eigen::Dynamic>& tangent) const;

  /// optional: sets `y` to the projection of `x`, a point near M (a short
  /// step from a point of M), by a cheaper path than `project()`; false when
  /// it fails (the chart then hands the centroid to the descent).  Thread-safe.
  bool project_nearby(const CGAL::Meshless_subdivision::Vector<dimension>& x,
                      CGAL::Meshless_subdivision::Vector<dimension>& y) const;

  /// optional: as `project_nearby(x, y)`, and sets `tangent` as
  /// `tangent_basis(y, tangent)` would, from the work of the projection
  /// (the chart centroids then need no separate `tangent_basis()` call per
  /// step).  Thread-safe.
  bool project_nearby(const CGAL::Meshless_subdivision::Vector<dimension>& x,
                      CGAL::Meshless_subdivision::Vector<dimension>& y,
                      Eigen::Matrix<double, dimension, Eigen::Dynamic>& tangent) const;
};
