add_library(fibtree_spaces src/space.cpp src/reeds_shepp.cpp)
add_library(fibtree::spaces ALIAS fibtree_spaces)
target_include_directories(fibtree_spaces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OMPL supplies the Reeds-Shepp solver; it stays private (the public header only forward-declares).
target_include_directories(fibtree_spaces PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fibtree_spaces PRIVATE fibtree_options ${OMPL_LIBRARIES})
