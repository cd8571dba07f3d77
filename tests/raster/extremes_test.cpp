// Extremes: huge and sliver triangles, vertices at 1e6 under a far/near ratio of 1e7, and a
// shininess of 1e6 under Phong: no crash, no NaN, sensible pixels. And watertightness of a
// closed mesh through the whole pipeline.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "raster/rasterizer.h"
#include "src/core/shading/shading_context.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

void expectFiniteInRange(const RenderOutput& out) {
  for (float v : out.color.data()) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
  }
}

TEST(Extremes, TriangleAMillionPixelsWide) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0, 0, 1}));
  // At depth 1 a pixel of a 64-pixel-high image is 2 tan(22.5 deg) / 64 = 0.0129 units. 1e6
  // pixels fit the fixed-point range; 1e9 pixels go through the guard-band clip planes.
  for (double pixels : {1e6, 1e9})
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
      for (Evaluation ev : {Evaluation::Incremental, Evaluation::Direct}) {
        const double e = pixels * 0.0129;
        s.meshes = {makeMesh({{-e, -e, -1}, {e, -e, -1}, {0, e, -1}}, {0, 1, 2})};
        RasterOptions o = options(64, 64, sh);
        o.evaluation = ev;
        std::vector<int> hits;
        o.sampleHitCounts = &hits;
        const RenderOutput out = render(s, o);
        expectFiniteInRange(out);
        for (int n : hits) EXPECT_EQ(n, 1);
        EXPECT_NEAR(pixel(out, 32, 32).x, 0.84, 1e-3);  // 0.2 * 0.2 + 0.8
      }
}

TEST(Extremes, SliversAndDegenerates) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0, 0, 1}));
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> idx;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const glm::dvec3 a(u(rng), u(rng), -3), b(u(rng), u(rng), -3);
    const glm::dvec3 mid = 0.5 * (a + b) + glm::dvec3(1e-7 * u(rng), 1e-7 * u(rng), 0);
    const glm::dvec3 pts[3] = {a, mid, b};  // slivers, and exact duplicates below
    for (const glm::dvec3& q : pts) p.push_back(q);
    for (int k = 0; k < 3; ++k) p.push_back(a);
    const std::uint32_t base = std::uint32_t(p.size() - 6);
    idx.insert(idx.end(), {base, base + 1, base + 2, base + 3, base + 4, base + 5});
  }
  Mesh m = makeMesh(p, idx);
  s.materials.push_back(Material{});
  s.materials[0].doubleSided = true;
  m.material = 0;
  s.meshes.push_back(m);
  for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
    RasterOptions o = options(128, 128, sh);
    o.aovs.normal = o.aovs.depth = true;
    const RenderOutput out = render(s, o);
    expectFiniteInRange(out);
    for (float v : out.aovs.data()) ASSERT_FALSE(std::isnan(v));
  }
}

TEST(Extremes, FarAwayUnderAHugeDepthRatio) {
  Scene s = emptyScene();
  s.camera.znear = 0.1;
  s.camera.zfar = 1e6;  // far / near = 1e7
  s.lights.push_back(directionalLight({0, 0, 1}));
  Material red, green;
  red.front.diffuse = {1, 0, 0, 1};
  green.front.diffuse = {0, 1, 0, 1};
  s.materials = {red, green};
  // Two parallel squares far away; the nearer (green) must win in either drawing order. Window
  // depth is 1 - n/d to first order: 2e5 and 9.9e5 differ by 4e-7, some 7 float ulps below 1.
  // (9e5 against 9.9e5 would differ by 1e-8, below float resolution: both round to 1.0f and
  // the first drawn wins, as in any float window-z depth buffer.)
  Mesh back =
      quadMesh({.corner = {-4e5, -4e5, -9.9e5}, .u = {8e5, 0, 0}, .v = {0, 8e5, 0}, .vertexNormals = false});
  back.material = 0;
  Mesh front = quadMesh(
      {.corner = {-0.5e5, -0.5e5, -2.0e5}, .u = {1e5, 0, 0}, .v = {0, 1e5, 0}, .vertexNormals = false});
  front.material = 1;
  for (int order = 0; order < 2; ++order)
    for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
      s.meshes = order == 0 ? std::vector<Mesh>{back, front} : std::vector<Mesh>{front, back};
      RasterOptions o = options(64, 64, sh);
      o.aovs.depth = true;
      const RenderOutput out = render(s, o);
      expectFiniteInRange(out);
      const glm::dvec3 c = pixel(out, 32, 32);
      EXPECT_GT(c.y, 0.8);
      EXPECT_LT(c.x, 0.1);
      EXPECT_NEAR(aov(out, "Z", 32, 32), 2.0e5, 2.0e5 * 1e-4);
      EXPECT_GT(pixel(out, 2, 32).x, 0.8);  // the red square around it
    }
}

