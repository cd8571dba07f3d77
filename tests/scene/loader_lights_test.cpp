// Lights (docs/SCENE_FORMAT.md §4, §4.1): KHR_lights_punctual with or without extension, every
#include "src/core/shading/features.h"
// default, eye-space placement and directions, the range warning, and area lights.
#include "src/core/shading/features.h"
#include <gtest/gtest.h>
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
#include <cmath>
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
#include "loader_test_util.h"
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
namespace shadelab {
#include "src/core/shading/features.h"
namespace {
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
using namespace test;
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
constexpr const char* kFF = "SHADELAB_fixed_function";
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
// A triangle and a camera at (0, 0, 10) (eye = world translated by -10 in z).
#include "src/core/shading/features.h"
GltfBuilder sceneWithCamera() {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.addNode({{"name", "tri"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
#include "src/core/shading/features.h"
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
#include "src/core/shading/features.h"
  b.addNode({{"name", "cam"}, {"camera", c}, {"translation", {0, 0, 10}}});
#include "src/core/shading/features.h"
  return b;
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, WithoutExtensionMapsColorIntensityAndTypeDefaults) {
#include "src/core/shading/features.h"
  GltfBuilder b = sceneWithCamera();
#include "src/core/shading/features.h"
  const int dir = b.addLight({{"type", "directional"}, {"name", "sun"}, {"color", {1, 0.5, 0.25}}, {"intensity", 2}});
#include "src/core/shading/features.h"
  const int point = b.addLight({{"type", "point"}});
#include "src/core/shading/features.h"
  const int spot = b.addLight({{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}, {"color", {0, 1, 0}}});
#include "src/core/shading/features.h"
  const int spotDefault = b.addLight({{"type", "spot"}, {"spot", Json::object()}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", dir}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"name", "bulb"}, {"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", point}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"translation", {0, 0, 5}}, {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", spotDefault}}}}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "lights_plain.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.lights.size(), 4u);
#include "src/core/shading/features.h"
  const Light& d = s.lights[0];
#include "src/core/shading/features.h"
  EXPECT_EQ(d.name, "sun");
#include "src/core/shading/features.h"
  EXPECT_EQ(d.type, LightType::Directional);
#include "src/core/shading/features.h"
  expectNear(d.ambient, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(d.diffuse, {2, 1, 0.5, 1});
#include "src/core/shading/features.h"
  expectNear(d.specular, {2, 1, 0.5, 1});
#include "src/core/shading/features.h"
  expectNear(d.attenuation, {1, 0, 0});
#include "src/core/shading/features.h"
  EXPECT_EQ(d.spotCutoffDegrees, 180.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(d.spotExponent, 0.0);
#include "src/core/shading/features.h"
  expectNear(d.positionEye, {0, 0, 1, 0});  // the node's +Z, toward the light
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
  const Light& p = s.lights[1];
#include "src/core/shading/features.h"
  EXPECT_EQ(p.name, "bulb");  // unnamed light: the node's name
#include "src/core/shading/features.h"
  EXPECT_EQ(p.type, LightType::Point);
#include "src/core/shading/features.h"
  expectNear(p.diffuse, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(p.attenuation, {0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(p.positionEye, {1, 2, -7, 1});
#include "src/core/shading/features.h"
  EXPECT_FALSE(p.hasSpot());
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
  const Light& sp = s.lights[2];
#include "src/core/shading/features.h"
  EXPECT_EQ(sp.type, LightType::Spot);
#include "src/core/shading/features.h"
  expectNear(sp.diffuse, {0, 1, 0, 1});
#include "src/core/shading/features.h"
  expectNear(sp.attenuation, {0, 0, 1});
#include "src/core/shading/features.h"
  EXPECT_NEAR(sp.spotCutoffDegrees, 0.5 * 180.0 / M_PI, 1e-12);
#include "src/core/shading/features.h"
  EXPECT_EQ(sp.spotExponent, 0.0);
#include "src/core/shading/features.h"
  expectNear(sp.spotDirectionEye, {0, 0, -1});
#include "src/core/shading/features.h"
  expectNear(sp.positionEye, {0, 0, -5, 1});
#include "src/core/shading/features.h"
  EXPECT_NEAR(s.lights[3].spotCutoffDegrees, 45.0, 1e-9);  // outerConeAngle default pi/4
#include "src/core/shading/features.h"
  EXPECT_FALSE(hasWarning(s, "range"));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, WithExtensionIgnoresColorAndTakesGlDefaultsForAbsentKeys) {
#include "src/core/shading/features.h"
  GltfBuilder b = sceneWithCamera();
#include "src/core/shading/features.h"
  const int full = b.addLight({{"type", "point"}, {"color", {9, 9, 9}}, {"intensity", 9},
#include "src/core/shading/features.h"
                               {"extensions", {{kFF, {{"ambient", {0.1, 0.2, 0.3, 1}},
#include "src/core/shading/features.h"
                                                      {"diffuse", {0.4, 0.5, 0.6, 1}},
#include "src/core/shading/features.h"
                                                      {"specular", {0.7, 0.8, 0.9, 1}},
#include "src/core/shading/features.h"
                                                      {"attenuation", {1, 0.5, 0.25}},
#include "src/core/shading/features.h"
                                                      {"spotExponent", 3},
#include "src/core/shading/features.h"
                                                      {"spotCutoff", 60}}}}}});
#include "src/core/shading/features.h"
  const int empty = b.addLight({{"type", "point"}, {"color", {9, 9, 9}}, {"extensions", {{kFF, Json::object()}}}});
#include "src/core/shading/features.h"
  const int spot = b.addLight({{"type", "spot"}, {"spot", {{"outerConeAngle", 0.25}}},
#include "src/core/shading/features.h"
                               {"extensions", {{kFF, {{"diffuse", {1, 0, 0, 1}}}}}}});
#include "src/core/shading/features.h"
  for (int l : {full, empty, spot}) b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "lights_ext.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.lights.size(), 3u);
#include "src/core/shading/features.h"
  const Light& f = s.lights[0];
#include "src/core/shading/features.h"
  expectNear(f.ambient, {0.1, 0.2, 0.3, 1});
#include "src/core/shading/features.h"
  expectNear(f.diffuse, {0.4, 0.5, 0.6, 1});
#include "src/core/shading/features.h"
  expectNear(f.specular, {0.7, 0.8, 0.9, 1});
#include "src/core/shading/features.h"
  expectNear(f.attenuation, {1, 0.5, 0.25});
#include "src/core/shading/features.h"
  EXPECT_EQ(f.spotExponent, 3.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(f.spotCutoffDegrees, 60.0);
#include "src/core/shading/features.h"
  EXPECT_TRUE(f.hasSpot());  // a point light with a cutoff is a spot in GL
#include "src/core/shading/features.h"
  const Light& e = s.lights[1];
#include "src/core/shading/features.h"
  expectNear(e.ambient, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(e.diffuse, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(e.specular, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(e.attenuation, {1, 0, 0});
#include "src/core/shading/features.h"
  EXPECT_EQ(e.spotExponent, 0.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(e.spotCutoffDegrees, 180.0);
#include "src/core/shading/features.h"
  // A glTF spot keeps its cone as the cutoff unless the extension gives spotCutoff.
#include "src/core/shading/features.h"
  EXPECT_NEAR(s.lights[2].spotCutoffDegrees, 0.25 * 180.0 / M_PI, 1e-12);
#include "src/core/shading/features.h"
  expectNear(s.lights[2].diffuse, {1, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(s.lights[2].specular, {1, 1, 1, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, DirectionsFollowTheNodeMinusZInEyeSpace) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.addNode({{"name", "tri"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
#include "src/core/shading/features.h"
  // Camera turned +90 degrees about Y (looking down world -X); light turned -90 about X
#include "src/core/shading/features.h"
  // (pointing down world -Y... its -Z goes to world -Y).
#include "src/core/shading/features.h"
  const double h = std::sqrt(0.5);
#include "src/core/shading/features.h"
  const int c = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
#include "src/core/shading/features.h"
  b.addNode({{"name", "cam"}, {"camera", c}, {"rotation", {0, h, 0, h}}});
#include "src/core/shading/features.h"
  const int sun = b.addLight({{"type", "directional"}});
#include "src/core/shading/features.h"
  const int spot = b.addLight({{"type", "spot"}, {"spot", Json::object()}});
#include "src/core/shading/features.h"
  b.addNode({{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", sun}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"rotation", {0, h, 0, h}}, {"translation", {0, 0, -3}},
#include "src/core/shading/features.h"
             {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "lights_dirs.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.lights.size(), 2u);
#include "src/core/shading/features.h"
  // The directional light shines down world -Y, so toward it is world +Y = eye +Y.
#include "src/core/shading/features.h"
  expectNear(s.lights[0].positionEye, {0, 1, 0, 0}, 1e-12);
#include "src/core/shading/features.h"
  expectNear(s.lights[0].spotDirectionEye, {0, -1, 0}, 1e-12);
#include "src/core/shading/features.h"
  // The spot points down world -X, which is the camera's view direction (eye -Z); world
#include "src/core/shading/features.h"
  // (0, 0, -3) is eye (3, 0, 0) (eye +X is world -Z).
#include "src/core/shading/features.h"
  expectNear(s.lights[1].spotDirectionEye, {0, 0, -1}, 1e-12);
#include "src/core/shading/features.h"
  expectNear(s.lights[1].positionEye, {3, 0, 0, 1}, 1e-12);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, RangeIsIgnoredWithOneWarning) {
#include "src/core/shading/features.h"
  GltfBuilder b = sceneWithCamera();
#include "src/core/shading/features.h"
  const int a = b.addLight({{"type", "point"}, {"range", 5}});
#include "src/core/shading/features.h"
  const int c = b.addLight({{"type", "spot"}, {"spot", Json::object()}, {"range", 7}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", a}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", c}}}}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "lights_range.gltf");
#include "src/core/shading/features.h"
  EXPECT_EQ(countWarnings(s, "'range' is ignored"), 1);
#include "src/core/shading/features.h"
  expectNear(s.lights[0].attenuation, {0, 0, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, AreaLightInEyeSpaceWithDefaultsAndEmulation) {
#include "src/core/shading/features.h"
  GltfBuilder b = sceneWithCamera();
#include "src/core/shading/features.h"
  // Scaled by 2 in x, turned 180 degrees about X so that it faces world +Z (toward the camera).
#include "src/core/shading/features.h"
  b.addNode({{"name", "panel"}, {"translation", {0, 1, 2}}, {"rotation", {1, 0, 0, 0}}, {"scale", {2, 1, 1}},
#include "src/core/shading/features.h"
             {"extensions", {{kFF, {{"areaLight", {{"size", {1, 0.5}}, {"emulation", {4, 2}},
#include "src/core/shading/features.h"
                                                   {"diffuse", {0.5, 0.5, 0.5, 1}},
#include "src/core/shading/features.h"
                                                   {"spotCutoff", 90}}}}}}}});
#include "src/core/shading/features.h"
  b.addNode({{"name", "bare"},
#include "src/core/shading/features.h"
             {"extensions", {{kFF, {{"areaLight", {{"size", {3, 3}}}}}}}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "area.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.areaLights.size(), 2u);
#include "src/core/shading/features.h"
  const AreaLight& a = s.areaLights[0];
#include "src/core/shading/features.h"
  EXPECT_EQ(a.name, "panel");
#include "src/core/shading/features.h"
  expectNear(a.centerEye, {0, 1, -8});
#include "src/core/shading/features.h"
  expectNear(a.uEye, {2, 0, 0}, 1e-12);     // size[0] along local X, scaled by 2
#include "src/core/shading/features.h"
  expectNear(a.vEye, {0, -0.5, 0}, 1e-12);  // local Y turned to -Y
#include "src/core/shading/features.h"
  expectNear(a.normalEye, {0, 0, 1}, 1e-12);
#include "src/core/shading/features.h"
  EXPECT_EQ(a.emulationM, 4);
#include "src/core/shading/features.h"
  EXPECT_EQ(a.emulationN, 2);
#include "src/core/shading/features.h"
  expectNear(a.pointLight.diffuse, {0.5, 0.5, 0.5, 1});
#include "src/core/shading/features.h"
  expectNear(a.pointLight.specular, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(a.pointLight.ambient, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(a.pointLight.attenuation, {1, 0, 0});
#include "src/core/shading/features.h"
  EXPECT_EQ(a.pointLight.spotCutoffDegrees, 90.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(a.pointLight.type, LightType::Spot);
#include "src/core/shading/features.h"
  expectNear(a.pointLight.spotDirectionEye, {0, 0, 1}, 1e-12);
#include "src/core/shading/features.h"
  EXPECT_EQ(a.emulation().size(), 8u);
#include "src/core/shading/features.h"
  const AreaLight& d = s.areaLights[1];
#include "src/core/shading/features.h"
  EXPECT_EQ(d.emulationM, 1);
#include "src/core/shading/features.h"
  EXPECT_EQ(d.emulationN, 1);
#include "src/core/shading/features.h"
  EXPECT_EQ(d.pointLight.spotCutoffDegrees, 180.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(d.pointLight.spotExponent, 0.0);
#include "src/core/shading/features.h"
  expectNear(d.normalEye, {0, 0, -1});
#include "src/core/shading/features.h"
  EXPECT_TRUE(featuresOf(s).has(kFeatureAreaLights));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_lights, LightsOutsideTheDefaultSceneAreNotPlaced) {
#include "src/core/shading/features.h"
  GltfBuilder b = sceneWithCamera();
#include "src/core/shading/features.h"
  const int l = b.addLight({{"type", "point"}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}}, /*isRoot=*/false);
#include "src/core/shading/features.h"
  EXPECT_TRUE(load(b, "lights_unused.gltf").lights.empty());
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
}  // namespace
#include "src/core/shading/features.h"
}  // namespace shadelab
#include "src/core/shading/features.h"
