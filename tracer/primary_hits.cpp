// Hit resolution for primary rays (primary_hits.h).
#include "tracer/primary_hits.h"

namespace shadelab::tracer {

std::int64_t traceStream(const EmbreeScene& es, RTCRayHit* rays, RayRecord* records, unsigned count) {
  TraceContext ctx;
  initTraceContext(&ctx, records, true);
  rtcIntersect1M(es.handle(), &ctx.rtc, rays, count, sizeof(RTCRayHit));
  std::int64_t retraces = 0;
  for (unsigned k = 0; k < count; ++k) retraces += finishClosestHit(es, rays[k], records[k], &ctx.rtc);
  return retraces;
}

void resolveHits(const EmbreeScene& es, const RTCRayHit* rays, const RayRecord* records, std::size_t count,
                 SurfaceSample* hits, std::uint8_t* isHit) {
  for (std::size_t k = 0; k < count; ++k) {
    hits[k] = SurfaceSample{};
    isHit[k] = resolveHit(es, rays[k], records[k], &hits[k]) ? 1 : 0;
  }
}

}  // namespace shadelab::tracer
