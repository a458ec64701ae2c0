# Tests: a few executables (CGAL headers compile slowly), each gathering related checks.
find_package(GTest REQUIRED)
include(GoogleTest)

function(meshless_test name)
  meshless_program(${name} SOURCES ${name}.cpp LIBRARIES GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1800 LABELS ${name})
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
  add_test(NAME cli_bad_input COMMAND ${CMAKE_COMMAND} -E env MESHLESS_MAX_DIMENSION=${MESHLESS_MAX_DIMENSION}
           bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE_DIR:meshless_subdivide>)
  set_tests_properties(cli_bad_input PROPERTIES LABELS cli_bad_input)
endif()

# libFuzzer targets for the point-file readers (clang only): each runs in the
# suite for a fixed number of inputs from the committed corpus
# test/fuzz/corpus/FORMAT (never written: the inputs it finds go to the
# build tree), with AddressSanitizer.  A crash it finds is kept in the corpus
# as a regression input.
option(MESHLESS_FUZZERS "build the libFuzzer targets of the readers (clang)" ON)
# The three targets are linked from one object: each takes its format from
# its name (fuzz_ply, fuzz_off, fuzz_xyz).
if(MESHLESS_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_library(fuzz_point_file OBJECT fuzz/fuzz_point_file.cpp)
  target_link_libraries(fuzz_point_file PRIVATE Meshless_subdivision)
  target_compile_options(fuzz_point_file PRIVATE -fsanitize=fuzzer,address -O1 -g)
  foreach(format ply off xyz)
    add_executable(fuzz_${format} $<TARGET_OBJECTS:fuzz_point_file>)
    target_link_libraries(fuzz_${format} PRIVATE Meshless_subdivision)
    target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address)
    set(found ${CMAKE_CURRENT_BINARY_DIR}/fuzz_found_${format})
    file(MAKE_DIRECTORY ${found})
    add_test(NAME fuzz_${format}
             COMMAND fuzz_${format} -runs=20000 -seed=1 -max_len=2048 -rss_limit_mb=1024 -timeout=10
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz_${format}_
                     ${found} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${format})
    set_tests_properties(fuzz_${format} PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# Examples run as tests, so that they cannot rot.
foreach(name IN LISTS MESHLESS_EXAMPLES)
  add_test(NAME example_${name} COMMAND ${name})
endforeach()

# An outside project builds against the installed package (find_package).
add_test(NAME install_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outside_project/run.sh ${PROJECT_BINARY_DIR})
