# Meshless_subdivision_runs: the runs of the library that the command-line
# tools and the Python module share (meshless_runs.h), compiled once.  Each
# run is instantiated for every ambient dimension (3 to 6) in a unit of its
# own, so that no unit compiles them all: the subdivision with each oracle
# (its three masks and the normals; the fast-marching unit also the geodesic
# distances, which share its reset) and the farthest point simplification.
# A static library, position-independent since the Python module (a shared
# object) links it; built only when a tool or the module needs it.
set(_units "")
foreach(M RANGE 3 ${MESHLESS_MAX_DIMENSION})
  foreach(ORACLE sphere fast_marching extrinsic)
    set(_unit ${CMAKE_CURRENT_BINARY_DIR}/runs_subdivide_${ORACLE}_${M}.cpp)
    configure_file(subdivide_instance.cpp.in ${_unit} @ONLY)
    list(APPEND _units ${_unit})
  endforeach()
  set(_unit ${CMAKE_CURRENT_BINARY_DIR}/runs_simplify_${M}.cpp)
  configure_file(simplify_instance.cpp.in ${_unit} @ONLY)
  list(APPEND _units ${_unit})
endforeach()

add_library(Meshless_subdivision_runs STATIC EXCLUDE_FROM_ALL ${_units})
set_target_properties(Meshless_subdivision_runs PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(Meshless_subdivision_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(Meshless_subdivision_runs PUBLIC Meshless_subdivision)
if(MESHLESS_MAX_DIMENSION LESS 6)  # (the front ends' default is 6)
  target_compile_definitions(Meshless_subdivision_runs PUBLIC MESHLESS_MAX_DIMENSION=${MESHLESS_MAX_DIMENSION})
endif()
# (no precompiled header: that of meshless_pch is built without -fPIC)
