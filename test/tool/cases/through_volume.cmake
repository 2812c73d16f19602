# Surfaces deformed through their volume, with TetGen (test/tool.cmake reads this file only when
# the tool links ARAP::TetGen_support): the energies, the switches, the meshers, the wrap, the failures.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_tet_spokes)
  expect_tet_energy(tet-spokes "${CACTUS}" ${CACTUS_VERTICES} ${CACTUS_FACES})
  expect_json_null("${WORK}/t.json" alpha)
endfunction()

function(tool_case_tet_spokes_and_rims)
  expect_tet_energy(tet-spokes-and-rims "${CACTUS}" ${CACTUS_VERTICES} ${CACTUS_FACES} --threads 1)
  file(RENAME "${WORK}/t.off" "${WORK}/threads_1.off")
  # Bit for bit the same with two threads, and the plain iteration gives another result.
  expect_success(r "${CACTUS}.off" --energy tet-spokes-and-rims --iterations 20 --tolerance 0 --threads 2
                 --out threads_2.off --quiet)
  expect_same_file("${WORK}/threads_1.off" "${WORK}/threads_2.off")
  expect_success(r "${CACTUS}.off" --energy tet-spokes-and-rims --iterations 20 --tolerance 0 --accelerate none
                 --out none.off --stats none.json --quiet)
  expect_json("${WORK}/none.json" accelerate none)
  expect_json("${WORK}/none.json" fallbacks 0)
  expect_different_files("${WORK}/threads_1.off" "${WORK}/none.off")
  expect_non_increasing_trace("${WORK}/none.json")
endfunction()

function(tool_case_tet_elements)
  # The cylinder has near-coplanar faces: the self-intersection check before TetGen must be exact.
  expect_tet_energy(tet-elements "${CYLINDER}" ${CYLINDER_VERTICES} ${CYLINDER_FACES})
endfunction()

function(tool_case_tet_sr_arap)
  expect_tet_energy(tet-sr-arap "${CACTUS}" ${CACTUS_VERTICES} ${CACTUS_FACES})
  expect_json("${WORK}/t.json" alpha 0.02)
  expect_json("${WORK}/t.json" sr_update jacobi)
  file(RENAME "${WORK}/t.off" "${WORK}/default_alpha.off")
  expect_success(r "${CACTUS}.off" --energy tet-sr-arap --iterations 20 --tolerance 0 --alpha 0.5 --out alpha.off
                 --stats alpha.json --quiet)
  expect_json("${WORK}/alpha.json" alpha 0.5)
  expect_different_files("${WORK}/alpha.off" "${WORK}/default_alpha.off")
endfunction()

function(tool_case_tet_switches)
  # --tetgen replaces the switches: a volume bound (a) makes more, smaller tetrahedra.
  set(common "${CACTUS}.off" --energy tet-spokes --iterations 3 --tolerance 0 --quiet)
  expect_success(r ${common} --out d.off --stats d.json)
  expect_success(r ${common} --tetgen pzJYq2a1e-6Q --out a.off --stats a.json)
  expect_json("${WORK}/a.json" tetgen_switches pzJYq2a1e-6Q)
  json_get(default_tets "${WORK}/d.json" tets)
  json_get(bounded_tets "${WORK}/a.json" tets)
  if(NOT bounded_tets GREATER default_tets)
    fail("--tetgen pzJYq2a1e-6Q made ${bounded_tets} tetrahedra, the default ${default_tets}")
  endif()
  expect_cactus_off("${WORK}/a.off")
  # The switches as typed for the tetgen program (leading dash) are the same switches.
  expect_success(r ${common} --tetgen=-${DEFAULT_TETGEN_SWITCHES} --out dash.off --stats dash.json)
  expect_json("${WORK}/dash.json" tetgen_switches ${DEFAULT_TETGEN_SWITCHES})
  expect_same_file("${WORK}/d.off" "${WORK}/dash.off")
  # Without Q TetGen talks, but standard output stays empty.
  expect_success(r "${CACTUS}.off" --energy tet-spokes --iterations 3 --tetgen pzJYq2 --out talk.off)
  if(NOT r_out STREQUAL "")
    fail("TetGen wrote on standard output:\n${r_out}")
  endif()
  expect_success(r "${CACTUS}.off" --energy tet-spokes --iterations 3 --tetgen pzJYq2 --out talk.off --quiet)
  if(NOT r_out STREQUAL "" OR NOT r_err STREQUAL "")
    fail("--quiet printed something:\n${r_out}${r_err}")
  endif()
