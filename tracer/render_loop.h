// The tracing loop on an already built Embree scene, for callers that build once and render
// many times (the benchmark separates BVH build time from tracing time this way). render() in
// tracer.h is validateTraceOptions + EmbreeScene + traceImage.
#pragma once

#include "tracer/embree_scene.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {

RenderOutput traceImage(const Scene& scene, const TraceOptions& options, const EmbreeScene& es);

}  // namespace shadelab::tracer
