# shadelab_check_layers(): runs cmake/check_layers.cmake over the tree before any layer library
# compiles, and again whenever a source file changes, so an include against the layer order is
# a build error, not a review comment.
function(shadelab_check_layers)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/src/*.h" "${PROJECT_SOURCE_DIR}/src/*.cpp"
    "${PROJECT_SOURCE_DIR}/raster/*.h" "${PROJECT_SOURCE_DIR}/raster/*.cpp"
    "${PROJECT_SOURCE_DIR}/tracer/*.h" "${PROJECT_SOURCE_DIR}/tracer/*.cpp")
  set(stamp "${PROJECT_BINARY_DIR}/layer_check.stamp")
  set(script "${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake")
  add_custom_command(OUTPUT "${stamp}"
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DSTAMP=${stamp} -P ${script}
    DEPENDS ${sources} ${script}
    COMMENT "Checking the layers' includes"
    VERBATIM)
  add_custom_target(shadelab_layer_check ALL DEPENDS "${stamp}")
  foreach(lib shadelab_core shadelab_raster shadelab_tracer shadelab_render shadelab_compare shadelab_generate
              shadelab_artefacts shadelab_report shadelab_suite shadelab_cli shadelab)
    add_dependencies(${lib} shadelab_layer_check)
  endforeach()
endfunction()
