# Tests of the Python module arap (test/python/, pytest), one CTest test per file, labelled
# "python": ctest -L python. They run the module from the build folder (PYTHONPATH), compare with
# the arap_deform tool, and check that `cmake --install` puts an importable module in place.
if(NOT TARGET arap_python)
  return()
endif()
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "Python tests skipped: ${Python_EXECUTABLE} cannot import pytest (python3-pytest)")
  return()
endif()
set(environment "PYTHONPATH=$<TARGET_FILE_DIR:arap_python>" "ARAP_DATA_DIR=${ARAP_DATA_DIR}" "PYTHONDONTWRITEBYTECODE=1")
if(TARGET arap_deform)
  list(APPEND environment "ARAP_DEFORM=$<TARGET_FILE:arap_deform>")
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name} COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -rs ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${environment}" LABELS python TIMEOUT 1800)
endforeach()

add_test(NAME python.install
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/python_install
                 -DMODULE_DIR=${ARAP_PYTHON_INSTALL_DIR} -DPYTHON=${Python_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/python/install_and_import.cmake)
set_tests_properties(python.install PROPERTIES LABELS python TIMEOUT 300)

# The example the README and the manual point to runs as documented.
add_test(NAME python.example_drag COMMAND "${Python_EXECUTABLE}" ${PROJECT_SOURCE_DIR}/examples/python/drag.py
                                          ${ARAP_DATA_DIR}/botsch08)
set_tests_properties(python.example_drag PROPERTIES ENVIRONMENT "${environment}" LABELS python TIMEOUT 300)
