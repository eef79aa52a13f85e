add_library(fibtree_engine src/tree_store.cpp src/nearest.cpp src/problem.cpp src/node_planner.cpp src/settings.cpp src/planner.cpp
                           src/outcome.cpp src/rrt.cpp src/path_check.cpp src/fibration_tree.cpp src/fibration_rrt.cpp
                           src/section_search.cpp src/search_trace.cpp src/shortcut.cpp
                           src/ompl_bridge.cpp)
add_library(fibtree::engine ALIAS fibtree_engine)
target_include_directories(fibtree_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_engine PUBLIC fibtree::spaces fibtree::collision fibtree::scheduler
                                     PRIVATE nanoflann::nanoflann ${OMPL_LIBRARIES} Boost::serialization
                                             Boost::filesystem Boost::system fibtree_options)
