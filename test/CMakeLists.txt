find_package(GTest REQUIRED)
include(GoogleTest)

set(ARAP_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

# Test executables are few on purpose: every CGAL-heavy translation unit costs 20-40 s to build.
function(arap_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ARAP::ARAP ARAP_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ARAP_DATA_DIR="${ARAP_DATA_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

arap_add_gtest(test_surface_cgal test_surface_cgal.cpp)
arap_add_gtest(test_surface test_surface.cpp)
find_package(OpenMesh CONFIG QUIET)
if(OpenMesh_FOUND)
  target_compile_definitions(test_surface PRIVATE ARAP_TEST_OPENMESH)
  target_link_libraries(test_surface PRIVATE OpenMeshCore)
endif()

# A consumer project built against an installed copy of the package.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600)

foreach(fragment tool.cmake sr_arap.cmake volume.cmake manual.cmake fuzz.cmake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
    include(${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
  endif()
endforeach()
