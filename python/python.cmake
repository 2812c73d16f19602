# The Python module arap (doc/python.md), built when pybind11 and an interpreter with NumPy are found.
#
# ARAP_PYTHON: the interpreter to build for and test with. Default: Debian's /usr/bin/python3 when it
# imports NumPy, else the first python3 on PATH that does (a pyenv or virtualenv Python without NumPy
# is skipped).
# ARAP_PYTHON_INSTALL_DIR: where `cmake --install` puts the module, relative to CMAKE_INSTALL_PREFIX
# unless absolute. Default: that interpreter's platlib under the prefix (lib/python3.X/dist-packages
# for Debian's interpreter, which reads /usr/local/lib/python3.X/dist-packages; site-packages for
# the others).

set(ARAP_PYTHON "" CACHE FILEPATH "Python interpreter (with NumPy) for the module arap; empty: found")

function(arap_python_has_numpy interpreter result)
  execute_process(COMMAND "${interpreter}" -c "import numpy" RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
  if(code EQUAL 0)
    set(${result} ON PARENT_SCOPE)
  else()
    set(${result} OFF PARENT_SCOPE)
  endif()
endfunction()

set(ARAP_HAS_PYTHON OFF)
set(interpreter "${ARAP_PYTHON}")
if(NOT interpreter)
  find_program(ARAP_PATH_PYTHON3 python3)
  foreach(candidate /usr/bin/python3 ${ARAP_PATH_PYTHON3})
    if(EXISTS "${candidate}")
      arap_python_has_numpy("${candidate}" ok)
      if(ok)
        set(interpreter "${candidate}")
        break()
      endif()
    endif()
  endforeach()
endif()

if(NOT interpreter)
  message(STATUS "Python module arap: off (no python3 with NumPy found; set ARAP_PYTHON)")
else()
  arap_python_has_numpy("${interpreter}" ok)
  if(NOT ok)
    message(WARNING "Python module arap: off (ARAP_PYTHON=${interpreter} cannot import numpy)")
  else()
    set(Python_EXECUTABLE "${interpreter}")
    find_package(Python 3.7 COMPONENTS Interpreter Development.Module QUIET)
    if(Python_FOUND)
      find_package(pybind11 2.6 CONFIG QUIET)
    endif()
    if(NOT Python_FOUND)
      message(STATUS "Python module arap: off (no development files for ${interpreter}: python3-dev)")
    elseif(NOT pybind11_FOUND)
      message(STATUS "Python module arap: off (pybind11 not found: pybind11-dev)")
    else()
      set(ARAP_HAS_PYTHON ON)
    endif()
  endif()
endif()

if(ARAP_HAS_PYTHON)
  message(STATUS "Python module arap: on, for ${Python_EXECUTABLE} (Python ${Python_VERSION})")
  set(dir ${PROJECT_SOURCE_DIR}/python)
  pybind11_add_module(arap_python MODULE NO_EXTRAS ${dir}/module.cpp ${dir}/report.cpp ${dir}/readers.cpp ${dir}/arrays.cpp
                      ${dir}/session_binding.cpp ${dir}/surface.cpp ${dir}/volume.cpp)
  set_target_properties(arap_python PROPERTIES OUTPUT_NAME arap LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  # NO_EXTRAS: no link-time optimization, whose serial link costs more than it gains here.
  # The two CGAL-heavy files build on their own, in parallel; the light ones as one unit.
  set_target_properties(arap_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set_source_files_properties(${dir}/module.cpp ${dir}/report.cpp ${dir}/readers.cpp ${dir}/arrays.cpp
                              ${dir}/session_binding.cpp PROPERTIES UNITY_GROUP arap_python_light)
  target_compile_definitions(arap_python PRIVATE ARAP_VERSION="${PROJECT_VERSION}")
  if(ARAP_HAS_TETGEN)
    target_link_libraries(arap_python PRIVATE ARAP::TetGen_support)
  else()
    target_link_libraries(arap_python PRIVATE ARAP::ARAP)
  endif()
  if(TARGET ARAP_warnings)
    target_link_libraries(arap_python PRIVATE ARAP_warnings ARAP_compiled_solver)
  endif()

  if(NOT DEFINED ARAP_PYTHON_INSTALL_DIR)
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c
              "import sysconfig; p = sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '', 'base': ''}).lstrip('/'); print(p.replace('site-packages', 'dist-packages') if sysconfig.get_default_scheme() == 'posix_local' else p)"
      OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(ARAP_PYTHON_INSTALL_DIR "${platlib}" CACHE STRING "Where cmake --install puts the module arap (relative: to the prefix)")
  endif()
  install(TARGETS arap_python LIBRARY DESTINATION ${ARAP_PYTHON_INSTALL_DIR})
endif()
