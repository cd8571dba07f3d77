shadelab_add_gtest(unit_tests LABEL unit SOURCES
  lighting_model_test.cpp
  camera_test.cpp
  image_io_test.cpp
  image_readers_test.cpp ../support/image_corpus.cpp
  large_allocator_test.cpp
  progress_test.cpp
  # The tests write and inspect files with OpenImageIO itself, and write the readers' corpus
  # with libpng and OpenEXR (tests/support/image_corpus.h).
  LIBS PkgConfig::OIIO PNG::PNG ZLIB::ZLIB OpenEXR::OpenEXR)
shadelab_add_gtest(report_unit_tests LABEL unit SOURCES svg_plot_test.cpp pareto_test.cpp LIBS shadelab::report)
shadelab_add_gtest(artefact_measures_tests LABEL unit SOURCES artefact_measures_test.cpp LIBS shadelab::artefacts)
# Which processes load OpenImageIO (src/core/image/oiio_module_abi.h): links the core only.
shadelab_add_gtest(image_module_tests LABEL integration SOURCES image_module_test.cpp)
# OpenImageIO's own leak on a refused file (lsan_oiio.supp); the slow unwinder so that the
# suppression sees the library's frames.
set_tests_properties(unit_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_oiio.supp;ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0")
