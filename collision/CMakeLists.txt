add_library(fibtree_collision src/world.cpp src/robot.cpp src/checker.cpp src/kinematics.cpp)
add_library(fibtree::collision ALIAS fibtree_collision)
target_include_directories(fibtree_collision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fibtree_collision PUBLIC fibtree::spaces Eigen3::Eigen PRIVATE fcl fibtree_options)
