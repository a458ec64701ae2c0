# Meshless subdivision: a CGAL-style package for the intrinsic subdivision of
# point clouds (Moenning, Memoli, Sapiro, Dyn, Dodgson, Graphical Models 2007).
#
# Four parts, each a target and a folder:
#   Meshless_subdivision::Meshless_subdivision   include/     the core package (header only):
#                                                             CGAL, Eigen, Boost; TBB optional
#   Meshless_subdivision::Comparison             comparison/  Loop subdivision, the paper's metrics,
#                                                             surface distance, pictures, the experiments:
#                                                             OpenMesh and libpng as well
#   the command-line tools                       tools/       Boost.Program_options
#   the runs the tools and the module share      runs/        (a static library, compiled once)
#   the Python module meshless_subdivision       python/      pybind11, Python 3 and NumPy
cmake_minimum_required(VERSION 3.16)
file(STRINGS include/CGAL/Meshless_subdivision/version.h _version REGEX "define CGAL_MESHLESS_SUBDIVISION_VERSION \"")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _version "${_version}")
project(Meshless_subdivision VERSION ${_version} LANGUAGES CXX
        DESCRIPTION "Meshless geometric subdivision of point clouds")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MESHLESS_BUILD_TOOLS "Build the command-line tools" ON)
option(MESHLESS_BUILD_COMPARISON "Build the comparison with Loop subdivision (needs OpenMesh and libpng)" ON)
option(MESHLESS_BUILD_EXAMPLES "Build the examples" ON)
option(MESHLESS_BUILD_PYTHON "Build the Python module (needs Python 3 with NumPy, and pybind11)" ON)
option(MESHLESS_BUILD_TESTS "Build the tests" ON)
option(MESHLESS_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(MESHLESS_BUILD_DOC "Build the reference documentation with Doxygen" ON)
# The highest ambient dimension m the tools and the Python module handle
# (each m from 3 up is compiled once in runs/): a lower one builds faster, as
# the sanitizer build does (scripts/sanitize.sh).
set(MESHLESS_MAX_DIMENSION 6 CACHE STRING "the highest ambient dimension of the tools, 3 to 6")
if(NOT MESHLESS_MAX_DIMENSION MATCHES "^[3-6]$")
  message(FATAL_ERROR "MESHLESS_MAX_DIMENSION must be 3, 4, 5 or 6, got '${MESHLESS_MAX_DIMENSION}'")
endif()
# Every program under AddressSanitizer and UndefinedBehaviorSanitizer (with
# float-cast-overflow), stopping at the first report (scripts/sanitize.sh).
option(MESHLESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MESHLESS_SANITIZE)
  set(_sanitize -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_sanitize})
  add_link_options(${_sanitize})
endif()
# ccache, with paths relative to the source tree so that clones and worktrees
# of the project share their cache
find_program(CCACHE_PROGRAM ccache)
# A precompiled header saves parsing, but ccache cannot share the objects
# built with one between build trees (each tree's .gch differs): with ccache,
# a warm cache saves more, and the precompiled header is off by default.
if(CCACHE_PROGRAM)
  set(_pch_default OFF)
else()
  set(_pch_default ON)
endif()
option(MESHLESS_PRECOMPILED_HEADERS "Precompile the CGAL, Eigen and Boost headers of the programs" ${_pch_default})
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(Boost 1.70 REQUIRED)
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  message(STATUS "TBB found: Parallel_tag runs on threads")
else()
  message(STATUS "TBB not found: Parallel_tag falls back to one thread")
endif()

# ---------------------------------------------------------------------------
# The core package: header only.
add_library(Meshless_subdivision INTERFACE)
add_library(Meshless_subdivision::Meshless_subdivision ALIAS Meshless_subdivision)
target_include_directories(Meshless_subdivision INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Meshless_subdivision INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Meshless_subdivision INTERFACE CGAL::TBB_support)
endif()

include(cmake/Meshless_precompiled_headers.cmake)

# ---------------------------------------------------------------------------
# The comparison: needs OpenMesh (CGAL's FindOpenMesh misses Debian's layout:
# OpenMesh's own config) and libpng.
set(MESHLESS_HAVE_COMPARISON OFF)
if(MESHLESS_BUILD_COMPARISON)
  find_package(OpenMesh CONFIG QUIET)
  find_package(PNG QUIET)
  if(OpenMesh_FOUND AND PNG_FOUND)
    set(MESHLESS_HAVE_COMPARISON ON)
    add_subdirectory(comparison)
  else()
    set(_missing "")
    if(NOT OpenMesh_FOUND)
      list(APPEND _missing "OpenMesh (Debian: libopenmesh-dev)")
    endif()
    if(NOT PNG_FOUND)
      list(APPEND _missing "libpng (Debian: libpng-dev)")
    endif()
    list(JOIN _missing " and " _missing)
    message(NOTICE "Meshless subdivision: the comparison part (Loop subdivision, metrics, pictures, the "
                   "paper's experiments, their tests and benchmarks) is skipped: ${_missing} not found. "
                   "The core package, the tools and their tests are built.")
  endif()
endif()

# The runs that the tools and the Python module share (runs/), compiled once:
# a static library built only when one of them links it.
if(MESHLESS_BUILD_TOOLS OR MESHLESS_BUILD_PYTHON)
  add_subdirectory(runs)
endif()
if(MESHLESS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(MESHLESS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# CGAL's configuration turns BUILD_TESTING off: the package has its own switch.
if(MESHLESS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# ---------------------------------------------------------------------------
# The Python module: needs Python 3 with its headers and NumPy, and pybind11.
# An interpreter with NumPy is preferred: the first python3 on the PATH
# (e.g. pyenv's) may lack it where Debian's /usr/bin/python3 has it.
if(MESHLESS_BUILD_PYTHON)
  set(_missing "")
  if(NOT Python3_EXECUTABLE)
    find_program(_meshless_path_python3 NAMES python3)
    foreach(_candidate ${_meshless_path_python3} /usr/bin/python3)
      if(EXISTS "${_candidate}")
        execute_process(COMMAND "${_candidate}" -c "import numpy" RESULT_VARIABLE _no_numpy
                        OUTPUT_QUIET ERROR_QUIET)
        if(_no_numpy EQUAL 0)
          set(Python3_EXECUTABLE "${_candidate}" CACHE FILEPATH "The Python interpreter of the Python module")
          break()
        endif()
      endif()
    endforeach()
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(NOT Python3_FOUND)
    list(APPEND _missing "Python 3 with its headers (Debian: python3-dev)")
  else()
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _no_numpy
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT _no_numpy EQUAL 0)
      list(APPEND _missing "NumPy for ${Python3_EXECUTABLE} (Debian: python3-numpy)")
    endif()
    find_package(pybind11 2.6 CONFIG QUIET)
    if(NOT pybind11_FOUND)
      list(APPEND _missing "pybind11 (Debian: pybind11-dev)")
    endif()
  endif()
  if(_missing)
    list(JOIN _missing " and " _missing)
    message(NOTICE "Meshless subdivision: the Python module (python/, its tests and example) is skipped: "
                   "${_missing} not found.  The rest is built.")
  else()
    message(STATUS "Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
    add_subdirectory(python)
  endif()
endif()

if(MESHLESS_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmark)
  else()
    message(STATUS "Google Benchmark not found: benchmark/ is not built")
  endif()
endif()

if(MESHLESS_BUILD_DOC)
  add_subdirectory(doc)
endif()

include(cmake/Meshless_install.cmake)
