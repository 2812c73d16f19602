# Two uses:
#   cmake -DLOG=<doxygen warning log> -P check_warnings.cmake
#       fails if the log is not empty (the last step of the `doc` target);
#   cmake -DBUILD_DIR=<build dir> -P check_warnings.cmake
#       rebuilds the `doc` target from scratch and fails if it fails (the CTest test `manual`).
if(DEFINED BUILD_DIR)
  file(REMOVE ${BUILD_DIR}/doc/doxygen.stamp)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target doc RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    if(EXISTS ${BUILD_DIR}/doc/doxygen_warnings.log)
      file(READ ${BUILD_DIR}/doc/doxygen_warnings.log warnings)
    endif()
    message(FATAL_ERROR "The manual does not build without warnings:\n${warnings}")
  endif()
  return()
endif()
if(EXISTS "${LOG}")
  file(READ "${LOG}" warnings)
  string(STRIP "${warnings}" warnings)
  if(NOT warnings STREQUAL "")
    message(FATAL_ERROR "Doxygen warnings (the manual must build without any):\n${warnings}")
  endif()
endif()
