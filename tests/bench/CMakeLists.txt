# Benchmarks (Google Benchmark). Each section is self-contained; run a binary directly, e.g.
# `build/tests/bench/tracer_bench`.

# ---- tracer_bench (tracer): primary rays per second, full shading vs Embree traversal alone ----
find_package(benchmark REQUIRED)
add_executable(tracer_bench tracer_bench.cpp)
target_link_libraries(tracer_bench PRIVATE shadelab::tracer benchmark::benchmark TBB::tbb shadelab_warnings)
