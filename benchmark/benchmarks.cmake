# Each benchmark is one executable printing a Markdown table; doc/benchmarks.md says how to run them.
foreach(benchmark compare_cgal convergence drag_latency sr_update_orders)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE ARAP::ARAP ARAP_warnings)
  target_compile_definitions(${benchmark} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
