# One precompiled header of the third-party headers (CGAL, Eigen, Boost, the
# standard library) that the programs of the project include, built once and
# reused by every program and test (REUSE_FROM).  The package's own headers
# are not in it, so that it survives a change to them.
set(MESHLESS_PCH_HEADERS
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <fstream>
  <functional> <iomanip> <iostream> <limits> <map> <memory> <numeric> <optional> <random> <set>
  <sstream> <stdexcept> <string> <unordered_map> <utility> <vector>
  <Eigen/Dense> <Eigen/Eigenvalues>
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Epick_d.h>
  <CGAL/Orthogonal_k_neighbor_search.h> <CGAL/Search_traits_3.h> <CGAL/Search_traits_d.h>
  <CGAL/Search_traits_adapter.h> <CGAL/Fuzzy_sphere.h> <CGAL/property_map.h> <CGAL/tags.h>
  <CGAL/convex_hull_3.h> <CGAL/Triangulation.h> <CGAL/spatial_sort.h>
  <CGAL/IO/read_ply_points.h> <CGAL/IO/read_off_points.h> <CGAL/Simple_cartesian.h>)

add_library(meshless_pch STATIC ${CMAKE_CURRENT_LIST_DIR}/pch.cpp)
target_link_libraries(meshless_pch PUBLIC Meshless_subdivision)
if(MESHLESS_PRECOMPILED_HEADERS)
  target_precompile_headers(meshless_pch PRIVATE ${MESHLESS_PCH_HEADERS})
endif()

# meshless_program(NAME SOURCES... LIBRARIES libs...): an executable of the
# project, with the shared precompiled header.
function(meshless_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Meshless_subdivision ${ARG_LIBRARIES})
  if(MESHLESS_PRECOMPILED_HEADERS)
    target_precompile_headers(${name} REUSE_FROM meshless_pch)
  endif()
endfunction()
