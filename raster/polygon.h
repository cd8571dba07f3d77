// Native polygon scan conversion (PolygonMode::Native), generic over its sink (sink.h): a
// convex polygon drawn whole, the way many fixed-function rasterizers of the 1990s did. On each
// sample row the quantities (interpolation.h) are interpolated along the left and the right
// edge bounding the span, by the row's position between the edge's two vertices, and then along
// the span, by the sample's position between the two edge points. For a triangle this
// reproduces its plane; for a polygon with more vertices the result is not a function of the
// polygon alone: it depends on which edges bound each row, i.e. on the polygon's orientation
// on screen (the orientation dependence of polygon interpolation: rotate a quad with values
// (1, 0, 1, 0) and its centre changes colour).
//
// Incremental: each edge's quantities and x are stepped per sample row in float from the row
// where the edge first bounds a span (set directly there), and each span's per sample.
// Direct: the two linear interpolations are evaluated in double at every sample.
//
// Coverage is the span walker's, with the same fill rule as triangles; conservative coverage
// (ScanContext::conservative) hands every sample that may lie within the dilation radius to the
// sink's nearSample(). The polygon's primid is its first fan triangle's.
//
// What this does not do: concave or self-intersecting polygons.
#pragma once

#include <algorithm>
#include <vector>

#include "raster/sink.h"
#include "raster/triangle.h"

namespace shadelab::raster {

namespace detail {

// Moves `e` to edge (ea, eb) at row centre y: stepped by one row when it is the same edge and
// the evaluation is incremental, else set directly.
inline void updatePolygonEdge(PolygonEdge& e, int ea, int eb, const std::vector<RasterVertex>& v,
                              const std::vector<double>& vq, int n, double y, const SampleGrid& g,
                              bool incremental) {
  const RasterVertex& va = v[std::size_t(ea)];
  const RasterVertex& vb = v[std::size_t(eb)];
  const double* qa = &vq[std::size_t(ea) * kMaxQuantities];
  const double* qb = &vq[std::size_t(eb) * kMaxQuantities];
  const double dy = vb.y - va.y;
  e.t = dy != 0.0 ? (y - va.y) / dy : 0.0;
  if (incremental && ea == e.a && eb == e.b) {
    e.x += e.dx;
    for (int j = 0; j < n; ++j) e.q[j] += e.dq[j];
    return;
  }
  e.xDirect = va.x + e.t * (vb.x - va.x);
  for (int j = 0; j < n; ++j) e.qDirect[j] = qa[j] + e.t * (qb[j] - qa[j]);
  if (incremental) {
    // Per sample row: 1/k pixel in y.
    const double perRow = dy != 0.0 ? 1.0 / (dy * g.k) : 0.0;
    e.x = float(e.xDirect);
    e.dx = float((vb.x - va.x) * perRow);
    for (int j = 0; j < n; ++j) {
      e.q[j] = float(e.qDirect[j]);
      e.dq[j] = float((qb[j] - qa[j]) * perRow);
    }
  }
  e.a = ea;
  e.b = eb;
}

}  // namespace detail

// The part of native primitive p that lies in sample rows [rowBegin, rowEnd).
template <typename Sink>
void scanNativePolygon(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx, Sink& sink) {
  const std::vector<RasterVertex>& v = p.vertices;
  const int nv = int(v.size());
  const SampleGrid& g = ctx.grid;
  SHADELAB_CHECK_EQ(ctx.conservative, kSinkIsConservative<Sink>);
  if constexpr (kSinkIsConservative<Sink>) {
    std::vector<glm::dvec2> window(v.size());
    for (int i = 0; i < nv; ++i) window[std::size_t(i)] = {v[std::size_t(i)].x, v[std::size_t(i)].y};
    if constexpr (kSinkWantsPolygons<Sink>) sink.beginPolygon(p);
    const ConservativeSpans spans(g, window.data(), nv, p.dilation);
    const int last = std::min(spans.lastRow(), rowEnd - 1);
    for (int r = std::max(spans.firstRow(), rowBegin); r <= last; ++r) {
      const Span s = spans.span(r);
      for (int col = s.begin; col < s.end; ++col) sink.nearSample(p, col, r);
    }
    return;
  } else {
    std::vector<FixedPoint> fixed(v.size());
    for (int i = 0; i < nv; ++i) fixed[std::size_t(i)] = v[std::size_t(i)].fixed;
    if (twiceSignedArea(fixed.data(), nv) <= 0) return;
    if constexpr (kSinkWantsPolygons<Sink>) sink.beginPolygon(p);
    const int n = quantityCount(ctx.attributeCount);
    std::vector<double> vq(v.size() * kMaxQuantities);
    for (int i = 0; i < nv; ++i)
      vertexQuantities(v[std::size_t(i)], ctx.attributeCount, ctx.perspective,
                       &vq[std::size_t(i) * kMaxQuantities]);

    SpanWalker walker(g, fixed.data(), nv);
    const int last = std::min(walker.lastRow(), rowEnd - 1);
    PolygonEdge left, right;
    const int first = ctx.incremental ? walker.firstRow() : std::max(walker.firstRow(), rowBegin);
    for (int r = first; r <= last; ++r) {
      int le[2] = {-1, -1}, re[2] = {-1, -1};
      const Span s = walker.span(r, le, re);
      if (le[0] < 0 || re[0] < 0) continue;
      const double y = g.sampleCentre(r);
      detail::updatePolygonEdge(left, le[0], le[1], v, vq, n, y, g, ctx.incremental);
      detail::updatePolygonEdge(right, re[0], re[1], v, vq, n, y, g, ctx.incremental);
      if (r < rowBegin || s.empty()) continue;
      if constexpr (kSinkWantsPolygonRows<Sink>) sink.polygonRow(p, r, left, right);

      if (ctx.incremental) {
        const float width = right.x - left.x;
        float ddx[kMaxQuantities], q[kMaxQuantities];
        const float perSample = width > 0.0f ? 1.0f / (width * float(g.k)) : 0.0f;
        const float offset = (float(g.sampleCentre(s.begin)) - left.x) * float(g.k);
        for (int j = 0; j < n; ++j) {
          ddx[j] = (right.q[j] - left.q[j]) * perSample;
          q[j] = left.q[j] + offset * ddx[j];
        }
        for (int col = s.begin; col < s.end; ++col) {
          sink.sample(p, col, r, q);
          for (int j = 0; j < n; ++j) q[j] += ddx[j];
        }
      } else {
        const double width = right.xDirect - left.xDirect;
        double q[kMaxQuantities];
        for (int col = s.begin; col < s.end; ++col) {
          const double t = width > 0.0 ? (g.sampleCentre(col) - left.xDirect) / width : 0.0;
          for (int j = 0; j < n; ++j) q[j] = left.qDirect[j] + t * (right.qDirect[j] - left.qDirect[j]);
          sink.sample(p, col, r, q);
        }
      }
    }
  }
}

// Either kind of primitive.
template <typename Sink>
void scanPrimitive(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx, Sink& sink) {
  if (p.native)
    scanNativePolygon(p, rowBegin, rowEnd, ctx, sink);
  else
    scanTriangleFan(p, rowBegin, rowEnd, ctx, sink);
}

}  // namespace shadelab::raster
