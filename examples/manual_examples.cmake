# The examples the manual includes (doc/*.md, \snippet). Each checks its own result and returns
# non-zero on failure; CTest runs each of them (label "example", under 10 s each).
# Few translation units on purpose: each CGAL-heavy one costs 30-60 s to build.
set(ARAP_MANUAL_EXAMPLES ex_surface_mesh ex_polyhedron_point_map ex_sr_arap ex_c3t3)
if(TARGET ARAP::TetGen_support)
  list(APPEND ARAP_MANUAL_EXAMPLES ex_volume_tetgen)
else()
  message(STATUS "TetGen not found: ex_volume_tetgen is not built")
endif()

if(BUILD_TESTING OR ARAP_BUILD_TESTS)
  enable_testing() # examples/ is added before the top level enables testing
endif()
foreach(example ${ARAP_MANUAL_EXAMPLES})
  add_executable(${example} ${CMAKE_CURRENT_LIST_DIR}/${example}.cpp)
  if(example STREQUAL "ex_volume_tetgen")
    target_link_libraries(${example} PRIVATE ARAP::TetGen_support ARAP_warnings)
  else()
    target_link_libraries(${example} PRIVATE ARAP::ARAP ARAP_warnings)
  endif()
  target_compile_definitions(${example} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # -O1: each runs in two seconds at most (under load), and -O3's optimisation is nearly half of each
  # build (-ftime-report).
  target_compile_options(${example} PRIVATE $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU,Clang>>:-O1>)
  if(BUILD_TESTING OR ARAP_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND ${example})
    set_tests_properties(example_${example} PROPERTIES TIMEOUT 900 LABELS example) # generous: sanitizer builds run 10-20x slower
  endif()
endforeach()
