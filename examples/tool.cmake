# The arap_deform command-line tool (manual: doc/arap_deform.md).
include(${CMAKE_CURRENT_LIST_DIR}/tool_dependencies.cmake)

add_executable(arap_deform ${CMAKE_CURRENT_LIST_DIR}/arap_deform.cpp)
target_link_libraries(arap_deform PRIVATE ARAP_warnings)
arap_use_tool_dependencies(arap_deform)
