/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `MeshlessSubdivisionTraits` tells the package how to read the
coordinates of a user's point type and how to build one.  The engine and the
oracles compute on `CGAL::Meshless_subdivision::Vector<m>` (a fixed-size Eigen
vector of m doubles) whatever the user's type; a traits class converts at the
boundary (`CGAL::Meshless_subdivision::to_vectors()`,
`CGAL::Meshless_subdivision::from_vectors()`,
`CGAL::Meshless_subdivision::subdivide_point_set()`).  Its functions are
static: the package never builds a traits object.

A plain call on a `std::vector` of CGAL 3D points, of `std::array<double, m>`
or of `Vector<m>` needs no traits: `Default_point_traits` picks the model.

\cgalHasModel `CGAL::Meshless_subdivision::Kernel_3_traits<K>`: the 3D points of any CGAL kernel
\cgalHasModel `CGAL::Meshless_subdivision::Cartesian_d_traits<m>`: `std::array<double, m>`
\cgalHasModel `CGAL::Meshless_subdivision::Eigen_vector_traits<m>`: the engine's own vectors

The stub `stubs::Traits` of `test/test_sphere_engine.cpp` has only what this
page lists, and `subdivide_point_set()` compiles and runs on it.
*/
class MeshlessSubdivisionTraits {
public:
  /// the user's point type
  typedef unspecified_type Point;
  /// the ambient dimension m (3 or more), that of the oracle
  static constexpr int dimension;
  /// returns coordinate `i` (0 <= i < m) of `p` as a double
  static double coordinate(const Point& p, int i);
  /// returns the point with the coordinates `v`
  static Point construct(const CGAL::Meshless_subdivision::Vector<dimension>& v);
  /// optional: the type of the normals that
  /// `CGAL::Meshless_subdivision::subdivide_point_set_with_normals()` writes
  /// (`Kernel_3_traits<K>`: `K::Vector_3`); without it (and
  /// `construct_normal()`), the normals are `Vector<dimension>`
  typedef unspecified_type Normal;
  /// optional: returns the normal with the coordinates `v`
  static Normal construct_normal(const CGAL::Meshless_subdivision::Vector<dimension>& v);
};
