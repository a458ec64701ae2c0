# Benchmarks print figures; they are not tests.  Build Release to run them.
function(meshless_benchmark name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARGN})
  endif()
endfunction()

meshless_benchmark(bench_sphere_iteration Meshless_subdivision_loop)
meshless_benchmark(bench_fast_marching Meshless_subdivision)
meshless_benchmark(bench_point_cloud_iteration Meshless_subdivision)
meshless_benchmark(bench_grid_spacing Meshless_subdivision_loop)
