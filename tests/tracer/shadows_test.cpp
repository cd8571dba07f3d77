// --shadows: an occluded light keeps only its ambient term. A sphere shadows a plane under a
// directional light; the test decides occlusion by its own ray-sphere solve.
#include <gtest/gtest.h>

#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

TEST(Shadows, SphereShadowOnAPlaneMatchesItsClosedForm) {
  Scene s;
  s.camera.yfovRadians = 60.0 * kPi / 180.0;
  s.materials.push_back(makeMaterial({0.3, 0.3, 0.3}, {0.7, 0.6, 0.5}, {0, 0, 0}, 0));
  const glm::dvec3 c(0.5, 0.0, -4.0);
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), c),
                                 .exactSurface = true},
                                0));
  const glm::dvec3 corner(-6, -6, -6), u(12, 0, 0), v(0, 12, 0);
  s.meshes.push_back(quadMesh({.corner = corner, .u = u, .v = v}, 0));
  Light l;
  l.positionEye = glm::dvec4(1.0, 0.3, 0.8, 0.0);
  l.ambient = glm::dvec4(0.1, 0.1, 0.1, 1);
  s.lights.push_back(l);
  Scene dark = s;  // the same light with its diffuse and specular terms removed
  dark.lights[0].diffuse = dark.lights[0].specular = glm::dvec4(0, 0, 0, 1);

  const int W = 40, H = 40;
  TraceOptions o;
  o.viewport = {W, H};
  o.progress = false;
  o.shadows = true;
  std::vector<glm::dvec3> color;
  o.colorDouble = &color;
  const RenderOutput out = render(s, o);
  const glm::dvec3 toLight = glm::normalize(glm::dvec3(l.positionEye));
  int shadowed = 0, lit = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const TestRay ray = testRay(s.camera, W, H, x + 0.5, H - 1 - y + 0.5);
      double tangency;
      if (testRaySphere(ray, c, 1.0, &tangency) || std::abs(tangency) < 1e-7) continue;  // plane pixels only
      const double t = (corner.z - ray.origin.z) / ray.direction.z;
      const glm::dvec3 p = ray.origin + t * ray.direction;
      double shadowTangency;
      const auto blocker = testRaySphere({p, toLight}, c, 1.0, &shadowTangency);
      if (std::abs(shadowTangency) < 1e-7) continue;
      const bool inShadow = blocker.has_value() && *blocker > 0.0;
      const Scene& ref = inShadow ? dark : s;
      const glm::dvec3 expected = testClamp(testLightingUnclamped(ref, s.materials[0].front, p, {0, 0, 1}));
      EXPECT_LE(glm::length(color[std::size_t(y) * W + x] - expected), 1e-12) << x << "," << y;
      (inShadow ? shadowed : lit)++;
    }
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 300);
  EXPECT_NE(out.summary.find("rays"), std::string::npos);
}

}  // namespace
}  // namespace shadelab::tracer
