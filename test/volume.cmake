# Volume ARAP, the TetrahedralMesh models and the TetGen bridge: one translation unit on purpose
# (each CGAL-heavy one costs 30-60 s to build).
if(TARGET ARAP::TetGen_support)
  arap_add_gtest(test_volume test_volume.cpp)
  target_link_libraries(test_volume PRIVATE ARAP::TetGen_support)
else()
  message(STATUS "TetGen not found: test_volume is not built")
endif()
