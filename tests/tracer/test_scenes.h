// Scene pieces for the tracer tests (materials, exact-vs-mesh traces), and the tests' own closed
// forms. The meshes come from tests/support/scene_builders.h (spheres: SphereStyle::OpenPoles).
//
// The reference functions here are written independently of the shared lighting model on
// purpose: a closed-form image is only a check if the formula is derived a second time. They
// follow GL 2.1 §2.14.1 (eq. 2.1 to 2.5) and §3.10 fog literally.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "src/core/scene/scene.h"
#include "tracer/tracer.h"

namespace shadelab::tracer::testing {

constexpr double kPi = 3.14159265358979323846;

// The unrounded colours of the same scene traced on its exact surfaces and on its mesh, for
// the exact-vs-mesh comparisons.
struct ExactAndMesh {
  std::vector<glm::dvec3> exact, mesh;
};
inline ExactAndMesh traceExactAndMesh(const Scene& s, const Viewport& viewport) {
  TraceOptions o;
  o.viewport = viewport;
  o.progress = false;
  ExactAndMesh r;
  o.colorDouble = &r.exact;
  render(s, o);
  o.geometry = Geometry::Mesh;
  o.colorDouble = &r.mesh;
  render(s, o);
  return r;
}

inline Material makeMaterial(const glm::dvec3& ambient, const glm::dvec3& diffuse, const glm::dvec3& specular,
                             double shininess, const glm::dvec3& emission = glm::dvec3(0.0)) {
  Material mat;
  mat.name = "test";
  mat.hasExtension = true;
  MaterialFace f;
  f.ambient = glm::dvec4(ambient, 1.0);
  f.diffuse = glm::dvec4(diffuse, 1.0);
  f.specular = glm::dvec4(specular, 1.0);
  f.emission = glm::dvec4(emission, 1.0);
  f.shininess = shininess;
  mat.front = mat.back = f;
  return mat;
}

// ---- the tests' own derivations ----

struct TestRay {
  glm::dvec3 origin, direction;
};

// The ray through window point (xw, yw) derived from the projection's definition: the sample's
// NDC point on the near plane (perspective, through the eye) or a -Z ray (orthographic).
inline TestRay testRay(const Camera& cam, int W, int H, double xw, double yw) {
  const double xn = 2.0 * xw / W - 1.0, yn = 2.0 * yw / H - 1.0;
  if (cam.projection == Camera::Projection::Orthographic)
    return {{xn * cam.xmag, yn * cam.ymag, 0.0}, {0.0, 0.0, -1.0}};
  const double aspect = cam.aspectRatio > 0.0 ? cam.aspectRatio : double(W) / H;
  const double top = std::tan(cam.yfovRadians / 2.0);
  return {{0.0, 0.0, 0.0}, {xn * top * aspect, yn * top, -1.0}};
}

// Nearest ray-sphere root with t >= tMin (the sphere seen from outside), and how close the ray
// is to tangency (|closest approach| - r, relative to r) so tests can skip silhouette pixels.
inline std::optional<double> testRaySphere(const TestRay& ray, const glm::dvec3& c, double r,
                                           double* tangency = nullptr) {
  const double dd = glm::dot(ray.direction, ray.direction);
  const double tc = glm::dot(c - ray.origin, ray.direction) / dd;
  const glm::dvec3 closest = ray.origin + tc * ray.direction - c;
  const double h2 = r * r - glm::dot(closest, closest);
  if (tangency) *tangency = (std::sqrt(glm::dot(closest, closest)) - r) / r;
  if (h2 < 0.0) return std::nullopt;
  return tc - std::sqrt(h2 / dd);
}

// What a closed-form evaluation must avoid: points within `margin` of a discontinuity.
struct Discontinuity {
  double spotEdge = std::numeric_limits<double>::infinity();  // min |cos - cos cutoff|
  double horizon = std::numeric_limits<double>::infinity();   // min |n . L|
};

// GL 2.1 eq. 2.1 at an eye-space point with unit normal n, unclamped.
inline glm::dvec3 testLightingUnclamped(const Scene& s, const MaterialFace& m, const glm::dvec3& p,
                                        const glm::dvec3& n, Discontinuity* disc = nullptr) {
  const glm::dvec3 ma(m.ambient), md(m.diffuse), ms(m.specular), me(m.emission);
  glm::dvec3 c = me + ma * glm::dvec3(s.state.lightModelAmbient);
  for (const Light& L : s.lights) {
    glm::dvec3 l;
    double att = 1.0;
    if (L.positionEye.w != 0.0) {
      const glm::dvec3 toLight = glm::dvec3(L.positionEye) / L.positionEye.w - p;
      const double d = glm::length(toLight);
      l = toLight / d;
      att = 1.0 / (L.attenuation.x + L.attenuation.y * d + L.attenuation.z * d * d);
    } else {
      l = glm::normalize(glm::dvec3(L.positionEye));
    }
    double spot = 1.0;
    if (L.spotCutoffDegrees != 180.0) {
      const double cosAngle = glm::dot(-l, glm::normalize(L.spotDirectionEye));
      const double cosCutoff = std::cos(L.spotCutoffDegrees * kPi / 180.0);
      if (disc) disc->spotEdge = std::min(disc->spotEdge, std::abs(cosAngle - cosCutoff));
      spot = cosAngle >= cosCutoff
                 ? (L.spotExponent == 0.0 ? 1.0 : std::pow(std::max(cosAngle, 0.0), L.spotExponent))
                 : 0.0;
    }
    const double nl = glm::dot(n, l);
    if (disc) disc->horizon = std::min(disc->horizon, std::abs(nl));
    glm::dvec3 term = ma * glm::dvec3(L.ambient) + std::max(nl, 0.0) * md * glm::dvec3(L.diffuse);
    if (nl > 0.0) {
      const glm::dvec3 v = s.state.localViewer ? glm::normalize(-p) : glm::dvec3(0, 0, 1);
      double base;
      if (s.state.specular == SpecularModel::Phong)
        base = glm::dot(2.0 * nl * n - l, v);
      else
        base = glm::dot(n, glm::normalize(l + v));
      const double sf = m.shininess == 0.0 ? 1.0 : std::pow(std::max(base, 0.0), m.shininess);
      term += sf * ms * glm::dvec3(L.specular);
    }
    c += att * spot * term;
  }
  return c;
}

inline glm::dvec3 testClamp(const glm::dvec3& c) {
  return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0));
}

