shadelab_add_gtest(artefacts_tests SOURCES artefact_runs_test.cpp artefacts_cli_test.cpp
  LIBS shadelab::artefacts)
