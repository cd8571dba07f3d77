# shadelab::tracer — the Embree 3 ground truth. Never includes raster/.
add_library(shadelab_tracer STATIC tracer.cpp)
add_library(shadelab::tracer ALIAS shadelab_tracer)
target_include_directories(shadelab_tracer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shadelab_tracer PUBLIC shadelab::core PRIVATE shadelab_warnings embree TBB::tbb)
