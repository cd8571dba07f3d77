// Closed-form images: an exact sphere and a plane, every pixel compared with the GL formula
// derived in the test (test_scenes.h), in double (TraceOptions::colorDouble). Pixels whose
// sample lies within 1e-7 of a discontinuity (silhouette, spot cone, the n.L = 0 horizon that
// gates the specular term) are skipped by this analysis, not hidden by a loose tolerance.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

constexpr double kTolerance = 1e-6;  // the tracer's promised accuracy; see the printed maximum
constexpr double kMargin = 1e-7;     // distance to a discontinuity below which a pixel is skipped

Scene baseSphereScene(Camera::Projection projection) {
  Scene s;
  s.camera.projection = projection;
  s.camera.yfovRadians = 45.0 * kPi / 180.0;
  s.camera.znear = 0.1;
  s.camera.xmag = s.camera.ymag = 1.6;
  s.state.background = glm::dvec3(0.1, 0.2, 0.3);
  s.materials.push_back(makeMaterial({0.2, 0.1, 0.05}, {0.7, 0.5, 0.3}, {0.6, 0.6, 0.6}, 20.0));
  // Rotated and scaled in its node: the normal matrix is exercised.
  const glm::dmat4 eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -0.05, -4.0)) *
                                  glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3))) *
                                  glm::scale(glm::dmat4(1.0), glm::dvec3(1.2));
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 12,
                                 .slices = 24,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = eyeFromModel,
                                 .exactSurface = true},
                                0));
  return s;
}

Light directional(const glm::dvec3& toLight) {
  Light l;
  l.type = LightType::Directional;
  l.positionEye = glm::dvec4(toLight, 0.0);
  l.ambient = glm::dvec4(0.1, 0.1, 0.1, 1.0);
  return l;
}

Light point(const glm::dvec3& p, const glm::dvec3& attenuation = {1, 0, 0}) {
  Light l;
  l.type = LightType::Point;
  l.positionEye = glm::dvec4(p, 1.0);
  l.attenuation = attenuation;
  l.diffuse = glm::dvec4(0.9, 0.8, 0.7, 1.0);
  l.specular = glm::dvec4(0.5, 0.7, 0.9, 1.0);
  l.ambient = glm::dvec4(0.05, 0.1, 0.02, 1.0);
  return l;
}

struct SphereCase {
  std::string name;
  std::function<void(Scene&)> configure;
};

std::vector<SphereCase> sphereCases() {
  std::vector<SphereCase> cases;
  cases.push_back({"directional_blinn", [](Scene& s) { s.lights.push_back(directional({1, 1, 2})); }});
  cases.push_back({"point_attenuation_phong", [](Scene& s) {
                     s.lights.push_back(point({2, 2, -1}, {0.5, 0.2, 0.05}));
                     s.state.specular = SpecularModel::Phong;
                   }});
  cases.push_back({"spot_cutoff_exponent", [](Scene& s) {
                     Light l = point({0.5, 3, -2}, {1, 0.1, 0});
                     l.type = LightType::Spot;
                     l.spotDirectionEye =
                         glm::normalize(glm::dvec3(0.1, -0.05, -4.0) - glm::dvec3(0.5, 3, -2));
                     l.spotCutoffDegrees = 25.0;
                     l.spotExponent = 8.0;
                     s.lights.push_back(l);
                   }});
  cases.push_back({"spot_exponent_zero_wide", [](Scene& s) {
                     Light l = point({-2, 1, 0});
                     l.type = LightType::Spot;
                     l.spotDirectionEye = glm::normalize(glm::dvec3(0.1, -0.05, -4.0) - glm::dvec3(-2, 1, 0));
                     l.spotCutoffDegrees = 14.0;
                     s.lights.push_back(l);
                   }});
  cases.push_back({"local_viewer_blinn", [](Scene& s) {
                     s.state.localViewer = true;
                     s.lights.push_back(point({-1, 2, 0}));
                   }});
  cases.push_back({"local_viewer_phong", [](Scene& s) {
                     s.state.localViewer = true;
                     s.state.specular = SpecularModel::Phong;
                     s.lights.push_back(point({1, -2, -1}, {0.2, 0.1, 0.1}));
                   }});
  cases.push_back({"emission_two_lights_shininess0", [](Scene& s) {
                     s.materials[0].front.emission = glm::dvec4(0.2, 0.05, 0.0, 1.0);
                     s.materials[0].front.shininess = 0.0;
                     s.lights.push_back(directional({-1, 0.5, 1}));
                     s.lights.push_back(point({2, 0, -2}));
                   }});
  cases.push_back({"lighting_off", [](Scene& s) {
                     s.state.lighting = false;
                     s.lights.push_back(directional({1, 1, 1}));
                   }});
  const std::pair<const char*, FogMode> modes[] = {{"linear", FogMode::Linear},
                                                   {"exp", FogMode::Exp},
                                                   {"exp2", FogMode::Exp2},
                                                   {"depthcue", FogMode::DepthCue}};
  for (const auto& [modeName, mode] : modes)
    for (FogDistance dist : {FogDistance::EyePlane, FogDistance::Radial})
      cases.push_back(
          {std::string("fog_") + modeName + (dist == FogDistance::Radial ? "_radial" : "_eyeplane"),
           [mode = mode, dist](Scene& s) {  // clang 14 cannot capture a structured binding
             s.lights.push_back(point({2, 2, -1}, {0.5, 0.2, 0.05}));
             Fog& f = s.state.fog;
             f.mode = mode;
             f.distance = dist;
             f.color = glm::dvec3(0.5, 0.6, 0.7);
             f.start = 2.5;
             f.end = 6.0;
             f.density = 0.25;
             f.nearDistance = 3.0;
             f.farDistance = 4.5;
             f.nearScale = 0.9;
             f.farScale = 0.1;
           }});
  return cases;
}

