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
