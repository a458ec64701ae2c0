/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `SubdivisionWeights` gives the weight of each point in the
centroids of the paper's refinement and averaging rules (its Sec. 6.1), as
`CGAL::Meshless_subdivision::Natural_neighbour_masks` uses it: the masks
normalise the weights of a neighbourhood to sum to 1.

The reference distance `d` passed to the policy is the geodesic distance
d(p, x) from the neighbour x to p for the averaging rule at p, and
(d(p, x) + d(q, x)) / 2 for the refinement rule of the pair {p, q}, which is
symmetric in p and q and never below d(p, q) / 2.

The weights are asked concurrently with `CGAL::Parallel_tag`, on a `const`
policy: `operator()` must be thread-safe.

\cgalHasModel `CGAL::Meshless_subdivision::Uniform_weights`: the paper's default (1)
\cgalHasModel `CGAL::Meshless_subdivision::Reciprocal_distance_weights`: 1/d, the paper's Youthful run

`minimal::Distance_weights` of `test/test_concepts.cpp` (weight d) and
`stubs::Square_weights` of `test/test_sphere_engine.cpp` (weight d^2) have
only what this page lists, and the engine runs them.
*/
class SubdivisionWeights {
public:
  /// `true` if the policy reads `d`; `false` lets the masks skip the geodesic
  /// distances (they then pass `d` = 0)
  static constexpr bool needs_distances;

  /// returns the unnormalised weight, positive and finite, of a point at
  /// reference distance `d` (the weights of a neighbourhood must not all be 0).
  double operator()(double d) const;
};
