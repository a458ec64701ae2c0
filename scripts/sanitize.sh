#!/usr/bin/env bash
# The sanitizer job: installs what is missing, builds the core's tests and
# the tools under AddressSanitizer and UndefinedBehaviorSanitizer (with
# float-cast-overflow; the first report stops the program and fails its
# test) into build-sanitize/, for ambient dimension 3 only (the tools'
# other dimensions are the same code at another m, and compiling them under
# the sanitizers would triple the build), and runs a subset that finishes in
# a few minutes: the readers (test_io), the engine on small clouds
# (test_sphere_engine, test_concepts), the oracle and the simplification on
# small clouds (test_fast_marching, test_simplification, without their
# large-cloud cases), and the tools' good runs and bad-input matrix
# (cli_bad_input).  Extra arguments go to ctest.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
export MESHLESS_BUILD_DIR="${MESHLESS_SANITIZE_BUILD_DIR:-$repo/build-sanitize}"
export MESHLESS_CMAKE_ARGS="-DMESHLESS_SANITIZE=ON -DMESHLESS_MAX_DIMENSION=3 -DMESHLESS_BUILD_COMPARISON=OFF
  -DMESHLESS_BUILD_EXAMPLES=OFF -DMESHLESS_BUILD_PYTHON=OFF -DMESHLESS_BUILD_BENCHMARKS=OFF -DMESHLESS_BUILD_DOC=OFF
  -DMESHLESS_FUZZERS=OFF"
# (everything these settings leave: the core's tests and the tools, in parallel)
unset MESHLESS_BUILD_TARGETS
bash "$repo/scripts/setup.sh"
cd "$MESHLESS_BUILD_DIR"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# the large-cloud cases, left to the Release suite (scripts/test.sh)
large="SphereGeodesicDistances|AveragingGridFindsTheNaturalNeighbours|ChartAndDescentCentroidsAgreeOnATorus"
large="$large|TranslatedAndScaledCloudsGiveTheTransformedOutput|Sphere20000To2144|CliffordTorusInR4"
large="$large|AveragingMapsReachTheAveragingCentroids|SphereOfVaryingDensity|VoronoiByRegionsIsTheWholeMarch"
ctest --output-on-failure -j"$(nproc)" -L "^(test_io|test_sphere_engine|test_concepts|test_fast_marching|test_simplification|cli_bad_input)$" \
  -E "$large" "$@"
