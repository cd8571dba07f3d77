# Benchmarks (Google Benchmark). Not part of ctest: run them with `make bench`, which prints
# figures as ratios against a peer measured in the same run. Each section is self-contained;
# a binary can also be run directly, e.g. `build/tests/bench/tracer_bench`.
find_package(benchmark REQUIRED)

# ---- lighting_bench: one evaluation of the shared model, minimal vs full feature set ----
add_executable(lighting_bench lighting_bench.cpp)
target_link_libraries(lighting_bench PRIVATE shadelab::core shadelab_warnings benchmark::benchmark)

# ---- tracer_bench (tracer): primary rays per second, full shading vs Embree traversal alone ----
add_executable(tracer_bench tracer_bench.cpp)
target_link_libraries(tracer_bench PRIVATE shadelab::tracer benchmark::benchmark TBB::tbb shadelab_warnings)

# ---- raster_bench (raster): frame time per shading, interpolation and evaluation ----
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE shadelab::raster shadelab_warnings benchmark::benchmark)

# ---- verify_bench (verify): the verdict and the diagnosis against one render of the scene ----
add_executable(verify_bench verify_bench.cpp)
target_link_libraries(verify_bench PRIVATE shadelab::verify shadelab_warnings benchmark::benchmark)

# ---- loader_bench (scene loading): loadScene against tinygltf alone on the same 1M-triangle
# file (.glb, .gltf with a data URI, .gltf with a .bin), and the peak memory of one load ----
add_executable(loader_bench loader_bench.cpp)
target_link_libraries(loader_bench PRIVATE shadelab::core shadelab::generate TinyGLTF::TinyGLTF shadelab_warnings
  benchmark::benchmark)

# ---- envelope_compare (verify): the traversal envelope against the four-render one, pixel by
# pixel, on the gallery (looser / tighter, at edges and inside) ----
add_executable(envelope_compare envelope_compare.cpp)
target_link_libraries(envelope_compare PRIVATE shadelab::verify shadelab_warnings)
target_compile_definitions(envelope_compare PRIVATE SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SHADELAB_BUILD_ORACLE)  # and Mesa's images judged by both
  target_link_libraries(envelope_compare PRIVATE shadelab_mesa_oracle)
  target_compile_definitions(envelope_compare PRIVATE SHADELAB_ENVELOPE_COMPARE_MESA)
endif()

# ---- mesa_bench (oracle): Mesa's frame on the ~100k-triangle Gouraud scene at 1024 x 1024,
# with the rasterizer's frame of the same scene as its peer ----
if(SHADELAB_BUILD_ORACLE)
  add_executable(mesa_bench mesa_bench.cpp)
  target_link_libraries(mesa_bench PRIVATE shadelab_mesa_oracle shadelab::raster shadelab_warnings
    benchmark::benchmark)
endif()
