// Extremes: far-away small objects, huge and zero shininess, a light on the surface, grazing
// rays, extreme near and far planes, and how much worse --precision float is.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// A sphere of radius 0.05 whose model-space centre is 3000 units from the origin, placed in
// eye space at `centerEye`, lit by a point light and a directional light near it.
Scene farSphereScene(const glm::dvec3& centerEye, double yfovRadians, double znear) {
  Scene s;
  s.camera.yfovRadians = yfovRadians;
  s.camera.znear = znear;
  s.materials.push_back(makeMaterial({0.2, 0.1, 0.05}, {0.7, 0.5, 0.3}, {0.6, 0.6, 0.6}, 40.0));
  const glm::dvec3 centerModel(3000.0, 0.0, 0.0);
  const glm::dmat4 eyeFromModel = glm::translate(glm::dmat4(1.0), centerEye - centerModel);
  s.meshes.push_back(sphereMesh({.center = centerModel,
                                 .radius = 0.05,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = eyeFromModel,
                                 .exactSurface = true},
                                0));
  Light p;
  p.positionEye = glm::dvec4(centerEye + glm::dvec3(0.08, 0.1, 0.12), 1.0);
  p.attenuation = {0.3, 2.0, 10.0};
  s.lights.push_back(p);
  Light d;
  d.type = LightType::Directional;
  d.positionEye = glm::dvec4(-1, 1, 1, 0);
  d.diffuse = glm::dvec4(0.3, 0.3, 0.3, 1);
  s.lights.push_back(d);
  s.state.localViewer = true;
  return s;
}

TEST(Extremes, SmallSphereFarFromTheOriginCameraNear) {
  // World far away, eye space near: the model-to-eye transform carries the 3000.
  const Scene s = farSphereScene({0.004, 0.01, -0.3}, 45.0 * kPi / 180.0, 0.01);
  int compared, hits;
  const double worst = compareSphereImage(s, {0.004, 0.01, -0.3}, 0.05, 48, 48, &compared, &hits, 1e-5);
  std::printf("near camera: worst %.3g over %d sphere pixels\n", worst, hits);
  EXPECT_GT(hits, 250);
}

TEST(Extremes, SmallSphereFarFromTheOriginCameraFar) {
  // Eye space far too: the sphere is 3000 units down the view axis, seen with a narrow lens.
  const glm::dvec3 c(0.002, -0.001, -3000.0);
  const Scene s = farSphereScene(c, 2.0 * std::atan(0.07 / 3000.0), 1.0);
  int compared, hits;
  const double worst = compareSphereImage(s, c, 0.05, 48, 48, &compared, &hits, 1e-5);
  std::printf("far camera: worst %.3g over %d sphere pixels\n", worst, hits);
  EXPECT_GT(hits, 500);
}

TEST(Extremes, SmallQuadFarFromTheOriginIsSolvedInDouble) {
  // Triangles 3000 units away whose float vertices are 2e-4 off: the hit is re-solved on the
  // double triangle, so a linear colour across it still matches its closed form.
  Scene s;
  s.camera.yfovRadians = 2.0 * std::atan(0.05 / 3000.0);
  s.camera.znear = 1.0;
  s.state.lighting = false;
  s.materials.push_back(makeMaterial({0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0));
  const glm::dvec3 corner(-0.1, -0.1, -3000.01), u(0.2, 0, 0.004), v(0, 0.2, 0.003);
  auto colorAt = [&](const glm::dvec3& p) {
    return glm::dvec4(0.5 + 2.0 * (p.x + 0.1), 0.25 + 1.5 * (p.y + 0.1), 0.5 + 40.0 * (p.z + 3000.01), 1.0);
  };
  s.meshes.push_back(quadMesh(
      {.corner = corner,
       .u = u,
       .v = v,
       .colors = {colorAt(corner), colorAt(corner + u), colorAt(corner + u + v), colorAt(corner + v)}},
      0));
  TraceOptions o;
  o.viewport = {32, 32};
  o.progress = false;
  std::vector<glm::dvec3> color;
  o.colorDouble = &color;
  render(s, o);
  const glm::dvec3 n = glm::normalize(glm::cross(u, v));
  double worst = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const TestRay ray = testRay(s.camera, 32, 32, x + 0.5, 31 - y + 0.5);
      const double t = glm::dot(corner - ray.origin, n) / glm::dot(ray.direction, n);
      const glm::dvec3 expected = testClamp(glm::dvec3(colorAt(ray.origin + t * ray.direction)));
      worst = std::max(worst, glm::length(color[std::size_t(y) * 32 + x] - expected));
    }
  std::printf("far quad: worst %.3g\n", worst);
  EXPECT_LE(worst, 1e-5);
}