class SphereClosedForm : public ::testing::TestWithParam<std::tuple<int, Camera::Projection>> {};

TEST_P(SphereClosedForm, EveryPixelMatchesTheFormula) {
  const SphereCase c = sphereCases()[std::size_t(std::get<0>(GetParam()))];
  Scene s = baseSphereScene(std::get<1>(GetParam()));
  c.configure(s);
  int compared = 0, hits = 0;
  const double worst = compareSphereImage(s, {0.1, -0.05, -4.0}, 1.2, 40, 32, &compared, &hits, kTolerance);
  std::printf("[ %s ] worst |diff| %.3g over %d pixels (%d on the sphere)\n", c.name.c_str(), worst, compared,
              hits);
  EXPECT_GT(hits, 300);
  EXPECT_GT(compared, 40 * 32 - 200);
}

INSTANTIATE_TEST_SUITE_P(Cases, SphereClosedForm,
                         ::testing::Combine(::testing::Range(0, int(sphereCases().size())),
                                            ::testing::Values(Camera::Projection::Perspective,
                                                              Camera::Projection::Orthographic)),
                         [](const auto& info) {
                           return sphereCases()[std::size_t(std::get<0>(info.param))].name +
                                  (std::get<1>(info.param) == Camera::Projection::Perspective ? "_persp"
                                                                                              : "_ortho");
                         });

// A plane of two triangles with affine vertex colours driving ambient and diffuse (colour
// material): barycentric interpolation of an affine function is exact, so the closed form is
// the affine colour at the hit point.
TEST(PlaneClosedForm, ColourMaterialSpotLocalViewer) {
  for (Camera::Projection projection : {Camera::Projection::Perspective, Camera::Projection::Orthographic}) {
    Scene s;
    s.camera.projection = projection;
    s.camera.xmag = s.camera.ymag = 2.5;
    s.state.localViewer = true;
    s.state.colorMaterial.enabled = true;
    s.state.colorMaterial.mode = ColorMaterialMode::AmbientAndDiffuse;
    s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}, {0.5, 0.4, 0.3}, 12.0));
    auto colorAt = [](const glm::dvec3& p) {
      return glm::dvec4(0.2 + 0.1 * (p.x + 3.0), 0.7 - 0.05 * (p.y + 3.0), 0.3 + 0.02 * (p.x + p.y + 6.0),
                        1.0);
    };
    const glm::dvec3 corner(-3, -3, -5), u(6, 0, 0.5), v(0, 6, -0.5);
    s.meshes.push_back(quadMesh(
        {.corner = corner,
         .u = u,
         .v = v,
         .colors = {colorAt(corner), colorAt(corner + u), colorAt(corner + u + v), colorAt(corner + v)}},
        0));
    Light l = point({0.3, 0.8, -2.0}, {0.8, 0.1, 0.02});
    l.type = LightType::Spot;
    l.spotDirectionEye = glm::normalize(glm::dvec3(0.2, -0.3, -1.0));
    l.spotCutoffDegrees = 40.0;
    l.spotExponent = 3.0;
    s.lights.push_back(l);
    const int W = 36, H = 30;
    TraceOptions o;
    o.viewport = {W, H};
    o.progress = false;
    std::vector<glm::dvec3> color;
    o.colorDouble = &color;
    render(s, o);
    const glm::dvec3 n = glm::normalize(glm::cross(u, v));
    int compared = 0;
    double worst = 0.0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const TestRay ray = testRay(s.camera, W, H, x + 0.5, H - 1 - y + 0.5);
        const double t = glm::dot(corner - ray.origin, n) / glm::dot(ray.direction, n);
        const glm::dvec3 p = ray.origin + t * ray.direction;
        MaterialFace m = s.materials[0].front;
        m.ambient = m.diffuse = colorAt(p);
        Discontinuity d;
        const glm::dvec3 expected = testClamp(testLightingUnclamped(s, m, p, n, &d));
        if (d.spotEdge < kMargin || d.horizon < kMargin) continue;
        const double diff = glm::length(color[std::size_t(y) * W + x] - expected);
        worst = std::max(worst, diff);
        ASSERT_LE(diff, kTolerance) << "pixel " << x << "," << y;
        ++compared;
      }
    std::printf("[ plane ] worst |diff| %.3g over %d pixels\n", worst, compared);
    EXPECT_GT(compared, W * H / 2);
  }
}

}  // namespace
}  // namespace shadelab::tracer
