# A tool built without TetGen (test/tool.cmake reads this file only then): the tet-* energies
# through Mesh_3 alone.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_volume_energy_unsupported)
  foreach(energy tet-spokes tet-spokes-and-rims tet-elements tet-sr-arap)
    expect_failure(2 "energy '${energy}' deforms through the volume, but this build has no TetGen support"
                   --energy ${energy})
  endforeach()
endfunction()

function(tool_case_tet_mesher_cgal_only)
  # A build without TetGen: Mesh_3 is the tet-* energies' only mesher, and it deforms the cactus.
  expect_success(r "${CACTUS}.off" --energy tet-elements --mesher cgal --iterations 20 --tolerance 0 --accelerate none
                 --out c.off --stats c.json --quiet)
  expect_cactus_off("${WORK}/c.off")
  expect_json("${WORK}/c.json" mesher cgal)
  expect_non_increasing_trace("${WORK}/c.json")
  expect_failure(2 "pass --mesher cgal to mesh with CGAL's Mesh_3" --energy tet-elements)
endfunction()
