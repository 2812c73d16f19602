# Each benchmark is one executable printing a Markdown table; doc/benchmarks.md says how to run them.
foreach(benchmark compare_cgal convergence drag_latency sr_update_orders loop_problem)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE ARAP::ARAP ARAP_compiled_solver ARAP_warnings)
  target_compile_definitions(${benchmark} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# The volume energies on TetGen meshes: needs TetGen (AGPL), hence ARAP::TetGen_support.
if(TARGET ARAP::TetGen_support)
  add_executable(volume_scaling volume_scaling.cpp)
  target_link_libraries(volume_scaling PRIVATE ARAP::TetGen_support ARAP_compiled_solver ARAP_warnings)
  target_compile_definitions(volume_scaling PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
else()
  message(STATUS "TetGen not found: volume_scaling is not built")
endif()
