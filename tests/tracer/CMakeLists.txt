# The tracer's tests: closed-form images, extremes, determinism, convergence, area lights,
# exact-surface intersectors, bad input and inspect, Embree errors, and the render command's tracer warnings.
shadelab_add_gtest(tracer_tests SOURCES
  closed_form_test.cpp
  extremes_test.cpp
  area_light_test.cpp
  determinism_test.cpp
  exact_surfaces_test.cpp
  bad_input_test.cpp
  embree_error_test.cpp
  subdivision_test.cpp
  shadows_test.cpp
  render_cli_test.cpp
  LIBS shadelab::tracer TBB::tbb)
add_dependencies(tracer_tests shadelab)  # render_cli_test runs the command
