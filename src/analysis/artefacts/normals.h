// The normals artefact: a corrugated strip whose vertex normals all agree. Its options, its result (the
// numbers, for tests and the report) and its JSON (what DIR/normals.json holds); the run, which generates the
// scene, renders it through src/render and measures it, is normals.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct NormalsOptions {
  int quads = 8;
  double depth = 0.25;
};
struct NormalsResult {
  long pixels = 0;
  std::vector<MethodError> methods;  // flat, gouraud, phong against the exact facets
  const MethodError& method(const std::string& name) const;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const NormalsOptions& options, const RunContext& context);
NormalsResult runNormals(const NormalsOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
