// Clipping in homogeneous coordinates: geometry crossing the near plane, through w = 0 and
// behind the eye, checked against exact ray intersections computed independently here.
#include <cmath>

#include <gtest/gtest.h>

#include "raster/rasterizer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// A floor y = -1 over x in [-10, 10], z in [-20, +4] (it runs behind the eye), as a grid of
// quads so that many shared edges cross the near plane and w = 0.
Mesh floorGrid(int nx, int nz) {
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> idx;
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) p.push_back({-10.0 + 20.0 * i / nx, -1.0, 4.0 - 24.0 * j / nz});
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      // Viewed from above (+y), CCW order (a, b, c) goes +x then -z: the facing the camera sees.
      idx.insert(idx.end(), {a, b, c, a, c, d});
    }
  return makeMesh(p, idx);
}

TEST(Clipping, FloorThroughTheNearPlaneAndBehindTheEye) {
  Scene s = emptyScene();
  s.meshes.push_back(floorGrid(7, 13));
  s.materials.push_back(Material{});
  s.materials[0].doubleSided = true;
  s.meshes[0].material = 0;
  for (Evaluation ev : {Evaluation::Direct, Evaluation::Incremental}) {
    RasterOptions o = options(80, 60, Shading::Phong);
    o.evaluation = ev;
    o.aovs.depth = true;
    std::vector<int> hits;
    o.sampleHitCounts = &hits;
    const RenderOutput out = render(s, o);
    int checked = 0;
    for (int j = 0; j < 60; ++j)
      for (int i = 0; i < 80; ++i) {
        const EyeRay ray = eyeRayThroughWindow(s.camera, o.viewport, i + 0.5, j + 0.5);
        // The plane y = -1: t = -1 / dir.y; inside the floor's x and z extents.
        const double t = ray.direction.y < 0 ? -1.0 / ray.direction.y : -1.0;
        const glm::dvec3 p = ray.origin + t * ray.direction;
        const bool inside = t > 0 && std::abs(p.x) < 9.99 && p.z > -19.99;
        const bool outside = t < 0 || std::abs(p.x) > 10.01 || p.z < -20.01;
        const int n = hits[std::size_t(j) * 80 + std::size_t(i)];
        if (inside) {
          EXPECT_EQ(n, 1) << i << ", " << j;
          const double z = aov(out, "Z", i, j);
          EXPECT_NEAR(z, glm::length(p), 2e-4 * glm::length(p)) << i << ", " << j;
          ++checked;
        } else if (outside) {
          EXPECT_EQ(n, 0) << i << ", " << j;
        }
      }
    EXPECT_GT(checked, 1000);
  }
}

TEST(Clipping, TriangleEntirelyBehindTheEyeDrawsNothing) {
  Scene s = emptyScene();
  s.meshes.push_back(makeMesh({{-1, -1, 2}, {1, -1, 2}, {0, 1, 3}}, {0, 1, 2}));
  s.meshes.push_back(makeMesh({{-1, -1, 2}, {0, 1, 3}, {1, -1, 2}}, {0, 1, 2}));  // both windings
  std::vector<int> hits;
  RasterOptions o = options(32, 32);
  o.sampleHitCounts = &hits;
  render(s, o);
  for (int n : hits) EXPECT_EQ(n, 0);
}

// A triangle with one vertex on the eye plane (w = 0) and one behind the eye: what remains in
// front of the near plane is drawn exactly where the rays hit it, with the right depth.
TEST(Clipping, TriangleThroughWZero) {
  for (double zBack : {0.0, 1.5}) {
    Scene s = emptyScene();
    const glm::dvec3 a{-2, -1, -4}, b{2, -1.5, -5}, c{0.3, -0.5, zBack};
    s.meshes.push_back(makeMesh({a, b, c}, {0, 1, 2}));
    s.materials.push_back(Material{});
    s.materials[0].doubleSided = true;
    s.meshes[0].material = 0;
    RasterOptions o = options(64, 48, Shading::Phong);
    o.aovs.depth = true;
    o.evaluation = Evaluation::Direct;
    std::vector<int> hits;
    o.sampleHitCounts = &hits;
    const RenderOutput out = render(s, o);
    int covered = 0;
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 64; ++i) {
        const EyeRay ray = eyeRayThroughWindow(s.camera, o.viewport, i + 0.5, j + 0.5);
        const RayHit h = intersect(ray, a, b, c);
        const int n = hits[std::size_t(j) * 64 + std::size_t(i)];
        const bool inFront = h.t > 0 && -h.pEye.z > s.camera.znear + 1e-3;
        if (inFront && h.minBarycentric > 1e-3) {
          EXPECT_EQ(n, 1) << i << ", " << j;
          EXPECT_NEAR(aov(out, "Z", i, j), glm::length(h.pEye), 2e-4 * glm::length(h.pEye));
          ++covered;
        } else if (h.minBarycentric < -1e-3 || (h.t > 0 && -h.pEye.z < s.camera.znear - 1e-3)) {
          EXPECT_EQ(n, 0) << i << ", " << j;
        }
      }
    EXPECT_GT(covered, 200);
  }
}

TEST(Clipping, FarPlaneAndInfiniteFar) {
  Scene s = emptyScene();
  s.meshes.push_back(
      quadMesh({.corner = {-5e5, -5e5, -5e5}, .u = {1e6, 0, 0}, .v = {0, 1e6, 0}, .vertexNormals = false}));
  std::vector<int> hits;
  RasterOptions o = options(16, 16);
  o.sampleHitCounts = &hits;
  render(s, o);  // no far plane: drawn
  for (int n : hits) EXPECT_EQ(n, 1);
  s.camera.zfar = 1e5;
  render(s, o);  // beyond the far plane: clipped
  for (int n : hits) EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace shadelab::raster
