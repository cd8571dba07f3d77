// The silhouette artefact: a tessellated sphere's outline against the exact sphere's. Its options, its result
// (the numbers, for tests and the report) and its JSON (what DIR/silhouette.json holds); the run, which
// generates the scene, renders it through src/render and measures it, is silhouette.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct SilhouetteOptions {
  std::vector<int> segments{6, 8, 12, 16, 24, 32, 48, 64};  // rings = max(2, segments / 2)
};
struct SilhouettePoint {
  int segments = 0;
  double radiusPixels = 0;  // the exact sphere's projected radius
  double bound = 0;         // radiusPixels (1 - cos(pi / segments))
  // The geometric prediction at this camera: radiusPixels minus the distance from the projected
  // centre to the convex hull of the projected mesh vertices (a convex mesh's outline is that
  // hull). It exceeds `bound` for coarse meshes seen from close by: the side vertices lie
  // behind the tangent circle.
  double hullInset = 0;
  double tracerMesh = 0;        // Hausdorff (px): tracer on the triangles vs the exact sphere
  double raster = 0;            // Hausdorff (px): rasterized coverage vs the exact sphere
  long coverageDifference = 0;  // pixels whose coverage differs (tracer mesh vs exact)
};
struct SilhouetteResult {
  std::vector<SilhouettePoint> series;
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const SilhouetteOptions& options, const RunContext& context);
SilhouetteResult runSilhouette(const SilhouetteOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
