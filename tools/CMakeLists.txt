# The command-line tools and what they share (tool_support.h).
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)

# meshless_subdivide: the command line in one unit, the run of each oracle in
# each ambient dimension (3 to 6) in a unit of its own, so that no unit
# instantiates them all.
set(_units meshless_subdivide.cpp)
foreach(M 3 4 5 6)
  foreach(ORACLE sphere fast_marching extrinsic)
    set(_unit ${CMAKE_CURRENT_BINARY_DIR}/meshless_subdivide_${ORACLE}_${M}.cpp)
    configure_file(meshless_subdivide_instance.cpp.in ${_unit} @ONLY)
    list(APPEND _units ${_unit})
  endforeach()
endforeach()
meshless_program(meshless_subdivide SOURCES ${_units} LIBRARIES Boost::program_options)
target_include_directories(meshless_subdivide PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

meshless_program(meshless_geodesics SOURCES meshless_geodesics.cpp LIBRARIES Boost::program_options)
meshless_program(meshless_simplify SOURCES meshless_simplify.cpp LIBRARIES Boost::program_options)
install(TARGETS meshless_subdivide meshless_geodesics meshless_simplify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
