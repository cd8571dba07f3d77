// The report's Markdown summary (README.md), for a code-hosting site that shows Markdown but no
// script: the gallery's plots and Pareto front, one RMS line per scene, then per scene its
// images, heatmaps, metrics and artefact figures, then the artefacts section. Written from a
// ReportSummary alone (report_summary.h); it links the files, it embeds nothing.
#pragma once

#include <string>

#include "src/analysis/report/report_summary.h"

namespace shadelab::report {

std::string reportMarkdown(const ReportSummary& summary);

// dir/README.md, atomically.
void writeMarkdown(const ReportSummary& summary, const std::string& dir);

}  // namespace shadelab::report
