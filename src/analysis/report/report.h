// The comparison report behind `shadelab report`, put together from its parts:
//   report_summary.h   plan (validate everything, write nothing), then render and measure
//                      into a ReportSummary: per scene the ground truth, flat, Gouraud and
//                      Phong images, heatmaps, metrics, artefact figures, trade-off sweep;
//                      the sphere gallery's sweep; the artefacts section;
//   report_html.h      the HTML pages (index.html, <scene>.html, artefacts.html), from the summary;
//   report_markdown.h  README.md, from the summary;
//   report_assets.h    the pages' style and script (assets/report.css, assets/report.js).
//
// DIR appears whole or not at all (report_folder.h): the report is written into a temporary
// folder beside it and renamed onto it when complete, so a failed run leaves DIR as it was and
// a run that succeeds leaves only its own files. DIR must be absent, empty, or a report.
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
// Validates everything first (checkReportDestination, planReport) and throws InputError for a
// missing or bad scene, a bad option or a destination it may not replace before anything is
// rendered or written; anything thrown later leaves DIR as it was.
ReportSummary writeReport(const std::vector<std::string>& scenes, const std::string& dir,
                          const ReportOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace shadelab::report
