# The manual: `cmake --build <build> --target doc` runs Doxygen on doc/Doxyfile.in, writes the HTML
# to <build>/doc/html (open <build>/doc/html/index.html) and fails on any Doxygen warning (WARN_AS_ERROR; the warnings are also in
# <build>/doc/doxygen_warnings.log). Included from the top-level CMakeLists.txt when Doxygen is found.
find_package(Doxygen QUIET OPTIONAL_COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no `doc` target")
  return()
endif()

set(ARAP_DOC_OUTPUT_DIR ${PROJECT_BINARY_DIR}/doc)
set(ARAP_DOC_WARN_LOG ${ARAP_DOC_OUTPUT_DIR}/doxygen_warnings.log)
if(DOXYGEN_DOT_FOUND)
  set(ARAP_DOC_HAVE_DOT YES)
else()
  set(ARAP_DOC_HAVE_DOT NO)
endif()
# Every Markdown page of doc/ (index.md is the main page, listed first by the Doxyfile).
file(GLOB ARAP_DOC_PAGE_LIST CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/doc/*.md)
list(REMOVE_ITEM ARAP_DOC_PAGE_LIST ${PROJECT_SOURCE_DIR}/doc/index.md)
# doc/benchmarks.md is linked from the manual; until it is written, a placeholder keeps the link valid.
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/doc/benchmarks.md)
  file(WRITE ${ARAP_DOC_OUTPUT_DIR}/placeholder/benchmarks.md
       "# Benchmarks {#benchmarks}\n\nThe benchmark page (doc/benchmarks.md) is not written yet.\n")
  list(APPEND ARAP_DOC_PAGE_LIST ${ARAP_DOC_OUTPUT_DIR}/placeholder/benchmarks.md)
endif()
list(JOIN ARAP_DOC_PAGE_LIST " " ARAP_DOC_PAGES)
configure_file(${PROJECT_SOURCE_DIR}/doc/Doxyfile.in ${ARAP_DOC_OUTPUT_DIR}/Doxyfile @ONLY)

file(GLOB_RECURSE ARAP_DOC_DEPENDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/doc/*.md ${PROJECT_SOURCE_DIR}/doc/fig/*.png
     ${PROJECT_SOURCE_DIR}/include/ARAP/*.h ${PROJECT_SOURCE_DIR}/examples/*.cpp)
# The stamp is written only when Doxygen succeeded without a warning, so a failed run is redone.
set(ARAP_DOC_STAMP ${ARAP_DOC_OUTPUT_DIR}/doxygen.stamp)
add_custom_command(OUTPUT ${ARAP_DOC_STAMP}
                   COMMAND ${CMAKE_COMMAND} -E remove -f ${ARAP_DOC_WARN_LOG} ${ARAP_DOC_STAMP}
                   COMMAND Doxygen::doxygen ${ARAP_DOC_OUTPUT_DIR}/Doxyfile
                   # WARN_AS_ERROR stops Doxygen at the first warning with a failure status;
                   # the log is checked too, in case a warning slipped through with status 0.
                   COMMAND ${CMAKE_COMMAND} -DLOG=${ARAP_DOC_WARN_LOG} -P ${PROJECT_SOURCE_DIR}/doc/check_warnings.cmake
                   COMMAND ${CMAKE_COMMAND} -E touch ${ARAP_DOC_STAMP}
                   DEPENDS ${ARAP_DOC_OUTPUT_DIR}/Doxyfile ${ARAP_DOC_DEPENDS}
                   WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                   COMMENT "Building the ARAP manual with Doxygen"
                   VERBATIM)
add_custom_target(doc DEPENDS ${ARAP_DOC_STAMP})