TEST(Extremes, ShininessAMillionUnderPhong) {
  Scene s = emptyScene();
  Light l;
  l.positionEye = {0, 0, 0, 1};  // at the eye: the highlight is where the normal faces the eye
  s.lights.push_back(l);
  s.state.localViewer = true;
  Material m;
  m.front.specular = {1, 1, 1, 1};
  m.front.shininess = 1e6;
  m.front.diffuse = {0.2, 0.2, 0.2, 1};
  s.materials.push_back(m);
  Mesh sp = sphereMesh({.center = {0, 0, -5}, .radius = 1.5, .stacks = 24, .slices = 32});
  sp.material = 0;
  s.meshes.push_back(sp);
  RasterOptions o = options(65, 65, Shading::Phong);
  const RenderOutput out = render(s, o);
  expectFiniteInRange(out);
  // The centre faces the light and the eye exactly: (n . h)^1e6 is 1 to within the normal's
  // interpolation, so the centre is far brighter than its diffuse-only neighbourhood.
  const glm::dvec3 centre = pixel(out, 32, 32), off = pixel(out, 40, 32);
  EXPECT_GT(centre.x, 0.9);
  EXPECT_LT(off.x, 0.3);
}

// A closed sphere through the whole pipeline: front faces cover its silhouette exactly once;
// drawn double-sided, back faces cover it exactly once more; nothing is hit outside.
TEST(Watertight, ClosedSphereThroughThePipeline) {
  for (int spp : {1, 4}) {
    Scene s = emptyScene();
    s.meshes.push_back(sphereMesh(
        {.center = {0.1, -0.05, -4}, .radius = 1.3, .stacks = 40, .slices = 80}));  // 6320 triangles
    s.materials.push_back(Material{});
    s.meshes[0].material = 0;
    RasterOptions o = options(120, 100);
    o.spp = spp;
    std::vector<int> single, both;
    o.sampleHitCounts = &single;
    render(s, o);
    s.materials[0].doubleSided = true;
    o.sampleHitCounts = &both;
    render(s, o);
    int inside = 0;
    for (std::size_t i = 0; i < single.size(); ++i) {
      EXPECT_LE(single[i], 1) << i;
      EXPECT_EQ(both[i], 2 * single[i]) << i;
      inside += single[i];
    }
    EXPECT_GT(inside, 2000 * spp);
    // The silhouette is a disc: no holes inside it.
    const int k = spp == 1 ? 1 : 2;
    int holes = 0;
    for (int r = 0; r < 100 * k; ++r)
      for (int c = 0; c < 120 * k; ++c) {
        const EyeRay ray = eyeRayThroughWindow(s.camera, o.viewport, (c + 0.5) / k, (r + 0.5) / k);
        const glm::dvec3 d = glm::normalize(ray.direction), centre(0.1, -0.05, -4);
        const double distance = glm::length(glm::cross(d, centre));  // ray to sphere centre
        if (distance < 1.3 * 0.99)
          holes += single[std::size_t(r) * std::size_t(120 * k) + std::size_t(c)] != 1;
      }
    EXPECT_EQ(holes, 0);
  }
}

}  // namespace
}  // namespace shadelab::raster
