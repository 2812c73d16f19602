find_package(CLI11 QUIET)

# The example programs beside the tool: each is a CGAL-heavy translation unit of its own. The
# sanitizer pass leaves them out (scripts/test_sanitizers.sh): the library paths they run are the ones
# the tests run there.
option(ARAP_BUILD_EXAMPLE_PROGRAMS "Build the manual's example programs" ON)
set(ARAP_EXAMPLE_FRAGMENTS tool.cmake studio.cmake)
if(ARAP_BUILD_EXAMPLE_PROGRAMS)
  list(APPEND ARAP_EXAMPLE_FRAGMENTS manual_examples.cmake)
endif()
foreach(fragment ${ARAP_EXAMPLE_FRAGMENTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
    include(${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
  endif()
endforeach()
