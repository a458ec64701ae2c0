/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `DistanceOracle` is the intrinsic geometry of the current point
set: everything the subdivision engine (`CGAL::Meshless_subdivision::subdivide()`,
Algorithm 1 of the paper) knows about the manifold M that the points sample.
One engine runs on any model: the exact geodesics of the sphere, fast
marching in the offset band of the cloud, or the extrinsic baseline.

\cgalHeading{How the engine uses a model}

- `reset()` is called on the point set of every level: before the refinement
  of each iteration and before each of the
  `Subdivision_parameters::averaging_steps` averaging steps.  When
  `Subdivision_parameters::natural_neighbor_pairs` is given, the first reset
  is the optional `reset(points, pairs)`.  The queries refer
  to the points of the last reset by their index, 0 to `number_of_points()` - 1.
- Between two resets the engine only calls the `const` queries.  With
  `CGAL::Parallel_tag` it calls them concurrently from several threads (the
  refinement points of the pairs, the averaged positions of the points):
  every `const` member function must be safe to call concurrently, and must
  give the same result whatever the thread, so that the output of the engine
  does not depend on the number of threads.
- The refinement asks one `weighted_centroid()` per natural-neighbour pair
  {p, q}, p < q (`neighbour_pairs()`); the averaging asks one per point that
  has a natural neighbour.  A point without natural neighbour keeps its
  position `points()[p]`.
- What the centroids are made of comes from the masks (a model of
  `SubdivisionMasks`), which read `natural_neighbors()` and, for
  distance-dependent weights, `geodesic_distance()`.
- An exception thrown by `reset()` or by a query leaves the engine at once;
  `subdivide()` then leaves its points unchanged.

\cgalHasModel `CGAL::Meshless_subdivision::Exact_sphere_oracle<m>`: S^{m-1} in R^m, exact
\cgalHasModel `CGAL::Meshless_subdivision::Fast_marching_oracle<m, Projector>`: any sampled manifold (Mémoli–Sapiro), the paper's method
\cgalHasModel `CGAL::Meshless_subdivision::Extrinsic_oracle<m, Projector>`: the same natural neighbours, projected Euclidean centroids (the paper's Isis run; a fast mode and a baseline)

The stub `stubs::Polygon_oracle` of `test/test_sphere_engine.cpp` has only
what this page lists (not the optional `reset()`), and the engine compiles and
runs on it.
*/
class DistanceOracle {
public:
  /// the ambient dimension m (3 or more)
  static constexpr int dimension;

  /// computes the natural neighbours (and whatever the queries need) of
  /// `points`.  Throws `std::invalid_argument`, with a message that says what
  /// is wrong and what to change, when the points cannot be processed (too
  /// few, a NaN coordinate, two equal points, points off the manifold the
  /// model is for, ...).
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points);

  /// optional: the same as `reset(points)`, told which centroids will be
  /// asked until the next reset: `Centroid_use::any`, or
  /// `Centroid_use::averaging` (only the averaging masks, N_p or {p} ∪ N_p).
  /// The engine calls it, with `Centroid_use::averaging`, before each
  /// averaging step when the expression `oracle.reset(points, Centroid_use::any)`
  /// is valid and the masks declare `one_ring_averaging`; otherwise it calls
  /// `reset(points)`.  A model may then do less work (the fast-marching
  /// oracle computes shorter local distance maps), but must still answer a
  /// query beyond what it prepared, if more slowly.
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points,
             CGAL::Meshless_subdivision::Centroid_use use);

  /// optional: sets the function that the following resets call, on the
  /// calling thread, with the fraction of the reset done (in [0, 1]); when it
  /// returns false, the reset stops and throws
  /// `CGAL::Meshless_subdivision::Cancelled`.  An empty function reports
  /// nothing.  When the expression is valid, the engine sets it before each
  /// reset to its own `callback` (phase "neighbours", the fraction of the
  /// reset), clears it after, and returns a cancelled report when the reset
  /// throws `Cancelled`.
  void set_progress(std::function<bool(double)> progress);

  /// returns the number of points of the last reset.
  std::size_t number_of_points() const;

  /// returns the points of the last reset; a model may have moved them onto M
  /// (the sphere oracle normalises them).
  const CGAL::Meshless_subdivision::Point_vector<dimension>& points() const;

  /// returns the natural neighbours N_i of point `i`: sorted increasingly,
  /// without `i`, and symmetric (j is in N_i if and only if i is in N_j).
  /// The paper's masks merge N_p and N_q by `std::set_union`, which needs the
  /// order; `neighbour_pairs()` needs the symmetry to list each pair once.
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const;

  /// returns the geodesic distance between points `i` and `j`.  Needed for
  /// `j` in the 2-ring of `i` (the neighbours of its neighbours: the
  /// refinement weights of the pair {p, q} measure d(q, x) for x in N_p);
  /// a model may throw `std::out_of_range` farther away.
  double geodesic_distance(std::size_t i, std::size_t j) const;

  /// returns the weighted geodesic centroid (the weighted Karcher mean,
  /// eq. 8 of the paper), a point of M, of the points `indices` with the
  /// weights `weights` (as many, non-negative, summing to 1).  `indices` is
  /// what the masks give: N_p ∪ N_q (the paper's refinement of {p, q}), {p, q}
  /// (midpoints), N_p (the paper's averaging), {p} ∪ N_p, ...  May throw
  /// `std::runtime_error` when the centroid is undefined (the sphere oracle:
  /// points spread over the whole sphere).  Called concurrently: thread-safe.
  CGAL::Meshless_subdivision::Vector<dimension>
  weighted_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights) const;

  /// optional: sets `n` to the unit normal, either orientation, of the
  /// manifold (a hypersurface) at its point `x`, near the points of the last
  /// reset; returns false when it has none there.
  /// `CGAL::Meshless_subdivision::subdivide_point_set_with_normals()` calls
  /// it after the subdivision; without it, an oracle whose `projector()` has
  /// `normal(x, n)` (`CGAL::Meshless_subdivision::Alexa_adamson_projector`)
  /// gives the projector's normal, and any other oracle the normal of an
  /// Alexa-Adamson projector on the output points.
  /// Thread-safe.
  bool normal(const CGAL::Meshless_subdivision::Vector<dimension>& x,
              CGAL::Meshless_subdivision::Vector<dimension>& n) const;
};
