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
  # volume/tool_tet_mesh_file.cpp runs the tool (the build's slowest unit must not wait for it).
  set(tool)
  if(TARGET arap_deform)
    set(tool arap_deform)
  endif()
  arap_add_gtest(test_volume ${ARAP_VOLUME_TESTS} RUNS ${tool})
  target_link_libraries(test_volume_objects PUBLIC ARAP::TetGen_support)
  arap_unity_group(test_volume_objects volume ${ARAP_VOLUME_TESTS})
  if(tool)
    target_compile_definitions(test_volume_objects PRIVATE ARAP_DEFORM_TOOL="$<TARGET_FILE:arap_deform>")
  endif()
else()
  message(STATUS "TetGen not found: test_volume is not built")
endif()
