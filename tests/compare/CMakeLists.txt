# The comparison library's metrics on their own (unit), and the library and `shadelab diff`
# against idiff itself (integration): those tests run the installed `idiff` and the command on
# the same pairs and compare figures, exit codes, heatmaps and written bytes. idiff missing is a
# test FAILURE (not a skip): without it nothing proves the figures match.
shadelab_add_gtest(compare_tests LABEL unit SOURCES
  ciede2000_test.cpp
  ssim_test.cpp
  flip_test.cpp
  LIBS shadelab::compare)
# ssim_test.cpp checks SSIM against scikit-image (tests/compare/ssim_reference.py), with the
# interpreter Debian's python3-skimage is installed for: a python3 found first on PATH (pyenv,
# a virtualenv) need not see it. Missing, the test fails and says to run .ci/install-deps.
find_program(SHADELAB_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SHADELAB_PYTHON3 NAMES python3)
target_compile_definitions(compare_tests PRIVATE SHADELAB_PYTHON3="${SHADELAB_PYTHON3}")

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
set_tests_properties(compare_cli_tests PROPERTIES COST 28)
