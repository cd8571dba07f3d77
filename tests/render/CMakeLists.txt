# The render front door: request validation, the renderers' options, the commands' refusals.
shadelab_add_gtest(render_tests SOURCES render_request_test.cpp LIBS shadelab::render)
add_dependencies(render_tests shadelab)  # CommandsRefuseBeforeAnyWork runs the command
