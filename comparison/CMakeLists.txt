# The comparison with mesh subdivision: the Loop adapter (CGAL and OpenMesh),
# the advancing-front base mesh, the paper's metrics, the distance to a
# reference surface, the pictures (libpng) and the paper's experiments.
add_library(Meshless_subdivision_comparison INTERFACE)
add_library(Meshless_subdivision::Comparison ALIAS Meshless_subdivision_comparison)
set_target_properties(Meshless_subdivision_comparison PROPERTIES EXPORT_NAME Comparison)
target_include_directories(Meshless_subdivision_comparison INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(Meshless_subdivision_comparison INTERFACE
  Meshless_subdivision OpenMeshCore OpenMeshTools PNG::PNG)

# The paper's experiments (the sphere, Sec. 6.1; real shapes, Sec. 6.2).
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
meshless_program(sphere_experiment SOURCES sphere_experiment.cpp
                 LIBRARIES Meshless_subdivision_comparison)
meshless_program(real_shapes_experiment SOURCES real_shapes_experiment.cpp real_shapes_meshless.cpp real_shapes_loop.cpp
                 LIBRARIES Meshless_subdivision_comparison Boost::program_options)
target_include_directories(real_shapes_experiment PRIVATE ${PROJECT_SOURCE_DIR}/tools)
