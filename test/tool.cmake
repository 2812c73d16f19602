# Tests of the arap_deform command-line tool, all labelled "tool": ctest -L tool
if(NOT TARGET arap_deform)
  message(STATUS "arap_deform tests skipped: the tool is not built (ARAP_BUILD_EXAMPLES is OFF)")
  return()
endif()

# The headers that need no CGAL (atomic output, JSON text, strict OFF/PLY/OBJ reading), tested directly.
add_executable(test_arap_deform_io ${CMAKE_CURRENT_LIST_DIR}/tool/test_arap_deform_io.cpp)
target_include_directories(test_arap_deform_io PRIVATE ${PROJECT_SOURCE_DIR}/examples/arap_deform)
target_link_libraries(test_arap_deform_io PRIVATE ARAP_warnings GTest::gtest GTest::gtest_main
                                                  nlohmann_json::nlohmann_json)
target_compile_features(test_arap_deform_io PRIVATE cxx_std_17)
gtest_discover_tests(test_arap_deform_io TEST_PREFIX "tool_io." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS tool TIMEOUT 300)

# The child-process meshing of the tet-* energies (examples/arap_deform/child_meshing.h), on the tool's objects.
if(TARGET ARAP::TetGen_support)
  add_executable(test_child_meshing ${CMAKE_CURRENT_LIST_DIR}/tool/child_meshing.cpp)
  arap_use_tool_dependencies(test_child_meshing)
  target_link_libraries(test_child_meshing PRIVATE ARAP_warnings GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_child_meshing TEST_PREFIX "tool_child_meshing." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS tool TIMEOUT 300)
endif()

# The tool itself, one process per case; tool/tool_test.cmake writes each case's fixtures.
if(CMAKE_VERSION VERSION_LESS 3.19)
  message(STATUS "arap_deform command-line tests skipped: they need CMake 3.19 (string(JSON))")
  return()
endif()
# One test per case function of tool/cases/<section>.cmake (tool_case_<name>()), found there: a
# case is declared once, where it is written. The tet-* energies deform through the volume with
# TetGen when the tool links ARAP::TetGen_support (examples/tool.cmake); otherwise only with
# --mesher cgal (Mesh_3), and the default is a usage error.
set(ARAP_TOOL_TEST_SECTIONS runs usage_errors input_errors deformation_failures output_errors tet_mesh_files)
if(TARGET ARAP::TetGen_support)
  list(APPEND ARAP_TOOL_TEST_SECTIONS through_volume)
else()
  list(APPEND ARAP_TOOL_TEST_SECTIONS without_tetgen)
endif()
foreach(section IN LISTS ARAP_TOOL_TEST_SECTIONS)
  set(file ${CMAKE_CURRENT_LIST_DIR}/tool/cases/${section}.cmake)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} declarations REGEX "^function\\(tool_case_[a-z0-9_]+\\)")
  foreach(declaration IN LISTS declarations)
    string(REGEX REPLACE "^function\\(tool_case_([a-z0-9_]+)\\).*$" "\\1" case "${declaration}")
    add_test(NAME tool_${case}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:arap_deform> -DDATA=${PROJECT_SOURCE_DIR}/data
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tool/${case} -DSECTION=${section} -DCASE=${case}
                     -P ${CMAKE_CURRENT_LIST_DIR}/tool/tool_test.cmake)
    set_tests_properties(tool_${case} PROPERTIES LABELS tool TIMEOUT 600) # sanitizer builds run 10-20x slower
  endforeach()
endforeach()

# The tool under valgrind's memcheck (test/tool/memcheck.cmake): a surface run, a run through the
# volume, a run that fails on its input. Labelled memcheck; a few minutes in all.
find_program(ARAP_VALGRIND valgrind)
function(arap_add_memcheck name status)
  string(JOIN "|" arguments ${ARGN}) # a list separator that survives the command line
  add_test(NAME tool_memcheck_${name}
           COMMAND ${CMAKE_COMMAND} -DVALGRIND=${ARAP_VALGRIND} -DTOOL=$<TARGET_FILE:arap_deform>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/memcheck/${name} -DEXPECT=${status} "-DARGS=${arguments}"
                   -P ${CMAKE_CURRENT_LIST_DIR}/tool/memcheck.cmake)
  set_tests_properties(tool_memcheck_${name} PROPERTIES LABELS "tool;memcheck" TIMEOUT 900)
endfunction()
if(ARAP_VALGRIND)
  set(cactus ${PROJECT_SOURCE_DIR}/data/botsch08/cactus)
  arap_add_memcheck(surface 0 ${cactus}.off --iterations 5 --out out.off --stats out.json --quiet)
  arap_add_memcheck(failure 3 ${cactus}.off --sel ${PROJECT_SOURCE_DIR}/data/botsch08/bar.sel --out out.off --quiet)
  if(TARGET ARAP::TetGen_support)
    arap_add_memcheck(volume 0 ${cactus}.off --energy tet-spokes-and-rims --iterations 5 --out out.off --quiet)
  endif()
else()
  message(STATUS "valgrind not found: no memcheck tests of arap_deform")
endif()