endfunction()

function(tool_case_tet_notes)
  expect_success(r "${CACTUS}.off" --energy tet-spokes --iterations 2 --alpha 0.5 --out a.off)
  expect_contains("${r_err}" "--alpha only affects --energy sr-arap and tet-sr-arap" "stderr")
  expect_contains("${r_err}" "TetGen: " "stderr")
  expect_success(r "${CACTUS}.off" --iterations 2 --tetgen pq1.5 --out s.off)
  expect_contains("${r_err}" "--tetgen only affects the tet-* energies" "stderr")
  expect_success(r "${CACTUS}.off" --iterations 2 --out plain.off --quiet)
  expect_same_file("${WORK}/s.off" "${WORK}/plain.off")
endfunction()

function(tool_case_tet_mesher_cgal)
  # CGAL's Mesh_3 in place of TetGen (--mesher cgal): the cactus deformed through its volume, the plain
  # iteration's energy never rising; the statistics name the mesher and its criteria, not TetGen's.
  expect_success(r "${CACTUS}.off" --energy tet-elements --mesher cgal --iterations 20 --tolerance 0 --accelerate none
                 --out c.off --stats c.json)
  expect_contains("${r_err}" "tetrahedralizing the inside with CGAL's Mesh_3" "stderr")
  expect_contains("${r_err}" "Mesh_3: " "stderr")
  expect_cactus_off("${WORK}/c.off")
  expect_finite_off("${WORK}/c.off")
  expect_json("${WORK}/c.json" mesher cgal)
  expect_json("${WORK}/c.json" volume_path surface)
  expect_json_null("${WORK}/c.json" tetgen_switches)
  expect_json_null("${WORK}/c.json" tetgen_seconds)
  json_get(criteria "${WORK}/c.json" mesh_3_criteria)
  expect_contains("${criteria}" "cell_size " "mesh_3_criteria")
  json_get(tet_vertices "${WORK}/c.json" tet_vertices)
  json_get(moved "${WORK}/c.json" max_displacement)
  if(NOT tet_vertices GREATER CACTUS_VERTICES OR NOT moved GREATER 0)
    fail("c.json: ${tet_vertices} tet vertices, max_displacement ${moved}")
  endif()
  expect_non_increasing_trace("${WORK}/c.json")
  # TetGen stays the default, and the two meshers give different tetrahedral meshes of one solid.
  expect_success(r "${CACTUS}.off" --energy tet-elements --iterations 20 --tolerance 0 --accelerate none --out t.off
                 --stats t.json --quiet)
  expect_json("${WORK}/t.json" mesher tetgen)
  expect_json_null("${WORK}/t.json" mesh_3_criteria)
  expect_different_files("${WORK}/c.off" "${WORK}/t.off")
  # Surface energies and tetrahedral mesh files mesh nothing: the option is noted and ignored.
  expect_success(r "${CACTUS}.off" --iterations 2 --mesher cgal --out s.off --stats s.json)
  expect_contains("${r_err}" "--mesher only affects the tet-* energies" "stderr")
  expect_json_null("${WORK}/s.json" mesher)
  # exit 2: an unknown mesher, and the TetGen-only options with Mesh_3.
  expect_failure(2 "--mesher: gmsh not in {tetgen,cgal}" --energy tet-elements --mesher gmsh)
  expect_failure(2 "use --mesher tetgen for them" --energy tet-elements --mesher cgal --wrap)
  expect_failure(2 "--mesher cgal does not run TetGen" --energy tet-elements --mesher cgal --tetgen pq2)
  # exit 3: an open surface; Mesh_3 does not fall back on the (TetGen) wrap.
  expect_failure(3 "cannot tetrahedralize the inside: the surface is not closed" "${DATA}/botsch08/bar.off"
                 --energy tet-elements --mesher cgal)
  expect_failure(3 "--mesher tetgen deforms such a surface through its alpha wrap" "${DATA}/botsch08/bar.off"
                 --energy tet-elements --mesher cgal)
endfunction()

function(tool_case_tet_bad_switches)
  expect_failure(2 "the maximum volume after 'a' must be greater than 0" --energy tet-spokes --tetgen pa0)
  expect_failure(2 "the radius-edge ratio after 'q' must be at least 1" --energy tet-spokes --tetgen pq0.5)
  expect_failure(2 "must include 'p'" --energy tet-spokes --tetgen zq2)
  expect_failure(2 "switch 'h' cannot be used here" --energy tet-spokes --tetgen ph)
