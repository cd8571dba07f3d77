#include "raster/triangle.h"

#include <algorithm>

#include "raster/interpolation.h"

namespace shadelab::raster {

namespace {

void drawTriangle(const Primitive& p, const RasterVertex& a, const RasterVertex& b, const RasterVertex& c,
                  int rowBegin, int rowEnd, const ScanContext& ctx, FragmentSink& sink) {
  const FixedPoint fixed[3] = {a.fixed, b.fixed, c.fixed};
  // A fan triangle that snapping turned over (or flattened) covers nothing: its edge
  // half-planes do not intersect, and skipping it keeps the fill rule exact.
  if (twiceSignedArea(fixed, 3) <= 0) return;
  SpanWalker walker(ctx.grid, fixed, 3);
  PlaneEquations planes;
  if (!planes.build(a, b, c, ctx.attributeCount, ctx.perspective)) return;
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

}  // namespace

void drawTriangleFan(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx,
                     FragmentSink& sink) {
  const std::vector<RasterVertex>& v = p.vertices;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    drawTriangle(p, v[0], v[i], v[i + 1], rowBegin, rowEnd, ctx, sink);
}

}  // namespace shadelab::raster
