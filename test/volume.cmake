# The volume front, its TetrahedralMesh models, the TetGen and Mesh_3 bridges. Most of these tests mesh with
# TetGen, so the executable is built only with ARAP::TetGen_support (the volume energy builders are
# tested without it, in test_builders). One translation unit: every file instantiates
# Volume_deformation_3 and the solver, so splitting them costs that work twice and, on two cores,
# does not build sooner.
if(TARGET ARAP::TetGen_support)
  set(ARAP_VOLUME_TESTS volume/energies.cpp volume/through_volume.cpp volume/tetrahedral_mesh_models.cpp
                        volume/bad_input.cpp volume/tetrahedralize.cpp volume/through_wrap.cpp
                        volume/tetrahedral_mesh_files.cpp volume/tool_tet_mesh_file.cpp volume/through_mesh_3.cpp
                        volume/rigidity_and_handles.cpp volume/rigidity_errors.cpp)
  # The sources compile as an object library, which does not wait for arap_deform: only the link
  # does (volume/tool_tet_mesh_file.cpp runs the tool). After the tool, the slowest unit of the build
  # would start last and end the build alone.
  add_library(test_volume_objects OBJECT ${ARAP_VOLUME_TESTS})
  target_link_libraries(test_volume_objects PRIVATE ARAP::ARAP ARAP_compiled_solver ARAP_warnings GTest::gtest
                                                  ARAP::TetGen_support)
  target_include_directories(test_volume_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_volume_objects PRIVATE ARAP_DATA_DIR="${ARAP_DATA_DIR}")
  arap_unity_group(test_volume_objects volume ${ARAP_VOLUME_TESTS})
  arap_add_gtest(test_volume $<TARGET_OBJECTS:test_volume_objects>)
  target_link_libraries(test_volume PRIVATE ARAP::TetGen_support)
  if(TARGET arap_deform)
    target_compile_definitions(test_volume_objects PRIVATE ARAP_DEFORM_TOOL="$<TARGET_FILE:arap_deform>")
    add_dependencies(test_volume arap_deform)
  endif()
else()
  message(STATUS "TetGen not found: test_volume is not built")
endif()
