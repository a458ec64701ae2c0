# Short programs, one topic each; each runs as a test (test/CMakeLists.txt).
set(MESHLESS_EXAMPLES subdivide_sphere_points)
foreach(name IN LISTS MESHLESS_EXAMPLES)
  meshless_program(${name} SOURCES ${name}.cpp)
endforeach()
set(MESHLESS_EXAMPLES ${MESHLESS_EXAMPLES} PARENT_SCOPE)
