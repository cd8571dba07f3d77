shadelab_add_gtest(unit_tests LABEL unit SOURCES
  lighting_model_test.cpp
  camera_test.cpp
  image_io_test.cpp
  LIBS PkgConfig::OIIO)  # the tests write and inspect files with OpenImageIO itself
shadelab_add_gtest(report_unit_tests LABEL unit SOURCES svg_plot_test.cpp pareto_test.cpp LIBS shadelab::report)
shadelab_add_gtest(artefact_measures_tests LABEL unit SOURCES artefact_measures_test.cpp LIBS shadelab::artefacts)
# Which processes load OpenImageIO (src/core/image/oiio_module_abi.h): links the core only.
shadelab_add_gtest(image_module_tests LABEL integration SOURCES image_module_test.cpp)
