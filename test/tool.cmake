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
set(ARAP_TOOL_TEST_CASES
    help default_run verbose progress_terminal quiet stats zero_iterations tolerance energies threads formats precision replace_existing
    anderson anderson_energy tiny rigidity_and_handles
    # exit 2: usage
    unknown_energy bad_iterations bad_tolerance bad_alpha bad_threads bad_sr_update bad_accelerate
    unknown_option two_meshes bad_out_extension out_is_input
    # exit 3: invalid input
    missing_mesh mesh_is_directory unsupported_mesh garbled_off empty_off nan_coordinate overflowing_coordinate
    non_finite_homogeneous truncated_off extra_data_off fractional_index index_out_of_range quad_face repeated_vertex
    non_manifold_edge non_manifold_vertex inconsistent_orientation nan_obj obj_bad_index garbled_ply missing_selection selection_count
    selection_status missing_transform transform_count transform_values
    ply_property_before_element truncated_ply ply_huge_count truncated_obj infinite_coordinate selection_negative
    transform_non_finite bad_rigidity bad_point_handles
    # exit 4: the deformation fails
    empty_roi unconstrained degenerate_triangle intrinsic_weights isolated_vertex component_without_constraint
    # finite results from unusual but valid input
    duplicated_vertices huge_coordinates tiny_coordinates
    # exit 5: unwritable output
    out_directory_missing out_is_directory stats_unwritable
    # tetrahedral mesh files, deformed as they are (no TetGen): success, then exit 2, 3, 4
    tet_mesh_file tet_mesh_formats tet_mesh_options tet_mesh_inverted tet_mesh_inverted_output tet_mesh_degenerate tet_mesh_index_out_of_range
    tet_mesh_truncated tet_mesh_bad_formats)
# The tet-* energies deform through the volume with TetGen when the tool links ARAP::TetGen_support
# (examples/tool.cmake); otherwise only with --mesher cgal (Mesh_3), and the default is a usage error.
if(TARGET ARAP::TetGen_support)
  list(APPEND ARAP_TOOL_TEST_CASES
       tet_spokes tet_spokes_and_rims tet_elements tet_sr_arap tet_switches tet_notes tet_mesher_cgal
       # exit 2, 3, 4
       tet_bad_switches tet_open_mesh tet_quad_faces tet_self_intersecting tet_empty_roi tet_unconstrained
       tet_meshing_crash tet_isolated_outside_wrap)
else()
  list(APPEND ARAP_TOOL_TEST_CASES volume_energy_unsupported tet_mesher_cgal_only)
endif()
foreach(case IN LISTS ARAP_TOOL_TEST_CASES)
  add_test(NAME tool_${case}
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:arap_deform> -DDATA=${PROJECT_SOURCE_DIR}/data
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tool/${case} -DCASE=${case}
                   -P ${CMAKE_CURRENT_LIST_DIR}/tool/tool_test.cmake)
  set_tests_properties(tool_${case} PROPERTIES LABELS tool TIMEOUT 600) # sanitizer builds run 10-20x slower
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
