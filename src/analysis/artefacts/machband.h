// The machband artefact: the kink of Gouraud's piecewise-linear shading at triangle edges. Its options, its
// result (the numbers, for tests and the report) and its JSON (what DIR/machband.json holds); the run, which
// generates the scene, renders it through src/render and measures it, is machband.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct MachbandOptions {
  int segments = 12;       // diffuse sphere, rings = segments / 2
  double rowOffset = 0.3;  // the profile row, as a fraction of the projected radius above centre
  double dogSigma = 1.5;   // pixels
};
struct MachbandMethod {
  std::string name;                          // gouraud, phong, flat, truth
  double meanEdgeJump = 0, maxEdgeJump = 0;  // |slope jump| across the edges the row crosses
  double meanOffEdgeJump = 0;                // |slope jump| away from edges (the baseline)
  double maxDog = 0;                         // max |DoG| over the profile's interior
  double maxDogMinusTruth = 0;               // max |DoG(method) - DoG(truth)|
};
struct MachbandResult {
  int edgeCrossings = 0, row = 0;
  std::vector<MachbandMethod> methods;
  const MachbandMethod& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const MachbandOptions& options, const RunContext& context);
MachbandResult runMachband(const MachbandOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
