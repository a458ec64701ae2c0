# Tests: a few executables (CGAL headers compile slowly), each gathering related checks.
find_package(GTest REQUIRED)
include(GoogleTest)

function(meshless_test name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1800)
  endif()
endfunction()

meshless_test(test_sphere_engine Meshless_subdivision)
meshless_test(test_loop_metrics Meshless_subdivision_loop PNG::PNG)
meshless_test(test_io Meshless_subdivision)
meshless_test(test_fast_marching Meshless_subdivision)
meshless_test(test_simplification Meshless_subdivision)

# The command-line tools, driven as a user drives them.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh AND TARGET meshless_subdivide)
  add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE_DIR:meshless_subdivide>)
endif()

# Examples run as tests, so that they cannot rot.
if(TARGET subdivide_sphere_points)
  add_test(NAME example_subdivide_sphere_points COMMAND subdivide_sphere_points)
endif()
