# Deformations that fail (exit 4, nothing written), and the parts of a region that nothing holds.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_empty_roi)
  write_tiny(tiny)
  file(WRITE "${WORK}/none.sel" "0\n0\n0\n0\n0\n0\n0\n0\n0\n")
  expect_failure(4 "preprocessing failed (empty ROI)" tiny.off --sel none.sel)
endfunction()

function(tool_case_unconstrained)
  write_mesh(tet "${TET}")
  file(WRITE "${WORK}/tet.sel" "1\n1\n1\n1\n")
  expect_failure(4 "preprocessing failed (unconstrained free region)" tet.off --unconstrained-parts fail)
endfunction()

function(tool_case_intrinsic_weights)
  # Vertex 4 pushed towards vertex 8 and up: the edges around it are no longer all Delaunay.
  string(REPLACE "1 1 0\n" "1.45 1.4 0.3\n" vertices "${TINY_VERTICES}")
  write_mesh(obtuse "OFF\n9 8 0\n${vertices}${TINY_FACES}")
  expect_success(r obtuse.off --weights intrinsic-delaunay --out idt_out.off --stats idt.json)
  expect_contains("${r_err}" "intrinsic Delaunay weights:" "stderr")
  expect_json("${WORK}/idt.json" weights "intrinsic-delaunay")
  expect_finite_off("${WORK}/idt_out.off")
  expect_success(r obtuse.off --out cot_out.off --stats cot.json)
  expect_json("${WORK}/cot.json" weights "cotangent")
  expect_json("${WORK}/cot.json" intrinsic_flips 0)
  expect_failure(2 "intrinsic-delaunay" obtuse.off --weights delaunay)
endfunction()

function(tool_case_degenerate_triangle)
  # Vertex 4 moved onto the edge from vertex 0 to vertex 1: the triangle (0, 1, 4) is flat.
  string(REPLACE "1 1 0\n" "0.5 0 0\n" vertices "${TINY_VERTICES}")
  write_mesh(flat "OFF\n9 8 0\n${vertices}${TINY_FACES}")
  # It contributes no energy, said in a notice and the statistics; the result is finite.
  expect_success(r flat.off --out flat_out.off --stats flat.json)
  expect_contains("${r_err}" "1 triangle(s) of the region have zero area and contribute no energy" "stderr")
  expect_json("${WORK}/flat.json" degenerate_faces 1)
  expect_finite_off("${WORK}/flat_out.off")
  # A vertex whose every triangle is flat (all nine vertices on the x axis) is refused, named.
  string(REGEX REPLACE "([0-9]) ([0-9]) 0\n" "\\1 0 0\n" line "${TINY_VERTICES}")
  write_mesh(line "OFF\n9 8 0\n${line}${TINY_FACES}")
  expect_failure(4 "has zero area, so nothing determines its cell's rotation" line.off)
endfunction()

function(tool_case_isolated_vertex)
  # A vertex in no face: free, nothing determines it (exit 4, named); fixed, it stays where it is.
  write_mesh(iso "OFF\n10 8 0\n${TINY_VERTICES}5 5 5\n${TINY_FACES}")
  file(WRITE "${WORK}/iso.sel" "${TINY_SEL}1\n")
  expect_failure(4 "the free region containing vertex 9 has no fixed or control vertex" iso.off
                 --unconstrained-parts fail)
  # By default such a part stays where it is, with a notice.
  expect_success(r iso.off --out iso_kept.off)
  expect_contains("${r_err}" "1 part(s) of the region, 1 vertices in all, have no fixed or handle vertex" "stderr")
  file(STRINGS "${WORK}/iso_kept.off" lines)
  list(GET lines 12 last_vertex)
  if(NOT last_vertex STREQUAL "5 5 5")
    fail("the kept isolated vertex moved to '${last_vertex}'")
  endif()
  file(WRITE "${WORK}/iso.sel" "${TINY_SEL}0\n")
  expect_success(r iso.off --out iso_out.off --quiet)
  file(STRINGS "${WORK}/iso_out.off" lines)
  list(GET lines 12 last_vertex) # after OFF, the counts, a blank line and vertices 0 to 8
  if(NOT last_vertex STREQUAL "5 5 5")
    fail("the fixed isolated vertex moved to '${last_vertex}'")
  endif()
endfunction()

function(tool_case_component_without_constraint)
  # Two components; the second is all free: exit 4 naming one of its vertices.
  set(vertices "${TINY_VERTICES}5 0 0\n6 0 0\n5 1 0\n")
  write_mesh(two "OFF\n12 9 0\n${vertices}${TINY_FACES}3 9 10 11\n")
  file(WRITE "${WORK}/two.sel" "${TINY_SEL}1\n1\n1\n")
  expect_failure(4 "the free region containing vertex 9 has no fixed or control vertex" two.off
                 --unconstrained-parts fail)
  # By default it stays where it is, named in a notice and counted in the statistics.
  expect_success(r two.off --out two_out.off --stats two.json)
  expect_contains("${r_err}" "1 part(s) of the region, 3 vertices in all" "stderr")
  expect_json("${WORK}/two.json" kept_parts 1)
  expect_json("${WORK}/two.json" kept_part_vertices 3)
  file(STRINGS "${WORK}/two_out.off" lines)
  list(SUBLIST lines 12 3 kept) # after OFF, the counts, a blank line and vertices 0 to 8
  if(NOT kept STREQUAL "5 0 0;6 0 0;5 1 0")
    fail("the kept component moved to '${kept}'")
  endif()
endfunction()
