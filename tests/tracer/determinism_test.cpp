// Determinism across thread counts, supersampling, AOVs, and exact-vs-mesh convergence.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>

#include "tests/tracer/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

Scene busyScene() {
  Scene s;
  s.camera.yfovRadians = 50.0 * kPi / 180.0;
  s.state.twoSide = true;
  s.state.fog.mode = FogMode::Exp;
  s.state.fog.density = 0.05;
  s.materials.push_back(makeMaterial({0.2, 0.1, 0.05}, {0.7, 0.5, 0.3}, {0.6, 0.6, 0.6}, 30.0));
  Material twoSided = makeMaterial({0.1, 0.2, 0.1}, {0.3, 0.8, 0.3}, {0.2, 0.2, 0.2}, 8.0);
  twoSided.doubleSided = true;
  twoSided.back.diffuse = glm::dvec4(0.8, 0.2, 0.2, 1.0);
  s.materials.push_back(twoSided);
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 12,
                                 .slices = 24,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(-0.8, 0, -4)),
                                 .exactSurface = true},
                                0));
  Mesh tess = sphereMesh({.radius = 0.8,
                          .stacks = 6,
                          .slices = 12,
                          .style = SphereStyle::OpenPoles,
                          .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(1.0, 0.3, -4.5)),
                          .exactSurface = true},
                         0);
  tess.surface.reset();  // a plain triangle mesh
  s.meshes.push_back(tess);
  s.meshes.push_back(quadMesh({.corner = {-3, -1.5, -6}, .u = {6, 0, 0}, .v = {0, 0, 3}},
                              1));  // seen edge-on-ish, both sides
  Light l;
  l.positionEye = glm::dvec4(1, 2, 0, 1);
  l.attenuation = {1, 0.05, 0.01};
  s.lights.push_back(l);
  AreaLight al;
  al.centerEye = {0, 3, -3};
  al.uEye = {1, 0, 0};
  al.vEye = {0, 0, 1};
  al.normalEye = {0, -1, 0};
  s.areaLights.push_back(al);
  return s;
}

RenderOutput renderWithThreads(const Scene& s, int threads, int spp) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  TraceOptions o;
  o.viewport = {45, 37};  // not a multiple of the tile size
  o.spp = spp;
  o.progress = false;
  o.aovs.depth = o.aovs.normal = o.aovs.primid = o.aovs.coverage = true;
  o.areaTolerance = 1e-3;
  return render(s, o);
}

TEST(Determinism, IdenticalBytesForAnyThreadCount) {
  const Scene s = busyScene();
  for (int spp : {1, 4}) {
    const RenderOutput one = renderWithThreads(s, 1, spp);
    for (int threads : {2, 4}) {
      const RenderOutput many = renderWithThreads(s, threads, spp);
      ASSERT_EQ(one.color.data().size(), many.color.data().size());
      EXPECT_EQ(0, std::memcmp(one.color.data().data(), many.color.data().data(),
                               one.color.data().size() * sizeof(float)))
          << threads << " threads, spp " << spp;
      ASSERT_EQ(one.aovs.data().size(), many.aovs.data().size());
      EXPECT_EQ(0, std::memcmp(one.aovs.data().data(), many.aovs.data().data(),
                               one.aovs.data().size() * sizeof(float)));
    }
  }
}

