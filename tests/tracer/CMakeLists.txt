# The tracer's tests: closed-form images, extremes, determinism, convergence, area lights, the
# prepared and batched lighting model,
# exact-surface intersectors, bad input and inspect, Embree errors; and, apart because it runs
# the command, the render command's tracer warnings.
shadelab_add_gtest(tracer_tests LABEL unit SOURCES
  closed_form_test.cpp
  extremes_test.cpp
  area_light_test.cpp
  determinism_test.cpp
  exact_surfaces_test.cpp
  bad_input_test.cpp
  embree_error_test.cpp
  subdivision_test.cpp
  shadows_test.cpp
  prepared_lighting_test.cpp
  LIBS shadelab::tracer TBB::tbb)
shadelab_add_gtest(tracer_cli_tests LABEL integration SOURCES render_cli_test.cpp)
