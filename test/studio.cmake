# The studio's tests (doc/studio.md), label "studio": the protocol without a server (no CGAL), and the
# real arap_studio driven by the headless client: a session against the library and arap_deform
# (the one CGAL-heavy translation unit), and the refusals.
if(NOT TARGET arap_studio)
  return()
endif()
add_executable(test_studio_protocol studio/protocol.cpp ${PROJECT_SOURCE_DIR}/examples/arap_studio/session.cpp
                                    ${PROJECT_SOURCE_DIR}/examples/arap_studio/access.cpp)
target_link_libraries(test_studio_protocol PRIVATE arap_studio_protocol Eigen3::Eigen ARAP_warnings GTest::gtest
                                                   GTest::gtest_main)
# Label memory too: the protocol decoding is where a client's bytes meet the server's memory
# (scripts/test_sanitizers.sh runs it instrumented).
gtest_discover_tests(test_studio_protocol DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "studio;memory" TIMEOUT 120)

arap_add_gtest(test_studio studio/session.cpp studio/access.cpp studio/display.cpp RUNS arap_studio arap_deform
               LABELS studio)
target_link_libraries(test_studio_objects PUBLIC arap_studio_client_lib)
target_include_directories(test_studio_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/studio)
target_compile_definitions(test_studio_objects PRIVATE ARAP_STUDIO_EXE="$<TARGET_FILE:arap_studio>"
                                                       ARAP_DEFORM_EXE="$<TARGET_FILE:arap_deform>"
                                                       ARAP_STUDIO_TEST_WEB="${CMAKE_CURRENT_SOURCE_DIR}/studio/web"
                                                       ARAP_STUDIO_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/studio_work")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/studio_work)

# The page in a real browser (examples/arap_studio/web.cmake), label "browser".
arap_studio_add_browser_tests(arap_studio arap_deform)
