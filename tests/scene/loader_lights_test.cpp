// Lights (docs/SCENE_FORMAT.md §4, §4.1): KHR_lights_punctual with and without the extension, every
// default, eye-space placement and directions, the range warning, and area lights.
#include <gtest/gtest.h>

#include <cmath>

#include "src/core/shading/features.h"
#include "tests/scene/loader_test_util.h"

namespace shadelab {
namespace {

using namespace test;

constexpr const char* kFF = "SHADELAB_fixed_function";

// A triangle and a camera at (0, 0, 10) (eye = world translated by -10 in z).
GltfBuilder sceneWithCamera() {
  GltfBuilder b;
  b.addNode({{"name", "tri"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.addNode({{"name", "cam"}, {"camera", c}, {"translation", {0, 0, 10}}});
  return b;
}

TEST(scene_lights, WithoutExtensionMapsColorIntensityAndTypeDefaults) {
  GltfBuilder b = sceneWithCamera();
  const int dir =
      b.addLight({{"type", "directional"}, {"name", "sun"}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}});
  const int point = b.addLight({{"type", "point"}});
  const int spot = b.addLight({{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}, {"color", {0, 1, 0}}});
  const int spotDefault = b.addLight({{"type", "spot"}, {"spot", Json::object()}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", dir}}}}}});
  b.addNode({{"name", "bulb"},
             {"translation", {1, 2, 3}},
             {"extensions", {{"KHR_lights_punctual", {{"light", point}}}}}});
  b.addNode({{"translation", {0, 0, 5}}, {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", spotDefault}}}}}});
  const Scene s = load(b, "lights_plain.gltf");
  ASSERT_EQ(s.lights.size(), 4u);
  const Light& d = s.lights[0];
  EXPECT_EQ(d.name, "sun");
  EXPECT_EQ(d.type, LightType::Directional);
  expectNear(d.ambient, {0, 0, 0, 1});
  expectNear(d.diffuse, {2, 1, 0.5, 1});
  expectNear(d.specular, {2, 1, 0.5, 1});
  expectNear(d.attenuation, {1, 0, 0});
  EXPECT_EQ(d.spotCutoffDegrees, 180.0);
  EXPECT_EQ(d.spotExponent, 0.0);
  expectNear(d.positionEye, {0, 0, 1, 0});  // the node's +Z, toward the light

  const Light& p = s.lights[1];
  EXPECT_EQ(p.name, "bulb");  // unnamed light: the node's name
  EXPECT_EQ(p.type, LightType::Point);
  expectNear(p.diffuse, {1, 1, 1, 1});
  expectNear(p.attenuation, {0, 0, 1});
  expectNear(p.positionEye, {1, 2, -7, 1});
  EXPECT_FALSE(p.hasSpot());

  const Light& sp = s.lights[2];
  EXPECT_EQ(sp.type, LightType::Spot);
  expectNear(sp.diffuse, {0, 1, 0, 1});
  expectNear(sp.attenuation, {0, 0, 1});
  EXPECT_NEAR(sp.spotCutoffDegrees, 0.5 * 180.0 / M_PI, 1e-12);
  EXPECT_EQ(sp.spotExponent, 0.0);
  expectNear(sp.spotDirectionEye, {0, 0, -1});
  expectNear(sp.positionEye, {0, 0, -5, 1});
  EXPECT_NEAR(s.lights[3].spotCutoffDegrees, 45.0, 1e-9);  // outerConeAngle default pi/4
  EXPECT_FALSE(hasWarning(s, "range"));
}

TEST(scene_lights, WithExtensionIgnoresColorAndTakesGlDefaultsForAbsentKeys) {
  GltfBuilder b = sceneWithCamera();
  const int full = b.addLight({{"type", "point"},
                               {"color", {9, 9, 9}},
                               {"intensity", 9},
                               {"extensions",
                                {{kFF,
                                  {{"ambient", {0.1, 0.2, 0.3, 1}},
                                   {"diffuse", {0.4, 0.5, 0.6, 1}},
                                   {"specular", {0.7, 0.8, 0.9, 1}},
                                   {"attenuation", {1, 0.5, 0.25}},
                                   {"spotExponent", 3},
                                   {"spotCutoff", 60}}}}}});
  const int empty =
      b.addLight({{"type", "point"}, {"color", {9, 9, 9}}, {"extensions", {{kFF, Json::object()}}}});
  const int spot = b.addLight({{"type", "spot"},
                               {"spot", {{"outerConeAngle", 0.25}}},
                               {"extensions", {{kFF, {{"diffuse", {1, 0, 0, 1}}}}}}});
  for (int l : {full, empty, spot}) b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}});
  const Scene s = load(b, "lights_ext.gltf");
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& f = s.lights[0];
  expectNear(f.ambient, {0.1, 0.2, 0.3, 1});
  expectNear(f.diffuse, {0.4, 0.5, 0.6, 1});
  expectNear(f.specular, {0.7, 0.8, 0.9, 1});
  expectNear(f.attenuation, {1, 0.5, 0.25});
  EXPECT_EQ(f.spotExponent, 3.0);
  EXPECT_EQ(f.spotCutoffDegrees, 60.0);
  EXPECT_TRUE(f.hasSpot());  // a point light with a cutoff is a spot in GL
  const Light& e = s.lights[1];
  expectNear(e.ambient, {0, 0, 0, 1});
  expectNear(e.diffuse, {1, 1, 1, 1});
  expectNear(e.specular, {1, 1, 1, 1});
  expectNear(e.attenuation, {1, 0, 0});
  EXPECT_EQ(e.spotExponent, 0.0);
  EXPECT_EQ(e.spotCutoffDegrees, 180.0);
  // A glTF spot keeps its cone as the cutoff unless the extension gives spotCutoff.
  EXPECT_NEAR(s.lights[2].spotCutoffDegrees, 0.25 * 180.0 / M_PI, 1e-12);
  expectNear(s.lights[2].diffuse, {1, 0, 0, 1});
  expectNear(s.lights[2].specular, {1, 1, 1, 1});
}

TEST(scene_lights, DirectionsFollowTheNodeMinusZInEyeSpace) {
  GltfBuilder b;
  b.addNode({{"name", "tri"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
  // Camera turned +90 degrees about Y (looking down world -X); light turned -90 about X
  // (pointing down world -Y... its -Z goes to world -Y).
  const double h = std::sqrt(0.5);
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
  b.addNode({{"name", "cam"}, {"camera", c}, {"rotation", {0, h, 0, h}}});
  const int sun = b.addLight({{"type", "directional"}});
  const int spot = b.addLight({{"type", "spot"}, {"spot", Json::object()}});
  b.addNode({{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", sun}}}}}});
  b.addNode({{"rotation", {0, h, 0, h}},
             {"translation", {0, 0, -3}},
             {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
  const Scene s = load(b, "lights_dirs.gltf");
  ASSERT_EQ(s.lights.size(), 2u);
  // The directional light shines down world -Y, so toward it is world +Y = eye +Y.
  expectNear(s.lights[0].positionEye, {0, 1, 0, 0}, 1e-12);
  expectNear(s.lights[0].spotDirectionEye, {0, -1, 0}, 1e-12);
  // The spot points down world -X, which is the camera's view direction (eye -Z); world
  // (0, 0, -3) is eye (3, 0, 0) (eye +X is world -Z).
  expectNear(s.lights[1].spotDirectionEye, {0, 0, -1}, 1e-12);
  expectNear(s.lights[1].positionEye, {3, 0, 0, 1}, 1e-12);
}

TEST(scene_lights, RangeIsIgnoredWithOneWarning) {
  GltfBuilder b = sceneWithCamera();
  const int a = b.addLight({{"type", "point"}, {"range", 5}});
  const int c = b.addLight({{"type", "spot"}, {"spot", Json::object()}, {"range", 7}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", a}}}}}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", c}}}}}});
  const Scene s = load(b, "lights_range.gltf");
  EXPECT_EQ(countWarnings(s, "'range' is ignored"), 1);
  expectNear(s.lights[0].attenuation, {0, 0, 1});
}

TEST(scene_lights, AreaLightInEyeSpaceWithDefaultsAndEmulation) {
  GltfBuilder b = sceneWithCamera();
  // Scaled by 2 in x, turned 180 degrees about X so that it faces world +Z (toward the camera).
  b.addNode({{"name", "panel"},
             {"translation", {0, 1, 2}},
             {"rotation", {1, 0, 0, 0}},
             {"scale", {2, 1, 1}},
             {"extensions",
              {{kFF,
                {{"areaLight",
                  {{"size", {1, 0.5}},
                   {"emulation", {4, 2}},
                   {"diffuse", {0.5, 0.5, 0.5, 1}},
                   {"spotCutoff", 90}}}}}}}});
  b.addNode({{"name", "bare"}, {"extensions", {{kFF, {{"areaLight", {{"size", {3, 3}}}}}}}}});
  const Scene s = load(b, "area.gltf");
  ASSERT_EQ(s.areaLights.size(), 2u);
  const AreaLight& a = s.areaLights[0];
  EXPECT_EQ(a.name, "panel");
  expectNear(a.centerEye, {0, 1, -8});
  expectNear(a.uEye, {2, 0, 0}, 1e-12);     // size[0] along local X, scaled by 2
  expectNear(a.vEye, {0, -0.5, 0}, 1e-12);  // local Y turned to -Y
  expectNear(a.normalEye, {0, 0, 1}, 1e-12);
  EXPECT_EQ(a.emulationM, 4);
  EXPECT_EQ(a.emulationN, 2);
  expectNear(a.pointLight.diffuse, {0.5, 0.5, 0.5, 1});
  expectNear(a.pointLight.specular, {1, 1, 1, 1});
  expectNear(a.pointLight.ambient, {0, 0, 0, 1});
  expectNear(a.pointLight.attenuation, {1, 0, 0});
  EXPECT_EQ(a.pointLight.spotCutoffDegrees, 90.0);
  EXPECT_EQ(a.pointLight.type, LightType::Spot);
  expectNear(a.pointLight.spotDirectionEye, {0, 0, 1}, 1e-12);
  EXPECT_EQ(a.emulation().size(), 8u);
  const AreaLight& d = s.areaLights[1];
  EXPECT_EQ(d.emulationM, 1);
  EXPECT_EQ(d.emulationN, 1);
  EXPECT_EQ(d.pointLight.spotCutoffDegrees, 180.0);
  EXPECT_EQ(d.pointLight.spotExponent, 0.0);
  expectNear(d.normalEye, {0, 0, -1});
  EXPECT_TRUE(featuresOf(s).has(kFeatureAreaLights));
}

TEST(scene_lights, LightsOutsideTheDefaultSceneAreNotPlaced) {
  GltfBuilder b = sceneWithCamera();
  const int l = b.addLight({{"type", "point"}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}}, /*isRoot=*/false);
  EXPECT_TRUE(load(b, "lights_unused.gltf").lights.empty());
}

}  // namespace
}  // namespace shadelab
