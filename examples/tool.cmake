# The arap_deform command-line tool (manual: doc/arap_deform.md).
find_package(CLI11 REQUIRED)

add_executable(arap_deform ${CMAKE_CURRENT_LIST_DIR}/arap_deform.cpp)
target_link_libraries(arap_deform PRIVATE ARAP::ARAP ARAP_warnings CLI11::CLI11)
# The default run (no argument) deforms the bundled cactus, found through the source tree.
target_compile_definitions(arap_deform PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                               ARAP_VERSION="${PROJECT_VERSION}")
if(nlohmann_json_FOUND)
  target_link_libraries(arap_deform PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(arap_deform PRIVATE ARAP_TOOL_WITH_NLOHMANN_JSON)
endif()
# The tet-* energies tetrahedralize with TetGen (AGPL): only when ARAP::TetGen_support exists; without
# it they exit with a "no TetGen support" usage error.
if(TARGET ARAP::TetGen_support)
  target_link_libraries(arap_deform PRIVATE ARAP::TetGen_support)
endif()
