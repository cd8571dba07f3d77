shadelab_add_gtest(raster_tests LABEL unit SOURCES
  fill_rule_test.cpp
  render_test.cpp
  clipping_test.cpp
  shading_test.cpp
  interpolation_test.cpp
  polygon_test.cpp
  extremes_test.cpp
  pixel_probe_test.cpp
  variant_switch_test.cpp
  only_rows_test.cpp
  LIBS shadelab::raster)
