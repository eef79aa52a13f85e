# Microbenchmarks (Google Benchmark). Run: build/bin/fibtree_micro --benchmark_counters_tabular=true
add_executable(fibtree_micro micro.cpp)
target_link_libraries(fibtree_micro PRIVATE fibtree::scenarios benchmark::benchmark fibtree_options)
target_compile_definitions(fibtree_micro PRIVATE FIBTREE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
