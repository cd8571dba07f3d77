// The comparison report behind `shadelab report`: for each scene the ground truth (tracer,
// exact where the scene declares a surface, high spp), flat, Gouraud and Phong images (the
// last two with perspective-correct and screen-space interpolation), abs-error heatmaps on one
// scale per scene, a metrics table (compare/), a trade-off plot (tradeoff.h), and the artefact
// figures that apply to that scene (SceneFigure: silhouette distance when it declares an exact
// surface, screen-space against perspective-correct Gouraud when its camera is perspective,
// the specular peak Gouraud and Phong keep when it has a lit specular material); one HTML page
// per scene, an artefacts page (artefact_plots.h: the perspective, orientation and silhouette
// runs with their plots against the analytic curves), an index page, and a Markdown summary
// (README.md) for a code-hosting site.
//
// The HTML pages are self-contained for the interactive part: every image is embedded as a
// PNG data: URI (so a page opened from file:// can read its pixels from a canvas without
// taint), with a wipe slider between any two images, a nearest-pixel zoom and a readout of
// the values under the cursor in every image (8-bit PNG values, i.e. what the files hold). The
// static image grid links the PNG files next to the page.
//
// Layout of DIR: index.html, README.md, <scene>.html, <scene>/<image>.png (the images, their
// <image>-error.png heatmaps, gouraud-screen-vs-perspective.png when that figure applies),
// <scene>/tradeoff.svg and <scene>/tradeoff.json for scene files; with the sphere gallery
// (the scene name kSphereGallery, or no scene at all) scenes/sphere-N.gltf, tessellation.svg,
// tradeoff.svg, tradeoff.json. Unless ReportOptions::artefacts is off: artefacts.html and
// artefacts/ (perspective.svg, orientation.svg, silhouette.svg, KIND.json, and the runs'
// scenes and PNGs). Every file is written atomically (util/atomic_file.h); files of earlier
// runs with other names are left.
//
// What it does not do: no EXR output, no AOV pages, no cross-scene aggregation beyond the
// index table, no artefact kinds beyond the three above on the artefacts page.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "src/analysis/report/artefact_plots.h"
#include "src/analysis/report/tradeoff.h"
#include "src/core/scene/scene.h"

namespace shadelab::report {

struct ReportOptions {
  Viewport viewport{256, 256};
  int referenceSpp = 16;
  int spp = 1;                                  // the rasterizer's samples per pixel
  // The sphere gallery's segment counts, and those at which a file's declared surfaces are
  // re-tessellated in its trade-off sweep (tradeoff.h).
  std::vector<int> galleryTessellations{8, 16, 32};
  bool tradeoff = true;                         // run the sweep for the plots
  TradeoffOptions sweep;                        // viewport and referenceSpp are overridden
  bool artefacts = true;                        // the artefacts page (artefacts.html, artefacts/)
  ArtefactSectionOptions artefactRuns;          // viewport is overridden by `viewport`
};

// One artefact measure on a scene page, computed from the page's own renders.
struct SceneFigure {
  std::string id;     // "silhouette" | "perspective" | "highlight"
  std::string title;  // for people
  bool applies = false;
  std::string note;   // how it was measured, or why it does not apply
  // The numbers, in order (empty when it does not apply and nothing was measured).
  std::vector<std::pair<std::string, double>> values;
  std::string image;  // a heatmap relative to DIR, or empty
  double value(const std::string& key) const;  // NaN when absent
};

// One image on a scene page.
struct ReportImage {
  std::string id;     // "truth", "flat", "gouraud-perspective", ...
  std::string title;  // for people
  std::string file;   // relative to DIR
  std::string heatmap;  // relative to DIR; empty for the truth
  double mean = 0, rms = 0, max = 0, psnr = 0, flipMean = 0, deltaE = 0;
};

struct ReportPage {
  std::string name;  // scene name (file stem or sphere-N)
  std::string html;  // relative to DIR
  std::vector<ReportImage> images;  // the truth first
  std::string tradeoffSvg;           // relative; empty when not run
  std::vector<SceneFigure> figures;  // silhouette, perspective, highlight: always all three
  const SceneFigure& figure(const std::string& id) const;
};

struct ReportSummary {
  std::vector<ReportPage> pages;
  ArtefactSection artefacts;  // ran == false when ReportOptions::artefacts is off
  double seconds = 0;         // the whole report, artefacts section included
};

// scenes: files, and kSphereGallery for the generated spheres (empty: the sphere gallery alone).
// Throws InputError for a missing or bad scene.
ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace shadelab::report
