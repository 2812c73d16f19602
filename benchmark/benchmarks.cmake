# Each benchmark is one executable printing a Markdown table; doc/benchmarks.md says how to run them.
foreach(benchmark compare_cgal convergence drag_latency sr_update_orders loop_problem)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE ARAP::ARAP ARAP_compiled_solver ARAP_warnings)
  target_compile_definitions(${benchmark} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# The volume energies on TetGen meshes (their cost as the mesh grows; the enclosed volume each energy
# changes, doc/volume.md): need TetGen (AGPL), hence ARAP::TetGen_support.
if(TARGET ARAP::TetGen_support)
  foreach(benchmark volume_scaling volume_change)
    add_executable(${benchmark} ${benchmark}.cpp)
    target_link_libraries(${benchmark} PRIVATE ARAP::TetGen_support ARAP_compiled_solver ARAP_warnings)
    target_compile_definitions(${benchmark} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  endforeach()
else()
  message(STATUS "TetGen not found: volume_scaling and volume_change are not built")
endif()
