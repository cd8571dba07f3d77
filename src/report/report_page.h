// The comparison report behind `shadelab report`: for each scene the ground truth (tracer,
// exact where the scene declares a surface, high spp), flat, Gouraud and Phong images (the
// last two with perspective-correct and screen-space interpolation), abs-error heatmaps on one
// scale per scene, a metrics table (compare/), a trade-off plot (tradeoff.h); one HTML page
// per scene, an index page, and a Markdown summary (README.md) for a code-hosting site.
//
// The HTML pages are self-contained for the interactive part: every image is embedded as a
// PNG data: URI (so a page opened from file:// can read its pixels from a canvas without
// taint), with a wipe slider between any two images, a nearest-pixel zoom and a readout of
// the values under the cursor in every image (8-bit PNG values, i.e. what the files hold). The
// static image grid links the PNG files next to the page.
//
// Layout of DIR: index.html, README.md, <scene>.html, <scene>/<image>.png, <scene>/tradeoff.svg,
// and for the default gallery scenes/sphere-N.gltf, tessellation.svg, tradeoff.svg. Every file
// is written atomically (util/atomic_file.h); files of earlier runs with other names are left.
//
// What it does not do: no EXR output, no AOV pages, no cross-scene aggregation beyond the
// index table.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "report/tradeoff.h"
#include "scene/scene.h"

namespace shadelab::report {

struct ReportOptions {
  Viewport viewport{256, 256};
  int referenceSpp = 16;
  int spp = 1;                                  // the rasterizer's samples per pixel
  std::vector<int> galleryTessellations{8, 16, 32};  // the default gallery (no scenes given)
  bool tradeoff = true;                         // run the sweep for the plots
  TradeoffOptions sweep;                        // viewport and referenceSpp are overridden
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
};

struct ReportSummary {
  std::vector<ReportPage> pages;
  double seconds = 0;
};

// scenes empty: the default gallery. Throws InputError for a missing or bad scene.
ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace shadelab::report
