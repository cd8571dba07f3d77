shadelab_add_gtest(scene_tests LABEL unit SOURCES
  loader_geometry_test.cpp
  loader_camera_test.cpp
  loader_lights_test.cpp
  loader_material_state_test.cpp
  loader_broken_test.cpp
  loader_fuzz_test.cpp
  retessellate_test.cpp
  scene_lint_test.cpp
  LIBS shadelab::generate)
