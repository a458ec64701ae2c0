# The reference documentation (Doxygen), built and checked in the test suite.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: the reference documentation is not built")
  return()
endif()
