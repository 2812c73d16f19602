# The manual builds with no Doxygen warning (doc/doc.cmake, WARN_AS_ERROR). Only when Doxygen is
# found and the `doc` target exists (the top-level CMakeLists.txt includes doc/doc.cmake before
# add_subdirectory(test)).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND TARGET doc)
  add_test(NAME manual COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/doc/check_warnings.cmake)
  set_tests_properties(manual PROPERTIES TIMEOUT 600 LABELS doc)
elseif(DOXYGEN_FOUND)
  message(STATUS "test/manual.cmake: no `doc` target (include doc/doc.cmake before the tests); no manual test")
endif()
