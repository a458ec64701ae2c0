# Meshless subdivision: a CGAL-style package for the intrinsic subdivision of
# point clouds (Moenning, Memoli, Sapiro, Dyn, Dodgson, Graphical Models 2007).
cmake_minimum_required(VERSION 3.16)
project(Meshless_subdivision LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
# CGAL ships a FindOpenMesh module that misses Debian's layout: use OpenMesh's own config.
find_package(OpenMesh CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  message(STATUS "TBB found: Parallel_tag runs on threads")
else()
  message(STATUS "TBB not found: Parallel_tag falls back to one thread")
endif()

# The package itself: header only.
add_library(Meshless_subdivision INTERFACE)
target_include_directories(Meshless_subdivision INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(Meshless_subdivision INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Meshless_subdivision INTERFACE CGAL::TBB_support)
endif()

# The Loop comparison needs OpenMesh as well.
add_library(Meshless_subdivision_loop INTERFACE)
target_link_libraries(Meshless_subdivision_loop INTERFACE Meshless_subdivision OpenMeshCore OpenMeshTools)

add_subdirectory(examples)

# CGAL's configuration turns BUILD_TESTING off: the package has its own switch.
option(MESHLESS_BUILD_TESTS "Build the tests" ON)
if(MESHLESS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(benchmark)
else()
  message(STATUS "Google Benchmark not found: benchmark/ is not built")
endif()
