# `cmake --install` of the build into a temporary prefix, then the module imported from the
# documented place under it (ARAP_PYTHON_INSTALL_DIR) by the interpreter it was built for.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
if(IS_ABSOLUTE "${MODULE_DIR}")
  message(STATUS "ARAP_PYTHON_INSTALL_DIR is absolute (${MODULE_DIR}): the module was not installed under the prefix")
  return()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${MODULE_DIR} PYTHONNOUSERSITE=1 ${PYTHON} -c
                        "import arap, os, sys; p = os.path.realpath(arap.__file__); assert p.startswith(os.path.realpath(sys.argv[1])), p; print(p)"
                        ${PREFIX}/${MODULE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed module does not import (${rc}):\n${out}\n${err}")
endif()
message(STATUS "installed and imported: ${out}")
