# Mesa (OSMesa, Gallium llvmpipe) as an oracle for the rasterizer and the shared lighting model.
# Link libOSMesa only: with libGL beside it, GL calls would resolve to libGL's dispatch and
# draw nowhere.
find_library(OSMESA_LIB OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
if(NOT OSMESA_LIB OR NOT OSMESA_INCLUDE_DIR)
  message(FATAL_ERROR "OSMesa not found: install libosmesa6-dev (.ci/install-deps does), or configure "
                      "with -DSHADELAB_BUILD_ORACLE=OFF to build without the Mesa oracle tests")
endif()

add_library(shadelab_mesa_oracle STATIC mesa_renderer.cpp oracle_scenes.cpp probe_scenes.cpp)
target_include_directories(shadelab_mesa_oracle PUBLIC ${OSMESA_INCLUDE_DIR})
target_link_libraries(shadelab_mesa_oracle PUBLIC shadelab::core shadelab_gl_draw ${OSMESA_LIB} PRIVATE shadelab_warnings)

shadelab_add_gtest(oracle_tests LABEL oracle SOURCES
  mesa_model_test.cpp
  oracle_test.cpp
  mesa_conventions_test.cpp
  LIBS shadelab::raster shadelab_mesa_oracle ${OSMESA_LIB})

# shadelab-mesa: a scene file drawn by Mesa, for `make demo` and the verify tests.
add_executable(shadelab-mesa mesa_render_main.cpp)
target_link_libraries(shadelab-mesa PRIVATE shadelab_mesa_oracle shadelab::compare ${OSMESA_LIB} shadelab_warnings)

# verify against Mesa's own images: zero false alarms on llvmpipe and softpipe, and the
# mistakes GL state can express diagnosed as themselves.
shadelab_add_gtest(oracle_verify_tests LABEL oracle SOURCES verify_mesa_test.cpp verify_extremes_test.cpp
  LIBS shadelab::verify shadelab_mesa_oracle ${OSMESA_LIB})
add_test(NAME oracle_verify_tests_softpipe COMMAND oracle_verify_tests --gtest_color=no)
set_tests_properties(oracle_verify_tests_softpipe PROPERTIES LABELS oracle SKIP_RETURN_CODE 77 ENVIRONMENT GALLIUM_DRIVER=softpipe)
