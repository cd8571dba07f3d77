# The comparison library against idiff itself: the tests run the installed `idiff` on the same
# pairs and compare figures. idiff missing is a test FAILURE (not a skip): without it nothing
# proves the figures match.
find_program(SHADELAB_IDIFF_EXECUTABLE idiff)
shadelab_add_gtest(compare_tests SOURCES
  idiff_compat_test.cpp
  exit_codes_test.cpp
  ciede2000_test.cpp
  ssim_test.cpp
  flip_test.cpp
  heatmap_test.cpp
  masks_test.cpp
  determinism_test.cpp
  real_input_test.cpp
  LIBS shadelab::compare)
target_compile_definitions(compare_tests PRIVATE SHADELAB_IDIFF="${SHADELAB_IDIFF_EXECUTABLE}")
target_link_libraries(compare_tests PRIVATE TBB::tbb)
add_dependencies(compare_tests shadelab)
