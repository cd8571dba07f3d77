# The rasterizer's benchmarks (raster_bench.cpp), included from tests/bench/CMakeLists.txt.
add_executable(raster_bench ${CMAKE_CURRENT_LIST_DIR}/raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE shadelab::raster shadelab_warnings benchmark::benchmark)
