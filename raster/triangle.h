// Triangle scan conversion, generic over its sink (sink.h): the span walker (scanline.h) gives
// each sample row's covered columns, the triangle's plane equations (interpolation.h) give the
// quantities at each sample, evaluated directly or by the float DDA. A clipped triangle is a
// convex polygon; it is drawn as the fan (v0, vi, vi+1), each with its own planes (identical
// planes in exact arithmetic under perspective interpolation, since clipping interpolates in
// clip space); the fan's inner edges follow the fill rule like any shared edge.
//
// T-vertices: nothing special. A vertex of one triangle lying on the edge of another is
// snapped to the grid like every vertex, so it generally lies a fraction of 2^-B pixel off
// that edge: samples in the sliver between the edge and the snapped T-vertex are covered twice
// or not at all (cracks one sample wide at most), and the attributes on the two sides of the
// T-junction differ (the long edge interpolates its own end values, the split side the
// T-vertex's). The rasterizer is watertight only for meshes whose triangles share whole edges.
//
// Conservative coverage (ScanContext::conservative): every sample that may lie within the
// primitive's dilation radius goes to the sink's nearSample(), zero-area triangles included;
// nothing is evaluated.
#pragma once

#include <algorithm>

#include "raster/sink.h"
#include "src/core/util/check.h"

namespace shadelab::raster {

namespace detail {

template <typename Sink>
void scanConservative(const Primitive& p, const TriangleScan& t, int rowBegin, int rowEnd,
                      const ScanContext& ctx, Sink& sink) {
  const glm::dvec2 window[3] = {{t.v[0]->x, t.v[0]->y}, {t.v[1]->x, t.v[1]->y}, {t.v[2]->x, t.v[2]->y}};
  const ConservativeSpans spans(ctx.grid, window, 3, p.dilation);
  const int last = std::min(spans.lastRow(), rowEnd - 1);
  for (int r = std::max(spans.firstRow(), rowBegin); r <= last; ++r) {
    const Span s = spans.span(r);
    for (int col = s.begin; col < s.end; ++col) sink.nearSample(p, col, r);
  }
}

template <typename Sink>
void scanTriangle(const Primitive& p, int fan, const RasterVertex& a, const RasterVertex& b,
                  const RasterVertex& c, int rowBegin, int rowEnd, const ScanContext& ctx, Sink& sink) {
  const FixedPoint fixed[3] = {a.fixed, b.fixed, c.fixed};
  TriangleScan t;
  t.fan = fan;
  t.v[0] = &a;
  t.v[1] = &b;
  t.v[2] = &c;
  PlaneEquations planes;
  SHADELAB_CHECK_EQ(ctx.conservative, kSinkIsConservative<Sink>);
  if constexpr (kSinkIsConservative<Sink>) {
    if (planes.build(a, b, c, ctx.attributeCount, ctx.perspective)) t.planes = &planes;
    if constexpr (kSinkWantsTriangles<Sink>)
      if (!sink.beginTriangle(p, t)) return;
    scanConservative(p, t, rowBegin, rowEnd, ctx, sink);
    return;
  } else {
    // A fan triangle that snapping turned over (or flattened) covers nothing: its edge
    // half-planes do not intersect, and skipping it keeps the fill rule exact.
    if (twiceSignedArea(fixed, 3) <= 0) return;
    SpanWalker walker(ctx.grid, fixed, 3);
    if (!planes.build(a, b, c, ctx.attributeCount, ctx.perspective)) return;
    t.planes = &planes;
    if constexpr (kSinkWantsTriangles<Sink>)
      if (!sink.beginTriangle(p, t)) return;
    const int last = std::min(walker.lastRow(), rowEnd - 1);
    const SampleGrid& g = ctx.grid;

    if (ctx.incremental) {
      IncrementalPlanes dda;
      dda.init(planes, g);
      float q[kMaxQuantities];
      // From the triangle's first row, whatever the band, so every band sees the same sums.
      for (int r = walker.firstRow(); r <= last; ++r) {
        const Span s = walker.span(r);
        dda.advance(planes, g, std::min(s.begin, g.columns()), r);
        if (r < rowBegin || s.empty()) continue;
        std::copy(dda.row, dda.row + dda.n, q);
        for (int col = s.begin; col < s.end; ++col) {
          sink.sample(p, col, r, q);
          for (int j = 0; j < dda.n; ++j) q[j] += dda.ddx[j];
        }
      }
      return;
    }
    double q[kMaxQuantities];
    for (int r = std::max(walker.firstRow(), rowBegin); r <= last; ++r) {
      const Span s = walker.span(r);
      const double y = g.sampleCentre(r);
      for (int col = s.begin; col < s.end; ++col) {
        planes.at(g.sampleCentre(col), y, q);
        sink.sample(p, col, r, q);
      }
    }
  }
}

}  // namespace detail

// The part of primitive p (not native) that lies in sample rows [rowBegin, rowEnd).
template <typename Sink>
void scanTriangleFan(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx, Sink& sink) {
  const std::vector<RasterVertex>& v = p.vertices;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    detail::scanTriangle(p, int(i) - 1, v[0], v[i], v[i + 1], rowBegin, rowEnd, ctx, sink);
}

}  // namespace shadelab::raster
