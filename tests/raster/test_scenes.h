// Hand-built scenes for the rasterizer tests: an empty scene, a light, options, reading pixels
// and AOVs, a ray-triangle intersection. The meshes come from tests/support/scene_builders.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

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
