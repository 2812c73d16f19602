# Usage errors: exit 2, nothing written.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_unknown_energy)
  # CLI11's IsMember message: the option, the value, the choices (the energy tags' names).
  expect_failure(2 "--energy: arap not in {spokes,spokes-and-rims,sr-arap,tet-spokes" --energy arap)
endfunction()

function(tool_case_bad_iterations)
  expect_failure(2 "--iterations: Value -3 not in range 0 to 4294967295" --iterations -3)
  expect_failure(2 "--iterations: Value 2.5 not in range 0 to 4294967295" --iterations 2.5)
  expect_failure(2 "--iterations: Value 99999999999 not in range 0 to 4294967295" --iterations 99999999999)
endfunction()

function(tool_case_bad_tolerance)
  expect_failure(2 "--tolerance: Value nan is not a finite number >= 0" --tolerance nan)
  expect_failure(2 "--tolerance: Value -1e-3 is not a finite number >= 0" --tolerance -1e-3)
endfunction()

function(tool_case_bad_alpha)
  expect_failure(2 "--alpha: Value inf is not a finite number >= 0" --energy sr-arap --alpha inf)
endfunction()

function(tool_case_bad_threads)
  expect_failure(2 "--threads: Value 100000 not in range 0 to 1024" --threads 100000)
endfunction()

function(tool_case_bad_sr_update)
  expect_failure(2 "--sr-update: gauss_seidel not in {jacobi,gauss-seidel}" --energy sr-arap --sr-update gauss_seidel)
endfunction()

function(tool_case_bad_accelerate)
  expect_failure(2 "--accelerate: fast not in {automatic,anderson,lbfgs,newton,newton-krylov,none}" --accelerate fast)
  expect_failure(2 "--accelerate: 1 not in {automatic,anderson,lbfgs,newton,newton-krylov,none}" --accelerate 1)
  expect_failure(2 "--negative-weights: drop not in {keep,clamp}" --negative-weights drop)
  expect_failure(2 "--quiet excludes --verbose" --quiet --verbose)
endfunction()

function(tool_case_unknown_option)
  expect_failure(2 "--frobnicate" --frobnicate)
endfunction()

function(tool_case_two_meshes)
  expect_failure(2 "not expected" "${CACTUS}.off" "${CACTUS}.off")
endfunction()

function(tool_case_bad_out_extension)
  expect_failure(2 "unsupported extension '.xyz'" --out result.xyz)
endfunction()

function(tool_case_out_is_input)
  write_tiny(tiny)
  file(READ "${WORK}/tiny.off" before)
  expect_failure(2 "never overwrites its inputs" tiny.off --out tiny.off)
  expect_failure(2 "never overwrites its inputs" tiny.off --out ./tiny.off)
  expect_failure(2 "never overwrites its inputs" tiny.off --stats tiny.sel)
  file(READ "${WORK}/tiny.off" after)
  if(NOT before STREQUAL after)
    fail("the input mesh was modified")
  endif()
endfunction()
