# Microbenchmarks (Google Benchmark). Run: build/bin/fibtree_micro --benchmark_counters_tabular=true
add_executable(fibtree_micro micro.cpp)
target_link_libraries(fibtree_micro PRIVATE fibtree::scenarios benchmark::benchmark fibtree_options)
target_compile_definitions(fibtree_micro PRIVATE FIBTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Thread scaling with CPU-time normalisation: build/bin/fibtree_scaling disks-in-maze --tree none
add_executable(fibtree_scaling scaling.cpp)
target_link_libraries(fibtree_scaling PRIVATE fibtree::scenarios fibtree_options)

# Cancel latency (trip -> solve() return): build/bin/fibtree_cancel_latency reeds-shepp-decomposition
add_executable(fibtree_cancel_latency cancel_latency.cpp)
target_link_libraries(fibtree_cancel_latency PRIVATE fibtree::scenarios fibtree_options)

# Soak: thousands of short solves in one process, every path re-checked, resident memory tracked.
# Run: build/bin/fibtree_soak --solves 10000 (ctest runs 300 as SoakProgram.ThreeHundredSolves).
add_executable(fibtree_soak soak.cpp)
target_link_libraries(fibtree_soak PRIVATE fibtree::scenarios fibtree_options)

# Fibration-RRT next to OMPL's RRT in ompl::tools::Benchmark:
# build/bin/fibtree_ompl_benchmark multi-disks --runs 10 --time-limit 10
add_executable(fibtree_ompl_benchmark ompl_benchmark.cpp)
target_include_directories(fibtree_ompl_benchmark PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_ompl_benchmark PRIVATE fibtree::scenarios ${OMPL_LIBRARIES} fibtree_options)

# Cost of the OMPL wrapper (and, with perf/layer_cost.py, of Python) over the plain C++ call:
# build/bin/fibtree_layer_cost multi-disks-decomposition --runs 20
add_executable(fibtree_layer_cost layer_cost.cpp)
target_include_directories(fibtree_layer_cost PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_layer_cost PRIVATE fibtree::scenarios ${OMPL_LIBRARIES} fibtree_options)
