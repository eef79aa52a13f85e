# libFuzzer targets (FIBTREE_FUZZ=ON, clang only). The fibtree libraries are instrumented with
# fuzzer-no-link (coverage) + ASan + UBSan through fibtree_options; only the target links libFuzzer.
add_executable(fibtree_fuzz_scenario scenario_loader_fuzzer.cpp)
target_link_libraries(fibtree_fuzz_scenario PRIVATE fibtree::scenarios fibtree_options)
target_link_options(fibtree_fuzz_scenario PRIVATE -fsanitize=fuzzer)
