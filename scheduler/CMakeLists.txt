add_library(fibtree_scheduler src/scheduler.cpp src/stop_token.cpp src/quantum_sizer.cpp)
add_library(fibtree::scheduler ALIAS fibtree_scheduler)
# The installed name equals the alias (fibtree::scheduler); public headers need C++20.
set_target_properties(fibtree_scheduler PROPERTIES EXPORT_NAME scheduler)
target_compile_features(fibtree_scheduler PUBLIC cxx_std_20)
target_include_directories(fibtree_scheduler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fibtree_scheduler PUBLIC fibtree::spaces TBB::tbb PRIVATE $<BUILD_INTERFACE:fibtree_options>)
