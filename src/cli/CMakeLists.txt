# The shadelab executable: a thin CLI over the libraries (parse, call, print). Everything but
# main() is the library shadelab_cli, so the option parser's fuzz target (tests/fuzz) runs the
# same code as the executable.
add_library(shadelab_cli STATIC
  app.cpp
  commands.cpp
  cmd_scene.cpp
  cmd_scene_wrap.cpp
  scene_options.cpp
  cmd_inspect.cpp
  cmd_render.cpp
  cmd_diff.cpp
  cmd_artefacts.cpp
  cmd_report.cpp
  cmd_tradeoff.cpp
  cmd_verify.cpp
  cmd_suite.cpp
  cmd_suite_generate.cpp
  cmd_suite_run.cpp
  raster_flags.cpp)
add_library(shadelab::cli ALIAS shadelab_cli)
target_link_libraries(shadelab_cli PUBLIC shadelab::report shadelab::verify shadelab::suite CLI11::CLI11 PRIVATE shadelab_warnings)

add_executable(shadelab main.cpp)
target_link_libraries(shadelab PRIVATE shadelab::cli shadelab_warnings)
