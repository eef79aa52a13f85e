# The Python module: build/python/fibtree/ is an importable package (PYTHONPATH=build/python).
# Debian's numpy and pytest are visible only to the system interpreter, so prefer it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built and tested for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(fibtree_python MODULE src/module.cpp)
set_target_properties(fibtree_python PROPERTIES OUTPUT_NAME _fibtree
                                                LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fibtree)
target_link_libraries(fibtree_python PRIVATE fibtree::scenarios $<BUILD_INTERFACE:fibtree_options>)
configure_file(fibtree/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/fibtree/__init__.py COPYONLY)
if(FIBTREE_INSTALL)
  install(TARGETS fibtree_python LIBRARY DESTINATION ${FIBTREE_INSTALL_PYTHONDIR}/fibtree)
  install(FILES fibtree/__init__.py DESTINATION ${FIBTREE_INSTALL_PYTHONDIR}/fibtree)
endif()

if(FIBTREE_BUILD_TESTS)
  add_test(NAME Python.Bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Bindings PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
  if(FIBTREE_INSTALL)
    # The installed package, run from a temporary prefix, reads the installed catalogue.
    add_test(NAME Python.Installed
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DFIBTREE_BINARY_DIR=${PROJECT_BINARY_DIR}
                     -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed -DPYTHONDIR=${FIBTREE_INSTALL_PYTHONDIR}
                     -DSCENARIODIR=${FIBTREE_INSTALL_SCENARIODIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed.cmake)
  endif()
endif()
