# The reference documentation (Doxygen), built and checked in the test suite,
# and the check that the manual quotes the examples as they are.

# The manual's code blocks are the examples/ files, verbatim (no Doxygen needed).
if(MESHLESS_BUILD_TESTS)
  add_test(NAME manual_examples
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_manual_examples.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/Meshless_subdivision/User_manual.md
                   ${CMAKE_CURRENT_SOURCE_DIR}/Meshless_subdivision/Design.md)
endif()

find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: the reference documentation is not built (Debian: doxygen)")
  return()
endif()

set(MESHLESS_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
configure_file(Meshless_subdivision/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

# `cmake --build build --target doc`: the HTML reference in build/doc/html
add_custom_target(doc
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen: the reference documentation in ${CMAKE_CURRENT_BINARY_DIR}/html"
  VERBATIM)

# The test runs Doxygen into the build tree and fails on any warning that
# names a file of the package (it prints them all).
if(MESHLESS_BUILD_TESTS)
  add_test(NAME doxygen_reference
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doxygen.sh ${DOXYGEN_EXECUTABLE}
                   ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(doxygen_reference PROPERTIES TIMEOUT 600)
endif()
