# The command-line tools and what they share (tool_support.h).  Each tool is
# one unit: its command line, messages and I/O; the library's runs (the
# subdivision with each oracle, the simplification, the geodesic distances)
# are those of Meshless_subdivision_runs (runs/), compiled once for the tools
# and the Python module.
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)

foreach(TOOL meshless_subdivide meshless_geodesics meshless_simplify)
  meshless_program(${TOOL} SOURCES ${TOOL}.cpp LIBRARIES Meshless_subdivision_runs Boost::program_options)
  target_include_directories(${TOOL} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
install(TARGETS meshless_subdivide meshless_geodesics meshless_simplify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
