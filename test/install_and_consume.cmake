# Installs the package into a temporary prefix, then configures, builds and runs a consumer project
# that finds it with find_package(ARAP REQUIRED). The Python module is left out: nothing is built
# here, and test/python.cmake installs it on its own.
file(REMOVE_RECURSE ${BINARY_DIR})
set(prefix ${BINARY_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}/package -G ${GENERATOR} -DCMAKE_INSTALL_PREFIX=${prefix}
    -DARAP_BUILD_TESTS=OFF -DARAP_BUILD_EXAMPLES=OFF -DARAP_BUILD_BENCHMARKS=OFF -DARAP_BUILD_PYTHON=OFF
    -DARAP_BUILD_DOC=OFF)
run(${CMAKE_COMMAND} --install ${BINARY_DIR}/package)
# No build type: no optimisation and no debug information, the consumer's compile is most of this
# test's time, and what it checks (the installed headers and the targets' usage requirements) does
# not depend on the flags.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${BINARY_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=)
run(${CMAKE_COMMAND} --build ${BINARY_DIR}/consumer)
run(${BINARY_DIR}/consumer/consumer ${SOURCE_DIR}/data/botsch08/cactus.off)
message(STATUS "consumer built and ran against ${prefix}")
