// The attenuation artefact: a point light close to a plane, per-vertex vs per-pixel. Its options, its result
// (the numbers, for tests and the report) and its JSON (what DIR/attenuation.json holds); the run, which
// generates the scene, renders it through src/render and measures it, is attenuation.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct AttenuationOptions {
  std::vector<int> cells{2, 4, 8, 16};
  glm::dvec3 attenuation{0.2, 0.0, 2.0};
  double lightHeight = 0.4;
};
struct AttenuationPoint {
  int cells = 0;
  MethodError gouraud, phong;
};
struct AttenuationResult {
  std::vector<AttenuationPoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const AttenuationOptions& options, const RunContext& context);
AttenuationResult runAttenuation(const AttenuationOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
