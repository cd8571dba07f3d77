#include "raster/setup.h"

#include <algorithm>
#include <cmath>

namespace shadelab::raster {

PrimitiveSetup::PrimitiveSetup(const VertexStage& stage, const SampleGrid& grid, const Viewport& viewport,
                               glm::dvec2 windowOffset)
    : stage_(stage),
      grid_(grid),
      viewport_(viewport),
      windowOffset_(windowOffset),
      planes_(clipPlanes(stage.scene().camera, viewport)) {}

void PrimitiveSetup::triangle(std::size_t mesh, std::size_t t, std::uint32_t primid, const VertexCache& cache,
                              Primitive& out, std::vector<ClipVertex>& work,
                              std::vector<ClipVertex>& scratch) const {
  const Mesh& m = stage_.scene().meshes[mesh];
  const Triangle& tri = m.triangles[t];
  if (!cache.empty()) {
    // Per-vertex results: when the triangle lies inside every clip plane it goes straight from
    // the cache to window space (what clipPolygon would return is the triangle itself).
    const double* rows[3] = {cache.row(tri.v[0]), cache.row(tri.v[1]), cache.row(tri.v[2])};
    if (triviallyInside(3, rows)) {
      const double* attrs[3] = {rows[0] + 4, rows[1] + 4, rows[2] + 4};
      static const VertexColors kNone;
      out.native = false;
      out.mesh = int(mesh);
      out.primid = primid;
      emit(3, rows, attrs, stage_.shading() == Shading::Flat ? cache.colors(tri.v[tri.provoking]) : kNone,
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
  const double* clipInline[kInline];
  const double* attrInline[kInline];
  std::vector<const double*> clipHeap, attrHeap;
  const double** clip = clipInline;
  const double** attr = attrInline;
  if (polygon.size() > kInline) {
    clipHeap.resize(polygon.size());
    attrHeap.resize(polygon.size());
    clip = clipHeap.data();
    attr = attrHeap.data();
  }
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    clip[i] = &polygon[i].clip.x;
    attr[i] = polygon[i].attr;
  }
  emit(int(polygon.size()), clip, attr, provoking, mesh, out);
}

void PrimitiveSetup::emit(int n, const double* const* clip, const double* const* attr,
                          const VertexColors& provoking, std::size_t mesh, Primitive& out) const {
  out.firstRow = 0;
  out.lastRow = -1;
  // Positions first: a primitive that is culled or covers no sample row or column (most of a
  // dense mesh's triangles) is done before any attribute is copied.
  std::int64_t xMin = 0, xMax = 0, yMin = 0, yMax = 0;
  out.vertices.resize(std::size_t(n));
  for (int vi = 0; vi < n; ++vi) {
    const double* c = clip[vi];
    RasterVertex& r = out.vertices[std::size_t(vi)];
    const glm::dvec3 window = windowFromNdc(glm::dvec3(c[0], c[1], c[2]) / c[3], viewport_);
    r.fixed = {grid_.snap(window.x + windowOffset_.x), grid_.snap(window.y + windowOffset_.y)};
    r.x = grid_.toWindow(r.fixed.x);
    r.y = grid_.toWindow(r.fixed.y);
    r.z = window.z;
    r.invW = 1.0 / c[3];
    if (vi == 0) xMin = xMax = r.fixed.x, yMin = yMax = r.fixed.y;
    xMin = std::min(xMin, r.fixed.x);
    xMax = std::max(xMax, r.fixed.x);
    yMin = std::min(yMin, r.fixed.y);
    yMax = std::max(yMax, r.fixed.y);
  }
  const Int128 area = twiceSignedAreaOf(n, [&out](int i) { return out.vertices[std::size_t(i)].fixed; });
  if (area == 0) return;  // (firstRow > lastRow: invisible)
  out.frontFacing = area > 0;
  if (!out.frontFacing && !stage_.doubleSided(mesh)) return;  // culled
  int firstColumn = 0, lastColumn = -1, firstRow = 0, lastRow = -1;
  sampleColumnRange(grid_, xMin, xMax, &firstColumn, &lastColumn);
  sampleRowRange(grid_, yMin, yMax, &firstRow, &lastRow);
  if (firstColumn > lastColumn || firstRow > lastRow) return;

  const int attributeCount = stage_.layout().count;
  for (int vi = 0; vi < n; ++vi)
    std::copy(attr[vi], attr[vi] + attributeCount, out.vertices[std::size_t(vi)].attr);
  if (!out.frontFacing) std::reverse(out.vertices.begin(), out.vertices.end());

  const Face face = lightingFace(stage_.scene().state, out.frontFacing);
  out.flatColor = face == Face::Back ? provoking.back : provoking.front;
  const AttributeLayout& l = stage_.layout();
  out.colorAttribute = (face == Face::Back && l.colorBack >= 0) ? l.colorBack : l.colorFront;
  out.firstRow = firstRow;
  out.lastRow = lastRow;
}

}  // namespace shadelab::raster