TEST(Extremes, ShininessZeroHugeAndLarge) {
  for (double shininess : {0.0, 128.0, 1e6}) {
    Scene s;
    s.camera.yfovRadians = 45.0 * kPi / 180.0;
    s.materials.push_back(makeMaterial({0.1, 0.1, 0.1}, {0.4, 0.3, 0.2}, {0.9, 0.9, 0.9}, shininess));
    s.meshes.push_back(sphereMesh({.radius = 1.0,
                                   .stacks = 8,
                                   .slices = 16,
                                   .style = SphereStyle::OpenPoles,
                                   .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -3.5)),
                                   .exactSurface = true},
                                  0));
    Light l;
    l.positionEye = glm::dvec4(0.3, 0.4, 1.0, 0.0);
    s.lights.push_back(l);
    int compared, hits;
    const double worst = compareSphereImage(s, {0, 0, -3.5}, 1.0, 64, 64, &compared, &hits, 1e-6);
    std::printf("shininess %g: worst %.3g\n", shininess, worst);
    EXPECT_GT(hits, 1000);
  }
}

TEST(Extremes, LightOnTheSurfaceAndGrazingRays) {
  // A point light exactly on the sphere, at the point the eye sees head-on; pixels near the
  // silhouette (grazing rays down to 1e-7 of tangency) are all compared.
  Scene s;
  s.camera.yfovRadians = 40.0 * kPi / 180.0;
  s.materials.push_back(makeMaterial({0.1, 0.1, 0.1}, {0.6, 0.6, 0.6}, {0.3, 0.3, 0.3}, 5.0));
  const glm::dvec3 c(0.0, 0.0, -4.0);
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                 .exactSurface = true},
                                0));
  Light l;
  l.positionEye = glm::dvec4(c + glm::dvec3(0.3, 0.2, std::sqrt(1.0 - 0.13)), 1.0);
  l.attenuation = {1.0, 0.5, 0.25};
  s.lights.push_back(l);
  Light side;
  side.positionEye = glm::dvec4(1, 0, 0, 0);  // lights the silhouette region at grazing view
  s.lights.push_back(side);
  int compared, hits;
  const double worst = compareSphereImage(s, c, 1.0, 96, 96, &compared, &hits, 1e-6);
  std::printf("light on surface + grazing: worst %.3g over %d sphere pixels\n", worst, hits);
  EXPECT_GT(hits, 1500);
}

TEST(Extremes, TinyNearPlaneAndHugeFarPlane) {
  Scene s;
  s.camera.yfovRadians = 30.0 * kPi / 180.0;
  s.camera.znear = 1e-4;
  s.camera.zfar = 1e6;
  s.materials.push_back(makeMaterial({0.1, 0.1, 0.1}, {0.6, 0.5, 0.4}, {0.3, 0.3, 0.3}, 5.0));
  const glm::dvec3 c(1e3, -2e3, -5e5);
  s.meshes.push_back(sphereMesh({.radius = 1.2e5,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                 .exactSurface = true},
                                0));
  Light l;
  l.positionEye = glm::dvec4(1, 2, 3, 0);
  s.lights.push_back(l);
  int compared, hits;
  const double worst = compareSphereImage(s, c, 1.2e5, 48, 48, &compared, &hits, 1e-6);
  std::printf("znear 1e-4, zfar 1e6: worst %.3g over %d sphere pixels\n", worst, hits);
  EXPECT_GT(hits, 300);
}

TEST(Extremes, NearAndFarPlanesClipExactly) {
  // A single-sided sphere cut by the near plane: where its front root is nearer than znear the
  // ray would see the inside (back faces, culled): background. Likewise beyond zfar.
  for (bool nearCase : {true, false}) {
    Scene s;
    s.camera.yfovRadians = 60.0 * kPi / 180.0;
    s.camera.znear = nearCase ? 1.5 : 0.1;
    s.camera.zfar = nearCase ? std::numeric_limits<double>::infinity() : 2.3;
    s.state.lighting = false;
    s.state.background = glm::dvec3(0.25);
    s.materials.push_back(makeMaterial({0, 0, 0}, {1, 0.5, 0}, {0, 0, 0}, 0));
    const glm::dvec3 c(0, 0, nearCase ? -2.2 : -3.0);
    s.meshes.push_back(sphereMesh({.radius = 1.0,
                                   .stacks = 8,
                                   .slices = 16,
                                   .style = SphereStyle::OpenPoles,
                                   .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                   .exactSurface = true},
                                  0));
    TraceOptions o;
    o.viewport = {40, 40};
    o.progress = false;
    std::vector<glm::dvec3> color;
    o.colorDouble = &color;
    render(s, o);
    int clipped = 0, visible = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const TestRay ray = testRay(s.camera, 40, 40, x + 0.5, 39 - y + 0.5);
        double tangency;
        const auto t = testRaySphere(ray, c, 1.0, &tangency);
        if (std::abs(tangency) < 1e-7) continue;
        bool seen = t.has_value() && *t >= s.camera.znear && *t <= s.camera.zfar;
        if (t.has_value() && (std::abs(*t - s.camera.znear) < 1e-9 || std::abs(*t - s.camera.zfar) < 1e-9))
          continue;
        if (t.has_value() && !seen) ++clipped;
        if (seen) ++visible;
        const glm::dvec3 expected = seen ? glm::dvec3(1, 0.5, 0) : glm::dvec3(0.25);
        ASSERT_EQ(color[std::size_t(y) * 40 + x], expected) << x << "," << y << " near " << nearCase;
      }
    EXPECT_GT(clipped, 20);
    EXPECT_GT(visible, 20);
  }
}

