# Render regression tests for users (and for shadelab's own rasterizer suite).
#
#   include(ShadelabRenderTest)
#   shadelab_add_render_test(NAME SCENE METHOD GOLDEN
#       [THRESHOLDS --fail 0.004 --failpercent 0.5 ...]   # any `shadelab diff` options
#       [RENDER_ARGS --size 256x256 --spp 4 ...]          # any `shadelab render` options
#       [SHADELAB path/to/shadelab])
#
# registers a CTest that renders SCENE with METHOD into the build folder and compares it with
# GOLDEN through `shadelab diff` (idiff's thresholds and exit codes: 0 pass, 1 warn, 2 fail,
# 3 size mismatch, 4 file error; a warning passes). On failure the fresh image, the golden and
# a heatmap of their difference are written beside each other in
# <build>/render-tests/NAME/ so the evidence is one folder away.
#
# Refresh goldens by running the tests with SHADELAB_UPDATE_GOLDENS=1 in the environment: each
# test then copies its fresh render over its golden instead of comparing.
set(_SHADELAB_RENDER_TEST_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/run_render_test.cmake")

function(shadelab_add_render_test name scene method golden)
  cmake_parse_arguments(ARG "" "SHADELAB" "THRESHOLDS;RENDER_ARGS" ${ARGN})
  if(ARG_SHADELAB)
    set(exe "${ARG_SHADELAB}")
  elseif(TARGET shadelab)
    set(exe "$<TARGET_FILE:shadelab>")
  else()
    find_program(exe shadelab REQUIRED)
  endif()
  set(outdir "${CMAKE_BINARY_DIR}/render-tests/${name}")
  string(REPLACE ";" "\\;" thresholds "${ARG_THRESHOLDS}")
  string(REPLACE ";" "\\;" renderArgs "${ARG_RENDER_ARGS}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DSHADELAB=${exe} -DSCENE=${scene} -DMETHOD=${method} -DGOLDEN=${golden}
      -DOUTDIR=${outdir} -DTHRESHOLDS=${thresholds} -DRENDER_ARGS=${renderArgs}
      -P ${_SHADELAB_RENDER_TEST_SCRIPT})
  set_tests_properties(${name} PROPERTIES LABELS render)
endfunction()
