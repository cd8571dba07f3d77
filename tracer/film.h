// The tracer's film: where each pixel's primary samples become the output image, as pbrt-v4's
// Film::AddSample (film.h) ends its pixel sample evaluation. A pixel's samples, in the order of
// samplePattern(), are box-filtered: the colour is the mean of the shaded colours and of the
// background for the samples that hit nothing, and the AOVs follow the rules both renderers
// share (src/core/image/aov_resolve.h). GL rows become file rows (top first).
//
// Determinism: a pixel is computed from its own samples only, in pattern order, and written
// once, so any thread may add any pixel and the image is bit-identical for any schedule.
//
// What it does not do: generate, trace or shade the samples (primary_rays.h, primary_hits.h,
// shading.h), or filter across pixels.
#pragma once

#include <cstdint>
#include <vector>

#include "src/core/image/aov_resolve.h"
#include "src/core/image/image.h"
#include "src/core/scene/scene.h"
#include "tracer/shading.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {

// GL's depth-buffer value of an eye-space point: window z of its clip-space position, clamped
// to [0, 1] as a depth buffer stores it (the windowdepth AOV).
double windowDepthOf(const glm::dmat4& clipFromEye, const Viewport& vp, const glm::dvec3& pEye);

class Film {
 public:
  // The options' viewport, sample count, AOVs and colorDouble (filled here when set).
  Film(const Scene& scene, const TraceOptions& options);

  // Pixel (x, glRow) from its samples: hits[s], isHit[s] and shaded[s] for s < the sample
  // count, in pattern order (shaded[s] and hits[s] are read only where isHit[s]).
  void addPixel(int x, int glRow, const SurfaceSample* hits, const std::uint8_t* isHit,
                const ShadeResult* shaded);

  // The colour and AOV images; once, after every pixel was added.
  RenderOutput takeOutput();

 private:
  RenderOutput out_;
  AovLayout layout_;
  Viewport viewport_;
  int spp_ = 1;
  glm::dvec3 background_{0.0};
  glm::dmat4 clipFromEye_{1.0};
  std::vector<glm::dvec3>* colorDouble_ = nullptr;
};

}  // namespace shadelab::tracer
