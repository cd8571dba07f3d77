target_sources(shadelab_core PRIVATE svg_plot.cpp pareto.cpp)

# The sweeps and pages that render with both renderers: a separate library, because
# shadelab_core must not depend on raster/ and tracer/ (which depend on core). raster/ and
# tracer/ are added after src/; linking by target name resolves at generate time. The report's
# artefacts section runs shadelab_artefacts' kinds (which depends only on core, raster, tracer).
add_library(shadelab_reporting STATIC tradeoff.cpp report_page.cpp artefact_plots.cpp)
target_include_directories(shadelab_reporting PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(shadelab_reporting PUBLIC shadelab::core shadelab_raster shadelab_tracer shadelab_artefacts
  PRIVATE shadelab_warnings shadelab_fp TBB::tbb nlohmann_json::nlohmann_json)
