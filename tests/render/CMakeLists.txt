# The render front door: request validation and the renderers' options (unit), and the commands'
# refusals before any work (integration: they run the shadelab binary).
shadelab_add_gtest(render_tests LABEL unit SOURCES render_request_test.cpp window_depth_test.cpp inspect_sample_test.cpp LIBS shadelab::render)
shadelab_add_gtest(render_cli_tests LABEL integration SOURCES render_cli_test.cpp inspect_cli_test.cpp)
