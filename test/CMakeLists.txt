# Tests: a few executables (CGAL headers compile slowly), each gathering related checks.
find_package(GTest REQUIRED)
include(GoogleTest)

function(meshless_test name)
  meshless_program(${name} SOURCES ${name}.cpp LIBRARIES GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1800)
endfunction()

# the core package
meshless_test(test_sphere_engine)
meshless_test(test_io)
meshless_test(test_fast_marching)
meshless_test(test_simplification)
meshless_test(test_concepts)       # the concept pages, as minimal models in the real hosts
meshless_test(test_cgal_inputs)    # Point_set_3, property maps, ranges of pairs and tuples; normals out

# the comparison
if(MESHLESS_HAVE_COMPARISON)
  meshless_test(test_loop_metrics Meshless_subdivision_comparison)
endif()

# The command-line tools, driven as a user drives them.
if(TARGET meshless_subdivide)
  add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE_DIR:meshless_subdivide>)
endif()

# Examples run as tests, so that they cannot rot.
foreach(name IN LISTS MESHLESS_EXAMPLES)
  add_test(NAME example_${name} COMMAND ${name})
endforeach()

# An outside project builds against the installed package (find_package).
add_test(NAME install_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_project/run.sh ${PROJECT_BINARY_DIR})
