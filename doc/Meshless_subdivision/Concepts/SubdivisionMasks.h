/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `SubdivisionMasks` decides which points, with which weights, make
the centroid of each rule of the engine (`CGAL::Meshless_subdivision::refine()`,
`CGAL::Meshless_subdivision::average()`, `CGAL::Meshless_subdivision::subdivide()`).
The engine is the host and a masks class the policy, as in CGAL's
Subdivision_method_3, where a refinement host takes a geometry mask.

Passing a model of `SubdivisionWeights` to the engine instead means the
paper's rules with those weights (`Natural_neighbour_masks<Weights>`): the
engine tells the two apart by `is_subdivision_masks`.

\cgalHeading{How the engine uses a model}

- The refinement calls `refinement_mask()` once for each natural-neighbour
  pair {p, q} of the oracle's current points (p < q, in the order of
  `neighbour_pairs()`); the new point is the oracle's weighted centroid of the
  mask.  Two refinement points that coincide exactly are merged
  (`Subdivision_report::merged`).
- The averaging calls `averaging_mask()` once for each point p that has a
  natural neighbour; p moves to the weighted centroid of the mask, all the
  centroids of one step computed from the positions before the step.
- Both are called on a `const` masks object, concurrently from several
  threads with `CGAL::Parallel_tag`: they must be thread-safe and give the
  same masks whatever the thread.
- The indices of a mask are indices into the oracle's current points; the
  weights are as many, non-negative, and sum to 1.  A mask may read the
  oracle's `natural_neighbors()` and `geodesic_distance()` (within the
  2-ring).

\cgalHasModel `CGAL::Meshless_subdivision::Natural_neighbour_masks<Weights>`: the paper's rules, N_p ∪ N_q and N_p
\cgalHasModel `CGAL::Meshless_subdivision::Midpoint_masks`: geodesic midpoints and a partial, relaxing averaging over {p} ∪ N_p

`minimal::Pair_and_ring_masks` of `test/test_concepts.cpp` has only what this
page requires ({p, q} for the refinement, N_p for the averaging, no
`one_ring_averaging`) and `subdivide()` runs it on the exact sphere oracle.
*/
class SubdivisionMasks {
public:
  /// tells the engine that this is a masks class, not a weights policy;
  /// must be `true`.
  static constexpr bool is_subdivision_masks = true;

  /// optional: `true` promises that every averaging mask of p lies in
  /// {p} ∪ N_p.  The engine then resets the oracle before each averaging step
  /// with `Centroid_use::averaging` when the oracle offers that reset (see
  /// `DistanceOracle`), which lets the fast-marching oracle compute shorter
  /// local distance maps.  Absent or `false`: the plain `reset(points)`.
  static constexpr bool one_ring_averaging = true;

  /// fills `indices` and `weights` (as many, non-negative, summing to 1) with
  /// the points whose weighted geodesic centroid is the refinement point of
  /// the natural-neighbour pair {p, q}.  Thread-safe.
  template <class DistanceOracle>
  void refinement_mask(const DistanceOracle& oracle, std::size_t p, std::size_t q,
                       std::vector<std::size_t>& indices, std::vector<double>& weights) const;

  /// fills `indices` and `weights` (as many, non-negative, summing to 1) with
  /// the points whose weighted geodesic centroid is the new position of p
  /// (which has at least one natural neighbour).  Thread-safe.
  template <class DistanceOracle>
  void averaging_mask(const DistanceOracle& oracle, std::size_t p,
                      std::vector<std::size_t>& indices, std::vector<double>& weights) const;
};
