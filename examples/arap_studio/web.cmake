# The studio's page (examples/arap_studio/web): three.js, and puppeteer-core for the browser tests,
# from npm, pinned in web/package.json and web/package-lock.json. arap_studio serves the page's own
# files as /static/NAME and three.js straight from web/node_modules/three (doc/studio.md, "Static
# files"), so the build only has to install the lock file's packages there.
#
# Include it where the arap_studio target is defined, then
#   add_dependencies(arap_studio arap_studio_web)
#   arap_studio_add_browser_tests(arap_studio arap_deform)   # in a tested build
#
# `npm ci` runs only when web/node_modules is missing or older than the lock file: a build whose
# node_modules is in place needs no network (and no registry is contacted at run time: the page
# loads nothing from outside the machine). --ignore-scripts: none of the packages needs an install
# script, and puppeteer-core downloads no browser (the tests drive Debian's /usr/bin/chromium).

set(ARAP_STUDIO_WEB_DIR "${CMAKE_CURRENT_LIST_DIR}/web" CACHE INTERNAL "the studio page's folder")
find_program(ARAP_NODE_EXECUTABLE node)
find_program(ARAP_NPM_EXECUTABLE npm)
find_program(ARAP_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ARAP_CHROMIUM_EXECUTABLE)
  find_program(ARAP_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
endif()

set(ARAP_STUDIO_WEB_FOUND FALSE CACHE INTERNAL "")
if(ARAP_NODE_EXECUTABLE AND ARAP_NPM_EXECUTABLE)
  execute_process(COMMAND "${ARAP_NODE_EXECUTABLE}" --version OUTPUT_VARIABLE _arap_node_version
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _arap_node_result)
  string(REGEX REPLACE "^v([0-9]+).*" "\\1" _arap_node_major "${_arap_node_version}")
  # Node 18 is Debian 12's; the lock file's packages all accept it (their `engines`).
  if(_arap_node_result EQUAL 0 AND _arap_node_major GREATER_EQUAL 18)
    set(ARAP_STUDIO_WEB_FOUND TRUE CACHE INTERNAL "node 18 or newer and npm")
  else()
    message(STATUS "ARAP Studio: node ${_arap_node_version} is older than 18: no page")
  endif()
endif()

if(ARAP_STUDIO_WEB_FOUND AND NOT TARGET arap_studio_web)
  set(_arap_npm_stamp "${ARAP_STUDIO_WEB_DIR}/node_modules/.package-lock.json")
  add_custom_command(
    OUTPUT "${_arap_npm_stamp}"
    COMMAND "${CMAKE_COMMAND}" -E env PUPPETEER_SKIP_DOWNLOAD=1
            "${ARAP_NPM_EXECUTABLE}" ci --no-audit --no-fund --ignore-scripts --loglevel=error
    # npm leaves the hidden lock file's time alone when nothing changed; the stamp must be newer
    # than the lock file for the next build to skip this step.
    COMMAND "${CMAKE_COMMAND}" -E touch "${_arap_npm_stamp}"
    DEPENDS "${ARAP_STUDIO_WEB_DIR}/package.json" "${ARAP_STUDIO_WEB_DIR}/package-lock.json"
    WORKING_DIRECTORY "${ARAP_STUDIO_WEB_DIR}"
    COMMENT "ARAP Studio: npm ci (three.js, puppeteer-core) in examples/arap_studio/web"
    VERBATIM)
  add_custom_target(arap_studio_web DEPENDS "${_arap_npm_stamp}"
    SOURCES "${ARAP_STUDIO_WEB_DIR}/index.html" "${ARAP_STUDIO_WEB_DIR}/studio.css"
            "${ARAP_STUDIO_WEB_DIR}/studio.js" "${ARAP_STUDIO_WEB_DIR}/app.js" "${ARAP_STUDIO_WEB_DIR}/colours.js"
            "${ARAP_STUDIO_WEB_DIR}/viewer.js" "${ARAP_STUDIO_WEB_DIR}/mesh.js" "${ARAP_STUDIO_WEB_DIR}/picking.js"
            "${ARAP_STUDIO_WEB_DIR}/brush.js" "${ARAP_STUDIO_WEB_DIR}/groups.js" "${ARAP_STUDIO_WEB_DIR}/tools.js"
            "${ARAP_STUDIO_WEB_DIR}/keys.js" "${ARAP_STUDIO_WEB_DIR}/settings.js" "${ARAP_STUDIO_WEB_DIR}/files.js"
            "${ARAP_STUDIO_WEB_DIR}/overlay.js" "${ARAP_STUDIO_WEB_DIR}/connection.js" "${ARAP_STUDIO_WEB_DIR}/frame_loop.js"
            "${ARAP_STUDIO_WEB_DIR}/protocol.js" "${ARAP_STUDIO_WEB_DIR}/topology.js" "${ARAP_STUDIO_WEB_DIR}/rigidity.js"
            "${ARAP_STUDIO_WEB_DIR}/colour_map.js")
endif()

# The page's tests. `studio_page_units`: the frame decoding and topology in Node (no browser).
# `studio_browser`: arap_studio on the cactus, driven by real mouse events in headless chromium,
# checked against arap_deform (web/test/browser.test.mjs says what it checks). Label `browser`.
function(arap_studio_add_browser_tests server_target tool_target)
  if(NOT ARAP_STUDIO_WEB_FOUND)
    return()
  endif()
  add_test(NAME studio_page_units
           COMMAND "${ARAP_NODE_EXECUTABLE}" --test "${ARAP_STUDIO_WEB_DIR}/test/units.test.mjs")
  set_tests_properties(studio_page_units PROPERTIES LABELS "browser" TIMEOUT 60)
  if(NOT ARAP_CHROMIUM_EXECUTABLE)
    message(STATUS "ARAP Studio: no chromium (apt-get install chromium): no browser test")
    return()
  endif()
  set(_work "${CMAKE_CURRENT_BINARY_DIR}/studio_browser")
  add_test(NAME studio_browser
           COMMAND "${ARAP_NODE_EXECUTABLE}" "${ARAP_STUDIO_WEB_DIR}/test/browser.test.mjs"
                   --server "$<TARGET_FILE:${server_target}>" --tool "$<TARGET_FILE:${tool_target}>"
                   --mesh "${PROJECT_SOURCE_DIR}/data/botsch08/cactus.off" --work "${_work}"
                   --chromium "${ARAP_CHROMIUM_EXECUTABLE}")
  # RUN_SERIAL: chromium's SwiftShader and the server's deformation thread both want the cores;
  # beside other tests the frame timings it waits on stretch.
  set_tests_properties(studio_browser PROPERTIES LABELS "browser" TIMEOUT 240 RUN_SERIAL TRUE)
endfunction()
