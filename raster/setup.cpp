#include "raster/setup.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::raster {

PrimitiveSetup::PrimitiveSetup(const VertexStage& stage, const SampleGrid& grid, const Viewport& viewport,
                               glm::dvec2 windowOffset, const ConservativeSetup* conservative)
    : stage_(stage),
      conservative_(conservative),
      grid_(grid),
      viewport_(viewport),
      windowOffset_(windowOffset),
      planes_(clipPlanes(stage.scene().camera, viewport)) {}

void PrimitiveSetup::triangle(std::size_t mesh, std::size_t t, std::uint32_t primid, const VertexCache& cache,
                              Primitive& out, std::vector<ClipVertex>& work,
                              std::vector<ClipVertex>& scratch) const {
  const Mesh& m = stage_.scene().meshes[mesh];
  const Triangle& tri = m.triangles[t];
  if (conservative_) out.dilation = dilationOf(mesh, tri.v, 3);
  if (cache.hasWindow()) {
    // Per-vertex results mapped once: when the triangle's vertices lie inside every clip plane
    // (what clipPolygon would return is the triangle itself) it is set up from them directly.
    const WindowVertex* window[3] = {&cache.window(tri.v[0]), &cache.window(tri.v[1]),
                                     &cache.window(tri.v[2])};
    if (window[0]->inside && window[1]->inside && window[2]->inside) {
      out.native = false;
      out.mesh = int(mesh);
      out.primid = primid;
      if (scanned_ && !touchesScannedBand(window)) {
        out.firstRow = 0, out.lastRow = -1, out.culled = false;  // invisible: no scanned band
        return;
      }
      const double* attrs[3] = {cache.row(tri.v[0]) + 4, cache.row(tri.v[1]) + 4, cache.row(tri.v[2]) + 4};
      static const VertexColors kNone;
      emit(3, window, attrs, stage_.shading() == Shading::Flat ? cache.colors(tri.v[tri.provoking]) : kNone,
           mesh, out);
      return;
    }
  }
  work.clear();
  for (int c = 0; c < 3; ++c) {
    const std::uint32_t v = tri.v[c];
    work.push_back(cache.empty()
                       ? stage_.vertex(mesh, m.positionsEye[v], m.cornerNormalEye(t, c), vertexColorOf(m, v))
                       : cache.vertex(v));
  }
  VertexColors provoking;
  if (stage_.shading() == Shading::Flat) {
    const int c = int(tri.provoking);
    const std::uint32_t v = tri.v[c];
    provoking = cache.empty()
                    ? stage_.colors(mesh, m.positionsEye[v], m.cornerNormalEye(t, c), vertexColorOf(m, v))
                    : cache.colors(v);
  }
  out.native = false;
  out.mesh = int(mesh);
  out.primid = primid;
  finish(work, provoking, mesh, out, scratch);
}

void PrimitiveSetup::polygon(std::size_t mesh, std::size_t p, std::uint32_t primid, const VertexCache& cache,
                             Primitive& out, std::vector<ClipVertex>& work,
                             std::vector<ClipVertex>& scratch) const {
  const Mesh& m = stage_.scene().meshes[mesh];
  const Polygon& poly = m.polygons[p];
  if (conservative_) out.dilation = dilationOf(mesh, &m.polygonVertices[poly.first], poly.count);
  work.clear();
  auto normalAt = [&](std::uint32_t v) {
    return m.hasVertexNormals() ? m.normalsEye[v] : m.facetNormalsEye[poly.firstTriangle];
  };
  for (std::uint32_t i = 0; i < poly.count; ++i) {
    const std::uint32_t v = m.polygonVertices[poly.first + i];
    work.push_back(cache.empty() ? stage_.vertex(mesh, m.positionsEye[v], normalAt(v), vertexColorOf(m, v))
                                 : cache.vertex(v));
  }
  VertexColors provoking;
  if (stage_.shading() == Shading::Flat && poly.count > 0) {
    const std::uint32_t v = m.polygonVertices[poly.first];
    provoking = cache.empty() ? stage_.colors(mesh, m.positionsEye[v], normalAt(v), vertexColorOf(m, v))
                              : cache.colors(v);
  }
  out.native = true;
  out.mesh = int(mesh);
  out.primid = primid;
  finish(work, provoking, mesh, out, scratch);
}

bool PrimitiveSetup::triviallyInside(int n, const double* const* clip) const {
  for (int i = 0; i < n; ++i) {
    const double* c = clip[i];
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]) || !std::isfinite(c[3]))
      return false;
    for (const ClipPlane& plane : planes_)
      if (!(glm::dot(plane.coefficients, glm::dvec4(c[0], c[1], c[2], c[3])) >= 0.0)) return false;
  }
  return true;
}

