# Installs fibtree into PREFIX and imports the installed Python package from there (ctest
# Python.Installed): it must find the installed catalogue and solve a built-in scenario.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${FIBTREE_BINARY_DIR} --prefix ${PREFIX} OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
file(REAL_PATH ${PREFIX}/${SCENARIODIR} expected)
set(script [[
import sys, fibtree
expected = sys.argv[1]
assert fibtree.__file__.startswith(sys.argv[2]), fibtree.__file__
assert fibtree.catalogue_dir() == expected, (fibtree.catalogue_dir(), expected)
r = fibtree.solve(fibtree.load("disks-in-crossing"), threads=2, seed=1)
assert r.solved and fibtree.check(fibtree.load("disks-in-crossing"), r.path), r
print("installed module:", fibtree.__file__, "catalogue:", fibtree.catalogue_dir())
]])
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PYTHONDIR}
                        ${PYTHON} -c "${script}" ${expected} ${PREFIX}/${PYTHONDIR}
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc)  # not the build tree's package
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed Python package failed (${rc})")
endif()
