# Invalid input files: exit 3, nothing written.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_missing_mesh)
  expect_failure(3 "cannot open mesh no_such_mesh.off: no such file" no_such_mesh.off)
endfunction()

function(tool_case_mesh_is_directory)
  file(MAKE_DIRECTORY "${WORK}/dir.off")
  expect_failure(3 "it is a directory" dir.off)
endfunction()

function(tool_case_unsupported_mesh)
  write_tiny(tiny)
  file(RENAME "${WORK}/tiny.off" "${WORK}/tiny.xyz")
  expect_failure(3 "unsupported format '.xyz'" tiny.xyz --sel tiny.sel --def tiny.def)
endfunction()

function(tool_case_garbled_off)
  write_mesh(garbled "this is not a mesh\n")
  expect_failure(3 "garbled.off:1: 'this' is not an OFF header" garbled.off)
endfunction()

function(tool_case_empty_off)
  write_mesh(empty "")
  expect_failure(3 "empty.off: the file is empty" empty.off)
endfunction()

function(tool_case_nan_coordinate)
  string(REPLACE "1 1 0\n" "1 nan 0\n" vertices "${TINY_VERTICES}")
  write_mesh(nan "OFF\n9 8 0\n${vertices}${TINY_FACES}")
  expect_failure(3 "nan.off:7: coordinate 'nan' of vertex 4 is not a finite number" nan.off)
endfunction()

function(tool_case_overflowing_coordinate)
  string(REPLACE "1 1 0\n" "1 1e999 0\n" vertices "${TINY_VERTICES}")
  write_mesh(big "OFF\n9 8 0\n${vertices}${TINY_FACES}")
  expect_failure(3 "coordinate '1e999' of vertex 4 is not a finite number" big.off)
endfunction()

function(tool_case_non_finite_homogeneous)
  # Homogeneous OFF: w = 0 parses fine but makes an infinite point, which the reader lets through.
  string(REGEX REPLACE "\n" " 1\n" vertices "${TINY_VERTICES}")
  string(REPLACE "1 1 0 1\n" "1 1 0 0\n" vertices "${vertices}")
  write_mesh(homogeneous "4OFF\n9 8 0\n${vertices}${TINY_FACES}")
  expect_failure(3 "homogeneous.off: vertex 4 has a non-finite coordinate" homogeneous.off)
endfunction()

function(tool_case_truncated_off)
  write_mesh(truncated "OFF\n9 8 0\n${TINY_VERTICES}3 0 1 4\n")
  expect_failure(3 "the file ends after 1 of the 8 faces its header declares" truncated.off)
endfunction()

function(tool_case_extra_data_off)
  write_mesh(extra "OFF\n9 8 0\n${TINY_VERTICES}${TINY_FACES}3 2 5 8\n")
  expect_failure(3 "unexpected data after the 9 vertices and 8 faces the header declares" extra.off)
endfunction()

function(tool_case_fractional_index)
  string(REPLACE "3 0 1 4\n" "3 0 1 4.5\n" faces "${TINY_FACES}")
  write_mesh(fraction "OFF\n9 8 0\n${TINY_VERTICES}${faces}")
  expect_failure(3 "face 0: vertex index '4.5' is not a non-negative integer" fraction.off)
endfunction()

function(tool_case_index_out_of_range)
  string(REPLACE "3 4 8 7\n" "3 4 8 9\n" faces "${TINY_FACES}")
  write_mesh(range "OFF\n9 8 0\n${TINY_VERTICES}${faces}")
  expect_failure(3 "face 7: vertex index 9 is out of range (the file has 9 vertices)" range.off)
endfunction()

function(tool_case_quad_face)
  # A quad among triangles deforms, written back as a quad; STL, which stores triangles, refuses it.
  write_mesh(quad "OFF\n9 7 0\n${TINY_VERTICES}3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n4 3 4 7 6\n3 4 5 8\n3 4 8 7\n")
  expect_success(r quad.off --out quad_out.off --quiet)
  expect_off_counts("${WORK}/quad_out.off" 9 7)
  file(READ "${WORK}/quad_out.off" quad_text)
  string(REGEX MATCH "\n4 +3 +4 +7 +6[ \r]*\n" quad_line "${quad_text}")
  if(NOT quad_line)
    fail("the quad 3 4 7 6 is not in the output:\n${quad_text}")
  endif()
  expect_failure(3 "face 4 has 4 vertices; --out quad_out.stl is STL, which stores triangles only" quad.off
                 --out quad_out.stl)
endfunction()

function(tool_case_repeated_vertex)
  string(REPLACE "3 0 1 4\n" "3 0 1 1\n" faces "${TINY_FACES}")
  write_mesh(repeated "OFF\n9 8 0\n${TINY_VERTICES}${faces}")
  expect_failure(3 "face 0 uses a vertex twice" repeated.off)
