add_library(fibtree_engine src/tree_store.cpp src/nearest.cpp src/problem.cpp src/node_planner.cpp src/settings.cpp src/planner.cpp
                           src/outcome.cpp src/rrt.cpp src/path_check.cpp src/fibration_tree.cpp src/fibration_rrt.cpp src/prioritized_fallback.cpp src/partial_map.cpp src/task_steering.cpp src/task_rrt.cpp src/partial_section.cpp src/arm_section.cpp
                           src/section_search.cpp src/prioritized_section.cpp src/parallel_section.cpp src/search_trace.cpp src/shortcut.cpp src/time_section.cpp src/time_routes.cpp src/tcp_box_sampler.cpp src/goal_postures.cpp
                           src/ompl_bridge.cpp src/drrt.cpp
                           src/ompl_planner.cpp)
add_library(fibtree::engine ALIAS fibtree_engine)
# The installed name equals the alias (fibtree::engine); public headers need C++20.
set_target_properties(fibtree_engine PROPERTIES EXPORT_NAME engine)
target_compile_features(fibtree_engine PUBLIC cxx_std_20)
target_include_directories(fibtree_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_engine PUBLIC fibtree::spaces fibtree::collision fibtree::scheduler
                                     PRIVATE nanoflann::nanoflann ${OMPL_LIBRARIES} Boost::serialization
                                             Boost::filesystem Boost::system $<BUILD_INTERFACE:fibtree_options>)
