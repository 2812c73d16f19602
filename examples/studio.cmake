# ARAP Studio (doc/studio.md): the arap_studio server, its headless client arap_studio_client, and
# the objects the tests and the fuzz target link. Boost.Beast serves the studio only: the library
# gains no dependency. On by default when Beast's headers and the page's folder are there.
include(CheckIncludeFileCXX)
find_package(Boost QUIET)
set(ARAP_STUDIO_DIR ${CMAKE_CURRENT_LIST_DIR}/arap_studio)
set(ARAP_STUDIO_WEB_DIR ${ARAP_STUDIO_DIR}/web)
set(ARAP_STUDIO_DEFAULT OFF)
# The page's npm step and browser tests (web.cmake): finds Node, npm and chromium.
include(${ARAP_STUDIO_DIR}/web.cmake)
if(Boost_FOUND AND EXISTS ${Boost_INCLUDE_DIRS}/boost/beast.hpp AND EXISTS ${ARAP_STUDIO_WEB_DIR}/package.json
   AND ARAP_STUDIO_WEB_FOUND)
  set(ARAP_STUDIO_DEFAULT ON)
endif()
option(ARAP_BUILD_STUDIO "Build arap_studio (needs Boost.Beast's headers, the page in examples/arap_studio/web and Node 18+ with npm)"
       ${ARAP_STUDIO_DEFAULT})
if(NOT ARAP_BUILD_STUDIO)
  message(STATUS "arap_studio not built (ARAP_BUILD_STUDIO is OFF: Boost.Beast or the page's folder is missing)")
  return()
endif()
find_package(Threads REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/tool_dependencies.cmake)

# The CGAL-heavy sources (the mesh through arap_deform's readers, the library's fronts; compiled once
# for the server, the tests and the replay) one translation unit each, so that they build in
# parallel; the Beast server; and the rest (protocol, session, worker, glue), which needs neither, as
# one unity group of one concern per file.
set(ARAP_STUDIO_HEAVY ${ARAP_STUDIO_DIR}/mesh_input.cpp ${ARAP_STUDIO_DIR}/live_deformation.cpp
                      ${ARAP_STUDIO_DIR}/solid_meshing.cpp)
set(ARAP_STUDIO_LIGHT ${ARAP_STUDIO_DIR}/protocol.cpp ${ARAP_STUDIO_DIR}/frames.cpp ${ARAP_STUDIO_DIR}/session.cpp ${ARAP_STUDIO_DIR}/worker.cpp
                      ${ARAP_STUDIO_DIR}/studio.cpp ${ARAP_STUDIO_DIR}/studio_messages.cpp ${ARAP_STUDIO_DIR}/studio_save.cpp
                      ${ARAP_STUDIO_DIR}/studio_overlay.cpp ${ARAP_STUDIO_DIR}/access.cpp ${ARAP_STUDIO_DIR}/static_files.cpp
                      ${ARAP_STUDIO_DIR}/options.cpp)
# Kept for arap_add_studio_sources(), which test/ calls from its own directory scope.
set(ARAP_STUDIO_DIR ${ARAP_STUDIO_DIR} CACHE INTERNAL "")
set(ARAP_STUDIO_HEAVY ${ARAP_STUDIO_HEAVY} CACHE INTERNAL "")
set(ARAP_STUDIO_LIGHT ${ARAP_STUDIO_LIGHT} CACHE INTERNAL "")
add_library(arap_studio_objects OBJECT ${ARAP_STUDIO_HEAVY} ${ARAP_STUDIO_LIGHT})
set_target_properties(arap_studio_objects PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(${ARAP_STUDIO_HEAVY} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_source_files_properties(${ARAP_STUDIO_LIGHT} PROPERTIES UNITY_GROUP studio_light)
target_include_directories(arap_studio_objects PUBLIC ${ARAP_STUDIO_DIR})
target_link_libraries(arap_studio_objects PUBLIC ARAP::ARAP ARAP_compiled_solver CLI11::CLI11 nlohmann_json::nlohmann_json
                                                 Threads::Threads PRIVATE ARAP_warnings)
# The mesh input and the fronts are arap_deform's (input.h, tet_mesh_files.h, front_run.h, child_meshing.h):
# its objects, compiled once, are linked into the programs (arap_studio, the fuzz replay), not
# recompiled. Its headers only here: linking its object library would make these units wait for
# the tool's, and the two sets are the build's slowest.
target_include_directories(arap_studio_objects PUBLIC ${ARAP_DEFORM_SOURCE_DIR})
if(TARGET ARAP::TetGen_support)
  target_link_libraries(arap_studio_objects PUBLIC ARAP::TetGen_support)
endif()

# The Beast server is the program's alone: the tests and the fuzz target drive the handler without it.
add_executable(arap_studio ${ARAP_STUDIO_DIR}/main.cpp ${ARAP_STUDIO_DIR}/server.cpp)
target_link_libraries(arap_studio PRIVATE arap_studio_objects ARAP_warnings)
arap_use_tool_dependencies(arap_studio)
target_compile_definitions(arap_studio PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                               ARAP_STUDIO_WEB_DIR="${ARAP_STUDIO_WEB_DIR}")
# three.js in web/node_modules, which the server serves as /static/three/...
add_dependencies(arap_studio arap_studio_web)

# The protocol's encoding and decoding (no CGAL, no Beast: it reads the library's option names,
# Solver/Option_names.h, which need only the standard library), for the headless client and the
# protocol's tests.
add_library(arap_studio_protocol STATIC ${ARAP_STUDIO_DIR}/protocol.cpp ${ARAP_STUDIO_DIR}/frames.cpp)
target_include_directories(arap_studio_protocol PUBLIC ${ARAP_STUDIO_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arap_studio_protocol PUBLIC nlohmann_json::nlohmann_json PRIVATE ARAP_warnings)
target_compile_features(arap_studio_protocol PUBLIC cxx_std_17)
# The headless client: Beast's WebSocket client on the protocol.
add_library(arap_studio_client_lib STATIC ${ARAP_STUDIO_DIR}/client.cpp)
target_link_libraries(arap_studio_client_lib PUBLIC arap_studio_protocol Threads::Threads PRIVATE ARAP_warnings)
if(Boost_FOUND)
  target_include_directories(arap_studio_client_lib PUBLIC ${Boost_INCLUDE_DIRS})
endif()
add_executable(arap_studio_client ${ARAP_STUDIO_DIR}/client_main.cpp)
target_link_libraries(arap_studio_client PRIVATE arap_studio_client_lib ARAP_warnings)

# The studio's handler compiled into `target` with its flags (the instrumented libFuzzer target of
# test/fuzz.cmake): the sources but the server's and main's, and the tool's.
function(arap_add_studio_sources target)
  target_sources(${target} PRIVATE ${ARAP_STUDIO_HEAVY} ${ARAP_STUDIO_LIGHT})
  target_include_directories(${target} PRIVATE ${ARAP_STUDIO_DIR})
  target_link_libraries(${target} PRIVATE Threads::Threads)
  arap_add_tool_sources(${target})
endfunction()
