// The box filter's rules for one pixel's AOVs, shared by the tracer's film (tracer/film.h) and
// the rasterizer's framebuffer resolve (raster/framebuffer.h), so that masks built from either
// renderer's AOV files agree (src/analysis/compare/masks.h):
//   Z        = mean |pEye| over the hit samples, +inf when none
//   N        = the normalised sum of the hit samples' normals (zero when none or degenerate)
//   primid   = that of the first hit sample in pattern order (samplePattern), -1 when none
//   coverage = the fraction of the pixel's samples that hit
//   windowdepth = the mean over all samples of GL's depth buffer (1, the cleared depth, where
//             nothing was hit)
// and the channel layout of RenderOutput::aovs (aov.h's fixed order).
//
// What it does not do: sum the samples or average the colour. Each renderer accumulates its
// own samples in its own arithmetic (the tracer divides by the sample count, the rasterizer
// multiplies by its reciprocal), and passes the coverage and the window depth as that
// arithmetic gives them, so each renderer's images stay what they were.
#pragma once

#include <cstdint>
#include <limits>

#include "src/core/image/aov.h"
#include "src/core/math/vecmath.h"

namespace shadelab {

// Where each requested AOV lives in a pixel of the AOV image (-1: not requested); "N" is
// three channels from `normal` on.
struct AovLayout {
  int depth = -1, normal = -1, primid = -1, coverage = -1, windowDepth = -1;
  explicit AovLayout(const AovRequest& request) {
    int next = 0;  // aov.h's order: depth, normal, primid, coverage, windowdepth
    if (request.depth) depth = next++;
    if (request.normal) normal = (next += 3) - 3;
    if (request.primid) primid = next++;
    if (request.coverage) coverage = next++;
    if (request.windowDepth) windowDepth = next++;
  }
};

// One pixel's samples as the renderer summed them, in pattern order.
struct PixelAovSums {
  int hits = 0;                   // samples that hit a surface
  double eyeDistanceSum = 0.0;    // sum of |pEye| over the hit samples
  glm::dvec3 normalSum{0.0};      // sum of the hit samples' normals
  std::int64_t firstPrimid = -1;  // primid of the first hit sample, -1 when none
  double coverage = 0.0;          // hits over the pixel's samples
  double windowDepth = 1.0;       // mean of the depth buffer over the pixel's samples
};

// Writes the requested AOVs of one pixel (`pixel`: its first AOV channel).
inline void writePixelAovs(const AovLayout& layout, const PixelAovSums& sums, float* pixel) {
  if (layout.depth >= 0)
    pixel[layout.depth] =
        sums.hits ? float(sums.eyeDistanceSum / sums.hits) : std::numeric_limits<float>::infinity();
  if (layout.normal >= 0) {
    const glm::dvec3 n = normalizeOrZero(sums.normalSum);
    pixel[layout.normal] = float(n.x);
    pixel[layout.normal + 1] = float(n.y);
    pixel[layout.normal + 2] = float(n.z);
  }
  if (layout.primid >= 0) pixel[layout.primid] = float(sums.firstPrimid);
  if (layout.coverage >= 0) pixel[layout.coverage] = float(sums.coverage);
  if (layout.windowDepth >= 0) pixel[layout.windowDepth] = float(sums.windowDepth);
}

}  // namespace shadelab