endfunction()

function(tool_case_non_manifold_edge)
  # A ninth triangle on the edge 1 -> 4, which two triangles already share: CGAL's repair splits the
  # edge's vertices into copies that share their positions; the output has the file's vertices and faces.
  write_mesh(fin "OFF\n10 9 0\n${TINY_VERTICES}1 0.5 1\n${TINY_FACES}3 1 4 9\n")
  file(APPEND "${WORK}/fin.sel" "1\n")
  expect_success(r fin.off --out fin_out.off --stats fin.json --quiet)
  expect_off_counts("${WORK}/fin_out.off" 10 9)
  expect_finite_off("${WORK}/fin_out.off")
  json_get(copies "${WORK}/fin.json" vertex_copies)
  if(copies LESS 1)
    fail("the fin's edge was not split: vertex_copies ${copies}")
  endif()
endfunction()

function(tool_case_non_manifold_vertex)
  # Two triangles touching at vertex 0 only, a bow tie: each keeps its one-ring, vertex 0 is one point
  # between them, pulled up by both handles; the output is the file's two triangles.
  file(WRITE "${WORK}/bowtie.off" "OFF\n5 2 0\n0 0 0\n1 0.2 0\n0.4 1 0\n-1 -0.2 0\n-0.4 -1 0\n3 0 1 2\n3 0 3 4\n")
  file(WRITE "${WORK}/bowtie.sel" "1\n0\n2\n0\n2\n")
  file(WRITE "${WORK}/bowtie.def" "${TINY_DEF}")
  expect_success(r bowtie.off --out bowtie_out.off --stats bowtie.json)
  expect_contains("${r_err}" "copies of vertices where separate sheets of faces meet" "the notice")
  expect_json("${WORK}/bowtie.json" vertex_copies 1)
  expect_json("${WORK}/bowtie.json" vertices 5)
  expect_off_counts("${WORK}/bowtie_out.off" 5 2)
  file(READ "${WORK}/bowtie_out.off" text)
  if(NOT text MATCHES "\n3 +0 +1 +2[ \r]*\n3 +0 +3 +4[ \r]*\n")
    fail("the output does not have the file's two faces:\n${text}")
  endif()
  string(REGEX MATCH "\n5 2 0[ \r]*\n+([^\n]*)\n" centre "${text}")
  separate_arguments(centre UNIX_COMMAND "${CMAKE_MATCH_1}")
  list(GET centre 2 z)
  if(NOT z GREATER 0.01 OR NOT z LESS 0.5)
    fail("vertex 0 should rise between its fixed neighbours and the handles (z in (0, 0.5)), is at ${centre}")
  endif()
endfunction()

function(tool_case_inconsistent_orientation)
  # Face 5 turned against its neighbours: CGAL's repair turns it back for the computation, so the
  # positions are those of the consistent grid, bit for bit; the output keeps the file's face.
  write_tiny(tiny)
  string(REPLACE "3 3 7 6\n" "3 3 6 7\n" faces "${TINY_FACES}")
  write_mesh(turned "OFF\n9 8 0\n${TINY_VERTICES}${faces}")
  expect_success(r tiny.off --out tiny_out.off --quiet)
  expect_success(r turned.off --out turned_out.off --stats turned.json)
  expect_contains("${r_err}" "1 face(s) turned to agree with their neighbours" "the notice")
  expect_json("${WORK}/turned.json" reoriented_faces 1)
  expect_json("${WORK}/turned.json" vertex_copies 0)
  file(READ "${WORK}/tiny_out.off" consistent)
  file(READ "${WORK}/turned_out.off" turned)
  string(REGEX REPLACE "\n3( +)3( +)6( +)7" "\n3\\13\\27\\36" turned_back "${turned}")
  if(turned_back STREQUAL turned)
    fail("the output lost the file's face 3 6 7:\n${turned}")
  endif()
  if(NOT turned_back STREQUAL consistent)
    fail("the turned grid deformed differently:\n${turned}\nthe consistent one:\n${consistent}")
  endif()
endfunction()

function(tool_case_nan_obj)
  file(WRITE "${WORK}/nan.obj" "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")
  file(WRITE "${WORK}/nan.sel" "0\n1\n2\n")
  file(WRITE "${WORK}/nan.def" "${TINY_DEF}")
  expect_failure(3 "nan.obj:3: coordinate 'nan' of vertex 2 is not a finite number" nan.obj)
endfunction()

