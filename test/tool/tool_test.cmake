# One test case of the arap_deform command-line tool, run as
#   cmake -DTOOL=<arap_deform> -DDATA=<data dir> -DWORK=<scratch dir> -DSECTION=<file of cases/>
#         -DCASE=<name> -P tool_test.cmake
# The cases are functions, tool_case_<name>(), one file of cases/ per section; these are the
# helpers and the fixtures they share.
# Each case starts from an empty WORK directory and writes its small fixtures there, so the
# repository holds no bad-input files. test/tool.cmake registers one CTest test per case.
cmake_minimum_required(VERSION 3.19)

foreach(variable TOOL DATA WORK CASE)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "tool_test.cmake: define ${variable}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(CACTUS "${DATA}/botsch08/cactus")
set(CACTUS_VERTICES 5261)
set(CACTUS_FACES 10518)
set(CYLINDER "${DATA}/botsch08/cylinder")
set(CYLINDER_VERTICES 4802)
set(CYLINDER_FACES 9600)
set(DEFAULT_TETGEN_SWITCHES pzJYq2Q)

function(fail)
  string(JOIN " " text ${ARGN})
  message(FATAL_ERROR "[${CASE}] ${text}")
endfunction()

# run_tool(<prefix> args...): runs the tool in WORK; sets <prefix>_rc, <prefix>_out, <prefix>_err.
function(run_tool prefix)
  execute_process(COMMAND "${TOOL}" ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(${prefix}_rc "${rc}" PARENT_SCOPE)
  set(${prefix}_out "${out}" PARENT_SCOPE)
  set(${prefix}_err "${err}" PARENT_SCOPE)
endfunction()

# expect_success(<prefix> args...): as run_tool, and the run must exit 0.
function(expect_success prefix)
  run_tool(r ${ARGN})
  if(NOT r_rc STREQUAL "0")
    string(JOIN " " command ${ARGN})
    fail("arap_deform ${command} exited with '${r_rc}' instead of 0; stderr:\n${r_err}")
  endif()
  set(${prefix}_out "${r_out}" PARENT_SCOPE)
  set(${prefix}_err "${r_err}" PARENT_SCOPE)
endfunction()

function(expect_contains text substring what)
  string(FIND "${text}" "${substring}" at)
  if(at EQUAL -1)
    fail("${what} does not contain '${substring}':\n${text}")
  endif()
endfunction()

function(expect_no_temporaries)
  file(GLOB_RECURSE leftovers "${WORK}/*.tmp.*")
  if(leftovers)
    fail("temporary files left behind: ${leftovers}")
  endif()
endfunction()

function(expect_same_file a b)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${a}" "${b}" RESULT_VARIABLE differ)
  if(differ)
    fail("${a} and ${b} differ")
  endif()
endfunction()

function(expect_different_files a b)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${a}" "${b}" RESULT_VARIABLE differ)
  if(NOT differ)
    fail("${a} and ${b} are identical")
  endif()
endfunction()

# off_counts(<file> <vertices var> <faces var>): the counts of an OFF header as the tool writes it.
function(off_counts file vertices faces)
  if(NOT EXISTS "${file}")
    fail("${file} was not written")
  endif()
  file(STRINGS "${file}" lines LIMIT_COUNT 2)
  list(GET lines 0 keyword)
  list(GET lines 1 counts)
  if(NOT keyword STREQUAL "OFF")
    fail("${file} does not start with OFF")
  endif()
  string(REGEX MATCH "^([0-9]+) ([0-9]+)" matched "${counts}")
  set(${vertices} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  set(${faces} "${CMAKE_MATCH_2}" PARENT_SCOPE)
endfunction()

# expect_off_counts(<file> <vertices> <faces>)
function(expect_off_counts file vertices faces)
  off_counts("${file}" nv nf)
  if(NOT nv EQUAL vertices OR NOT nf EQUAL faces)
    fail("${file} has ${nv} vertices and ${nf} faces instead of ${vertices} and ${faces}")
  endif()
endfunction()

function(expect_cactus_off file)
  expect_off_counts("${file}" ${CACTUS_VERTICES} ${CACTUS_FACES})
endfunction()

# expect_finite_off(<file>): no NaN or infinite coordinate in a file the tool wrote.
function(expect_finite_off file)
  file(READ "${file}" text)
  string(TOLOWER "${text}" text)
  if(text MATCHES "nan|inf")
    fail("${file} has a non-finite coordinate")
  endif()
endfunction()

# json_get(<var> <file> keys...): a value of a stats file ("" with an error for a missing key).
function(json_get var file)
  file(READ "${file}" json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    fail("${file}: ${error}")
  endif()
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

function(expect_json file key expected)
  json_get(value "${file}" ${key})
  if(NOT value STREQUAL expected)
    fail("${file}: ${key} is '${value}' instead of '${expected}'")
  endif()
endfunction()

function(expect_json_null file key)
  file(READ "${file}" json)
  string(JSON type ERROR_VARIABLE error TYPE "${json}" ${key})
  if(error OR NOT type STREQUAL "NULL")
    fail("${file}: ${key} should be null, is ${type} ${error}")
  endif()
endfunction()

# expect_non_increasing_trace(<stats file>): each local and global step minimises the energy over
# its variables, and Anderson acceleration keeps a round only if it does not raise the energy (else
# it takes the plain round): the trace never increases (up to the rounding of its sum).
function(expect_non_increasing_trace file)
  file(READ "${file}" json)
  string(JSON n LENGTH "${json}" energy_trace)
  if(n LESS 2)
    fail("${file}: energy_trace has ${n} entries")
  endif()
  string(JSON previous GET "${json}" energy_trace 0)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 1 ${last})
    string(JSON e GET "${json}" energy_trace ${i})
    if(e GREATER previous)
      math(EXPR before "${i} - 1")
      fail("${file}: energy_trace increases from ${previous} (iteration ${before}) to ${e}")
    endif()
    set(previous "${e}")
  endforeach()
  if(NOT previous GREATER 0)
    fail("${file}: final energy ${previous} is not positive")
  endif()
endfunction()

# A deformation through the volume (TetGen), with a modest iteration count: the usual statistics plus
# the tetrahedral mesh's, which keeps the surface's vertices (surface vertex i is tet vertex i) and
# adds interior ones; the output is the surface, with its vertex and face counts.
# expect_tet_energy(<energy> <mesh path without .off> <vertices> <faces> extra args...)
function(expect_tet_energy energy mesh vertices faces)
  expect_success(r "${mesh}.off" --energy ${energy} --iterations 20 --tolerance 0 --out t.off --stats t.json --quiet
                 ${ARGN})
  expect_off_counts("${WORK}/t.off" ${vertices} ${faces})
  set(stats "${WORK}/t.json")
  foreach(key vertices faces energy tet_vertices tets tetgen_switches tetgen_seconds preprocess_seconds iterations
              deform_seconds seconds_per_iteration energy_trace final_energy converged accelerate fallbacks
              factorization max_displacement)
    json_get(ignored "${stats}" ${key})
  endforeach()
  expect_json("${stats}" energy ${energy})
  expect_json("${stats}" vertices ${vertices})
  expect_json("${stats}" iterations 20)
  expect_json("${stats}" converged OFF)
  # The default, --accelerate automatic: truncated Newton rounds, Anderson's for smooth rotations.
  if(energy MATCHES "sr-arap")
    expect_json("${stats}" accelerate anderson)
  else()
    expect_json("${stats}" accelerate newton-krylov)
  endif()
  expect_json("${stats}" tetgen_switches ${DEFAULT_TETGEN_SWITCHES})
  json_get(tet_vertices "${stats}" tet_vertices)
  json_get(tets "${stats}" tets)
  if(tet_vertices LESS vertices OR NOT tets GREATER 0)
    fail("${stats}: ${tet_vertices} tet vertices and ${tets} tets for a surface of ${vertices} vertices")
  endif()
  file(READ "${stats}" json)
  string(JSON trace_length LENGTH "${json}" energy_trace)
  if(NOT trace_length EQUAL 20)
    fail("energy_trace has ${trace_length} entries instead of 20")
  endif()
  json_get(moved "${stats}" max_displacement)
  json_get(tetgen_seconds "${stats}" tetgen_seconds)
  if(NOT moved GREATER 0 OR tetgen_seconds LESS 0)
    fail("${stats}: max_displacement ${moved}, tetgen_seconds ${tetgen_seconds}")
  endif()
endfunction()

# expect_failure(<exit code> <message> args...): the run must exit with that code and print the
# message (a substring) as an "arap_deform: error:" line. Unless the case gives its own --out or
# --stats, both point to existing files, which must come out byte for byte as they were, with no
# temporary file left: a failed run writes nothing.
function(expect_failure code message)
  set(guard_out "${WORK}/guard_out.off")
  set(guard_stats "${WORK}/guard_stats.json")
  set(guard_out_text "OFF\n0 0 0\n# an existing output: a failed run must leave it alone\n")
  set(guard_stats_text "{\"existing\": true}\n")
  file(WRITE "${guard_out}" "${guard_out_text}")
  file(WRITE "${guard_stats}" "${guard_stats_text}")
  set(args ${ARGN})
  if(NOT "--out" IN_LIST args)
    list(APPEND args --out "${guard_out}")
  endif()
  if(NOT "--stats" IN_LIST args)
    list(APPEND args --stats "${guard_stats}")
  endif()
  run_tool(r ${args})
  string(JOIN " " command ${args})
  if(NOT r_rc STREQUAL "${code}")
    fail("arap_deform ${command} exited with '${r_rc}' instead of ${code}; stderr:\n${r_err}")
  endif()
  expect_contains("${r_err}" "arap_deform: error: " "stderr")
  expect_contains("${r_err}" "${message}" "stderr")
  file(READ "${guard_out}" now_out)
  file(READ "${guard_stats}" now_stats)
  if(NOT now_out STREQUAL guard_out_text OR NOT now_stats STREQUAL guard_stats_text)
    fail("a failed run changed an existing output file")
  endif()
  expect_no_temporaries()
endfunction()

# expect_bad_file(<option> <file> <text> <message>): tiny.off with <option> naming <file>, written
# with <text>, is an input error (exit 3) with the message.
function(expect_bad_file option file text message)
  file(WRITE "${WORK}/${file}" "${text}")
  expect_failure(3 "${message}" tiny.off ${option} ${file})
endfunction()

# Fixtures ---------------------------------------------------------------------------------------

# A 3x3 grid in the z = 0 plane, vertex j*3+i at (i, j, 0): left column fixed, middle free, right
# column the handle, moved up by 0.5.
set(TINY_VERTICES "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n0 2 0\n1 2 0\n2 2 0\n")
set(TINY_FACES "3 0 1 4\n3 0 4 3\n3 1 2 5\n3 1 5 4\n3 3 4 7\n3 3 7 6\n3 4 5 8\n3 4 8 7\n")
set(TINY_SEL "# status per vertex\n0\n1\n2\n0\n1\n2\n0\n1\n2\n")
set(TINY_DEF "# handle transform\n1 0 0 0\n0 1 0 0\n0 0 1 0.5\n0 0 0 1\n")

# The bundled tetrahedral cactus (data/tet/README.md).
set(TET_CACTUS "${DATA}/tet/cactus")
set(TET_CACTUS_VERTICES 690)
set(TET_CACTUS_TETS 1956)
set(TET_CACTUS_BOUNDARY 1236)

# write_two_tets(<name> <second tetrahedron>): NAME.mesh, two tetrahedra sharing a face (the second's
# line given, MEDIT indices from 1, with its reference), vertex 1 fixed, 5 the handle, moved up.
function(write_two_tets name second)
  file(WRITE "${WORK}/${name}.mesh" "MeshVersionFormatted 1\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
                                    "0 0 1 0\n1 1 1 0\nTetrahedra\n2\n1 2 3 4 0\n${second}\nEnd\n")
  file(WRITE "${WORK}/${name}.sel" "0\n1\n1\n1\n2\n")
  file(WRITE "${WORK}/${name}.def" "${TINY_DEF}")
endfunction()

# An existing tetrahedral output that a failed run must leave as it was (with expect_failure's guards).
set(GUARD_MESH_TEXT "MeshVersionFormatted 1\n# an existing output\n")
function(expect_guard_mesh)
  file(READ "${WORK}/guard.mesh" now)
  if(NOT now STREQUAL GUARD_MESH_TEXT)
    fail("a failed run changed guard.mesh")
  endif()
endfunction()
file(WRITE "${WORK}/guard.mesh" "${GUARD_MESH_TEXT}")

# write_mesh(<name> <off text>): NAME.off plus the tiny selection and transform next to it.
function(write_mesh name text)
  file(WRITE "${WORK}/${name}.off" "${text}")
  file(WRITE "${WORK}/${name}.sel" "${TINY_SEL}")
  file(WRITE "${WORK}/${name}.def" "${TINY_DEF}")
endfunction()

function(write_tiny name)
  write_mesh(${name} "OFF\n9 8 0\n${TINY_VERTICES}${TINY_FACES}")
endfunction()

# A closed tetrahedron, for regions with nothing fixed around them.
set(TET "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")

include(${CMAKE_CURRENT_LIST_DIR}/cases/${SECTION}.cmake)
if(NOT COMMAND tool_case_${CASE})
  fail("no case ${CASE} in cases/${SECTION}.cmake")
endif()
cmake_language(CALL tool_case_${CASE})
