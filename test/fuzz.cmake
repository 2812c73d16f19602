# Fuzz targets (test/fuzz/README.md). Always: each target linked with a replay driver, and a CTest
# test replaying its committed corpus and regression inputs. With ARAP_BUILD_FUZZERS=ON and clang:
# the libFuzzer executables fuzz_<target>, instrumented with ASan and UBSan.
option(ARAP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang and libclang-rt-dev)" OFF)
# The sanitizers the libFuzzer executables are built with; empty for plain libFuzzer builds, faster
# to compile and run (a crash is still caught, memory errors that do not crash are not).
set(ARAP_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the libFuzzer targets, comma-separated")
set(ARAP_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
include(${PROJECT_SOURCE_DIR}/examples/tool_dependencies.cmake)

function(arap_add_fuzz_target name)
  set(source ${ARAP_FUZZ_DIR}/fuzz_${name}.cpp)
  add_executable(fuzz_${name}_replay ${source} ${ARAP_FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ARAP::ARAP ARAP_compiled_solver ARAP_warnings)
  set(inputs ${ARAP_FUZZ_DIR}/corpus/${name})
  if(EXISTS ${ARAP_FUZZ_DIR}/regressions/${name})
    list(APPEND inputs ${ARAP_FUZZ_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${inputs})
  # COST: CTest starts the tests of higher cost first. A replay's time grows with its inputs, and the
  # largest replays are among the sanitizer pass's longest tests: started
  # last, as their place in the list would have them, they end the pass alone.
  set(input_files)
  foreach(folder ${inputs})
    file(GLOB_RECURSE folder_files LIST_DIRECTORIES false ${folder}/*)
    list(APPEND input_files ${folder_files})
  endforeach()
  list(LENGTH input_files input_count)
  set_tests_properties(fuzz_${name}_replay PROPERTIES TIMEOUT 900 LABELS fuzz COST ${input_count})
  if(ARAP_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "ARAP_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
    endif()
    add_executable(fuzz_${name} ${source})
    target_link_libraries(fuzz_${name} PRIVATE ARAP::ARAP ARAP_warnings)
    set(sanitizers fuzzer)
    if(ARAP_FUZZ_SANITIZERS)
      string(APPEND sanitizers ",${ARAP_FUZZ_SANITIZERS}")
    endif()
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=${sanitizers} -fno-omit-frame-pointer -g)
    if(ARAP_FUZZ_SANITIZERS MATCHES "undefined")
      target_compile_options(fuzz_${name} PRIVATE -fno-sanitize-recover=undefined)
    endif()
    target_link_options(fuzz_${name} PRIVATE -fsanitize=${sanitizers})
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

# The studio's message handler (examples/arap_studio), when the studio is built.
if(TARGET arap_studio_objects)
  arap_add_fuzz_target(studio_messages)
  target_link_libraries(fuzz_studio_messages_replay PRIVATE arap_studio_objects arap_deform_objects)
  if(TARGET fuzz_studio_messages)
    arap_add_studio_sources(fuzz_studio_messages)
  endif()
endif()
