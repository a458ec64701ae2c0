/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `DistanceOracle` is the intrinsic geometry of the current point
set: everything the subdivision engine (`subdivide()`, Algorithm 1 of the
paper) needs to know about the manifold M the points sample.  One engine runs
on any model: exact geodesics of the sphere, fast marching in the offset band
of the cloud, or the extrinsic baseline.

`reset()` is called on the point set of every level (before the refinement,
and before each averaging step); the queries refer to the points of the last
reset by their index.

\cgalHasModel `CGAL::Meshless_subdivision::Exact_sphere_oracle<m>`: S^{m-1} in R^m, exact
\cgalHasModel `CGAL::Meshless_subdivision::Fast_marching_oracle<m>`: any sampled manifold (Mémoli–Sapiro)
\cgalHasModel `CGAL::Meshless_subdivision::Extrinsic_oracle<m>`: the same natural neighbours, projected
Euclidean centroids (the paper's Isis run; a fast mode and a baseline)

The stub `stubs::Polygon_oracle` in `test/test_sphere_engine.cpp` has only what
this page lists, and the engine compiles and runs against it.
*/
class DistanceOracle {
public:
  /// the ambient dimension m
  static constexpr int dimension;

  /// computes the natural neighbours (and whatever the queries need) of `points`.
  /// Throws `std::invalid_argument` with a message that says what is wrong and
  /// what to change when the points cannot be processed (too few, NaN,
  /// duplicates, ...).
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points);

  /// optional: the same as `reset(points)`, told which centroids will be
  /// asked until the next reset (`Centroid_use::any`, or
  /// `Centroid_use::averaging`: only the averaging masks N_p or {p} ∪ N_p).
  /// The engine calls it before each averaging step when the oracle has it
  /// and the masks say `one_ring_averaging`; an oracle may then do less
  /// work (the fast-marching oracle computes shorter local maps).
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points,
             CGAL::Meshless_subdivision::Centroid_use use);

  /// returns the number of points of the last reset
  std::size_t number_of_points() const;

  /// returns the points of the last reset (an oracle may move them onto M)
  const CGAL::Meshless_subdivision::Point_vector<dimension>& points() const;

  /// returns the natural neighbours N_i of point `i`: sorted, without `i`,
  /// symmetric (j in N_i if and only if i in N_j)
  const std::vector<std::size_t>& natural_neighbors(std::size_t i) const;

  /// returns the geodesic distance between points `i` and `j`; needed for `j`
  /// in the 2-ring of `i` (the neighbours of its neighbours)
  double geodesic_distance(std::size_t i, std::size_t j) const;

  /// returns the weighted geodesic centroid (Karcher mean, eq. 8) of the
  /// points `indices` with `weights` (non-negative, summing to 1).  Called
  /// concurrently from several threads: must be thread-safe.  `indices` is
  /// N_p (averaging rule) or N_p ∪ N_q (refinement rule).
  CGAL::Meshless_subdivision::Vector<dimension>
  weighted_centroid(const std::vector<std::size_t>& indices, const std::vector<double>& weights) const;
};