function(tool_case_obj_bad_index)
  file(WRITE "${WORK}/bad.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
  file(WRITE "${WORK}/bad.sel" "0\n1\n2\n")
  file(WRITE "${WORK}/bad.def" "${TINY_DEF}")
  expect_failure(3 "face 0: vertex index 4 refers to a vertex not defined before it" bad.obj)
endfunction()

function(tool_case_garbled_ply)
  file(WRITE "${WORK}/bad.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                               "property double z\nend_header\nnot numbers at all\n")
  file(WRITE "${WORK}/bad.sel" "0\n1\n2\n")
  file(WRITE "${WORK}/bad.def" "${TINY_DEF}")
  expect_failure(3 "cannot read mesh bad.ply: not a valid ply file" bad.ply)
endfunction()

function(tool_case_ply_property_before_element)
  # Found by fuzz_arap_deform: CGAL's PLY reader reads past an empty vector on this header.
  file(WRITE "${WORK}/bad.ply" "ply\nformat ascii 1.0\nproperty double x\nelement vertex 3\nend_header\n0 0 0\n")
  file(WRITE "${WORK}/bad.sel" "0\n1\n2\n")
  file(WRITE "${WORK}/bad.def" "${TINY_DEF}")
  expect_failure(3 "bad.ply:3: a property before any element" bad.ply)
endfunction()

function(tool_case_truncated_ply)
  # A binary PLY cut short: the header declares 9 vertices of 24 bytes, the file holds 10 bytes.
  file(WRITE "${WORK}/cut.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 9\nproperty double x\n"
                               "property double y\nproperty double z\nelement face 8\n"
                               "property list uchar int vertex_indices\nend_header\n0123456789")
  file(WRITE "${WORK}/cut.sel" "${TINY_SEL}")
  file(WRITE "${WORK}/cut.def" "${TINY_DEF}")
  expect_failure(3 "cut.ply: the header declares more elements than the file holds" cut.ply)
endfunction()

function(tool_case_ply_huge_count)
  # A count CGAL would reserve memory for before reading a byte.
  file(WRITE "${WORK}/huge.ply" "ply\nformat ascii 1.0\nelement vertex 999999999999999999\nproperty double x\n"
                                "property double y\nproperty double z\nend_header\n0 0 0\n")
  file(WRITE "${WORK}/huge.sel" "0\n")
  file(WRITE "${WORK}/huge.def" "${TINY_DEF}")
  expect_failure(3 "more elements than the file holds" huge.ply)
endfunction()

function(tool_case_truncated_obj)
  file(WRITE "${WORK}/cut.obj" "v 0 0 0\nv 1 0 0\nv 0 1")
  file(WRITE "${WORK}/cut.sel" "0\n1\n2\n")
  file(WRITE "${WORK}/cut.def" "${TINY_DEF}")
  expect_failure(3 "cut.obj:3: vertex 2 has 2 coordinates instead of 3" cut.obj)
endfunction()

function(tool_case_infinite_coordinate)
  string(REPLACE "1 1 0\n" "1 -inf 0\n" vertices "${TINY_VERTICES}")
  write_mesh(inf "OFF\n9 8 0\n${vertices}${TINY_FACES}")
  expect_failure(3 "coordinate '-inf' of vertex 4 is not a finite number" inf.off)
endfunction()

function(tool_case_selection_negative)
  write_tiny(tiny)
  file(WRITE "${WORK}/neg.sel" "0\n1\n-1\n0\n1\n2\n0\n1\n2\n")
  expect_failure(3 "neg.sel:3: vertex status '-1' is not 0 (fixed), 1 (region of interest) or 2 (handle)" tiny.off
                 --sel neg.sel)
endfunction()

function(tool_case_transform_non_finite)
  write_tiny(tiny)
  file(WRITE "${WORK}/nan.def" "1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
  expect_failure(3 "nan.def:1: 'nan' is not finite" tiny.off --def nan.def)
  file(WRITE "${WORK}/text.def" "1 0 0 0\n0 one 0 0\n0 0 1 0\n0 0 0 1\n")
  expect_failure(3 "text.def:2: 'one' is not a number" tiny.off --def text.def)
endfunction()

function(tool_case_missing_selection)
  write_tiny(tiny)
  file(REMOVE "${WORK}/tiny.sel")
  expect_failure(3 "tiny.sel: cannot open the selection file (the default --sel for MESH; pass --sel FILE)" tiny.off)
endfunction()

function(tool_case_selection_count)
  write_tiny(tiny)
  file(WRITE "${WORK}/short.sel" "0\n1\n2\n")
  expect_failure(3 "short.sel: 3 vertex statuses for a mesh of 9 vertices" tiny.off --sel short.sel)
  file(WRITE "${WORK}/long.sel" "${TINY_SEL}1\n")
  expect_failure(3 "more statuses than the mesh's 9 vertices" tiny.off --sel long.sel)
endfunction()

function(tool_case_selection_status)
  write_tiny(tiny)
  string(REPLACE "\n2\n" "\n3\n" selection "${TINY_SEL}")
  file(WRITE "${WORK}/bad.sel" "${selection}")
  expect_failure(3 "bad.sel:4: vertex status '3' is not 0 (fixed), 1 (region of interest) or 2 (handle)" tiny.off
                 --sel bad.sel)
endfunction()

function(tool_case_missing_transform)
  write_tiny(tiny)
  expect_failure(3 "nothing.def: cannot open the transform file" tiny.off --def nothing.def)
endfunction()

function(tool_case_transform_count)
  write_tiny(tiny)
  file(WRITE "${WORK}/short.def" "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n")
  expect_failure(3 "short.def: 15 numbers where a 4x4 matrix needs 16" tiny.off --def short.def)
endfunction()

function(tool_case_targets_errors)
  write_tiny(tiny)
  expect_bad_file(--targets short.targets "2 2 0 0.5\n5 2 1\n"
                  "short.targets:2: 3 numbers where 'vertex x y z' needs 4")
  expect_bad_file(--targets range.targets "2 2 0 0.5\n9 2 1 0\n"
                  "range.targets:2: vertex 9 is not a vertex index below the mesh's 9 vertices")
  expect_bad_file(--targets twice.targets "2 2 0 0.5\n5 2 1 0\n2 2 0 1\n8 2 2 0\n"
                  "twice.targets:3: vertex 2 has a target already, on line 1")
  expect_bad_file(--targets free.targets "2 2 0 0.5\n5 2 1 0\n8 2 2 0\n4 1 1 0\n"
                  "free.targets: vertex 4 has a target, and the selection makes it no handle (status 1, not 2)")
  expect_bad_file(--targets missing.targets "2 2 0 0.5\n"
                  "missing.targets: 2 handle vertices have no target, vertex 5 the first")
  expect_bad_file(--targets nan.targets "2 2 0 nan\n5 2 1 0\n8 2 2 0\n" "nan.targets:1: 'nan' is not finite")
  expect_failure(3 "none.targets: cannot open the target file" tiny.off --targets none.targets)
  expect_failure(2 "--def excludes --targets" tiny.off --targets missing.targets --def tiny.def)
endfunction()

function(tool_case_transform_values)
  write_tiny(tiny)
  file(WRITE "${WORK}/projective.def" "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n")
  expect_failure(3 "projective.def: the last row must be 0 0 0 1" tiny.off --def projective.def)
  file(WRITE "${WORK}/singular.def" "1 0 0 0\n0 1 0 0\n0 0 0 0\n0 0 0 1\n")
  expect_failure(3 "singular.def: the linear part of the transform is singular" tiny.off --def singular.def)
  file(WRITE "${WORK}/nan.def" "1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
  expect_failure(3 "nan.def:1: 'nan' is not finite" tiny.off --def nan.def)
  file(WRITE "${WORK}/word.def" "1 0 0 x\n0 1 0 0\n0 0 1 0\n0 0 0 1\n")
  expect_failure(3 "word.def:1: 'x' is not a number" tiny.off --def word.def)
endfunction()

function(tool_case_bad_rigidity)
  write_tiny(tiny)
  expect_bad_file(--rigidity negative.rig "1 1 1 1 -1 1 1 1 1\n" "is not a finite non-negative number")
  expect_bad_file(--rigidity nan.rig "1 1 1 1 nan 1 1 1 1\n" "is not a finite non-negative number")
  expect_bad_file(--rigidity short.rig "# too few\n1 1 1\n" "3 weights for a mesh of 9 vertices")
  expect_failure(3 "cannot open the weight file" tiny.off --rigidity missing.rig)
  expect_failure(2 "--soft-handles" tiny.off --soft-handles 0)
  expect_failure(2 "--soft-handles" tiny.off --soft-handles -1)
endfunction()

function(tool_case_bad_point_handles)
  write_tiny(tiny)
  expect_bad_file(--point-handles range.txt "8 1 0 0 0 0 0 1\n" "face 8")
  expect_bad_file(--point-handles sum.txt "# comment\n0 0.5 0.6 0 0 0 0 1\n"
                  "sum.txt:2: the barycentric coordinates sum to")
  expect_bad_file(--point-handles weight.txt "0 1 0 0 0 0 0 0\n" "the weight must be positive")
  expect_bad_file(--point-handles count.txt "0 1 0 0 0 0 0\n" "7 numbers where 'face b0 b1 b2 x y z weight' needs 8")
  expect_bad_file(--point-handles nan.txt "0 1 0 0 nan 0 0 1\n" "is not finite")
endfunction()
