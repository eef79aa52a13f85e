# Install rules and the fibtree CMake package (find_package(fibtree CONFIG)), for the installed
# prefix and for the build tree. Consumers get the same target names as the in-tree aliases.
include(CMakePackageConfigHelpers)

set(FIBTREE_LIBRARIES fibtree_spaces fibtree_collision fibtree_scheduler fibtree_engine fibtree_scenarios)
set(FIBTREE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fibtree)

# fibtree_options (warnings, sanitizer flags) reaches only the build tree's export: the libraries
# link it as $<BUILD_INTERFACE:...>.
set_target_properties(fibtree_options PROPERTIES EXPORT_NAME build_options)
install(TARGETS ${FIBTREE_LIBRARIES} fibtree_options EXPORT fibtreeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(module spaces collision scheduler engine scenarios)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY ${FIBTREE_SCENARIO_DIR}/ DESTINATION ${FIBTREE_INSTALL_SCENARIODIR})
if(TARGET fibtree)
  install(TARGETS fibtree RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT fibtreeTargets NAMESPACE fibtree:: DESTINATION ${FIBTREE_CMAKE_DIR})
export(EXPORT fibtreeTargets NAMESPACE fibtree:: FILE ${PROJECT_BINARY_DIR}/fibtreeTargets.cmake)

# Static libraries carry their private dependencies to the consumer's link line.
get_target_property(FIBTREE_LIBRARY_TYPE fibtree_engine TYPE)
if(FIBTREE_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
  set(FIBTREE_STATIC_LIBRARIES ON)
else()
  set(FIBTREE_STATIC_LIBRARIES OFF)
endif()

# Installed: every path relative to the config file, so the prefix can move.
set(FIBTREE_CONFIG_SCENARIO_DIR ${FIBTREE_INSTALL_SCENARIODIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fibtreeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/install-config/fibtreeConfig.cmake
                              INSTALL_DESTINATION ${FIBTREE_CMAKE_DIR}
                              PATH_VARS FIBTREE_CONFIG_SCENARIO_DIR)
# Build tree (fibtree_DIR=<build dir>): the catalogue in the source tree.
set(FIBTREE_CONFIG_SCENARIO_DIR ${FIBTREE_SCENARIO_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fibtreeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fibtreeConfig.cmake
                              INSTALL_DESTINATION ${PROJECT_BINARY_DIR}
                              INSTALL_PREFIX ${PROJECT_BINARY_DIR}
                              PATH_VARS FIBTREE_CONFIG_SCENARIO_DIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fibtreeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/install-config/fibtreeConfig.cmake
              ${PROJECT_BINARY_DIR}/fibtreeConfigVersion.cmake
        DESTINATION ${FIBTREE_CMAKE_DIR})
