// RESULTS/index.html of a suite run: one page, no script, its style inline, its images
// beside it (RESULTS/images), so it opens from disk or as a CI artefact.
//
//  * table#counts: one row per status present, its count (td.count);
//  * table#results: every case, regressions first (a failure not in the baseline, then an
//    unexpected pass), then flakes, expected failures, skips and passes, each group in caselist
//    order; a row's data-status is its status;
//  * for each case with an image (failures keep theirs): a section with the renderer's
//    image, the envelope's violation heatmap, the ground truth (shadelab's own rasterization
//    of the case) and verify's diagnosis.
//
// What this does not do: draw images (runner.h writes them) or depend on the run's times, so
// the page of merged shards is the page of one run.
#pragma once

#include <string>
#include <vector>

#include "src/analysis/suite/results.h"

namespace shadelab::suite {

std::string suiteHtml(const std::vector<CaseRecord>& records);

// The order of the results table: a smaller rank comes first.
int reportRank(Status status);

}  // namespace shadelab::suite
