# shadelab::raster — the scanline rasterizer. Never includes tracer/.
add_library(shadelab_raster STATIC rasterizer.cpp)
add_library(shadelab::raster ALIAS shadelab_raster)
target_include_directories(shadelab_raster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shadelab_raster PUBLIC shadelab::core PRIVATE shadelab_warnings TBB::tbb)
