# The shadelab executable: a thin CLI over the libraries (parse, call, print).
add_executable(shadelab
  main.cpp
  cmd_scene.cpp
  scene_options.cpp
  cmd_inspect.cpp
  cmd_render.cpp
  cmd_diff.cpp
  cmd_artefacts.cpp
  cmd_report.cpp
  cmd_tradeoff.cpp
  cmd_verify.cpp
  raster_flags.cpp)
target_link_libraries(shadelab PRIVATE shadelab::report shadelab::verify shadelab_warnings CLI11::CLI11)
