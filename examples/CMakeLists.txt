find_package(CLI11 QUIET)

foreach(fragment tool.cmake volume.cmake manual_examples.cmake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
    include(${CMAKE_CURRENT_SOURCE_DIR}/${fragment})
  endif()
endforeach()
