add_executable(sr_update_orders sr_update_orders.cpp)
target_link_libraries(sr_update_orders PRIVATE ARAP::ARAP ARAP_warnings)
target_compile_definitions(sr_update_orders PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(compare_cgal compare_cgal.cpp)
target_link_libraries(compare_cgal PRIVATE ARAP::ARAP ARAP_warnings)
target_compile_definitions(compare_cgal PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(convergence convergence.cpp)
target_link_libraries(convergence PRIVATE ARAP::ARAP ARAP_warnings)
target_compile_definitions(convergence PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(drag_latency drag_latency.cpp)
target_link_libraries(drag_latency PRIVATE ARAP::ARAP ARAP_warnings)
target_compile_definitions(drag_latency PRIVATE ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
