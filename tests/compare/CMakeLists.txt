# The comparison library's metrics on their own (unit), and the library and `shadelab diff`
# against idiff itself (integration): those tests run the installed `idiff` and the command on
# the same pairs and compare figures, exit codes, heatmaps and written bytes. idiff missing is a
# test FAILURE (not a skip): without it nothing proves the figures match.
shadelab_add_gtest(compare_tests LABEL unit SOURCES
  ciede2000_test.cpp
  ssim_test.cpp
  flip_test.cpp
  LIBS shadelab::compare)

find_program(SHADELAB_IDIFF_EXECUTABLE idiff)
shadelab_add_gtest(compare_cli_tests LABEL integration SOURCES
  idiff_compat_test.cpp
  exit_codes_test.cpp
  heatmap_test.cpp
  masks_test.cpp
  determinism_test.cpp
  real_input_test.cpp
  LIBS shadelab::compare TBB::tbb PkgConfig::OIIO)  # real_input_test.cpp writes a 16-bit PNG with OIIO
target_compile_definitions(compare_cli_tests PRIVATE SHADELAB_IDIFF="${SHADELAB_IDIFF_EXECUTABLE}")
