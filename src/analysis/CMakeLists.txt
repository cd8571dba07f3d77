# The analysis layer: what is built on the renderers' images. One library per folder, each
# linking only what it names; the layer check (cmake/ShadelabLayers.cmake) refuses any include
# that these lines do not allow.
#   compare    idiff-compatible statistics, perceptual metrics, masks, heatmaps   -> core
#   generate   procedural scenes for `shadelab scene` (glTF writer)               -> core
#   artefacts  the classic artefacts: scenes, renders, measurements               -> render, compare, generate
#   verify     conformance envelope, verdict and diagnosis of other renderers' images -> render, compare
#   report     the trade-off sweep, the HTML/Markdown report, SVG plots           -> artefacts
#   suite      conformance suites: the generated corpus, runs, baselines, results -> verify, generate

add_library(shadelab_compare STATIC
  compare/idiff.cpp compare/masks.cpp compare/ciede2000.cpp compare/ssim.cpp compare/flip.cpp
  compare/heatmap.cpp compare/metrics.cpp compare/image_inputs.cpp compare/diff.cpp)
add_library(shadelab::compare ALIAS shadelab_compare)
target_link_libraries(shadelab_compare PUBLIC shadelab::core PRIVATE shadelab_warnings)

add_library(shadelab_generate STATIC
  generate/gltf_writer.cpp generate/scenes.cpp generate/options.cpp)
add_library(shadelab::generate ALIAS shadelab_generate)
target_link_libraries(shadelab_generate PUBLIC shadelab::core PRIVATE shadelab_warnings)

add_library(shadelab_artefacts STATIC
  artefacts/measures.cpp artefacts/run_context.cpp artefacts/registry.cpp artefacts/run_support.cpp
  artefacts/perspective.cpp artefacts/orientation.cpp artefacts/silhouette.cpp
  artefacts/tvertex.cpp artefacts/highlight.cpp artefacts/machband.cpp artefacts/normals.cpp
  artefacts/fog.cpp artefacts/attenuation.cpp)
add_library(shadelab::artefacts ALIAS shadelab_artefacts)
target_link_libraries(shadelab_artefacts
  PUBLIC shadelab::render shadelab::compare shadelab::generate PRIVATE shadelab_warnings)

add_library(shadelab_verify STATIC
  verify/envelope.cpp verify/verdict.cpp verify/catalogue.cpp verify/verify.cpp)
add_library(shadelab::verify ALIAS shadelab_verify)
target_link_libraries(shadelab_verify PUBLIC shadelab::render shadelab::compare PRIVATE shadelab_warnings TBB::tbb)

add_library(shadelab_suite STATIC
  suite/pairwise.cpp suite/corpus.cpp
  suite/renderer_command.cpp suite/baseline.cpp suite/results.cpp suite/junit.cpp suite/suite_html.cpp
  suite/runner.cpp)
add_library(shadelab::suite ALIAS shadelab_suite)
target_link_libraries(shadelab_suite PUBLIC shadelab::verify shadelab::generate PRIVATE shadelab_warnings)

add_library(shadelab_report STATIC
  report/svg_plot.cpp report/pareto.cpp report/requests.cpp report/tradeoff.cpp
  report/scene_figures.cpp report/report_summary.cpp report/report_text.cpp report/report_html.cpp
  report/report_markdown.cpp report/report_assets.cpp report/report_folder.cpp report/report.cpp
  report/artefact_plots.cpp)
add_library(shadelab::report ALIAS shadelab_report)
target_link_libraries(shadelab_report PUBLIC shadelab::artefacts PRIVATE shadelab_warnings)

# The report pages' style and script are files (report/assets/), embedded into the library at
# build time as string constants (report_assets.h), so every page stays self-contained.
set(report_css ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/report.css)
set(report_js ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/report.js)
set(report_embed ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/embed_assets.cmake)
set(report_assets_header ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets_data.h)
add_custom_command(OUTPUT ${report_assets_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${report_assets_header}
    -DASSETS=kReportCss=${report_css},kReportScript=${report_js} -P ${report_embed}
  DEPENDS ${report_css} ${report_js} ${report_embed}
  COMMENT "Embedding the report's style and script"
  VERBATIM)
target_sources(shadelab_report PRIVATE ${report_assets_header})
target_include_directories(shadelab_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
