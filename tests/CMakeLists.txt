include(GoogleTest)

# One executable per area keeps rebuilds small; all run under ctest.
function(fibtree_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fibtree_cli_lib GTest::gtest_main fibtree_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FIBTREE_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference/fibrationtrees-data"
                                              FIBTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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
fibtree_test(fibration_test fibration_test.cpp)
target_include_directories(fibration_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fibtree_test(reference_files_test reference_files_test.cpp)
fibtree_test(fibration_integration_test fibration_integration_test.cpp)
fibtree_test(reeds_shepp_test reeds_shepp_test.cpp)
target_include_directories(reeds_shepp_test PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(reeds_shepp_test PRIVATE ${OMPL_LIBRARIES})
fibtree_test(parallel_test parallel_test.cpp)
fibtree_test(urdf_robot_test urdf_robot_test.cpp)
fibtree_test(limits_test limits_test.cpp)
fibtree_test(stop_token_test stop_token_test.cpp)
fibtree_test(cli_check_test cli_check_test.cpp)
target_compile_definitions(cli_check_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(cli_check_test fibtree)
# The Makefile's TSan run builds only TSAN_TARGETS: every test it selects must live in one of them.
find_program(FIBTREE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FIBTREE_PYTHON3 AND FIBTREE_SANITIZE STREQUAL "" AND NOT FIBTREE_FUZZ)
  add_test(NAME Makefile.TsanTargetsHoldEveryTSanTest
           COMMAND ${FIBTREE_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-tsan-targets.py ${PROJECT_SOURCE_DIR}/Makefile
                   ${PROJECT_BINARY_DIR})
endif()
# The soak program with a small N (perf/soak.cpp; the full 10^4 is run by hand).
if(TARGET fibtree_soak)
  add_test(NAME SoakProgram.ThreeHundredSolves COMMAND fibtree_soak --solves 300 --warmup 100)
endif()
fibtree_test(fuzz_regressions_test fuzz_regressions_test.cpp)
target_include_directories(fuzz_regressions_test PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
fibtree_test(baselines_test baselines_test.cpp)
target_include_directories(baselines_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${OMPL_INCLUDE_DIRS})
fibtree_test(taskspace_test taskspace_test.cpp)
target_include_directories(taskspace_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(taskspace_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(taskspace_test fibtree)
# Issue 13: the paper's mode, the tail remedies, the search trace, path shortcutting.
fibtree_test(tails_test tails_test.cpp)
fibtree_test(fallback_stall_test fallback_stall_test.cpp)
target_include_directories(tails_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(tails_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(tails_test fibtree)
fibtree_test(shortcut_budget_test shortcut_budget_test.cpp)
target_include_directories(shortcut_budget_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fibtree_test(parallel_section_test parallel_section_test.cpp)
target_include_directories(parallel_section_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
# fibtree view pages in headless Chromium (WebGL on SwiftShader); screenshots in build/view-test/.
fibtree_test(view_browser_test view_browser_test.cpp)
target_compile_definitions(view_browser_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>"
                           FIBTREE_VIEW_TEST_DIR="${PROJECT_BINARY_DIR}/view-test"
                           FIBTREE_THREE_JS="${FIBTREE_THREE_DIR}/three.min.js")
add_dependencies(view_browser_test fibtree)

# Issue 12: the front-end's SE3Robot and MobileCarDisk classes (scenario files, planning, the CLI).
fibtree_test(robot_classes_test robot_classes_test.cpp)
target_include_directories(robot_classes_test PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)
target_compile_definitions(robot_classes_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(robot_classes_test fibtree)

# Fibration-RRT as an OMPL planner (engine/include/fibtree/engine/ompl_planner.hpp).
fibtree_test(ompl_planner_test ompl_planner_test.cpp)
target_include_directories(ompl_planner_test PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_planner_test PRIVATE ${OMPL_LIBRARIES})

# The CMake package from a project outside the tree (tests/consumer): installed to a temporary
# prefix, from the build tree, and as a subdirectory. Not in sanitizer or fuzz builds: the
# consumer is built without their runtime.
if(FIBTREE_SANITIZE STREQUAL "" AND NOT FIBTREE_FUZZ)
if(FIBTREE_INSTALL)
  foreach(mode install build-tree)
    add_test(NAME CMakePackage.Consumer-${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DFIBTREE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DFIBTREE_BINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode}
                     -DBUILD_TYPE=$<CONFIG> -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  endforeach()
endif()
add_test(NAME CMakePackage.Consumer-subdirectory
         COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DFIBTREE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DFIBTREE_BINARY_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-subdirectory
                 -DBUILD_TYPE=$<CONFIG> -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DPIC=${CMAKE_POSITION_INDEPENDENT_CODE} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
endif()
# Issue 11, time: timed robots, moving obstacles, time goals and the time fiber.
fibtree_test(time_test time_test.cpp)
target_include_directories(time_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(time_test PRIVATE FIBTREE_CLI_PATH="$<TARGET_FILE:fibtree>")
add_dependencies(time_test fibtree)
# Issue 11, the Hopf fibration (spaces/hopf.hpp).
fibtree_test(hopf_test hopf_test.cpp)
# Issue 13, forest: the rest-pose fiber hint (engine/src/fiber_rest.hpp).
fibtree_test(fiber_rest_test fiber_rest_test.cpp)
target_include_directories(fiber_rest_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fibtree_test(prioritized_section_test prioritized_section_test.cpp)
target_include_directories(prioritized_section_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
fibtree_test(broad_phase_test broad_phase_test.cpp)
