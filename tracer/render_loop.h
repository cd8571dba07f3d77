// The tracing loop on an already built Embree scene, for callers that build once and render
// many times (the benchmark separates BVH build time from tracing time this way). render() in
// tracer.h is validateTraceOptions + EmbreeScene + traceImage, and inspectPixel the same with
// the overload below.
#pragma once

#include "tracer/embree_scene.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {

// Throws std::runtime_error when Embree reported an error while tracing (EmbreeScene::checkNoError).
RenderOutput traceImage(const Scene& scene, const TraceOptions& options, const EmbreeScene& es);

// inspectPixel (tracer.h) on an already built scene; the same error check.
std::string inspectPixel(const Scene& scene, const TraceOptions& options, const EmbreeScene& es, int x,
                         int y);

}  // namespace shadelab::tracer
