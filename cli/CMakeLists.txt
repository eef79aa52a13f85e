# The CLI's pieces live in a small library so that tests can drive them without a process.
add_library(fibtree_cli_lib STATIC report.cpp svg.cpp bench.cpp campaign.cpp run_table.cpp)
target_include_directories(fibtree_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fibtree_cli_lib PUBLIC fibtree::scenarios nlohmann_json::nlohmann_json PRIVATE yaml-cpp fibtree_options)

add_executable(fibtree main.cpp)
target_link_libraries(fibtree PRIVATE fibtree_cli_lib CLI11::CLI11 fibtree_options)