void PrimitiveSetup::finish(std::vector<ClipVertex>& polygon, const VertexColors& provoking, std::size_t mesh,
                            Primitive& out, std::vector<ClipVertex>& scratch) const {
  out.firstRow = 0;
  out.lastRow = -1;
  if (polygon.size() < 3) return;
  for (const ClipVertex& v : polygon)
    if (!std::isfinite(v.clip.x) || !std::isfinite(v.clip.y) || !std::isfinite(v.clip.z) ||
        !std::isfinite(v.clip.w))
      return;
  const int attributeCount = stage_.layout().count;
  if (!clipPolygon(polygon, planes_, attributeCount, scratch)) return;
  constexpr std::size_t kInline = 16;
  WindowVertex windowInline[kInline];
  const WindowVertex* windowPtrInline[kInline];
  const double* attrInline[kInline];
  std::vector<WindowVertex> windowHeap;
  std::vector<const WindowVertex*> windowPtrHeap;
  std::vector<const double*> attrHeap;
  WindowVertex* window = windowInline;
  const WindowVertex** windowPtr = windowPtrInline;
  const double** attr = attrInline;
  if (polygon.size() > kInline) {
    windowHeap.resize(polygon.size());
    windowPtrHeap.resize(polygon.size());
    attrHeap.resize(polygon.size());
    window = windowHeap.data();
    windowPtr = windowPtrHeap.data();
    attr = attrHeap.data();
  }
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    window[i] = toWindow(&polygon[i].clip.x);
    windowPtr[i] = &window[i];
    attr[i] = polygon[i].attr;
  }
  emit(int(polygon.size()), windowPtr, attr, provoking, mesh, out);
}

WindowVertex PrimitiveSetup::toWindow(const double* c) const {
  WindowVertex r;
  const glm::dvec3 window = windowFromNdc(glm::dvec3(c[0], c[1], c[2]) / c[3], viewport_);
  r.fixed = {grid_.snap(window.x + windowOffset_.x), grid_.snap(window.y + windowOffset_.y)};
  r.x = grid_.toWindow(r.fixed.x);
  r.y = grid_.toWindow(r.fixed.y);
  r.z = window.z;
  r.invW = 1.0 / c[3];
  return r;
}

void PrimitiveSetup::mapToWindow(VertexCache& cache) const {
  std::vector<WindowVertex>& window = cache.windowVertices();
  window.resize(cache.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, window.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const double* clip = cache.row(std::uint32_t(v));
                        if (triviallyInside(1, &clip)) {
                          window[v] = toWindow(clip);
                          window[v].inside = true;
                        } else {
                          window[v] = WindowVertex{};  // clipped: set up through clipPolygon
                        }
                      }
                    });
}

bool PrimitiveSetup::touchesScannedBand(const WindowVertex* const* window) const {
  int first = 0, last = -1;
  sampleRowRange(grid_, std::min({window[0]->fixed.y, window[1]->fixed.y, window[2]->fixed.y}),
                 std::max({window[0]->fixed.y, window[1]->fixed.y, window[2]->fixed.y}), &first, &last);
  return first <= last && touchesScannedBand(first, last);
}

void PrimitiveSetup::neededVertices(std::size_t mesh, const VertexCache& cache,
                                    std::vector<unsigned char>& needed) const {
  const Mesh& m = stage_.scene().meshes[mesh];
  SHADELAB_CHECK(cache.hasWindow());
  needed.assign(cache.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.triangles.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t t = r.begin(); t != r.end(); ++t) {
                        const Triangle& tri = m.triangles[t];
                        const WindowVertex& a = cache.window(tri.v[0]);
                        const WindowVertex& b = cache.window(tri.v[1]);
                        const WindowVertex& c = cache.window(tri.v[2]);
                        const WindowVertex* window[3] = {&a, &b, &c};
                        // (One that needs clipping is set up its own way: all of it.)
                        const bool wanted = !(a.inside && b.inside && c.inside) || touchesScannedBand(window);
                        if (wanted)
                          for (std::uint32_t v : tri.v)
                            std::atomic_ref<unsigned char>(needed[v]).store(1, std::memory_order_relaxed);
                      }
                    });
}

