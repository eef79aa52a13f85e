add_library(fibtree_spaces src/space.cpp)
add_library(fibtree::spaces ALIAS fibtree_spaces)
target_include_directories(fibtree_spaces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fibtree_spaces PRIVATE fibtree_options)
