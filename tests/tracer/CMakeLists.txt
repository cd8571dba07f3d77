# The tracer's tests: closed-form images, extremes, determinism, convergence, area lights,
# exact-surface intersectors, bad input.
shadelab_add_gtest(tracer_tests SOURCES
  closed_form_test.cpp
  LIBS shadelab::tracer TBB::tbb)
