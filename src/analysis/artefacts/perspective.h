// The perspective artefact: screen-space vs perspective-correct interpolation on a receding floor. Its
// options, its result (the numbers, for tests and the report) and its JSON (what DIR/perspective.json holds);
// the run, which generates the scene, renders it through src/render and measures it, is perspective.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct PerspectiveOptions {
  // One floor per length: a single cell (width x length) whose vertex values are 0 at the near
  // edge and 1 at the far edge, so the value is the interpolation parameter itself.
  std::vector<double> lengths{0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
  double width = 1.0;
  double cameraHeight = 1.0;  // above the floor, over its near edge
  double cameraBack = 0.5;    // behind the near edge (+Z)
};
struct PerspectivePoint {
  double length = 0;
  double r = 0;                   // w_far / w_near from the loaded scene's eye-space vertices
  double measured = 0;            // max |screen - truth| over pixels both cover
  double bound = 0;               // (sqrt(r) - 1) / (sqrt(r) + 1)
  double perspectiveVsTruth = 0;  // max |perspective - truth|: the rasterizer's own accuracy
  double measuredRasterOnly = 0;  // max |screen - perspective|
  long pixels = 0;                // pixels measured
};
struct PerspectiveResult {
  std::vector<PerspectivePoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const PerspectiveOptions& options, const RunContext& context);
PerspectiveResult runPerspective(const PerspectiveOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
