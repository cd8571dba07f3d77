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

  std::int64_t yMin = 0, yMax = 0;
  out.vertices.resize(polygon.size());
  for (std::size_t vi = 0; vi < polygon.size(); ++vi) {
    const ClipVertex& c = polygon[vi];
    RasterVertex& r = out.vertices[vi];
    const glm::dvec3 window = windowFromNdc(glm::dvec3(c.clip) / c.clip.w, viewport_);
    r.fixed = {grid_.snap(window.x + windowOffset_.x), grid_.snap(window.y + windowOffset_.y)};
    r.x = grid_.toWindow(r.fixed.x);
    r.y = grid_.toWindow(r.fixed.y);
    r.z = window.z;
    r.invW = 1.0 / c.clip.w;
    std::copy(c.attr, c.attr + attributeCount, r.attr);
    if (vi == 0) yMin = yMax = r.fixed.y;
    yMin = std::min(yMin, r.fixed.y);
    yMax = std::max(yMax, r.fixed.y);
  }
  Int128 area = 0;
  for (std::size_t i = 0, n = out.vertices.size(); i < n; ++i) {
    const FixedPoint a = out.vertices[i].fixed, b = out.vertices[(i + 1) % n].fixed;
    area += Int128(a.x) * Int128(b.y) - Int128(b.x) * Int128(a.y);  // as twiceSignedArea
  }
  if (area == 0) return;  // (firstRow > lastRow: invisible)
  out.frontFacing = area > 0;
  if (!out.frontFacing && !stage_.doubleSided(mesh)) return;  // culled
  if (!out.frontFacing) std::reverse(out.vertices.begin(), out.vertices.end());

  const Face face = lightingFace(stage_.scene().state, out.frontFacing);
  out.flatColor = face == Face::Back ? provoking.back : provoking.front;
  const AttributeLayout& l = stage_.layout();
  out.colorAttribute = (face == Face::Back && l.colorBack >= 0) ? l.colorBack : l.colorFront;
  sampleRowRange(grid_, yMin, yMax, &out.firstRow, &out.lastRow);
}

}  // namespace shadelab::raster
