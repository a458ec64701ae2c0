# The Python module meshless_subdivision (pybind11): subdivide(), simplify()
# and geodesic_distances() on NumPy arrays.  Needs Python 3 with its headers,
# NumPy and pybind11 (Debian: python3-dev, python3-numpy, pybind11-dev); the
# top-level CMakeLists.txt skips this folder with a notice when one is missing.
#
# The module is built into ${CMAKE_BINARY_DIR}/python:
#   PYTHONPATH=build/python python3 -c "import meshless_subdivision"

# The module is one unit, its NumPy glue; the library's runs (the
# subdivision with each oracle, the simplification, the geodesic distances)
# are those of Meshless_subdivision_runs (runs/), compiled once for the module
# and the command-line tools.
# NO_EXTRAS: no link-time optimisation (it would compile the library's
# templates a second time at link, the heaviest part of the build)
pybind11_add_module(meshless_subdivision_python MODULE NO_EXTRAS module.cpp)
set_target_properties(meshless_subdivision_python PROPERTIES
  OUTPUT_NAME meshless_subdivision
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(meshless_subdivision_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshless_subdivision_python PRIVATE Meshless_subdivision_runs)

# (Debian's python3 looks in /usr/lib/python3/dist-packages and /usr/local/lib/python3/dist-packages)
set(MESHLESS_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS meshless_subdivision_python LIBRARY DESTINATION ${MESHLESS_PYTHON_INSTALL_DIR})

# the tests and the example, run with the interpreter the module was built for
if(MESHLESS_BUILD_TESTS)
  set(_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET meshless_subdivide)
    list(APPEND _env "MESHLESS_TOOLS_DIR=$<TARGET_FILE_DIR:meshless_subdivide>")
  endif()
  foreach(_test
          python_matches_tools:test_python.Matches_the_tools
          python_errors:test_python.Errors
          python_releases_gil:test_python.Releases_the_gil
          python_arguments:test_python.Arguments)
    string(REPLACE ":" ";" _test ${_test})
    list(GET _test 0 _name)
    list(GET _test 1 _case)
    add_test(NAME ${_name} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${_case}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    set_tests_properties(${_name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 900)
  endforeach()
  add_test(NAME python_example_subdivide_sphere
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/subdivide_sphere.py)
  set_tests_properties(python_example_subdivide_sphere PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 900)
endif()
