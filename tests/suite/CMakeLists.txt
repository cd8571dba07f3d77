# The conformance suite's components: the pairwise design's coverage (pairwise_tests).
shadelab_add_gtest(pairwise_tests LABEL unit SOURCES pairwise_test.cpp LIBS shadelab::suite)
