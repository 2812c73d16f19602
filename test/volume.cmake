# The volume front, its TetrahedralMesh models and the TetGen bridge. Most of these tests mesh with
# TetGen, so the executable is built only with ARAP::TetGen_support (the volume energy builders are
# tested without it, in test_builders). Two translation units, so that two cores build them at once:
# the energies, and everything else.
if(TARGET ARAP::TetGen_support)
  set(ARAP_VOLUME_ENERGY_TESTS volume/energies.cpp volume/through_volume.cpp)
  set(ARAP_VOLUME_OTHER_TESTS volume/tetrahedral_mesh_models.cpp volume/bad_input.cpp volume/tetrahedralize.cpp)
  arap_add_gtest(test_volume ${ARAP_VOLUME_ENERGY_TESTS} ${ARAP_VOLUME_OTHER_TESTS})
  target_link_libraries(test_volume PRIVATE ARAP::TetGen_support)
  arap_unity_group(test_volume volume_energies ${ARAP_VOLUME_ENERGY_TESTS})
  arap_unity_group(test_volume volume_others ${ARAP_VOLUME_OTHER_TESTS})
else()
  message(STATUS "TetGen not found: test_volume is not built")
endif()