// GL 2.1 §3.10: the fog blend at eye-space point p.
inline glm::dvec3 testFog(const Fog& fog, const glm::dvec3& color, const glm::dvec3& p) {
  if (fog.mode == FogMode::None) return color;
  const double c = fog.distance == FogDistance::Radial ? glm::length(p) : std::abs(p.z);
  double f = 1.0;
  switch (fog.mode) {
    case FogMode::Linear: f = (fog.end - c) / (fog.end - fog.start); break;
    case FogMode::Exp: f = std::exp(-fog.density * c); break;
    case FogMode::Exp2: f = std::exp(-std::pow(fog.density * c, 2.0)); break;
    case FogMode::DepthCue:
      if (c <= fog.nearDistance)
        f = fog.nearScale;
      else if (c >= fog.farDistance)
        f = fog.farScale;
      else
        f = fog.nearScale +
            (fog.farScale - fog.nearScale) * (c - fog.nearDistance) / (fog.farDistance - fog.nearDistance);
      break;
    case FogMode::None: break;
  }
  f = std::clamp(f, 0.0, 1.0);
  return f * color + (1.0 - f) * fog.color;
}

// Compares every pixel of a render of `s` with the test's own evaluation. Returns the largest
// difference; `compared` counts the pixels checked.
inline double compareSphereImage(const Scene& s, const glm::dvec3& centerEye, double radiusEye, int W, int H,
                                 int* compared, int* hits, double tolerance,
                                 Precision precision = Precision::Double, double margin = 1e-7,
                                 Geometry geometry = Geometry::Auto) {
  TraceOptions o;
  o.viewport = {W, H};
  o.progress = false;
  o.precision = precision;
  o.geometry = geometry;
  std::vector<glm::dvec3> color;
  o.colorDouble = &color;
  const RenderOutput out = render(s, o);
  EXPECT_EQ(out.color.width(), W);
  double worst = 0.0;
  *compared = 0;
  *hits = 0;
  const MaterialFace& m = s.materials[0].front;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int glRow = H - 1 - y;
      const TestRay ray = testRay(s.camera, W, H, x + 0.5, glRow + 0.5);
      double tangency;
      const std::optional<double> t = testRaySphere(ray, centerEye, radiusEye, &tangency);
      if (std::abs(tangency) < margin) continue;
      glm::dvec3 expected = s.state.background;
      if (t && *t >= s.camera.znear && *t <= s.camera.zfar) {
        const glm::dvec3 p = ray.origin + *t * ray.direction;
        const glm::dvec3 n = glm::normalize(p - centerEye);
        Discontinuity d;
        if (s.state.lighting) {
          expected = testClamp(testLightingUnclamped(s, m, p, n, &d));
        } else {
          expected = testClamp(glm::dvec3(m.diffuse));
        }
        if (d.spotEdge < margin || d.horizon < margin) continue;
        expected = testFog(s.state.fog, expected, p);
        ++*hits;
      }
      const glm::dvec3 got = color[std::size_t(y) * W + x];
      const double diff = glm::length(got - expected);
      worst = std::max(worst, diff);
      EXPECT_LE(diff, tolerance) << "pixel (" << x << ", " << y << "): got (" << got.x << ", " << got.y
                                 << ", " << got.z << ") expected (" << expected.x << ", " << expected.y
                                 << ", " << expected.z << ")";
      // The float image is the double colour rounded once.
      EXPECT_EQ(out.color.at(x, y, 0), float(got.x));
      EXPECT_LE(std::abs(double(out.color.at(x, y, 1)) - expected.y), tolerance + 6e-8);
      ++*compared;
      if (diff > tolerance) return worst;  // one report per image is enough
    }
  return worst;
}

}  // namespace shadelab::tracer::testing
