/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `SubdivisionWeights` gives the weight of each point in the
centroids of the refinement and averaging rules (paper Sec. 6.1).  The engine
normalises the weights of a neighbourhood to sum to 1.

The reference distance `d` passed to the policy is the geodesic distance from
the neighbour x to p for the averaging rule at p, and (d(p, x) + d(q, x)) / 2
for the refinement rule of the pair {p, q}.

\cgalHasModel `CGAL::Meshless_subdivision::Uniform_weights` (the paper's default)
\cgalHasModel `CGAL::Meshless_subdivision::Reciprocal_distance_weights` (1/d)

The stub `stubs::Square_weights` in `test/test_sphere_engine.cpp` has only what
this page lists.
*/
class SubdivisionWeights {
public:
  /// true if the policy reads `d`; false lets the engine skip the distances
  static constexpr bool needs_distances;
  /// returns the (unnormalised, positive) weight of a point at reference distance `d`
  double operator()(double d) const;
};
