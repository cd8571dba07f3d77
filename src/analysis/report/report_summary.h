// The comparison report as data: everything `shadelab report` computes, before any page is
// written. Two steps, both here:
//   planReport()   checks everything the report will need and writes nothing: the options,
//                  every render request (render::validate through validateRequest: --size,
//                  --spp, --reference-spp, --sweep-spp, --threads), the trade-off sweep's
//                  options (validateTradeoff), and every scene file (it exists and loads).
//   buildReport()  renders and measures into a folder: for each scene the ground truth (tracer,
//                  exact where the scene declares a surface, high spp) and the flat, Gouraud and
//                  Phong images (the last two with perspective-correct and screen-space
//                  interpolation), their abs-error heatmaps on one scale per scene, the metrics
//                  (compare/), the artefact figures that apply (scene_figures.h), the trade-off
//                  sweep (tradeoff.h) with its plot and JSON, the sphere gallery's sweep and
//                  plots, and the artefacts section (artefact_plots.h). It writes the files
//                  that hold the measurements (PNGs, heatmaps, SVG plots, JSON, the gallery's
//                  scenes) and returns a ReportSummary naming them.
// The pages are written from the ReportSummary alone (report_html.h, report_markdown.h), and
// writeReport() (report.h) puts the steps together in a folder that appears whole.
//
// Layout of the folder, relative paths as the summary holds them: <scene>/<image>.png (the
// images, their <image>-error.png heatmaps, gouraud-screen-vs-perspective.png when that figure
// applies), <scene>/tradeoff.svg and <scene>/tradeoff.json for scene files; with the sphere
// gallery scenes/sphere-N.gltf, tessellation.svg, tradeoff.svg, tradeoff.json; unless
// ReportOptions::artefacts is off, artefacts/ (perspective.svg, orientation.svg,
// silhouette.svg, KIND.json, the runs' scenes and PNGs).
//
// What it does not do: no EXR output, no AOVs beyond coverage (for the figures), no
// cross-scene aggregation beyond the index table, no artefact kinds beyond the three of
// artefact_plots.h.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/analysis/report/artefact_plots.h"
#include "src/analysis/report/scene_figures.h"
#include "src/analysis/report/tradeoff.h"
#include "src/core/scene/scene.h"
#include "src/render/render.h"

namespace shadelab::report {

struct ReportOptions {
  Viewport viewport{256, 256};
  int referenceSpp = 16;
  int spp = 1;      // the rasterizer's samples per pixel
  int threads = 0;  // 0: all cores; else render::Request::threads
  // The sphere gallery's segment counts, and those at which a file's declared surfaces are
  // re-tessellated in its trade-off sweep (tradeoff.h).
  std::vector<int> galleryTessellations{8, 16, 32};
  bool tradeoff = true;                 // run the sweep for the plots
  TradeoffOptions sweep;                // viewport, referenceSpp, threads, tessellations are overridden
  bool artefacts = true;                // the artefacts page (artefacts.html, artefacts/)
  ArtefactSectionOptions artefactRuns;  // viewport is overridden by `viewport`
  // LoadOptions::sceneStatePath for each scene file ("" = none); not for the sphere gallery.
  std::string sceneStatePath{};
};

// One image of a scene page and, for all but the truth, its error against the truth.
struct ReportImage {
  std::string id;       // "truth", "flat", "gouraud-perspective", ...
  std::string title;    // for people
  std::string file;     // relative to the report folder
  std::string heatmap;  // relative to the report folder; empty for the truth
  double mean = 0, rms = 0, max = 0, psnr = 0, flipMean = 0, deltaE = 0;
};

// A smooth-shaded method under both interpolations.
struct InterpolatedImages {
  ReportImage perspective;  // perspective-correct (GL's)
  ReportImage screen;       // screen-space
};

// One scene: its page and its images, by name.
struct ReportPage {
  std::string name;   // scene name (file stem or sphere-N)
  std::string html;   // its page, relative to the report folder
  std::string scene;  // the scene as shown: the file as given; a gallery sphere relative to the folder
  bool gallerySphere = false;
  ReportImage truth;  // the tracer
  ReportImage flat;
  InterpolatedImages gouraud;
  InterpolatedImages phong;
  std::string tradeoffSvg;                 // relative; the gallery's for a gallery sphere; empty when not run
  std::optional<TradeoffResult> tradeoff;  // the scene's own sweep (scene files)
  std::vector<SceneFigure> figures;        // silhouette, perspective, highlight: always all three

  // In page order: truth, flat, gouraud-perspective, gouraud-screen, phong-perspective, phong-screen.
  std::vector<std::reference_wrapper<const ReportImage>> images() const;
  // The same without the truth: the images measured against it.
  std::vector<std::reference_wrapper<const ReportImage>> compared() const;
  const SceneFigure& figure(const std::string& id) const;
};

// The sphere gallery's sweep: the index's plots and Pareto table.
struct GallerySweep {
  TradeoffResult result;
  std::string tradeoffSvg = "tradeoff.svg";
  std::string tessellationSvg = "tessellation.svg";
  std::string json = "tradeoff.json";
};

struct ReportSummary {
  Viewport viewport;
  int referenceSpp = 16;
  int rasterSpp = 1;
  std::vector<ReportPage> pages;
  std::optional<GallerySweep> gallery;  // when the sphere gallery is in the report and the sweep ran
  ArtefactSection artefacts;            // ran == false when ReportOptions::artefacts is off
  double seconds = 0;                   // the whole report, artefacts section included
};

// ---- the steps ----

// One scene of the report.
struct PlannedScene {
  std::string name;  // unique in the report: the file stem (made safe; -2, -3 when repeated), sphere-N
  std::string path;  // a file: as given; a gallery sphere: relative to the report folder
  bool gallerySphere = false;
  std::optional<Scene> scene;  // a file, loaded; a gallery sphere is generated by buildReport
};

// Every render a scene page makes, by the image it gives.
struct PageRequests {
  render::Request truth;  // trace, referenceSpp
  render::Request flat;
  render::Request gouraud, gouraudScreen;
  render::Request phong, phongScreen;
};

struct ReportPlan {
  ReportOptions options;
  std::vector<PlannedScene> scenes;  // in page order
  bool gallery = false;              // the sphere gallery is among the scenes
  PageRequests requests;
  TradeoffOptions sweep;  // when options.tradeoff
};

// scenes: files, and kSphereGallery for the generated spheres (empty: the sphere gallery
// alone). Throws InputError for anything the report would refuse later; writes nothing.
ReportPlan planReport(const std::vector<std::string>& scenes, const ReportOptions& options);

// Renders, measures and writes the measurement files into `dir` (an existing folder, empty).
// `progress(line)` (may be empty) is told what is running.
ReportSummary buildReport(const ReportPlan& plan, const std::string& dir,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace shadelab::report
