# What a target built from the sources of arap_deform links and defines: the tool itself, and the
# fuzz target that runs its input path in process (test/fuzz.cmake).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "arap_deform needs nlohmann-json (the header-only JSON library that writes --stats): "
                      "install Debian's nlohmann-json3-dev (scripts/install_dependencies.sh), or configure with "
                      "-DARAP_BUILD_EXAMPLES=OFF")
endif()

# Every source but main.cpp, which only calls arap_deform_main() (examples/arap_deform/main.h).
set(ARAP_DEFORM_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/arap_deform)
set(ARAP_DEFORM_SOURCES
    ${ARAP_DEFORM_SOURCE_DIR}/tool.cpp ${ARAP_DEFORM_SOURCE_DIR}/options.cpp ${ARAP_DEFORM_SOURCE_DIR}/input.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/output.cpp ${ARAP_DEFORM_SOURCE_DIR}/progress.cpp ${ARAP_DEFORM_SOURCE_DIR}/report.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/stats.cpp ${ARAP_DEFORM_SOURCE_DIR}/run_surface.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/run_volume.cpp ${ARAP_DEFORM_SOURCE_DIR}/run_wrap.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/run_tet_mesh.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/tet_mesh_files.cpp ${ARAP_DEFORM_SOURCE_DIR}/child_meshing.cpp
    ${ARAP_DEFORM_SOURCE_DIR}/meshers.cpp)

# The tool's sources compiled into `target` with what they need (for a target with flags of its
# own, as the instrumented libFuzzer executables).
function(arap_add_tool_sources target)
  target_sources(${target} PRIVATE ${ARAP_DEFORM_SOURCES})
  target_include_directories(${target} PUBLIC ${ARAP_DEFORM_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ARAP::ARAP CLI11::CLI11 nlohmann_json::nlohmann_json)
  # The default run (no argument) deforms the bundled cactus, found through the source tree.
  target_compile_definitions(${target} PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                ARAP_VERSION="${PROJECT_VERSION}")
  # The tet-* energies tetrahedralize with TetGen (AGPL) only when ARAP::TetGen_support exists; without
  # it only --mesher cgal (CGAL's Mesh_3) meshes, and the default is a "no TetGen support" usage error.
  if(TARGET ARAP::TetGen_support)
    target_link_libraries(${target} PUBLIC ARAP::TetGen_support)
  endif()
endfunction()

# The tool's sources, compiled once, linked into `target` (the tool, the fuzz target's replay).
function(arap_use_tool_dependencies target)
  if(NOT TARGET arap_deform_objects)
    add_library(arap_deform_objects OBJECT)
    # The objects' units take the compiled solver's extern declaration, and the programs its library.
    target_link_libraries(arap_deform_objects PUBLIC ARAP_compiled_solver PRIVATE ARAP_warnings)
    arap_add_tool_sources(arap_deform_objects)
    # The sources that deform nothing (options, reports, statistics, progress) in one translation
    # unit: each alone spends most of its compile reading the same CGAL and CLI11 headers. The
    # others instantiate a front or a mesher each, and build in parallel.
    set(light tool.cpp options.cpp progress.cpp report.cpp stats.cpp)
    list(TRANSFORM light PREPEND ${ARAP_DEFORM_SOURCE_DIR}/)
    set_target_properties(arap_deform_objects PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    set_source_files_properties(${light} PROPERTIES UNITY_GROUP tool_light)
  endif()
  target_link_libraries(${target} PRIVATE arap_deform_objects)
endfunction()
