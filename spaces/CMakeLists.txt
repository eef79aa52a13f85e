add_library(fibtree_spaces src/space.cpp src/reeds_shepp.cpp src/hopf.cpp)
add_library(fibtree::spaces ALIAS fibtree_spaces)
# The installed name equals the alias (fibtree::spaces); public headers need C++20.
set_target_properties(fibtree_spaces PROPERTIES EXPORT_NAME spaces)
target_compile_features(fibtree_spaces PUBLIC cxx_std_20)
target_include_directories(fibtree_spaces PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# OMPL supplies the Reeds-Shepp solver; it stays private (the public header only forward-declares).
target_include_directories(fibtree_spaces PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_spaces PRIVATE $<BUILD_INTERFACE:fibtree_options> ${OMPL_LIBRARIES})
