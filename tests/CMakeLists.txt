include(GoogleTest)

# One executable per area keeps rebuilds small; all run under ctest.
function(fibtree_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fibtree_cli_lib GTest::gtest_main fibtree_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FIBTREE_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/../shared/reference/fibrationtrees-data"
                                              FIBTREE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

fibtree_test(space_test space_conformance_test.cpp)
fibtree_test(nearest_test nearest_test.cpp)
fibtree_test(collision_test collision_test.cpp)
fibtree_test(planner_test planner_test.cpp)
fibtree_test(cli_bad_input_test cli_bad_input_test.cpp)
target_compile_definitions(cli_bad_input_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(cli_bad_input_test fibtree)
fibtree_test(ompl_bridge_test ompl_bridge_test.cpp)
target_link_libraries(ompl_bridge_test PRIVATE fibtree::engine ${OMPL_LIBRARIES})
target_include_directories(ompl_bridge_test PRIVATE ${OMPL_INCLUDE_DIRS})
fibtree_test(maze_coverage_test maze_coverage_test.cpp)
fibtree_test(bench_test bench_test.cpp)
