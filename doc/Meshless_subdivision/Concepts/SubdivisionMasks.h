/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `SubdivisionMasks` decides which points, with which weights, make
the centroid of each rule of the engine (`refine()`, `average()`,
`subdivide()`).  The engine is the host; a masks class is the policy, as in
CGAL's Subdivision_method_3 where a refinement host takes a geometry mask.

Passing a `SubdivisionWeights` model to the engine instead means the paper's
rules with those weights (`Natural_neighbour_masks<Weights>`).

\cgalHasModel `CGAL::Meshless_subdivision::Natural_neighbour_masks<Weights>` (the paper's rules)
\cgalHasModel `CGAL::Meshless_subdivision::Midpoint_masks` (geodesic midpoints and a partial, relaxing averaging)

`Midpoint_masks` has only what this page lists (and two accessors).
*/
class SubdivisionMasks {
public:
  /// tells the engine that this is a masks class, not a weights policy
  static constexpr bool is_subdivision_masks = true;

  /// fills `indices` and `weights` (summing to 1) with the points whose
  /// weighted geodesic centroid is the refinement point of the natural
  /// neighbour pair {p, q}.  Called concurrently: must be thread-safe.
  template <class DistanceOracle>
  void refinement_mask(const DistanceOracle& oracle, std::size_t p, std::size_t q,
                       std::vector<std::size_t>& indices, std::vector<double>& weights) const;

  /// fills `indices` and `weights` (summing to 1) with the points whose
  /// weighted geodesic centroid is the new position of p.
  template <class DistanceOracle>
  void averaging_mask(const DistanceOracle& oracle, std::size_t p,
                      std::vector<std::size_t>& indices, std::vector<double>& weights) const;
};
