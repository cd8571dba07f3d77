shadelab_add_gtest(scene_tests LABEL unit SOURCES
  caselist_test.cpp
  loader_geometry_test.cpp
  loader_camera_test.cpp
  loader_lights_test.cpp
  loader_material_state_test.cpp
  loader_broken_test.cpp
  loader_fuzz_test.cpp
  retessellate_test.cpp
  scene_lint_test.cpp
  LIBS shadelab::generate)
# User meshes (.obj, .ply, .stl, .off) through assimp, and --scene-state (docs/MESH_INPUT.md).
shadelab_add_gtest(mesh_import_tests LABEL unit SOURCES mesh_import_test.cpp LIBS shadelab::render)
shadelab_add_gtest(mesh_broken_tests LABEL unit SOURCES mesh_broken_test.cpp)
shadelab_add_gtest(mesh_cli_tests LABEL integration SOURCES mesh_cli_test.cpp)
set_tests_properties(mesh_import_tests mesh_broken_tests PROPERTIES
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_assimp.supp")
