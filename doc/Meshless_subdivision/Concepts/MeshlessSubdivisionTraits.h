/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `MeshlessSubdivisionTraits` tells the package how to read the
coordinates of a user's point type and how to build one.  The engine and the
oracles compute on `CGAL::Meshless_subdivision::Vector<m>` (a fixed-size Eigen
vector of `m` doubles) whatever the user's type; a traits class converts at
the boundary (`to_vectors()`, `from_vectors()`, `subdivide_point_set()`).

A plain call on a `std::vector` of CGAL 3D points or of `std::array<double, m>`
needs no traits: `Default_point_traits` picks the model.

\cgalHasModel `CGAL::Meshless_subdivision::Kernel_3_traits<K>` (any CGAL 3D kernel)
\cgalHasModel `CGAL::Meshless_subdivision::Cartesian_d_traits<m>` (`std::array<double, m>`)
\cgalHasModel `CGAL::Meshless_subdivision::Eigen_vector_traits<m>`

The stub `stubs::Traits` in `test/test_sphere_engine.cpp` has only what this
page lists, and the engine compiles and runs against it.
*/
class MeshlessSubdivisionTraits {
public:
  /// the user's point type
  typedef unspecified_type Point;
  /// the ambient dimension m (3 or more)
  static constexpr int dimension;
  /// returns coordinate `i` (0 <= i < m) of `p` as a double
  static double coordinate(const Point& p, int i);
  /// returns the point with coordinates `v`
  static Point construct(const CGAL::Meshless_subdivision::Vector<dimension>& v);
};
