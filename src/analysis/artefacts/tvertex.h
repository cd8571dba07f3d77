// The tvertex artefact: the shading jump and the coverage defects of a T-junction. Its options, its result
// (the numbers, for tests and the report) and its JSON (what DIR/tvertex.json holds); the run, which
// generates the scene, renders it through src/render and measures it, is tvertex.cpp.
//
// What it does not do: parse the command line (the registry, registry.h, names its options),
// print (table() gives the text), or judge: the numbers are reported, not pass/fail.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/analysis/artefacts/run_context.h"

namespace shadelab::artefacts {

// Crack / double-hit counts (measures.h CoverageDefects, kept here as plain numbers).
struct CoverageDefectsCount {
  long cracks = 0, doubleHits = 0, covered = 0;
};
struct TVertexRunOptions {
  double tPosition = 0.5;
  int subpixelBits = 8;            // the rasterizer's vertex snapping (fewer bits: coarser, more defects)
  double cameraRollDegrees = 0.0;  // turns the seam off the pixel rows (camera up vector)
};
// The jump is measured along the seam (the long edge 3-5) as a segment in window space, whatever
// its direction in the image: sample points about one pixel apart, and at each the image on
// either side along the seam's normal, extrapolated to the seam from offsets 1.5 and 3 px so the
// smooth shading gradient of each side drops out (exact for Gouraud's linear triangles). A
// sample is kept when its offset points' bilinear footprints lie inside the image, on pixels
// both renders cover, and clear of every edge other than the seam's (so neither side mixes in
// another triangle): the seam's ends and the T vertex's own edges are skipped. Fewer than
// kMinSeamSamples samples (the seam off screen, or too few pixels long: at the default view a
// 40 px image leaves 5, a 64 px one 15): not measurable.
inline constexpr int kMinSeamSamples = 10;
struct TVertexResult {
  int seamSamples = 0;          // samples along the seam that were measured
  bool seamMeasurable = false;  // seamSamples >= kMinSeamSamples; else the jumps below are 0
  double seamLengthPixels = 0;  // the projected long edge
  // |lower - upper| at the samples, lit by the kind's point light
  double gouraudMaxJump = 0, gouraudMeanJump = 0;
  double truthMaxJump = 0, truthMeanJump = 0;
  // Gouraud's jump at the T vertex itself: each side's samples fitted with a line in the
  // seam's parameter and evaluated there (the mean of the sides that have two samples or more)
  double gouraudJumpAtT = 0;
  // What the scene's lit vertex values predict (the rasterizer's vertex stage, the shared
  // lighting model): the lower side interpolates c3 -> c4 -> c5, the long edge c3 -> c5, so the
  // jump at the T vertex is |c4 - ((1 - t) c3 + t c5)| and falls linearly to 0 at the ends.
  double vertexValue3 = 0, vertexValue4 = 0, vertexValue5 = 0, tOnEdge = 0;
  double predictedJumpAtT = 0;
  double predictedMaxJump = 0, predictedMeanJump = 0;  // the prediction at the measured samples
  double maxDeviation = 0;               // max |measured - predicted| (signed jumps) over the samples
  std::vector<double> sampleParameters;  // each sample's position on the edge 3 -> 5, in [0, 1]
  std::vector<double> gouraudJumpProfile, truthJumpProfile, predictedJumpProfile;
  // coverage defects of the Gouraud rasterization against the tracer's coverage
  CoverageDefectsCount tvertex, watertight;  // watertight: a grid of the same extent
  nlohmann::json toJson() const;
  std::string table() const;
};
void validate(const TVertexRunOptions& options, const RunContext& context);
TVertexResult runTVertex(const TVertexRunOptions& options, const RunContext& context);

}  // namespace shadelab::artefacts
