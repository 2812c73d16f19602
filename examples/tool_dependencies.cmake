# What a translation unit containing examples/arap_deform.cpp links and defines: the tool itself, and
# the fuzz target that runs its input path in process (test/fuzz.cmake).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json QUIET)

function(arap_use_tool_dependencies target)
  target_link_libraries(${target} PRIVATE ARAP::ARAP CLI11::CLI11)
  # The default run (no argument) deforms the bundled cactus, found through the source tree.
  target_compile_definitions(${target} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                ARAP_VERSION="${PROJECT_VERSION}")
  if(nlohmann_json_FOUND)
    target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
    target_compile_definitions(${target} PRIVATE ARAP_TOOL_WITH_NLOHMANN_JSON)
  endif()
  # The tet-* energies tetrahedralize with TetGen (AGPL): only when ARAP::TetGen_support exists; without
  # it they exit with a "no TetGen support" usage error.
  if(TARGET ARAP::TetGen_support)
    target_link_libraries(${target} PRIVATE ARAP::TetGen_support)
  endif()
endfunction()
