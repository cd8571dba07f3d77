# shadelab::tracer — the Embree 3 ground truth. Never includes raster/.
#   embree_scene     device, scene, triangle filter, user-geometry callbacks
#   exact_surfaces   sphere / cylinder / torus / bilinear patch intersection in double
#   shading          hit -> colour through the shared lighting model
#   shade_batch      the prepared model over a batch of hits, vectorised (AVX-512 / AVX2 / SSE2)
#   area_light       adaptive integration of rectangle lights
#   primary_rays     ray generation: a window sample's primary ray, a tile row's rays
#   primary_hits     a ray stream through Embree, its hits resolved in double
#   film             a pixel's samples box-filtered into the colour and AOV images
#   tracer           the tile loop, render(), inspectPixel() and traceWindowSample()
add_library(shadelab_tracer STATIC
  tracer.cpp primary_rays.cpp primary_hits.cpp film.cpp embree_scene.cpp exact_surfaces.cpp shading.cpp shade_batch.cpp area_light.cpp)
add_library(shadelab::tracer ALIAS shadelab_tracer)
target_link_libraries(shadelab_tracer PUBLIC shadelab::core embree PRIVATE shadelab_warnings TBB::tbb)
# errno is never read: without it GCC vectorises sqrt (the values are IEEE sqrt either way).
set_source_files_properties(shade_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
