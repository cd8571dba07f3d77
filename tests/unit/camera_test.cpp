// The projection and window conventions of camera.h, each checked both ways.
#include "src/core/camera/camera.h"

#include <gtest/gtest.h>

#include "src/core/math/vecmath.h"

namespace shadelab {
namespace {

Camera perspective(double yfovDeg, double znear, double zfar) {
  Camera c;
  c.projection = Camera::Projection::Perspective;
  c.yfovRadians = yfovDeg * M_PI / 180.0;
  c.znear = znear;
  c.zfar = zfar;
  return c;
}

TEST(Camera, PerspectiveMatchesGluPerspective) {
  const Camera c = perspective(60.0, 0.5, 20.0);
  const Viewport vp{400, 200};
  const glm::dmat4 m = c.clipFromEye(vp);
  const double f = 1.0 / std::tan(M_PI / 6.0);
  EXPECT_DOUBLE_EQ(m[0][0], f / 2.0);
  EXPECT_DOUBLE_EQ(m[1][1], f);
  EXPECT_DOUBLE_EQ(m[2][2], (20.0 + 0.5) / (0.5 - 20.0));
  EXPECT_DOUBLE_EQ(m[3][2], 2.0 * 20.0 * 0.5 / (0.5 - 20.0));
  EXPECT_DOUBLE_EQ(m[2][3], -1.0);
  EXPECT_DOUBLE_EQ(m[3][3], 0.0);
}

TEST(Camera, NearAndFarPlanesMapToDepthRangeEnds) {
  const Viewport vp{64, 64};
  for (double zfar : {20.0, std::numeric_limits<double>::infinity()}) {
    const Camera c = perspective(45.0, 0.5, zfar);
    EXPECT_NEAR(windowFromEye(c, vp, {0, 0, -0.5}).z, 0.0, 1e-15);
    if (std::isfinite(zfar))
      EXPECT_NEAR(windowFromEye(c, vp, {0, 0, -20.0}).z, 1.0, 1e-15);
    else
      EXPECT_NEAR(windowFromEye(c, vp, {0, 0, -1e12}).z, 1.0, 1e-12);
  }
}

TEST(Camera, OrthographicMatchesGlOrtho) {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.xmag = 2.0;
  c.ymag = 1.0;
  c.znear = 1.0;
  c.zfar = 11.0;
  const Viewport vp{200, 100};
  const glm::dvec3 w = windowFromEye(c, vp, {2.0, -1.0, -6.0});
  EXPECT_DOUBLE_EQ(w.x, 200.0);
  EXPECT_DOUBLE_EQ(w.y, 0.0);
  EXPECT_DOUBLE_EQ(w.z, 0.5);
}

// One function builds the ray for a window sample; a point projected to window coordinates and
// the ray through that window point must agree.
TEST(Camera, RayThroughProjectedPointHitsThePoint) {
  const Viewport vp{320, 240};
  Camera persp = perspective(50.0, 0.1, 100.0);
  Camera ortho;
  ortho.projection = Camera::Projection::Orthographic;
  ortho.xmag = 3.0;
  ortho.ymag = 2.0;
  ortho.znear = 0.1;
  ortho.zfar = 100.0;
  for (const Camera& c : {persp, ortho}) {
    for (const glm::dvec3 p :
         {glm::dvec3(0.3, -0.2, -4.0), glm::dvec3(-1.1, 0.7, -9.5), glm::dvec3(0.0, 0.0, -0.5)}) {
      const glm::dvec3 w = windowFromEye(c, vp, p);
      const EyeRay ray = eyeRayThroughWindow(c, vp, w.x, w.y);
      EXPECT_DOUBLE_EQ(ray.direction.z, -1.0);
      const double t = -p.z;  // the ray parameter is the eye-plane depth
      const glm::dvec3 q = ray.origin + t * ray.direction;
      EXPECT_NEAR(q.x, p.x, 1e-12);
      EXPECT_NEAR(q.y, p.y, 1e-12);
    }
  }
}

TEST(Camera, PixelCentresAndStratifiedGrid) {
  const auto one = samplePattern(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], glm::dvec2(0.5, 0.5));
  const auto nine = samplePattern(9);
  ASSERT_EQ(nine.size(), 9u);
  EXPECT_EQ(nine[0], glm::dvec2(1.0 / 6.0, 1.0 / 6.0));
  EXPECT_EQ(nine[1], glm::dvec2(3.0 / 6.0, 1.0 / 6.0));  // a fastest
  EXPECT_EQ(nine[8], glm::dvec2(5.0 / 6.0, 5.0 / 6.0));
  EXPECT_TRUE(isValidSampleCount(16));
  EXPECT_FALSE(isValidSampleCount(8));
  EXPECT_FALSE(isValidSampleCount(0));
  EXPECT_EQ(fileRowFromGlRow(0, 10), 9);  // GL's bottom row is the file's last
}

TEST(Camera, AspectRatioOfCameraWinsOverImage) {
  Camera c = perspective(45.0, 1.0, 10.0);
  c.aspectRatio = 2.0;
  EXPECT_DOUBLE_EQ(c.effectiveAspect({100, 100}), 2.0);
  c.aspectRatio = 0.0;
  EXPECT_DOUBLE_EQ(c.effectiveAspect({100, 50}), 2.0);
}

TEST(Camera, DepthRangeIsInclusive) {
  const Camera c = perspective(45.0, 1.0, 10.0);
  EXPECT_TRUE(insideDepthRange(c, {0, 0, -1.0}));
  EXPECT_TRUE(insideDepthRange(c, {0, 0, -10.0}));
  EXPECT_FALSE(insideDepthRange(c, {0, 0, -0.999}));
  EXPECT_FALSE(insideDepthRange(c, {0, 0, -10.001}));
}

}  // namespace
}  // namespace shadelab
