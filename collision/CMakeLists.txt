add_library(fibtree_collision src/world.cpp src/robot.cpp src/checker.cpp src/kinematics.cpp)
add_library(fibtree::collision ALIAS fibtree_collision)
# The installed name equals the alias (fibtree::collision); public headers need C++20.
set_target_properties(fibtree_collision PROPERTIES EXPORT_NAME collision)
target_compile_features(fibtree_collision PUBLIC cxx_std_20)
target_include_directories(fibtree_collision PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fibtree_collision PUBLIC fibtree::spaces Eigen3::Eigen PRIVATE fcl $<BUILD_INTERFACE:fibtree_options>)
