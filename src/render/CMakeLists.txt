# shadelab::render: the one front door to both renderers: a render request validated whole
# before any work, then dispatched to raster/ or tracer/; and the description of a loaded
# scene that `inspect` prints.
add_library(shadelab_render STATIC scene_summary.cpp)
add_library(shadelab::render ALIAS shadelab_render)
target_link_libraries(shadelab_render PUBLIC shadelab::raster shadelab::tracer PRIVATE shadelab_warnings)
