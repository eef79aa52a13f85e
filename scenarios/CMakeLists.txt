add_library(fibtree_scenarios src/loader.cpp src/catalogue.cpp src/urdf_import.cpp)
add_library(fibtree::scenarios ALIAS fibtree_scenarios)
# The installed name equals the alias (fibtree::scenarios); public headers need C++20.
set_target_properties(fibtree_scenarios PROPERTIES EXPORT_NAME scenarios)
target_compile_features(fibtree_scenarios PUBLIC cxx_std_20)
target_include_directories(fibtree_scenarios PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The catalogue is looked up next to the installed library or program first (relocatable), then in
# the source tree (build tree use).
file(RELATIVE_PATH FIBTREE_SCENARIO_DIR_FROM_LIB ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_PREFIX}/${FIBTREE_INSTALL_SCENARIODIR})
file(RELATIVE_PATH FIBTREE_SCENARIO_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${FIBTREE_INSTALL_SCENARIODIR})
file(RELATIVE_PATH FIBTREE_SCENARIO_DIR_FROM_PYTHON ${CMAKE_INSTALL_PREFIX}/${FIBTREE_INSTALL_PYTHONDIR}/fibtree
     ${CMAKE_INSTALL_PREFIX}/${FIBTREE_INSTALL_SCENARIODIR})
set_source_files_properties(src/catalogue.cpp PROPERTIES COMPILE_DEFINITIONS
  "FIBTREE_SCENARIO_DIR=\"${FIBTREE_SCENARIO_DIR}\";FIBTREE_SCENARIO_DIR_FROM_LIB=\"${FIBTREE_SCENARIO_DIR_FROM_LIB}\";FIBTREE_SCENARIO_DIR_FROM_BIN=\"${FIBTREE_SCENARIO_DIR_FROM_BIN}\";FIBTREE_SCENARIO_DIR_FROM_PYTHON=\"${FIBTREE_SCENARIO_DIR_FROM_PYTHON}\"")
target_link_libraries(fibtree_scenarios PUBLIC fibtree::engine PRIVATE yaml-cpp assimp::assimp ${urdfdom_LIBRARIES} $<BUILD_INTERFACE:fibtree_options>)
target_include_directories(fibtree_scenarios PRIVATE ${urdfdom_INCLUDE_DIRS})
