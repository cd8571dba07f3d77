# shadelab verify: the envelope and the verdict (verify_tests), the catalogue's diagnosis
# (diagnosis_tests) on the rasterizer's own images
# (Mesa's are judged in tests/oracle), and the command line.
shadelab_add_gtest(verify_tests LABEL integration SOURCES verify_test.cpp LIBS shadelab::verify)
shadelab_add_gtest(diagnosis_tests LABEL integration SOURCES diagnosis_test.cpp LIBS shadelab::verify)
shadelab_add_gtest(verify_cli_tests LABEL integration SOURCES verify_cli_test.cpp)
# The traversal envelope's width on scenes known by hand, and its admission of every
# conforming rasterization (shadelab's own at every precision GL allows).
shadelab_add_gtest(envelope_tests LABEL unit SOURCES envelope_test.cpp LIBS shadelab::verify)
shadelab_add_gtest(diagnosis_cli_tests LABEL integration SOURCES diagnosis_cli_test.cpp)
