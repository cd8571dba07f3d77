# shadelab's own rasterizer regression suite: each CTest renders a gallery scene (scenes/) with
# one rasterizer configuration and compares it with its golden PNG in goldens/ through
# `shadelab diff`, with the helper users get (cmake/ShadelabRenderTest.cmake). The suite pins
# what the rasterizer draws today (the Mesa oracle and the analytic tests say whether that is
# right); a change of more than one 8-bit step in any channel of any pixel fails, a change of one
# step passes with idiff's warning in the log.
#
# Refresh every golden after an intended change: `make goldens` (it runs this suite with
# SHADELAB_UPDATE_GOLDENS=1), then review the changed PNGs with `git diff --stat` and
# `shadelab diff` before committing them.
include(ShadelabRenderTest)

set(_scenes ${PROJECT_SOURCE_DIR}/scenes)
set(_goldens ${CMAKE_CURRENT_SOURCE_DIR}/goldens)
set(_thresholds --fail 0.0040 --warn 0.000001)

# raster_golden(NAME SCENE METHOD [render options...]): golden goldens/NAME.png at 128x128.
function(raster_golden name scene method)
  shadelab_add_render_test(raster_${name} ${_scenes}/${scene}.gltf ${method} ${_goldens}/${name}.png
    THRESHOLDS ${_thresholds}
    RENDER_ARGS --size 128x128 ${ARGN})
endfunction()

# The terms of the model, one light type each, at the method that shows it.
raster_golden(ambient-flat            term-ambient          flat)
raster_golden(diffuse-gouraud         term-diffuse          gouraud)
raster_golden(specular-low-phong      term-specular-low     phong)
raster_golden(specular-high-gouraud   term-specular-high    gouraud)
raster_golden(specular-high-phong     term-specular-high    phong)
raster_golden(directional-gouraud     light-directional     gouraud)
raster_golden(point-gouraud           light-point           gouraud)
raster_golden(point-phong             light-point           phong)
raster_golden(spot-gouraud            light-spot            gouraud)
raster_golden(spot-phong              light-spot            phong)
raster_golden(warn-32-phong           light-warn-32         phong)
raster_golden(attenuation-gouraud     attenuation-quadratic gouraud)
raster_golden(area-phong              area-light            phong)
# State: fog and depth cue, two-sided lighting, the viewer, colour material, normalisation.
raster_golden(fog-linear-gouraud      fog-linear            gouraud)
raster_golden(fog-exp-phong           fog-exp               phong)
raster_golden(depthcue-gouraud        fog-depthcue          gouraud)
raster_golden(two-side-on-gouraud     two-side-on           gouraud)
raster_golden(two-side-off-gouraud    two-side-off          gouraud)
raster_golden(viewer-local-phong      viewer-local          phong)
raster_golden(viewer-infinite-phong   viewer-infinite       phong)
raster_golden(color-material-gouraud  color-material        gouraud)
raster_golden(normalize-gouraud       scaled-normalize      gouraud)
raster_golden(no-normalize-gouraud    scaled-no-normalize   gouraud)
raster_golden(unlit-flat              unlit-vertex-colours  flat)
raster_golden(unlit-gouraud           unlit-vertex-colours  gouraud)
# The rasterizer's own choices: interpolation, evaluation, polygons, snapping, coverage.
raster_golden(receding-screen         perspective-receding  gouraud --interp screen)
raster_golden(receding-perspective    perspective-receding  gouraud --interp perspective)
raster_golden(receding-direct         perspective-receding  gouraud --eval direct)
raster_golden(quad-45-native          orientation-quad-45   gouraud --polygons native)
raster_golden(quad-45-triangulated    orientation-quad-45   gouraud --polygons triangulate)
raster_golden(tvertex-lit-gouraud     tvertex-patch-lit     gouraud)
raster_golden(tvertex-coarse-snap     tvertex-patch         gouraud --subpixel-bits 2)
raster_golden(silhouette-12-flat      silhouette-sphere-12  flat)
raster_golden(silhouette-12-spp4      silhouette-sphere-12  gouraud --spp 4)
raster_golden(strip-normals-gouraud   strip-normals         gouraud)
raster_golden(strip-normals-phong     strip-normals         phong)

# The helper itself: a render that differs from its golden must fail and leave the evidence
# (render, golden, heatmap) in its folder; SHADELAB_UPDATE_GOLDENS=1 must write the golden.
add_test(NAME render_test_helper
  COMMAND ${CMAKE_COMMAND} -DSHADELAB=$<TARGET_FILE:shadelab> -DSCENE=${_scenes}/term-diffuse.gltf
    -DOTHER_GOLDEN=${_goldens}/diffuse-gouraud.png -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/helper
    -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/run_render_test.cmake
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_test_helper.cmake)
set_tests_properties(render_test_helper PROPERTIES LABELS "helper")