endfunction()

function(tool_case_tet_open_mesh)
  # The bar is open: it bounds no volume, so its alpha wrap's does; the output is the bar, moved.
  expect_success(r "${DATA}/botsch08/bar.off" --energy tet-elements --iterations 3 --out t.off --stats t.json)
  expect_contains("${r_err}" "TetGen cannot mesh the surface as it is (the surface is not closed" "stderr")
  expect_contains("${r_err}" "alpha wrap (alpha " "stderr")
  expect_off_counts("${WORK}/t.off" 6084 12106)
  expect_json("${WORK}/t.json" volume_path wrap)
  json_get(wrap_faces "${WORK}/t.json" wrap_faces)
  json_get(moved "${WORK}/t.json" max_displacement)
  if(NOT wrap_faces GREATER 0 OR NOT moved GREATER 0)
    fail("t.json: wrap_faces ${wrap_faces}, max_displacement ${moved}")
  endif()
  expect_failure(2 "--wrap-alpha: Value -1 not in range" "${DATA}/botsch08/bar.off" --energy tet-elements --wrap-alpha -1)
endfunction()

function(tool_case_tet_quad_faces)
  # A cube of six quads: TetGen meshes triangles only, the wrap takes the quads; the output keeps them.
  file(WRITE "${WORK}/cube.off"
       "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
       "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
  file(WRITE "${WORK}/cube.sel" "0\n0\n2\n2\n0\n0\n2\n2\n")
  file(WRITE "${WORK}/cube.def" "${TINY_DEF}")
  expect_success(r cube.off --energy tet-elements --iterations 3 --out cube_out.off --stats t.json)
  expect_contains("${r_err}" "the surface has polygon faces, which TetGen does not mesh: deforming through its alpha wrap"
                  "stderr")
  expect_json("${WORK}/t.json" volume_path wrap)
  expect_off_counts("${WORK}/cube_out.off" 8 6)
  file(READ "${WORK}/cube_out.off" cube_text)
  string(REGEX MATCH "\n4 +1 +2 +6 +5[ \r]*\n" quad_line "${cube_text}")
  if(NOT quad_line)
    fail("the quad 1 2 6 5 is not in the output:\n${cube_text}")
  endif()
endfunction()

function(tool_case_tet_self_intersecting)
  # Two closed tetrahedra, the second shifted into the first.
  file(WRITE "${WORK}/two.off"
       "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.2 0.2 0.2\n1.2 0.2 0.2\n0.2 1.2 0.2\n0.2 0.2 1.2\n"
       "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n")
  file(WRITE "${WORK}/two.sel" "0\n1\n1\n2\n0\n1\n1\n2\n")
  file(WRITE "${WORK}/two.def" "${TINY_DEF}")
  # TetGen refuses it; the wrap of the two is one solid.
  expect_success(r two.off --energy tet-elements --iterations 3 --stats t.json)
  expect_contains("${r_err}" "TetGen cannot mesh the surface as it is (the surface self-intersects" "stderr")
  expect_json("${WORK}/t.json" volume_path wrap)
endfunction()

function(tool_case_tet_empty_roi)
  string(REPEAT "0\n" ${CACTUS_VERTICES} zeros)
  file(WRITE "${WORK}/none.sel" "${zeros}")
  expect_failure(4 "preprocessing failed (empty ROI)" "${CACTUS}.off" --sel none.sel --energy tet-spokes)
endfunction()

function(tool_case_tet_unconstrained)
  # A closed tetrahedron, all free: nothing holds the volume in place.
  write_mesh(tet "${TET}")
  file(WRITE "${WORK}/tet.sel" "1\n1\n1\n1\n")
  expect_failure(4 "deformation through the volume failed (unconstrained free region)" tet.off
                 --energy tet-spokes-and-rims)
endfunction()

function(tool_case_tet_meshing_crash)
  # The meshing runs first in a child process: a signal there (here the kernel's at the CPU time
  # limit of 3 s, which the child inherits and counts from the fork; the wrap of the cactus with
  # this small alpha takes minutes, reading it well under a second) is exit 4 with the signal named,
  # and the existing output untouched.
  file(WRITE "${WORK}/out.off" "existing\n")
  execute_process(COMMAND sh -c "ulimit -t 3 && exec \"$0\" \"$@\"" "${TOOL}" "${CACTUS}.off" --sel "${CACTUS}.sel"
                          --def "${CACTUS}.def" --energy tet-elements --wrap --wrap-alpha 0.002 --out out.off
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc STREQUAL "4")
    fail("exit '${rc}' instead of 4; stderr:\n${err}")
  endif()
  expect_contains("${err}" "the alpha wrap or TetGen crashed on this surface (signal " "stderr")
  expect_contains("${err}" "nothing was written" "stderr")
  file(READ "${WORK}/out.off" kept)
  if(NOT kept STREQUAL "existing\n")
    fail("out.off changed")
  endif()
  expect_no_temporaries()
endfunction()

function(tool_case_tet_isolated_outside_wrap)
  # CGAL's cube-ouvert: an open box and a vertex in no face above it, outside the wrap of the faces.
  # The box deforms through the wrap; the lone vertex, a handle, goes to its target.
  file(WRITE "${WORK}/box.off"
       "OFF\n9 10 0\n-1 -1 -1\n-1 1 -1\n1 1 -1\n1 -1 -1\n-1 -1 1\n-1 1 1\n1 1 1\n1 -1 1\n1 2 1\n"
       "3 0 1 3\n3 3 1 2\n3 0 4 1\n3 1 4 5\n3 3 2 7\n3 7 2 6\n3 4 0 3\n3 7 4 3\n3 6 4 7\n3 6 5 4\n")
  file(WRITE "${WORK}/box.sel" "0\n2\n2\n0\n0\n2\n2\n0\n2\n")
  file(WRITE "${WORK}/box.def" "1 0 0 0.5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
  expect_success(r box.off --energy tet-elements --iterations 3 --out box_out.off --stats t.json)
  expect_contains("${r_err}" "note: 1 mesh vertices are in no face and outside the wrap" "stderr")
  expect_json("${WORK}/t.json" volume_path wrap)
  file(STRINGS "${WORK}/box_out.off" lines)
  list(GET lines 11 lone) # OFF, the counts, an empty line, vertices 0 to 8
  string(REGEX REPLACE "[ \t]+" ";" lone "${lone}")
  list(GET lone 0 x)
  list(GET lone 1 y)
  if(NOT x EQUAL 1.5 OR NOT y EQUAL 2)
    fail("the lone handle is at ${lone}, not at its target 1.5 2 1")
  endif()
endfunction()

# The whole energy through the volume: --rigidity of ones changes nothing to the bit (the inside takes
# its nearest surface vertex's weight, a tetrahedron the mean of its corners'); soft and point handles
# run, and the statistics split the energy as on the surface. Three runs through TetGen; Python's
# test_handle_energies.py compares each option with the library to the bit.
function(tool_case_tet_rigidity_and_handles)
  file(WRITE "${WORK}/ones.rig" "")
  foreach(i RANGE 1 ${CYLINDER_VERTICES})
    file(APPEND "${WORK}/ones.rig" "1\n")
  endforeach()
  set(common "${CYLINDER}.off" --energy tet-elements --iterations 6 --tolerance 0 --accelerate none --quiet)
  expect_success(r ${common} --out plain.off)
  expect_success(r ${common} --out ones.off --rigidity ones.rig --stats ones.json)
  expect_same_file("${WORK}/plain.off" "${WORK}/ones.off")
  expect_json("${WORK}/ones.json" rigidity ones.rig)
  # Face 480 is in the region of interest (its three vertices free).
  file(WRITE "${WORK}/points.txt" "480 0.2 0.3 0.5 0 0 0 1\n")
  expect_success(r ${common} --out soft.off --soft-handles 1 --point-handles points.txt --stats soft.json)
  expect_json("${WORK}/soft.json" soft_handles 1.0)
  expect_json("${WORK}/soft.json" point_handles points.txt)
  json_get(handle_energy "${WORK}/soft.json" final_handle_energy)
  if(NOT handle_energy GREATER 0)
    fail("soft handles through the volume: final_handle_energy ${handle_energy}")
  endif()
  expect_different_files("${WORK}/plain.off" "${WORK}/soft.off")
  file(WRITE "${WORK}/far.txt" "${CYLINDER_FACES} 1 0 0 0 0 0 1\n")
  expect_failure(3 "is not a face index below the mesh's ${CYLINDER_FACES} faces" ${common} --point-handles far.txt)
  expect_failure(2 "--weights applies to the surface energies only" ${common} --weights uniform)
endfunction()
