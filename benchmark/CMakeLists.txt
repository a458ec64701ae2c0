# Benchmarks print figures; they are not tests.  Build Release to run them.
function(meshless_benchmark name)
  meshless_program(${name} SOURCES ${name}.cpp LIBRARIES benchmark::benchmark ${ARGN})
endfunction()

meshless_benchmark(bench_fast_marching)
meshless_benchmark(bench_point_cloud_iteration)
meshless_benchmark(bench_growth)
if(MESHLESS_HAVE_COMPARISON)
  meshless_benchmark(bench_sphere_iteration Meshless_subdivision_comparison)
  meshless_benchmark(bench_grid_spacing Meshless_subdivision_comparison)
endif()
