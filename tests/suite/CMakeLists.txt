# The conformance corpus (`shadelab suite generate`): the pairwise design's coverage, the
# corpus's names, limits, determinism and loading (corpus_tests), and every case drawn by
# shadelab's own rasterizer judged conformant by verify (corpus_conformance_tests).
shadelab_add_gtest(pairwise_tests LABEL unit SOURCES pairwise_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(corpus_tests LABEL unit SOURCES corpus_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(corpus_conformance_tests LABEL integration SOURCES corpus_conformance_test.cpp
  LIBS shadelab::suite)
shadelab_add_gtest(suite_cli_tests LABEL integration SOURCES suite_cli_test.cpp)

# Every corpus scene through the Khronos glTF validator (as generate_khronos_validator does
# for the kinds); fails, not skips, without node or the validator package.
find_program(SHADELAB_NODE NAMES node nodejs)
add_test(NAME suite_corpus_khronos_validator
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_corpus.sh
    $<TARGET_FILE:shadelab> "${SHADELAB_NODE}" ${PROJECT_SOURCE_DIR}/tests/node
    ${CMAKE_CURRENT_BINARY_DIR}/validated)
set_tests_properties(suite_corpus_khronos_validator PROPERTIES LABELS "validator")

# shadelab suite run and merge: the runner's pieces in-process (runner_unit_tests), and the
# command against real children (runner_cli_tests): a renderer that misbehaves on purpose
# (fake_renderer.sh), shadelab's own rasterizer, Mesa, resume, shards merged; the results page
# in headless Chromium (suite_browser).
shadelab_add_gtest(runner_unit_tests LABEL unit SOURCES runner_unit_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(runner_cli_tests LABEL integration SOURCES runner_cli_test.cpp)
target_compile_definitions(runner_cli_tests PRIVATE
  SHADELAB_FAKE_RENDERER="${CMAKE_CURRENT_SOURCE_DIR}/fake_renderer.sh"
  SHADELAB_SCENES="${PROJECT_SOURCE_DIR}/scenes")
if(TARGET shadelab-mesa)
  target_compile_definitions(runner_cli_tests PRIVATE SHADELAB_MESA="$<TARGET_FILE:shadelab-mesa>")
  add_dependencies(runner_cli_tests shadelab-mesa)
endif()
set_tests_properties(runner_cli_tests PROPERTIES TIMEOUT 600 COST 20)

# The results page in headless Chromium (as tests/browser checks the report).
find_program(SHADELAB_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME suite_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_suite_browser_test.sh
    $<TARGET_FILE:shadelab> "${SHADELAB_NODE}" ${PROJECT_SOURCE_DIR}/tests/node "${SHADELAB_CHROMIUM}"
    ${CMAKE_CURRENT_BINARY_DIR}/browser-out ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(suite_browser PROPERTIES LABELS "browser" TIMEOUT 300)

# The corpus through shadelab's rasterizer, clean and with each mistake its switches draw.
# Label corpus: six runs of the whole corpus, minutes under ASan for code runner_cli_tests
# already runs there, so `make sanitize` leaves it to `make test`.
add_test(NAME suite_mistakes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_mistakes_test.sh $<TARGET_FILE:shadelab>
    ${CMAKE_CURRENT_BINARY_DIR}/mistakes-out)
set_tests_properties(suite_mistakes PROPERTIES LABELS "corpus" TIMEOUT 900 COST 80)
