// Hand-built scenes for the rasterizer tests: eye-space meshes, a camera, lights.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/rasterizer.h"
#include "src/core/scene/scene.h"

namespace shadelab::raster::testing {

// A scene with the default perspective camera (45 degrees, near 0.1, no far plane), no lights
// and no meshes.
inline Scene emptyScene() {
  Scene s;
  s.sourceFile = "(test)";
  s.camera.name = "test";
  s.state.background = {0.0, 0.0, 0.0};
  return s;
}

inline Light directionalLight(const glm::dvec3& towardLight) {
  Light l;
  l.name = "sun";
  l.type = LightType::Directional;
  l.positionEye = glm::dvec4(glm::normalize(towardLight), 0.0);
  return l;
}

// Facet normals from the triangles (unit; zero for degenerate ones).
inline void computeFacetNormals(Mesh& m) {
  m.facetNormalsEye.clear();
  for (const Triangle& t : m.triangles) {
    const glm::dvec3 a = m.positionsEye[t.v[0]], b = m.positionsEye[t.v[1]], c = m.positionsEye[t.v[2]];
    m.facetNormalsEye.push_back(normalizeOrZero(glm::cross(b - a, c - a)));
  }
}

// A mesh from positions and CCW triangles (provoking vertex 2: GL's "last").
inline Mesh makeMesh(std::vector<glm::dvec3> positions, const std::vector<std::uint32_t>& indices,
                     std::vector<glm::dvec3> normals = {}, std::vector<glm::dvec4> colors = {}) {
  Mesh m;
  m.name = "test mesh";
  m.positionsEye = std::move(positions);
  m.normalsEye = std::move(normals);
  m.colors = std::move(colors);
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
    m.triangles.push_back({{indices[i], indices[i + 1], indices[i + 2]}, 2});
  computeFacetNormals(m);
  return m;
}

// An axis-aligned rectangle facing +Z at depth z (eye space), centred at (cx, cy), CCW.
inline Mesh quad(double cx, double cy, double halfW, double halfH, double z) {
  return makeMesh({{cx - halfW, cy - halfH, z}, {cx + halfW, cy - halfH, z},
                   {cx + halfW, cy + halfH, z}, {cx - halfW, cy + halfH, z}},
                  {0, 1, 2, 0, 2, 3});
}

inline RasterOptions options(int w, int h, Shading shading = Shading::Gouraud) {
  RasterOptions o;
  o.viewport = {w, h};
  o.shading = shading;
  o.progress = false;
  return o;
}

// Colour of pixel (x, GL row j from the bottom).
inline glm::dvec3 pixel(const RenderOutput& out, int x, int glRow) {
  const Image& im = out.color;
  const float* p = im.pixel(x, fileRowFromGlRow(glRow, im.height()));
  return {p[0], p[1], p[2]};
}

}  // namespace shadelab::raster::testing

namespace shadelab::raster::testing {

// A UV sphere (closed, CCW outward, vertex normals) of `stacks` x `slices`, in eye space.
inline Mesh sphere(const glm::dvec3& centre, double radius, int stacks, int slices) {
  std::vector<glm::dvec3> p, n;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * (j % slices) / slices;
      const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      // Poles and the seam share exact positions so the mesh is closed.
      glm::dvec3 dd = (i == 0) ? glm::dvec3(0, 1, 0) : (i == stacks ? glm::dvec3(0, -1, 0) : d);
      p.push_back(centre + radius * dd);
      n.push_back(dd);
    }
  }
  std::vector<std::uint32_t> idx;
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * row + j, b = i * row + j + 1, c = (i + 1) * row + j + 1, d = (i + 1) * row + j;
      if (i != 0) idx.insert(idx.end(), {a, b, d});
      if (i != stacks - 1) idx.insert(idx.end(), {b, c, d});
    }
  return makeMesh(p, idx, n);
}

}  // namespace shadelab::raster::testing

namespace shadelab::raster::testing {

// An orthographic camera seeing [-xmag, xmag] x [-ymag, ymag], depth 0.1 to 100.
inline void useOrthographic(Scene& s, double xmag, double ymag) {
  s.camera.projection = Camera::Projection::Orthographic;
  s.camera.xmag = xmag;
  s.camera.ymag = ymag;
  s.camera.znear = 0.1;
  s.camera.zfar = 100.0;
}

// The AOV channel `name` at pixel (x, GL row j).
inline float aov(const RenderOutput& out, const std::string& name, int x, int glRow) {
  const int c = out.aovs.channelIndex(name);
  return out.aovs.at(x, fileRowFromGlRow(glRow, out.aovs.height()), c);
}

// Nearest intersection of the eye ray through window point (x, y) with triangle (a, b, c):
// the ray parameter t (|direction| != 1, see EyeRay) and the smallest barycentric coordinate,
// or t < 0 when missed.
struct RayHit {
  double t = -1.0, minBarycentric = -1.0;
  glm::dvec3 pEye{0.0};
  double u = 0, v = 0;  // barycentrics of b and c
};
inline RayHit intersect(const EyeRay& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  RayHit h;
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return h;
  const glm::dvec3 s = ray.origin - a;
  const double u = glm::dot(s, p) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) / det;
  const double t = glm::dot(e2, q) / det;
  h.minBarycentric = std::min({u, v, 1.0 - u - v});
  if (h.minBarycentric < 0.0 || t <= 0.0) return h;
  h.t = t;
  h.u = u;
  h.v = v;
  h.pEye = ray.origin + t * ray.direction;
  return h;
}

}  // namespace shadelab::raster::testing
