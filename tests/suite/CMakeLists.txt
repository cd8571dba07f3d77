# shadelab suite run and merge: the runner's pieces in-process (suite_unit_tests), and the
# command against real children (suite_cli_tests): a renderer that misbehaves on purpose
# (fake_renderer.sh), shadelab's own rasterizer, Mesa, resume, shards merged; the results page
# in headless Chromium (suite_browser).
shadelab_add_gtest(suite_unit_tests LABEL unit SOURCES suite_unit_test.cpp LIBS shadelab::suite)
shadelab_add_gtest(suite_cli_tests LABEL integration SOURCES suite_cli_test.cpp)
target_compile_definitions(suite_cli_tests PRIVATE
  SHADELAB_FAKE_RENDERER="${CMAKE_CURRENT_SOURCE_DIR}/fake_renderer.sh"
  SHADELAB_SCENES="${PROJECT_SOURCE_DIR}/scenes")
if(TARGET shadelab-mesa)
  target_compile_definitions(suite_cli_tests PRIVATE SHADELAB_MESA="$<TARGET_FILE:shadelab-mesa>")
  add_dependencies(suite_cli_tests shadelab-mesa)
endif()
set_tests_properties(suite_cli_tests PROPERTIES TIMEOUT 600)
