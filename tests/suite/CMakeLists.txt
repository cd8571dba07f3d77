# The conformance corpus (`shadelab suite generate`): the pairwise design's coverage, the
# corpus's names, limits, determinism and loading (corpus_tests), and every case drawn by
# shadelab's own rasterizer judged conformant by verify (corpus_conformance_tests).
shadelab_add_gtest(pairwise_tests LABEL unit SOURCES pairwise_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(corpus_tests LABEL unit SOURCES corpus_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(corpus_conformance_tests LABEL integration SOURCES corpus_conformance_test.cpp
  LIBS shadelab::suite)
shadelab_add_gtest(suite_cli_tests LABEL integration SOURCES suite_cli_test.cpp)
