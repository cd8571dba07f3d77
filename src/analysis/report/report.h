// The comparison report behind `shadelab report`, put together from its parts:
//   report_summary.h   plan (validate everything, write nothing), then render and measure
//                      into a ReportSummary: per scene the ground truth, flat, Gouraud and
//                      Phong images, heatmaps, metrics, artefact figures, trade-off sweep;
//                      the sphere gallery's sweep; the artefacts section;
//   report_html.h      the HTML pages (index.html, <scene>.html, artefacts.html), from the summary;
//   report_markdown.h  README.md, from the summary;
//   report_assets.h    the pages' style and script (assets/report.css, assets/report.js).
//
// Layout of DIR: index.html, README.md, <scene>.html, and the files of report_summary.h
// (<scene>/ with its images and plots; with the sphere gallery scenes/, tessellation.svg,
// tradeoff.svg, tradeoff.json; unless ReportOptions::artefacts is off artefacts.html and
// artefacts/).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/analysis/report/report_summary.h"

namespace shadelab::report {

// scenes: files, and kSphereGallery for the generated spheres (empty: the sphere gallery alone).
// Validates everything first (planReport) and throws InputError for a missing or bad scene or
// option before anything is rendered or written.
ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace shadelab::report
