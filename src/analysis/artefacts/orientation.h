// The orientation artefact: a quad's interpolation depends on its rotation about the view axis. Its options,
// its result (the numbers, for tests and the report) and its JSON (what DIR/orientation.json holds); the run,
// which generates the scene, renders it through src/render and measures it, is orientation.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct OrientationOptions {
  int angles = 12;  // rotations k * 180 / angles degrees, k = 0 .. angles - 1
  std::vector<double> values{1.0, 0.0, 1.0, 0.0};
  int gridPoints = 5;  // gridPoints^2 surface points in the quad's bilinear (u, v)
};
struct OrientationMethod {
  std::string name;
  double centreSpread = 0;  // max - min of the value at the quad's centre across rotations
  double maxSpread = 0;     // the largest spread over all sample points
  double meanSpread = 0;
  std::vector<double> centreValues;  // per angle
};
struct OrientationResult {
  std::vector<double> anglesDegrees;
  std::vector<OrientationMethod> methods;  // gouraud-native, gouraud-triangulated, tracer
  const OrientationMethod& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const OrientationOptions& options, const RunContext& context);
OrientationResult runOrientation(const OrientationOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
