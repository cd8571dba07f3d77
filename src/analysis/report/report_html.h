// The report's HTML pages, written from a ReportSummary alone (report_summary.h): an index
// (one row per scene, the RMS of each method; the gallery's plots and Pareto front), one page
// per scene and, when the artefacts section ran, artefacts.html (artefact_plots.h: the
// perspective, orientation and silhouette runs with their plots against the analytic curves).
//
// The pages are self-contained for the interactive part, so they work opened from file://:
// the style and the page script are embedded (report_assets.h), and every image of a scene
// page is embedded as a PNG data: URI (so the script can read its pixels from a canvas without
// taint), with a wipe slider between any two images, a nearest-pixel zoom and a readout of the
// values under the cursor in every image (8-bit PNG values, i.e. what the files hold). The
// static image grid links the PNG files next to the page.
//
// What it does not do: render, measure or plot. `dir` is the folder the summary's files are in;
// the writers read the PNGs there (the data URIs, the artefacts page's thumbnails that exist).
#pragma once

#include <string>

#include "src/analysis/report/report_summary.h"

namespace shadelab::report {

std::string indexHtml(const ReportSummary& summary);
std::string scenePageHtml(const ReportSummary& summary, const ReportPage& page, const std::string& dir);
std::string artefactsPageHtml(const ArtefactSection& artefacts, const std::string& dir);

// index.html, every page's <scene>.html and, when the artefacts section ran, artefacts.html,
// into `dir` (each atomically).
void writeHtmlPages(const ReportSummary& summary, const std::string& dir);

}  // namespace shadelab::report
