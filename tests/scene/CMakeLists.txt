shadelab_add_gtest(scene_tests SOURCES
  loader_geometry_test.cpp)
