# Unwritable outputs: exit 5, nothing half-written.
# One function per case, tool_case_<name>(): test/tool.cmake makes a CTest test of each
# (tool_<name>), which tool_test.cmake runs.

function(tool_case_out_directory_missing)
  expect_failure(5 "directory no_such_dir does not exist" --iterations 1 --out no_such_dir/out.off)
endfunction()

function(tool_case_out_is_directory)
  file(MAKE_DIRECTORY "${WORK}/taken.off")
  expect_failure(5 "--out taken.off is a directory" --iterations 1 --out taken.off)
endfunction()

function(tool_case_stats_unwritable)
  # The stats file cannot be created (its temporary's name is too long) after the mesh was written
  # to its temporary: the existing mesh must survive all the same.
  string(REPEAT "s" 250 long)
  expect_failure(5 "cannot create a temporary file" --iterations 1 --stats ${long}.json)
endfunction()
