// The highlight artefact: how much of the specular peak interpolated shading keeps, and where. Its options,
// its result (the numbers, for tests and the report) and its JSON (what DIR/highlight.json holds); the run,
// which generates the scene, renders it through src/render and measures it, is highlight.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct HighlightOptions {
  std::vector<int> segments{8, 16, 32};  // sphere tessellation (rings = segments / 2)
  std::vector<double> shininess{10.0, 50.0, 200.0};
};
struct HighlightPoint {
  int segments = 0;
  double shininess = 0;
  double truthPeak = 0;
  double gouraudPeakFraction = 0, phongPeakFraction = 0;    // method peak / truth peak
  double gouraudCentroidShift = 0, phongCentroidShift = 0;  // pixels, value-weighted centroids
};
struct HighlightResult {
  std::vector<HighlightPoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const HighlightOptions& options, const RunContext& context);
HighlightResult runHighlight(const HighlightOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
