# The tracer's tests: closed-form images, extremes, determinism, convergence, area lights,
# exact-surface intersectors, bad input and inspect.
shadelab_add_gtest(tracer_tests SOURCES
  closed_form_test.cpp
  extremes_test.cpp
  area_light_test.cpp
  determinism_test.cpp
  exact_surfaces_test.cpp
  bad_input_test.cpp
  subdivision_test.cpp
  shadows_test.cpp
  LIBS shadelab::tracer TBB::tbb)
