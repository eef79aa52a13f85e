# A project outside fibtree's tree that uses it the two documented ways:
#   find_package:     cmake -S . -B b -DCMAKE_PREFIX_PATH=<fibtree prefix or build dir>
#   add_subdirectory: cmake -S . -B b -DFIBTREE_SOURCE=<fibtree source tree>
# No C++ standard is set here: fibtree's targets must ask for C++20 themselves.
cmake_minimum_required(VERSION 3.22)
project(fibtree_consumer LANGUAGES CXX)

set(FIBTREE_SOURCE "" CACHE PATH "fibtree source tree to add_subdirectory (empty: find_package)")
if(FIBTREE_SOURCE)
  set(build_type_before "$CACHE{CMAKE_BUILD_TYPE}")
  add_subdirectory(${FIBTREE_SOURCE} fibtree EXCLUDE_FROM_ALL)
  # As a subproject fibtree must leave the parent's cache alone and build only its libraries.
  if(NOT "$CACHE{CMAKE_BUILD_TYPE}" STREQUAL "${build_type_before}")
    message(FATAL_ERROR "fibtree changed the parent's CMAKE_BUILD_TYPE to '$CACHE{CMAKE_BUILD_TYPE}'")
  endif()
  if(FIBTREE_BUILD_TESTS OR FIBTREE_BUILD_PERF OR FIBTREE_BUILD_CLI OR FIBTREE_BUILD_PYTHON)
    message(FATAL_ERROR "fibtree as a subproject should default its tests, perf, CLI and Python to OFF")
  endif()
else()
  find_package(fibtree 0.1 CONFIG REQUIRED)
  message(STATUS "fibtree ${fibtree_VERSION} from ${fibtree_DIR}; catalogue ${FIBTREE_SCENARIO_DIR}")
endif()
find_package(TBB REQUIRED)

add_executable(fibtree_consumer main.cpp)
target_link_libraries(fibtree_consumer PRIVATE fibtree::scenarios TBB::tbb)
# Installed next to a shared-library fibtree (BUILD_SHARED_LIBS=ON), it finds the libraries.
set_target_properties(fibtree_consumer PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS fibtree_consumer)
