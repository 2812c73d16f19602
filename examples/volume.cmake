# Volume ARAP examples; they need TetGen (AGPL), hence ARAP::TetGen_support.
if(TARGET ARAP::TetGen_support)
  add_executable(volume_change volume_change.cpp)
  target_link_libraries(volume_change PRIVATE ARAP::TetGen_support ARAP_compiled_solver ARAP_warnings)
  target_compile_definitions(volume_change PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
else()
  message(STATUS "TetGen not found: volume_change is not built")
endif()
