# The web page (web/, docs/web.md) in a real browser: tests/browser/run.mjs drives Debian's
# chromium headless through playwright-core against the built tunnelsight-server and CLI.
# ts_web (in ALL) runs `npm ci` in web/ when web/package-lock.json changed (the one step that
# downloads: at build time, never at test time) and builds web/dist; the test builds its own copy of
# the page from web/src into its output folder, so it always tests the sources as they are.
# Without node or npm the test is still registered, and fails saying so.
find_program(TS_NODE node)
find_program(TS_NPM npm)
set(TS_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(TS_BROWSER_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

if(TS_NODE AND TS_NPM)
  add_custom_command(
    OUTPUT ${TS_WEB_DIR}/node_modules/.package-lock.json
    COMMAND ${TS_NPM} ci --prefer-offline --no-audit --no-fund
    WORKING_DIRECTORY ${TS_WEB_DIR}
    DEPENDS ${TS_WEB_DIR}/package.json ${TS_WEB_DIR}/package-lock.json
    COMMENT "web: npm ci (web/package-lock.json)")
  file(GLOB TS_WEB_SOURCES CONFIGURE_DEPENDS ${TS_WEB_DIR}/src/*)
  add_custom_command(
    OUTPUT ${TS_WEB_DIR}/dist/index.html
    COMMAND ${TS_NPM} run build
    WORKING_DIRECTORY ${TS_WEB_DIR}
    DEPENDS ${TS_WEB_DIR}/node_modules/.package-lock.json ${TS_WEB_DIR}/build.mjs ${TS_WEB_SOURCES}
            ${PROJECT_SOURCE_DIR}/proto/tunnelsight.proto
    COMMENT "web: npm run build (web/dist)")
  add_custom_target(ts_web ALL DEPENDS ${TS_WEB_DIR}/dist/index.html)
  add_test(NAME browser_page COMMAND ${TS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs --bin ${CMAKE_BINARY_DIR}
                                     --out ${TS_BROWSER_OUT})
else()
  add_test(NAME browser_page COMMAND ${CMAKE_COMMAND} -DWHAT=node/npm -P ${CMAKE_CURRENT_SOURCE_DIR}/missing.cmake)
endif()
set_tests_properties(browser_page PROPERTIES LABELS browser TIMEOUT 120)
