# The arap_deform command-line tool (manual: doc/arap_deform.md), one source per concern in
# examples/arap_deform/.
include(${CMAKE_CURRENT_LIST_DIR}/tool_dependencies.cmake)

add_executable(arap_deform ${ARAP_DEFORM_SOURCE_DIR}/main.cpp)
target_link_libraries(arap_deform PRIVATE ARAP_warnings)
arap_use_tool_dependencies(arap_deform)