void PrimitiveSetup::emit(int n, const WindowVertex* const* window, const double* const* attr,
                          const VertexColors& provoking, std::size_t mesh, Primitive& out) const {
  out.firstRow = 0;
  out.lastRow = -1;
  out.culled = false;
  // Positions first: a primitive that is culled or covers no sample row or column (most of a
  // dense mesh's triangles) is done before any attribute is copied.
  std::int64_t xMin = window[0]->fixed.x, xMax = xMin, yMin = window[0]->fixed.y, yMax = yMin;
  out.vertices.resize(std::size_t(n));
  for (int vi = 0; vi < n; ++vi) {
    const WindowVertex& w = *window[vi];
    RasterVertex& r = out.vertices[std::size_t(vi)];
    r.fixed = w.fixed;
    r.x = w.x;
    r.y = w.y;
    r.z = w.z;
    r.invW = w.invW;
    xMin = std::min(xMin, r.fixed.x);
    xMax = std::max(xMax, r.fixed.x);
    yMin = std::min(yMin, r.fixed.y);
    yMax = std::max(yMax, r.fixed.y);
  }
  const Int128 area = twiceSignedAreaOf(n, [&out](int i) { return out.vertices[std::size_t(i)].fixed; });
  if (conservative_) {
    // Moving every vertex by at most r changes twice the signed area by at most r times the
    // perimeter plus 4 r^2 (the first-order terms are each vertex's move times the opposite
    // edge, the second the product of two moves): within that, some conforming snapping may
    // flatten the primitive or turn it over.
    double twiceArea = 0, xLo = out.vertices[0].x, xHi = xLo, yLo = out.vertices[0].y, yHi = yLo;
    for (int i = 0; i < n; ++i) {
      const RasterVertex& a = out.vertices[std::size_t(i)];
      const RasterVertex& b = out.vertices[std::size_t(i + 1 == n ? 0 : i + 1)];
      twiceArea += a.x * b.y - b.x * a.y;
      xLo = std::min(xLo, a.x), xHi = std::max(xHi, a.x), yLo = std::min(yLo, a.y), yHi = std::max(yHi, a.y);
    }
    const double r = out.dilation;
    // A convex polygon's perimeter is at most its bounding box's: most primitives are decided
    // without the square roots.
    const double slack = 4.0 * r * r;
    if (std::abs(twiceArea) > r * 2.0 * ((xHi - xLo) + (yHi - yLo)) + slack) {
      out.fragile = false;
    } else {
      double perimeter = 0;
      for (int i = 0; i < n; ++i) {
        const RasterVertex& a = out.vertices[std::size_t(i)];
        const RasterVertex& b = out.vertices[std::size_t(i + 1 == n ? 0 : i + 1)];
        perimeter += std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
      }
      out.fragile = std::abs(twiceArea) <= r * perimeter + slack;
    }
    const std::int64_t grow = std::int64_t(std::ceil(r * double(grid_.unitsPerPixel()))) + 1;
    xMin -= grow;
    xMax += grow;
    yMin -= grow;
    yMax += grow;
  } else if (area == 0) {
    return;  // (firstRow > lastRow: invisible)
  }
  out.frontFacing = area >= 0;
  if (!out.frontFacing && !stage_.doubleSided(mesh) && !(conservative_ && out.fragile)) {
    out.culled = true;
    return;
  }
  int firstColumn = 0, lastColumn = -1, firstRow = 0, lastRow = -1;
  sampleColumnRange(grid_, xMin, xMax, &firstColumn, &lastColumn);
  sampleRowRange(grid_, yMin, yMax, &firstRow, &lastRow);
  if (firstColumn > lastColumn || firstRow > lastRow) return;
  if (!touchesScannedBand(firstRow, lastRow)) return;  // (invisible: no scanned band)

  const int attributeCount = stage_.layout().count;
  for (int vi = 0; vi < n; ++vi)
    std::copy(attr[vi], attr[vi] + attributeCount, out.vertices[std::size_t(vi)].attr);
  if (!out.frontFacing) std::reverse(out.vertices.begin(), out.vertices.end());

  const Face face = lightingFace(stage_.scene().state, out.frontFacing);
  out.flatColor = face == Face::Back ? provoking.back : provoking.front;
  if (conservative_) out.flatColorOtherFace = face == Face::Back ? provoking.front : provoking.back;
  const AttributeLayout& l = stage_.layout();
  out.colorAttribute = (face == Face::Back && l.colorBack >= 0) ? l.colorBack : l.colorFront;
  out.firstRow = firstRow;
  out.lastRow = lastRow;
}

double PrimitiveSetup::dilationOf(std::size_t mesh, const std::uint32_t* vertices, std::size_t n) const {
  double extra = 0;
  if (conservative_->vertexRadius && !conservative_->vertexRadius->empty()) {
    const std::vector<float>& radius = (*conservative_->vertexRadius)[mesh];
    if (!radius.empty())
      for (std::size_t i = 0; i < n; ++i) extra = std::max(extra, double(radius[vertices[i]]));
  }
  return conservative_->radius + extra;
}

}  // namespace shadelab::raster
