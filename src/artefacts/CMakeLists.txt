target_sources(shadelab_core PRIVATE measures.cpp)

# The runs of `shadelab artefacts`: they render with both renderers, so they cannot live in
# shadelab_core (raster and tracer depend on it). raster/ and tracer/ are added after src/, and
# CMake resolves these target names at generate time.
add_library(shadelab_artefacts STATIC artefact_runs.cpp)
target_include_directories(shadelab_artefacts PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_artefacts PUBLIC shadelab::core shadelab::raster shadelab::tracer
  PRIVATE shadelab_warnings)
