# The artefact runs (each writes its scenes and JSON into a folder) and `shadelab artefacts`.
shadelab_add_gtest(artefacts_tests LABEL integration SOURCES artefact_runs_test.cpp artefacts_cli_test.cpp
  LIBS shadelab::artefacts)
