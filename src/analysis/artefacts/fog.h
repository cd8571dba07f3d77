// The fog artefact: per-vertex vs per-pixel, eye-plane vs radial distance as the camera turns. Its options,
// its result (the numbers, for tests and the report) and its JSON (what DIR/fog.json holds); the run, which
// generates the scene, renders it through src/render and measures it, is fog.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

struct FogOptions {
  std::vector<double> yawDegrees{0.0, 10.0, 20.0, 30.0};
  double start = 2.0, end = 8.0;  // linear fog
};
struct FogPoint {
  double yaw = 0;
  double eyePlaneVsRadial = 0;                  // max |tracer eye-plane - tracer radial|
  double gouraudEyePlane = 0;                   // max |gouraud - tracer|, eye-plane distance
  double gouraudRadial = 0;                     // max |gouraud - tracer|, radial distance
  double phongEyePlane = 0, phongRadial = 0;    // max |phong - tracer| (the rasterizer's per-fragment path)
  double centreEyePlane = 0, centreRadial = 0;  // tracer value at the wall's centre point
};
struct FogResult {
  std::vector<FogPoint> series;
  double centreSpreadEyePlane = 0, centreSpreadRadial = 0;  // across the yaws
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const FogOptions& options, const RunContext& context);
FogResult runFog(const FogOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
