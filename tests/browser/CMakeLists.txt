# The report in a real browser: Debian's Chromium, headless, driven by playwright-core (npm,
# tests/node). It must fail, not skip, when node, the package or the browser is missing.
find_program(SHADELAB_NODE NAMES node nodejs)
find_program(SHADELAB_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME report_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh
    $<TARGET_FILE:shadelab> "${SHADELAB_NODE}" ${PROJECT_SOURCE_DIR}/tests/node "${SHADELAB_CHROMIUM}"
    ${CMAKE_CURRENT_BINARY_DIR}/out ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(report_browser PROPERTIES LABELS "browser" TIMEOUT 300 COST 33)
