# Short programs, one topic each; each runs as a test (test/CMakeLists.txt).
set(MESHLESS_EXAMPLES
    subdivide_sphere_points   # the smallest use: CGAL points on the sphere, exact oracle
    subdivide_point_file      # a point file with CGAL's IO and the default fast-marching oracle
    simplify_then_subdivide   # farthest point simplification, then subdivision from its neighbours
    custom_weights            # a user-defined SubdivisionWeights model
    manifold_in_r4)           # a flat torus in R^4 with std::array<double, 4> points
foreach(name IN LISTS MESHLESS_EXAMPLES)
  meshless_program(${name} SOURCES ${name}.cpp)
endforeach()
set(MESHLESS_EXAMPLES ${MESHLESS_EXAMPLES} PARENT_SCOPE)
