# The command-line tools and what they share (tool_support.h).
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
meshless_program(meshless_subdivide SOURCES meshless_subdivide.cpp LIBRARIES Boost::program_options)
meshless_program(meshless_geodesics SOURCES meshless_geodesics.cpp LIBRARIES Boost::program_options)
meshless_program(meshless_simplify SOURCES meshless_simplify.cpp LIBRARIES Boost::program_options)
install(TARGETS meshless_subdivide meshless_geodesics meshless_simplify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
