# shadelab::raster — the scanline rasterizer. Never includes tracer/.
add_library(shadelab_raster STATIC
  rasterizer.cpp
  vertex_stage.cpp
  clipper.cpp
  setup.cpp
  scanline.cpp
  shading.cpp
  framebuffer.cpp
  pixel_probe.cpp
  envelope.cpp)
add_library(shadelab::raster ALIAS shadelab_raster)
target_link_libraries(shadelab_raster PUBLIC shadelab::core PRIVATE shadelab_warnings TBB::tbb)
