// Hit resolution for primary rays: a stream of rays traced by Embree (rtcIntersect1M, one call
// per stream, coherent), each closest hit finished (finishClosestHit: a rejected triangle hit
// is traced past), then each hit re-solved in double (resolveHit) into the SurfaceSample the
// shading reads, as pbrt-v4's intersection step of its pixel sample evaluation.
//
// What it does not do: make the rays (primary_rays.h), shade (shading.h), or trace shadow
// rays (shading.cpp's occluded).
#pragma once

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>

#include "tracer/embree_scene.h"
#include "tracer/shading.h"

namespace shadelab::tracer {

// Traces rays[0 .. count) (ids 0 .. count - 1, indexing records) as one stream and finishes
// every closest hit. Returns the number of rays that had to be re-traced past a rejected hit.
std::int64_t traceStream(const EmbreeScene& es, RTCRayHit* rays, RayRecord* records, unsigned count);

// hits[k] and isHit[k] for every traced ray k < count: the hit in double, or isHit[k] = 0
// for a ray that hit nothing.
void resolveHits(const EmbreeScene& es, const RTCRayHit* rays, const RayRecord* records, std::size_t count,
                 SurfaceSample* hits, std::uint8_t* isHit);

}  // namespace shadelab::tracer
