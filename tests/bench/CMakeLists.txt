# Benchmarks (Google Benchmark). Not part of ctest: run them with `make bench`, which prints
# figures as ratios against a peer measured in the same run.
find_package(benchmark REQUIRED)

add_executable(lighting_bench lighting_bench.cpp)
target_link_libraries(lighting_bench PRIVATE shadelab::core shadelab_warnings benchmark::benchmark)
include(${CMAKE_CURRENT_LIST_DIR}/raster.cmake)
