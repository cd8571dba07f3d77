// GL-limit and mesh-hygiene warnings (scene_lint.h): each finding with its count and the JSON
// path of one example, on files the loader reads; and clean scenes stay silent.
#include <gtest/gtest.h>

#include <cmath>

#include "src/core/scene/scene_lint.h"
#include "tests/scene/loader_test_util.h"
#include "tests/support/scene_builders.h"

namespace shadelab::test {
namespace {

std::vector<std::string> lintOf(const Scene& s) {
  return lintScene(s, "x.gltf");
}

int addPoint(GltfBuilder& b) {
  return b.addLight({{"type", "point"}});
}

TEST(scene_lint, NineLightsAreMoreThanGlGuaranteesAndNameTheNinth) {
  GltfBuilder b;
  addIdentityCamera(b);
  b.addNode({{"mesh", b.addMesh(Json::array({b.triangle()}))}});
  for (int i = 0; i < 9; ++i)
    b.addNode({{"name", "l" + std::to_string(i)},
               {"extensions", {{"KHR_lights_punctual", {{"light", addPoint(b)}}}}}});
  const Scene s = load(b, "lint_nine_lights.gltf");
  ASSERT_EQ(countWarnings(s, "MAX_LIGHTS"), 1) << ::testing::PrintToString(s.warnings);
  // Nodes: 0 camera, 1 mesh, 2..10 lights; the ninth light is nodes[10].
  EXPECT_TRUE(hasWarning(s, "nodes[10]: the scene has 9 lights"));

  GltfBuilder eight;
  addIdentityCamera(eight);
  eight.addNode({{"mesh", eight.addMesh(Json::array({eight.triangle()}))}});
  for (int i = 0; i < 8; ++i)
    eight.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", addPoint(eight)}}}}}});
  EXPECT_EQ(countWarnings(load(eight, "lint_eight_lights.gltf"), "MAX_LIGHTS"), 0);
}

TEST(scene_lint, AreaLightCountsAsItsEmulation) {
  Scene s;
  s.meshes.push_back(makeMesh({{0, 0, -1}, {1, 0, -1}, {0, 1, -1}}, {0, 1, 2}));
  AreaLight a;
  a.name = "panel";
  a.source = "nodes[4]";
  a.emulationM = 3;
  a.emulationN = 3;
  s.areaLights.push_back(a);
  const std::vector<std::string> w = lintOf(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(
      w[0].find("nodes[4].extensions.SHADELAB_fixed_function.areaLight: the scene has 9 lights (9 of them"),
      std::string::npos)
      << w[0];
  s.areaLights[0].emulationN = 2;  // 6 lights
  EXPECT_TRUE(lintOf(s).empty());
}

TEST(scene_lint, ZeroNormalsDegenerateDuplicateAndUnreferencedAreCounted) {
  GltfBuilder b;
  addIdentityCamera(b);
  // Vertices 0..3 of a quad, 4 collinear with 0 and 1, 5 never used.
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1, 2, 0, -1, 5, 5, -1});
  const int nrm = b.addVec3({0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  // (0 1 2) (0 2 3) (2 1 0: the first, other winding) (0 1 4: zero area) (3 3 2: repeated index)
  const int idx = b.addIndices({0, 1, 2, 0, 2, 3, 2, 1, 0, 0, 1, 4, 3, 3, 2});
  b.addNode({{"mesh", b.addMesh(Json::array(
                          {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}}}))}});
  const Scene s = load(b, "lint_hygiene.gltf");
  const auto& w = s.warnings;
  EXPECT_TRUE(hasWarning(s, "meshes[0].primitives[0].attributes.NORMAL[1]: 1 vertex normal is zero-length"))
      << ::testing::PrintToString(w);
  EXPECT_TRUE(hasWarning(s, "triangle 3 (vertices 0, 1, 4): 2 triangles are degenerate"))
      << ::testing::PrintToString(w);
  EXPECT_TRUE(hasWarning(s, "triangle 2 (vertices 2, 1, 0): 1 triangle repeats"))
      << ::testing::PrintToString(w);
  EXPECT_TRUE(hasWarning(s, "attributes.POSITION[5]: 1 vertex is referenced by no triangle"))
      << ::testing::PrintToString(w);
}

TEST(scene_lint, DepthPrecisionStatesTheBitsLost) {
  Scene s;
  s.camera.znear = 0.001;
  s.cameraSource = "cameras[0]";
  s.meshes.push_back(makeMesh({{0, 0, -100}, {1, 0, -100}, {0, 1, -100}}, {0, 1, 2}));
  const std::vector<std::string> w = lintOf(s);
  ASSERT_EQ(w.size(), 1u);
  // log2(100 / 0.001) = 16.6 bits; step there 100^2 / (0.001 * 2^24) = 0.596 units.
  EXPECT_NEAR(depthBitsLost(s.camera, 100.0), std::log2(1e5), 1e-12);
  EXPECT_NE(w[0].find("cameras[0]: znear 0.001"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("loses about 16.6 of its bits"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("steps of 0.596"), std::string::npos) << w[0];
  // A near plane 100 times farther: 9.97 bits, under the threshold.
  s.camera.znear = 0.1;
  EXPECT_TRUE(lintOf(s).empty());
  // Orthographic depth is linear: nothing lost.
  s.camera.znear = 0.001;
  s.camera.projection = Camera::Projection::Orthographic;
  EXPECT_TRUE(lintOf(s).empty());
}

TEST(scene_lint, CleanSceneIsSilent) {
  Scene s;
  // A closed tetrahedron in front of the camera: every vertex used, no two faces alike.
  s.meshes.push_back(
      makeMesh({{0, 0, -4}, {1, 0, -5}, {-1, 0, -5}, {0, 1, -4.5}}, {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3}));
  s.lights.resize(8);
  EXPECT_TRUE(lintOf(s).empty()) << ::testing::PrintToString(lintOf(s));
}

}  // namespace
}  // namespace shadelab::test
