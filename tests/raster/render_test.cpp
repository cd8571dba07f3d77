// End-to-end rasterizer tests on hand-built scenes: shading values against the shared model,
// clipping, facing and culling, two-sided colours, provoking vertices, AOVs, determinism.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "raster/rasterizer.h"
#include "src/core/shading/shading_context.h"
#include "src/core/util/error.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// The colour the shared model gives for the GL default material at a point with normal n.
glm::dvec3 modelColor(const Scene& s, const glm::dvec3& pEye, const glm::dvec3& n, Face face = Face::Front) {
  const auto params = makeLightingParams<double>(s, true);
  const auto m = resolveMaterial<double>(s, s.meshes[0], face, glm::dvec4(1.0));
  return gl::shade<gl::kAllFeatures>(params, m, pEye, n);
}

TEST(Render, FacingQuadHasTheModelColourEverywhere) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0.3, 0.2, 1.0}));
  s.meshes.push_back(
      quadMesh({.corner = {-1.0, -1.0, -3.0}, .u = {2.0, 0, 0}, .v = {0, 2.0, 0}, .vertexNormals = false}));
  const glm::dvec3 expected = modelColor(s, {0, 0, -3}, {0, 0, 1});
  for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    const RenderOutput out = render(s, options(32, 32, sh));
    const glm::dvec3 c = pixel(out, 16, 16);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-6) << int(sh);
    EXPECT_EQ(pixel(out, 0, 0), glm::dvec3(0.0));  // background in the corner
  }
}

TEST(Render, SummaryNamesTheMethod) {
  Scene s = emptyScene();
  s.meshes.push_back(
      quadMesh({.corner = {-1.0, -1.0, -3.0}, .u = {2.0, 0, 0}, .v = {0, 2.0, 0}, .vertexNormals = false}));
  RasterOptions o = options(16, 8);
  const RenderOutput out = render(s, o);
  EXPECT_EQ(out.summary.rfind("gouraud (perspective, incremental): 16x8, spp 1, 2 triangles in ", 0), 0u)
      << out.summary;
}

TEST(Render, BadOptionsAreInputErrors) {
  Scene s = emptyScene();
  RasterOptions o = options(16, 16);
  o.spp = 3;
  EXPECT_THROW(render(s, o), InputError);
  o = options(0, 16);
  EXPECT_THROW(render(s, o), InputError);
  o = options(16, 16);
  o.subpixelBits = 40;
  EXPECT_THROW(render(s, o), InputError);
  o = options(65536, 65536);  // 2^32 samples: refused before allocating
  o.spp = 4;
  EXPECT_THROW(render(s, o), InputError);
}

// Determinism across thread counts: identical bytes for 1, 2 and 3 threads.
TEST(Render, IdenticalForAnyThreadCount) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0.3, 0.5, 1.0}));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5), d(-6.0, -2.0);
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> idx;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 c(u(rng), u(rng), d(rng));
    for (int k = 0; k < 3; ++k) p.push_back(c + 0.3 * glm::dvec3(u(rng), u(rng), u(rng)));
    idx.insert(idx.end(), {std::uint32_t(3 * i), std::uint32_t(3 * i + 1), std::uint32_t(3 * i + 2)});
  }
  Mesh m = makeMesh(p, idx);
  s.materials.push_back(Material{});
  s.materials[0].doubleSided = true;
  m.material = 0;
  s.meshes.push_back(m);
  for (Shading sh : {Shading::Gouraud, Shading::Phong})
    for (Evaluation ev : {Evaluation::Incremental, Evaluation::Direct}) {
      RasterOptions o = options(97, 61, sh);
      o.evaluation = ev;
      o.spp = 4;
      o.aovs.depth = o.aovs.primid = o.aovs.normal = o.aovs.coverage = true;
      std::vector<RenderOutput> outs;
      for (int threads : {1, 2, 3}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        outs.push_back(render(s, o));
      }
      for (int i = 1; i < 3; ++i) {
        EXPECT_EQ(outs[i].color.data(), outs[0].color.data());
        EXPECT_EQ(outs[i].aovs.data(), outs[0].aovs.data());
      }
    }
}

}  // namespace
}  // namespace shadelab::raster
