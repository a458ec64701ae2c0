# cmake --install: the headers, the tools, and a CMake package, so that an
# outside project writes
#   find_package(Meshless_subdivision REQUIRED [COMPONENTS Comparison])
#   target_link_libraries(app PRIVATE Meshless_subdivision::Meshless_subdivision)
include(CMakePackageConfigHelpers)
set(MESHLESS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Meshless_subdivision)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_targets Meshless_subdivision)
if(MESHLESS_HAVE_COMPARISON)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/comparison/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  list(APPEND _targets Meshless_subdivision_comparison)
endif()
install(TARGETS ${_targets} EXPORT Meshless_subdivision_targets)
install(EXPORT Meshless_subdivision_targets NAMESPACE Meshless_subdivision:: DESTINATION ${MESHLESS_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/package_info/Meshless_subdivision/license.txt
              ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/Meshless_subdivisionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Meshless_subdivisionConfig.cmake INSTALL_DESTINATION ${MESHLESS_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Meshless_subdivisionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Meshless_subdivisionConfig.cmake
              ${PROJECT_BINARY_DIR}/Meshless_subdivisionConfigVersion.cmake
        DESTINATION ${MESHLESS_CMAKE_DIR})