TEST(Supersampling, BoxFilterOfTheStratifiedGridAndAovs) {
  // spp 4 on a half-covered pixel: coverage counts the samples, colour is their mean.
  Scene s;
  s.camera.projection = Camera::Projection::Orthographic;
  s.camera.xmag = s.camera.ymag = 1.0;
  s.state.lighting = false;
  s.state.background = glm::dvec3(0.0);
  s.materials.push_back(makeMaterial({0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0));
  // One quad covers the right pixel column (eye x in [0, 1]) exactly; a second covers eye x in
  // [-1, -0.6]: of the left column's sample columns x = -0.75 and -0.25, only the first.
  s.meshes.push_back(quadMesh({.corner = {0, -1, -1}, .u = {1, 0, 0}, .v = {0, 2, 0}}, 0));
  s.meshes.push_back(quadMesh({.corner = {-1, -1, -2}, .u = {0.4, 0, 0}, .v = {0, 2, 0}}, 0));
  TraceOptions o;
  o.viewport = {2, 2};
  o.spp = 4;
  o.progress = false;
  o.aovs.depth = o.aovs.coverage = o.aovs.primid = o.aovs.normal = true;
  const RenderOutput out = render(s, o);
  const int cov = out.aovs.channelIndex("coverage"), z = out.aovs.channelIndex("Z"),
            pid = out.aovs.channelIndex("primid");
  for (int y = 0; y < 2; ++y) {
    // Left pixel: window x in [0, 1] -> eye x in [-1, 0]; samples at x = -0.75, -0.25: one hits.
    EXPECT_FLOAT_EQ(out.aovs.at(0, y, cov), 0.5f);
    EXPECT_FLOAT_EQ(out.color.at(0, y, 0), 0.5f);
    // The first hitting sample lies on the second quad: triangles 2 or 3 (0-1 are the first).
    EXPECT_TRUE(out.aovs.at(0, y, pid) == 2.0f || out.aovs.at(0, y, pid) == 3.0f);
    EXPECT_FLOAT_EQ(out.aovs.at(1, y, cov), 1.0f);
    EXPECT_FLOAT_EQ(out.color.at(1, y, 0), 1.0f);
    EXPECT_GT(out.aovs.at(1, y, z), 1.0f);
    EXPECT_FLOAT_EQ(out.aovs.at(1, y, out.aovs.channelIndex("N.Z")), 1.0f);
  }
  o.spp = 1;
  const RenderOutput centre = render(s, o);
  EXPECT_TRUE(std::isinf(centre.aovs.at(0, 0, centre.aovs.channelIndex("Z"))));
  EXPECT_EQ(centre.aovs.at(0, 0, centre.aovs.channelIndex("primid")), -1.0f);
}

TEST(Convergence, MeshApproachesTheExactSphereAsTessellationGrows) {
  double previous = 1e9;
  for (int segments : {8, 16, 32, 64, 128}) {
    Scene s;
    s.camera.yfovRadians = 45.0 * kPi / 180.0;
    s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.7, 0.6, 0.5}, {0.5, 0.5, 0.5}, 20.0));
    s.meshes.push_back(sphereMesh({.radius = 1.0,
                                   .stacks = segments / 2,
                                   .slices = segments,
                                   .style = SphereStyle::OpenPoles,
                                   .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -3.5)),
                                   .exactSurface = true},
                                  0));
    Light l;
    l.positionEye = glm::dvec4(1, 1, 1, 0);
    s.lights.push_back(l);
    const auto [exact, mesh] = traceExactAndMesh(s, {48, 48});
    double sum = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i) sum += glm::length(exact[i] - mesh[i]);
    const double mean = sum / double(exact.size());
    std::printf("segments %d: mean |exact - mesh| %.3g\n", segments, mean);
    EXPECT_LT(mean, previous);
    previous = mean;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(Culling, BackFacesCulledUnlessDoubleSidedAndTwoSidedLightingFlips) {
  Scene s;
  s.camera.projection = Camera::Projection::Orthographic;
  s.state.background = glm::dvec3(0.5);
  s.state.lightModelAmbient = glm::dvec4(0.0);
  s.materials.push_back(makeMaterial({0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0));
  // Facing away from the eye (normal -z).
  s.meshes.push_back(quadMesh({.corner = {-2, -2, -3}, .u = {0, 4, 0}, .v = {4, 0, 0}}, 0));
  Light l;
  l.positionEye = glm::dvec4(0, 0, 1, 0);  // towards the eye: lights the back side
  s.lights.push_back(l);
  TraceOptions o;
  o.viewport = {4, 4};
  o.progress = false;
  std::vector<glm::dvec3> c;
  o.colorDouble = &c;
  render(s, o);
  EXPECT_EQ(c[5], glm::dvec3(0.5));  // culled
  s.materials[0].doubleSided = true;
  render(s, o);
  EXPECT_EQ(c[5], glm::dvec3(0.0));  // one-sided lighting: the front normal faces away
  s.state.twoSide = true;
  render(s, o);
  EXPECT_NEAR(c[5].x, 1.0, 1e-15);  // back face lit with the negated normal
}

}  // namespace
}  // namespace shadelab::tracer
