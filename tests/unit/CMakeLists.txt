shadelab_add_gtest(unit_tests LABEL unit SOURCES
  lighting_model_test.cpp
  camera_test.cpp
  image_io_test.cpp)
shadelab_add_gtest(report_unit_tests LABEL unit SOURCES svg_plot_test.cpp pareto_test.cpp LIBS shadelab::report)
shadelab_add_gtest(artefact_measures_tests LABEL unit SOURCES artefact_measures_test.cpp LIBS shadelab::artefacts)
