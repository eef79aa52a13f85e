add_library(fibtree_scheduler src/scheduler.cpp src/stop_token.cpp src/quantum_sizer.cpp)
add_library(fibtree::scheduler ALIAS fibtree_scheduler)
target_include_directories(fibtree_scheduler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fibtree_scheduler PUBLIC fibtree::spaces TBB::tbb PRIVATE fibtree_options)
