# arap_deform under valgrind's memcheck: no invalid read or write, no use of an uninitialised value,
# no definite leak, and the exit status the run should have. Run as
#   cmake -DVALGRIND=<valgrind> -DTOOL=<arap_deform> -DWORK=<dir> -DEXPECT=<status> -DARGS=<a|b|...> -P memcheck.cmake
cmake_minimum_required(VERSION 3.19)
foreach(variable VALGRIND TOOL WORK EXPECT ARGS)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "memcheck.cmake: define ${variable}")
  endif()
endforeach()
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# 99: what valgrind returns when it found an error, distinct from every status of the tool.
execute_process(COMMAND "${VALGRIND}" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
                        --show-leak-kinds=definite --track-origins=yes -q "${TOOL}" ${ARGS}
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc STREQUAL "99")
  message(FATAL_ERROR "memcheck found errors in arap_deform ${ARGS}:\n${err}")
endif()
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "arap_deform ${ARGS} exited with '${rc}' under valgrind instead of ${EXPECT}:\n${err}")
endif()
