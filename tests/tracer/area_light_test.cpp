// Area lights: the adaptive integral against closed forms.
#include <gtest/gtest.h>

#include <cstdio>

#include "src/core/shading/shading_context.h"
#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/area_light.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// (1/A) ∫∫ cos θs cos θl / d² dA for a point at distance h below the centre of an a x b
// rectangle facing it, the surface facing the rectangle: with d² = x² + y² + h² the integrand
// is h² / d⁴. Substituting x = h U, y = h V, the integral over one quarter of the rectangle is
// Q = ∫0^X ∫0^Y dU dV / (1 + U² + V²)² with X = a / 2h, Y = b / 2h (dimensionless), which
// integrates (first in V, then in U) to
//   Q = (1/2) [ X / √(1+X²) atan(Y / √(1+X²)) + Y / √(1+Y²) atan(X / √(1+Y²)) ],
// and the rectangle is four quarters: the area average is 4 Q / (a b).
double rectangleFormFactorAverage(double a, double b, double h) {
  const double X = a / (2.0 * h), Y = b / (2.0 * h);
  const double sx = std::sqrt(1.0 + X * X), sy = std::sqrt(1.0 + Y * Y);
  const double Q = 0.5 * (X / sx * std::atan(Y / sx) + Y / sy * std::atan(X / sy));
  return 4.0 * Q / (a * b);
}

// A diffuse plane at z = -5 facing the eye and a rectangle light h above its centre facing it:
// the GL term with attenuation (0, 0, 1), spot exponent 1, cutoff 90 is cos θs cos θl / d².
Scene formFactorScene(double a, double b, double h) {
  Scene s;
  s.camera.yfovRadians = 10.0 * kPi / 180.0;
  s.state.lightModelAmbient = glm::dvec4(0.0);
  s.materials.push_back(makeMaterial({0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0));
  s.meshes.push_back(quadMesh({.corner = {-10, -10, -5}, .u = {20, 0, 0}, .v = {0, 20, 0}}, 0));
  AreaLight area;
  area.name = "panel";
  area.centerEye = {0.0, 0.0, -5.0 + h};
  area.uEye = {a, 0.0, 0.0};
  area.vEye = {0.0, b, 0.0};
  area.normalEye = {0.0, 0.0, -1.0};
  area.pointLight.ambient = glm::dvec4(0, 0, 0, 1);
  area.pointLight.diffuse = glm::dvec4(1, 1, 1, 1);
  area.pointLight.specular = glm::dvec4(0, 0, 0, 1);
  area.pointLight.attenuation = {0, 0, 1};
  area.pointLight.spotExponent = 1.0;
  area.pointLight.spotCutoffDegrees = 90.0;
  s.areaLights.push_back(area);
  return s;
}

TEST(AreaLight, RectangleFormFactorUnderItsCentre) {
  const double a = 1.0, b = 0.6, h = 1.0;
  const double expected = rectangleFormFactorAverage(a, b, h);
  ASSERT_LT(expected, 1.0);  // not clamped
  const Scene s = formFactorScene(a, b, h);
  for (double tolerance : {1e-2, 1e-4, 1e-6}) {
    TraceOptions o;
    o.viewport = {9, 9};  // odd: pixel 4's centre ray is the axis, hitting (0, 0, -5)
    o.progress = false;
    o.areaTolerance = tolerance;
    std::vector<glm::dvec3> color;
    o.colorDouble = &color;
    render(s, o);
    const double got = color[4 * 9 + 4].x;
    std::printf("tolerance %g: |error| %.3g\n", tolerance, std::abs(got - expected));
    EXPECT_LE(std::abs(got - expected), tolerance);
  }
}

TEST(AreaLight, SmallFarLightTendsToAPointLight) {
  // A 1e-3 square light 5 units away is a point light up to O((size / distance)^2).
  Scene area;
  area.camera.yfovRadians = 45.0 * kPi / 180.0;
  area.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.7, 0.6, 0.5}, {0.4, 0.4, 0.4}, 10.0));
  const glm::dvec3 c(0, 0, -4);
  area.meshes.push_back(sphereMesh({.radius = 1.0,
                                    .stacks = 8,
                                    .slices = 16,
                                    .style = SphereStyle::OpenPoles,
                                    .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                    .exactSurface = true},
                                   0));
  const glm::dvec3 lightPos(3.0, 3.0, -1.0);
  Scene point = area;
  AreaLight al;
  al.centerEye = lightPos;
  al.normalEye = glm::normalize(c - lightPos);
  glm::dvec3 e1 = glm::normalize(glm::cross(al.normalEye, glm::dvec3(0, 1, 0)));
  al.uEye = 1e-3 * e1;
  al.vEye = 1e-3 * glm::cross(al.normalEye, e1);
  al.pointLight.attenuation = {1.0, 0.1, 0.02};
  al.pointLight.ambient = glm::dvec4(0.1, 0.1, 0.1, 1);
  area.areaLights.push_back(al);
  Light pl = al.pointLight;
  pl.positionEye = glm::dvec4(lightPos, 1.0);
  point.lights.push_back(pl);
  TraceOptions o;
  o.viewport = {32, 32};
  o.progress = false;
  o.areaTolerance = 1e-7;
  std::vector<glm::dvec3> ca, cp;
  o.colorDouble = &ca;
  render(area, o);
  o.colorDouble = &cp;
  render(point, o);
  double worst = 0.0;
  int compared = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      // Skip the n.L = 0 horizon, where the small light's penumbra of the kink lives.
      const TestRay ray = testRay(point.camera, 32, 32, x + 0.5, 31 - y + 0.5);
      double tangency;
      const auto t = testRaySphere(ray, c, 1.0, &tangency);
      if (std::abs(tangency) < 1e-7) continue;
      if (t) {
        const glm::dvec3 p = ray.origin + *t * ray.direction;
        if (std::abs(glm::dot(glm::normalize(p - c), glm::normalize(lightPos - p))) < 1e-3) continue;
      }
      worst = std::max(worst, glm::length(ca[std::size_t(y) * 32 + x] - cp[std::size_t(y) * 32 + x]));
      ++compared;
    }
  std::printf("small light vs point light: worst %.3g over %d pixels\n", worst, compared);
  EXPECT_LE(worst, 1e-6);
  EXPECT_GT(compared, 900);
}

