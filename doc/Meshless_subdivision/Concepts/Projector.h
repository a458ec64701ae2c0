/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `Projector` maps a point of the ambient space near the manifold M
onto M.  An oracle uses it for the starting point g0 of the centroid descent
(the projected Euclidean centroid, Algorithm 2) and to stay on M during the
descent; the extrinsic baseline uses it alone.

\cgalHasModel `CGAL::Meshless_subdivision::Sphere_projector<m>`: normalisation, exact for S^{m-1}
\cgalHasModel `CGAL::Meshless_subdivision::Alexa_adamson_projector<m>`: the almost-orthogonal
projection onto the point set surface (Algorithm 3, Gaussian weights)

The stub `stubs::Plane_projector` in `test/test_sphere_engine.cpp` has only what
this page lists.
*/
class Projector {
public:
  /// the ambient dimension m
  static constexpr int dimension;
  /// prepares the projection onto the manifold sampled by `points`
  void reset(const CGAL::Meshless_subdivision::Point_vector<dimension>& points);
  /// returns the projection of `x` onto M.  Thread-safe.
  CGAL::Meshless_subdivision::Vector<dimension> project(const CGAL::Meshless_subdivision::Vector<dimension>& x) const;
};
