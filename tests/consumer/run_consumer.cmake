# Builds and runs the consumer project one way; ctest calls it (tests/CMakeLists.txt).
#   cmake -DMODE=install|build-tree|subdirectory -DFIBTREE_SOURCE_DIR=... -DFIBTREE_BINARY_DIR=...
#         -DWORK_DIR=... [-DBUILD_TYPE=Release] [-DLAUNCHER=ccache] [-DPIC=ON] -P run_consumer.cmake
# install:      cmake --install fibtree into WORK_DIR/prefix, find_package from there; the consumer
#               is installed next to it and must read the installed catalogue.
# build-tree:   find_package with fibtree_DIR = fibtree's build tree.
# subdirectory: add_subdirectory(fibtree) in the consumer, as shared libraries (BUILD_SHARED_LIBS=ON):
#               the two package modes cover the static libraries.
foreach(var MODE FIBTREE_SOURCE_DIR FIBTREE_BINARY_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " line "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${line}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(args -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_INSTALL_PREFIX=${prefix})
if(LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(MODE STREQUAL "install")
  run(${CMAKE_COMMAND} --install ${FIBTREE_BINARY_DIR} --prefix ${prefix})
  foreach(file bin/fibtree share/fibtree/scenarios/disks-in-crossing.yaml include/fibtree/engine/planner.hpp)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "cmake --install did not install ${file}")
    endif()
  endforeach()
  list(APPEND args -DCMAKE_PREFIX_PATH=${prefix})
elseif(MODE STREQUAL "build-tree")
  list(APPEND args -Dfibtree_DIR=${FIBTREE_BINARY_DIR})
elseif(MODE STREQUAL "subdirectory")
  list(APPEND args -DFIBTREE_SOURCE=${FIBTREE_SOURCE_DIR} -DBUILD_SHARED_LIBS=ON)
  # The same code generation as the enclosing build, so that a compiler cache can serve it.
  if(PIC)
    list(APPEND args -DCMAKE_POSITION_INDEPENDENT_CODE=ON)
  endif()
else()
  message(FATAL_ERROR "MODE must be install, build-tree or subdirectory")
endif()

run(${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${WORK_DIR}/build ${args})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
if(MODE STREQUAL "install")
  # Installed program and installed consumer: both must find the installed catalogue, wherever
  # the prefix is (nothing of the build or source tree baked in first).
  run(${CMAKE_COMMAND} --install ${WORK_DIR}/build)
  execute_process(COMMAND ${prefix}/bin/fibtree list OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
  file(REAL_PATH ${prefix}/share/fibtree/scenarios installed_catalogue)
  string(FIND "${listing}" "catalogue: ${installed_catalogue}\n" at)
  if(NOT rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "installed fibtree list (${rc}) does not read ${installed_catalogue}:\n${listing}")
  endif()
  run(${prefix}/bin/fibtree solve disks-in-crossing --seed 1 --threads 2 --output ${WORK_DIR}/result.json)
  run(${prefix}/bin/fibtree_consumer ${installed_catalogue})
else()
  if(MODE STREQUAL "subdirectory")
    file(GLOB_RECURSE shared_libraries ${WORK_DIR}/build/fibtree/*libfibtree_engine.so)
    if(NOT shared_libraries)
      message(FATAL_ERROR "BUILD_SHARED_LIBS=ON did not build fibtree's engine as a shared library")
    endif()
  endif()
  run(${WORK_DIR}/build/fibtree_consumer ${FIBTREE_SOURCE_DIR}/scenarios/data)
endif()