TEST(AreaLight, CapIsReportedNotHidden) {
  // A spot cone edge crossing the rectangle is a jump: a tolerance of 1e-7 within 2000
  // evaluations cannot be met; the integrator says so.
  AreaLight al;
  al.centerEye = {0, 0, 1};
  al.uEye = {2, 0, 0};
  al.vEye = {0, 2, 0};
  al.normalEye = {0, 0, -1};
  al.pointLight.spotCutoffDegrees = 30.0;
  const AreaLightSetup<double> setup = makeAreaLightSetup<double>(al);
  gl::MaterialParams<double> m;
  gl::LightingParams<double> params;
  std::unique_ptr<AreaScratch, AreaScratchDeleter> scratch(newAreaScratch());
  const glm::dvec3 p(0.3, 0.2, 0.0), n(0, 0, 1), v(0, 0, 1);
  const AreaIntegral r = integrateAreaLight(setup, m, params, p, n, v, 1e-7, 2000, Visibility{}, *scratch);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.errorEstimate, 1e-7);
  EXPECT_LE(r.evaluations, 2000);
}

TEST(AreaLight, FineEmulationApproachesTheIntegral) {
  // The m x n point-light emulation is the midpoint rule of the same average: with specular,
  // spot and attenuation on, a 64 x 64 emulation must approach the integral and a 4 x 4 one be
  // further away (error O(1/m^2) where the integrand is smooth, O(1/m) on pixels whose
  // rectangle is cut by the specular gate n.L = 0: measured 5.3e-3 and 3.5e-4).
  Scene s;
  s.camera.yfovRadians = 45.0 * kPi / 180.0;
  s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.6, 0.5, 0.4}, {0.5, 0.5, 0.5}, 8.0));
  const glm::dvec3 c(0, 0, -4);
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                 .exactSurface = true},
                                0));
  AreaLight al;
  al.centerEye = {0.5, 2.5, -2.5};
  al.normalEye = glm::normalize(c - al.centerEye);
  const glm::dvec3 e1 = glm::normalize(glm::cross(al.normalEye, glm::dvec3(0, 0, 1)));
  al.uEye = 1.2 * e1;
  al.vEye = 0.8 * glm::cross(al.normalEye, e1);
  al.pointLight.attenuation = {0.5, 0.2, 0.1};
  al.pointLight.spotExponent = 2.0;
  al.pointLight.spotCutoffDegrees = 90.0;
  al.pointLight.ambient = glm::dvec4(0.05, 0.05, 0.05, 1);
  s.areaLights.push_back(al);
  TraceOptions o;
  o.viewport = {24, 24};
  o.progress = false;
  o.areaTolerance = 1e-6;
  std::vector<glm::dvec3> integral;
  o.colorDouble = &integral;
  render(s, o);
  double previous = 1e9;
  for (int m : {4, 64}) {
    Scene e = s;
    e.areaLights[0].emulationM = e.areaLights[0].emulationN = m;
    e.lights = e.areaLights[0].emulation();
    e.areaLights.clear();
    std::vector<glm::dvec3> emulated;
    o.colorDouble = &emulated;
    render(e, o);
    double worst = 0.0;
    for (std::size_t i = 0; i < emulated.size(); ++i)
      worst = std::max(worst, glm::length(emulated[i] - integral[i]));
    std::printf("emulation %dx%d: worst |emulated - integral| %.3g\n", m, m, worst);
    EXPECT_LT(worst, previous);
    previous = worst;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(AreaLight, SummaryCountsSamplesThatHitTheCap) {
  // The form-factor scene with a 20-degree spot cone: its edge crosses the rectangle as seen
  // from the centre pixel, a jump that 1e-7 cannot be reached for within the cap.
  Scene s = formFactorScene(1.0, 1.0, 1.0);
  s.areaLights[0].pointLight.spotCutoffDegrees = 20.0;
  s.areaLights[0].pointLight.spotExponent = 0.0;
  TraceOptions o;
  o.viewport = {1, 1};
  o.progress = false;
  o.areaTolerance = kMinAreaTolerance;
  const RenderOutput out = render(s, o);
  EXPECT_NE(out.summary.find("warning: 1 samples stopped at the area-integration cap"), std::string::npos)
      << out.summary;
  o.areaTolerance = 1e-2;  // reachable: no warning
  EXPECT_EQ(render(s, o).summary.find("warning"), std::string::npos);
}

}  // namespace
}  // namespace shadelab::tracer
