# shadelab-gl (src/gl) on Mesa's llvmpipe and softpipe through headless EGL, against verify and
# the OSMesa oracle (the same drawing code in another context).
foreach(driver llvmpipe softpipe)
  add_test(NAME gl_harness_${driver}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_gl_harness_test.sh
      $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab-gl> $<TARGET_FILE:shadelab-mesa> ${PROJECT_SOURCE_DIR}/scenes
      ${CMAKE_CURRENT_BINARY_DIR}/out-${driver})
  set_tests_properties(gl_harness_${driver} PROPERTIES LABELS "gl" TIMEOUT 600 COST 60 ENVIRONMENT GALLIUM_DRIVER=${driver})
endforeach()

# The generated corpus through shadelab-gl against the shipped baselines (baselines/).
foreach(driver llvmpipe softpipe)
  add_test(NAME gl_suite_${driver}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_gl_suite_test.sh
      $<TARGET_FILE:shadelab> $<TARGET_FILE:shadelab-gl> ${PROJECT_SOURCE_DIR}/baselines/${driver}.csv
      ${CMAKE_CURRENT_BINARY_DIR}/suite-${driver})
  set_tests_properties(gl_suite_${driver} PROPERTIES LABELS "gl" TIMEOUT 600 COST 60 ENVIRONMENT GALLIUM_DRIVER=${driver})
endforeach()
