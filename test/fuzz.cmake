# Fuzz targets (test/fuzz/README.md). Always: each target linked with a replay driver, and a CTest
# test replaying its committed corpus and regression inputs. With ARAP_BUILD_FUZZERS=ON and clang:
# the libFuzzer executables fuzz_<target>, instrumented with ASan and UBSan.
option(ARAP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang and libclang-rt-dev)" OFF)
set(ARAP_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
include(${PROJECT_SOURCE_DIR}/examples/tool_dependencies.cmake)

function(arap_add_fuzz_target name)
  set(source ${ARAP_FUZZ_DIR}/fuzz_${name}.cpp)
  add_executable(fuzz_${name}_replay ${source} ${ARAP_FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ARAP::ARAP ARAP_warnings)
  set(inputs ${ARAP_FUZZ_DIR}/corpus/${name})
  if(EXISTS ${ARAP_FUZZ_DIR}/regressions/${name})
    list(APPEND inputs ${ARAP_FUZZ_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${inputs})
  set_tests_properties(fuzz_${name}_replay PROPERTIES TIMEOUT 900 LABELS fuzz)
  if(ARAP_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "ARAP_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
    endif()
    add_executable(fuzz_${name} ${source})
    target_link_libraries(fuzz_${name} PRIVATE ARAP::ARAP ARAP_warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                                -fno-omit-frame-pointer -g)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endfunction()

arap_add_fuzz_target(selection)
arap_add_fuzz_target(transform)
arap_add_fuzz_target(tet_mesh_file)
arap_add_fuzz_target(arap_deform)
arap_use_tool_dependencies(fuzz_arap_deform_replay)
if(TARGET fuzz_arap_deform)
  arap_add_tool_sources(fuzz_arap_deform) # instrumented like the target itself
endif()
