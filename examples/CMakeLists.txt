# Examples and command-line tools.  Each program is added when its source exists.
function(meshless_program name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN})
  endif()
endfunction()

meshless_program(sphere_experiment Meshless_subdivision_loop PNG::PNG)
meshless_program(meshless_subdivide Meshless_subdivision Boost::program_options)
meshless_program(meshless_geodesics Meshless_subdivision Boost::program_options)
meshless_program(meshless_simplify Meshless_subdivision Boost::program_options)
meshless_program(real_shapes_experiment Meshless_subdivision_loop PNG::PNG Boost::program_options)
meshless_program(subdivide_sphere_points Meshless_subdivision)