TEST(Extremes, TrianglesClipAtTheNearAndFarPlanesInDouble) {
  // A tilted plane crossing both planes, with a second plane behind it: where the first is
  // nearer than znear or beyond zfar, the ray goes on to the second (or to nothing).
  Scene s;
  s.camera.yfovRadians = 90.0 * kPi / 180.0;
  s.camera.znear = 2.0;
  s.camera.zfar = 6.0;
  s.state.lighting = false;
  s.state.background = glm::dvec3(0.25);
  s.materials.push_back(makeMaterial({0, 0, 0}, {1, 0.5, 0}, {0, 0, 0}, 0));
  s.materials.push_back(makeMaterial({0, 0, 0}, {0, 0.5, 1}, {0, 0, 0}, 0));
  const glm::dvec3 corner(-3, -8, 1), u(6, 0, -12), v(0, 16, 0);  // z = -5 - 2x
  s.meshes.push_back(quadMesh({.corner = corner, .u = u, .v = v}, 0));
  const glm::dvec3 corner2(-8, -8, -5), u2(16, 0, 0), v2(0, 16, 0);  // z = -5
  s.meshes.push_back(quadMesh({.corner = corner2, .u = u2, .v = v2}, 1));
  TraceOptions o;
  o.viewport = {40, 40};
  o.progress = false;
  std::vector<glm::dvec3> color;
  o.colorDouble = &color;
  render(s, o);
  const glm::dvec3 n = glm::normalize(glm::cross(u, v));
  int nearClipped = 0, farClipped = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const TestRay ray = testRay(s.camera, 40, 40, x + 0.5, 39 - y + 0.5);
      const double t1 = glm::dot(corner - ray.origin, n) / glm::dot(ray.direction, n);
      const double t2 = 5.0;  // the back plane at z = -5, t = eye-plane depth
      if (std::abs(t1 - s.camera.znear) < 1e-9 || std::abs(t1 - s.camera.zfar) < 1e-9 ||
          std::abs(t1 - t2) < 1e-9)
        continue;
      glm::dvec3 expected(0.25);
      if (t1 >= s.camera.znear && t1 <= s.camera.zfar && t1 < t2)
        expected = glm::dvec3(1, 0.5, 0);
      else
        expected = glm::dvec3(0, 0.5, 1);
      if (t1 < s.camera.znear) ++nearClipped;
      if (t1 > s.camera.zfar) ++farClipped;
      ASSERT_EQ(color[std::size_t(y) * 40 + x], expected) << x << "," << y << " t1 " << t1;
    }
  EXPECT_GT(nearClipped, 50);
  EXPECT_GT(farClipped, 50);
}

TEST(Extremes, FloatPrecisionIsWorseByABoundedAmount) {
  // Measured on this scene: the float lighting evaluation differs from the closed form by at
  // most 4.6e-6 (float rounding of positions, normals and pow, against ~1e-14 in double); the
  // bound 2e-5 leaves about 4x headroom.
  Scene s;
  s.camera.yfovRadians = 45.0 * kPi / 180.0;
  s.state.localViewer = true;
  s.materials.push_back(makeMaterial({0.2, 0.1, 0.05}, {0.7, 0.5, 0.3}, {0.6, 0.6, 0.6}, 60.0));
  const glm::dvec3 c(0.2, 0.1, -4.0);
  s.meshes.push_back(sphereMesh({.radius = 1.1,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                 .exactSurface = true},
                                0));
  Light l;
  l.positionEye = glm::dvec4(2, 2, -1, 1);
  l.attenuation = {0.5, 0.2, 0.05};
  s.lights.push_back(l);
  int compared, hits;
  const double worstDouble = compareSphereImage(s, c, 1.1, 64, 64, &compared, &hits, 1e-6);
  const double worstFloat = compareSphereImage(s, c, 1.1, 64, 64, &compared, &hits, 2e-5, Precision::Float);
  std::printf("double: worst %.3g; float: worst %.3g\n", worstDouble, worstFloat);
  EXPECT_GT(worstFloat, worstDouble);  // float really is evaluated in float
}

}  // namespace
}  // namespace shadelab::tracer
