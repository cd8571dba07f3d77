#include "raster/polygon.h"

#include <algorithm>

#include "raster/interpolation.h"

namespace shadelab::raster {

namespace {

// One side of the span: the edge (a, b) that bounds it, and its quantities at the current row.
struct EdgeState {
  int a = -1, b = -1;
  double xDirect = 0;
  double qDirect[kMaxQuantities];
  float x = 0, dx = 0;
  float q[kMaxQuantities], dq[kMaxQuantities];

  void update(int ea, int eb, const std::vector<RasterVertex>& v, const std::vector<double>& vq, int n,
              double y, const SampleGrid& g, bool incremental) {
    const RasterVertex& va = v[std::size_t(ea)];
    const RasterVertex& vb = v[std::size_t(eb)];
    const double* qa = &vq[std::size_t(ea) * kMaxQuantities];
    const double* qb = &vq[std::size_t(eb) * kMaxQuantities];
    const double dy = vb.y - va.y;
    if (incremental && ea == a && eb == b) {
      x += dx;
      for (int j = 0; j < n; ++j) q[j] += dq[j];
      return;
    }
    const double t = dy != 0.0 ? (y - va.y) / dy : 0.0;
    xDirect = va.x + t * (vb.x - va.x);
    for (int j = 0; j < n; ++j) qDirect[j] = qa[j] + t * (qb[j] - qa[j]);
    if (incremental) {
      // Per sample row: 1/k pixel in y.
      const double perRow = dy != 0.0 ? 1.0 / (dy * g.k) : 0.0;
      x = float(xDirect);
      dx = float((vb.x - va.x) * perRow);
      for (int j = 0; j < n; ++j) {
        q[j] = float(qDirect[j]);
        dq[j] = float((qb[j] - qa[j]) * perRow);
      }
    }
    a = ea;
    b = eb;
  }
};

}  // namespace

void drawNativePolygon(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx,
                       FragmentSink& sink) {
  const std::vector<RasterVertex>& v = p.vertices;
  const int nv = int(v.size());
  std::vector<FixedPoint> fixed(v.size());
  for (int i = 0; i < nv; ++i) fixed[std::size_t(i)] = v[std::size_t(i)].fixed;
  if (twiceSignedArea(fixed.data(), nv) <= 0) return;
  const int n = quantityCount(ctx.attributeCount);
  std::vector<double> vq(v.size() * kMaxQuantities);
  for (int i = 0; i < nv; ++i)
    vertexQuantities(v[std::size_t(i)], ctx.attributeCount, ctx.perspective,
                     &vq[std::size_t(i) * kMaxQuantities]);

  const SampleGrid& g = ctx.grid;
  SpanWalker walker(g, fixed.data(), nv);
  const int last = std::min(walker.lastRow(), rowEnd - 1);
  EdgeState left, right;
  const int first = ctx.incremental ? walker.firstRow() : std::max(walker.firstRow(), rowBegin);
  for (int r = first; r <= last; ++r) {
    int le[2] = {-1, -1}, re[2] = {-1, -1};
    const Span s = walker.span(r, le, re);
    if (le[0] < 0 || re[0] < 0) continue;
    const double y = g.sampleCentre(r);
    left.update(le[0], le[1], v, vq, n, y, g, ctx.incremental);
    right.update(re[0], re[1], v, vq, n, y, g, ctx.incremental);
    if (r < rowBegin || s.empty()) continue;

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

}  // namespace shadelab::raster
