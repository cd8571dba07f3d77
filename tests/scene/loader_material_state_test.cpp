// Materials (§3), root scene state (§5), polygons (§2.1), exact surfaces (§2.2) and the
#include "src/core/shading/features.h"
// feature mask the loader computes.
#include "src/core/shading/features.h"
#include <gtest/gtest.h>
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
// One triangle primitive per material (-1: none), optionally with COLOR_0.
#include "src/core/shading/features.h"
Scene loadWithMaterials(GltfBuilder& b, const std::vector<int>& materials, bool colors,
#include "src/core/shading/features.h"
                        const std::string& name) {
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
#include "src/core/shading/features.h"
  const int col = b.addVec4({1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1});
#include "src/core/shading/features.h"
  Json prims = Json::array();
#include "src/core/shading/features.h"
  for (int m : materials) {
#include "src/core/shading/features.h"
    Json p = {{"attributes", {{"POSITION", pos}}}};
#include "src/core/shading/features.h"
    if (colors) p["attributes"]["COLOR_0"] = col;
#include "src/core/shading/features.h"
    if (m >= 0) p["material"] = m;
#include "src/core/shading/features.h"
    prims.push_back(p);
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(prims)}});
#include "src/core/shading/features.h"
  return load(b, name);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_material, PlainGltfMapsBaseColorAndEmission) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  const int m = b.addMaterial({{"name", "paint"},
#include "src/core/shading/features.h"
                               {"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}}},
#include "src/core/shading/features.h"
                               {"emissiveFactor", {0.5, 0.6, 0.7}},
#include "src/core/shading/features.h"
                               {"doubleSided", true}});
#include "src/core/shading/features.h"
  const int bare = b.addMaterial(Json::object());
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {m, bare, -1}, false, "mat_plain.gltf");
#include "src/core/shading/features.h"
  const Material& p = s.materials.at(0);
#include "src/core/shading/features.h"
  EXPECT_EQ(p.name, "paint");
#include "src/core/shading/features.h"
  EXPECT_FALSE(p.hasExtension);
#include "src/core/shading/features.h"
  EXPECT_TRUE(p.doubleSided);
#include "src/core/shading/features.h"
  for (const MaterialFace* f : {&p.front, &p.back}) {
#include "src/core/shading/features.h"
    expectNear(f->ambient, {0.1, 0.2, 0.3, 0.4});
#include "src/core/shading/features.h"
    expectNear(f->diffuse, {0.1, 0.2, 0.3, 0.4});
#include "src/core/shading/features.h"
    expectNear(f->specular, {0, 0, 0, 1});
#include "src/core/shading/features.h"
    expectNear(f->emission, {0.5, 0.6, 0.7, 1});
#include "src/core/shading/features.h"
    EXPECT_EQ(f->shininess, 0.0);
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  const Material& d = s.materials.at(1);  // glTF defaults: white, no emission, single-sided
#include "src/core/shading/features.h"
  expectNear(d.front.diffuse, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(d.front.emission, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  EXPECT_FALSE(d.doubleSided);
#include "src/core/shading/features.h"
  // No material: the GL default material.
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes.at(2).material, -1);
#include "src/core/shading/features.h"
  const Material& gl = materialOf(s, s.meshes[2]);
#include "src/core/shading/features.h"
  expectNear(gl.front.ambient, {0.2, 0.2, 0.2, 1});
#include "src/core/shading/features.h"
  expectNear(gl.front.diffuse, {0.8, 0.8, 0.8, 1});
#include "src/core/shading/features.h"
  expectNear(gl.front.specular, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(gl.front.emission, {0, 0, 0, 1});
#include "src/core/shading/features.h"
  EXPECT_EQ(gl.front.shininess, 0.0);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_material, ExtensionFrontBackShorthandAndGlDefaults) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  const int both = b.addMaterial(
#include "src/core/shading/features.h"
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}},
#include "src/core/shading/features.h"
       {"extensions", {{kFF, {{"front", {{"ambient", {0.2, 0, 0, 1}}, {"diffuse", {1, 0, 0, 1}},
#include "src/core/shading/features.h"
                                         {"specular", {1, 1, 1, 1}}, {"shininess", 32}}},
#include "src/core/shading/features.h"
                              {"back", {{"diffuse", {0, 0, 1, 1}}}}}}}}});
#include "src/core/shading/features.h"
  const int shorthand = b.addMaterial(
#include "src/core/shading/features.h"
      {{"extensions", {{kFF, {{"diffuse", {0, 1, 0, 1}}, {"emission", {0.1, 0.1, 0.1, 1}}, {"shininess", 200}}}}}});
#include "src/core/shading/features.h"
  const int empty = b.addMaterial({{"extensions", {{kFF, Json::object()}}}});
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {both, shorthand, empty}, false, "mat_ext.gltf");
#include "src/core/shading/features.h"
  const Material& m = s.materials.at(0);
#include "src/core/shading/features.h"
  EXPECT_TRUE(m.hasExtension);
#include "src/core/shading/features.h"
  expectNear(m.front.ambient, {0.2, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(m.front.diffuse, {1, 0, 0, 1});
#include "src/core/shading/features.h"
  expectNear(m.front.specular, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  expectNear(m.front.emission, {0, 0, 0, 1});  // GL default
#include "src/core/shading/features.h"
  EXPECT_EQ(m.front.shininess, 32.0);
#include "src/core/shading/features.h"
  expectNear(m.back.diffuse, {0, 0, 1, 1});
#include "src/core/shading/features.h"
  expectNear(m.back.ambient, {0.2, 0, 0, 1});  // from front
#include "src/core/shading/features.h"
  expectNear(m.back.specular, {1, 1, 1, 1});
#include "src/core/shading/features.h"
  EXPECT_EQ(m.back.shininess, 32.0);
#include "src/core/shading/features.h"
  const Material& sh = s.materials.at(1);
#include "src/core/shading/features.h"
  for (const MaterialFace* f : {&sh.front, &sh.back}) {
#include "src/core/shading/features.h"
    expectNear(f->diffuse, {0, 1, 0, 1});
#include "src/core/shading/features.h"
    expectNear(f->emission, {0.1, 0.1, 0.1, 1});
#include "src/core/shading/features.h"
    expectNear(f->ambient, {0.2, 0.2, 0.2, 1});
#include "src/core/shading/features.h"
    expectNear(f->specular, {0, 0, 0, 1});
#include "src/core/shading/features.h"
    EXPECT_EQ(f->shininess, 200.0);  // beyond GL's 128 is allowed up to 1e6
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  const Material& e = s.materials.at(2);
#include "src/core/shading/features.h"
  expectNear(e.front.ambient, {0.2, 0.2, 0.2, 1});
#include "src/core/shading/features.h"
  expectNear(e.front.diffuse, {0.8, 0.8, 0.8, 1});
#include "src/core/shading/features.h"
  expectNear(e.back.diffuse, {0.8, 0.8, 0.8, 1});
#include "src/core/shading/features.h"
  EXPECT_TRUE(featuresOf(s).has(kFeatureEmission));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_material, VertexColourDrivesOnlyPlainMaterialsWithoutColorMaterial) {
#include "src/core/shading/features.h"
  {
#include "src/core/shading/features.h"
    GltfBuilder b;
#include "src/core/shading/features.h"
    const int plain = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}});
#include "src/core/shading/features.h"
    const int ext = b.addMaterial({{"extensions", {{kFF, {{"diffuse", {1, 1, 1, 1}}}}}}});
#include "src/core/shading/features.h"
    const Scene s = loadWithMaterials(b, {plain, ext, -1}, true, "vc_rule.gltf");
#include "src/core/shading/features.h"
    EXPECT_TRUE(s.meshes[0].vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
    EXPECT_FALSE(s.meshes[1].vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
    EXPECT_FALSE(s.meshes[2].vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
    expectNear(s.meshes[0].colors[0], {0.5, 0, 0, 1});  // baseColorFactor * COLOR_0
#include "src/core/shading/features.h"
    expectNear(s.meshes[2].colors[1], {0, 1, 0, 1});    // no material: factor 1
#include "src/core/shading/features.h"
    EXPECT_TRUE(featuresOf(s).has(kFeatureColorMaterial));
#include "src/core/shading/features.h"
    EXPECT_TRUE(featuresOf(s).has(kFeatureVertexColor));
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  {
#include "src/core/shading/features.h"
    GltfBuilder b;
#include "src/core/shading/features.h"
    b.rootExtension()["colorMaterial"] = {{"face", "front"}, {"mode", "diffuse"}};
#include "src/core/shading/features.h"
    const int plain = b.addMaterial(Json::object());
#include "src/core/shading/features.h"
    const Scene s = loadWithMaterials(b, {plain}, true, "vc_colormaterial.gltf");
#include "src/core/shading/features.h"
    EXPECT_FALSE(s.meshes[0].vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
    EXPECT_TRUE(s.state.colorMaterial.enabled);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.state.colorMaterial.face, Face::Front);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.state.colorMaterial.mode, ColorMaterialMode::Diffuse);
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  {
#include "src/core/shading/features.h"
    GltfBuilder b;
#include "src/core/shading/features.h"
    const int plain = b.addMaterial(Json::object());
#include "src/core/shading/features.h"
    const Scene s = loadWithMaterials(b, {plain}, false, "vc_none.gltf");
#include "src/core/shading/features.h"
    EXPECT_FALSE(s.meshes[0].vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
    EXPECT_FALSE(featuresOf(s).has(kFeatureColorMaterial));
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_material, TexturesGiveOneWarning) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.doc["images"] = Json::array({{{"uri", "missing.png"}}});
#include "src/core/shading/features.h"
  b.doc["textures"] = Json::array({{{"source", 0}}});
#include "src/core/shading/features.h"
  const int a = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
#include "src/core/shading/features.h"
  const int c = b.addMaterial({{"emissiveTexture", {{"index", 0}}}});
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {a, c}, false, "textures.gltf");
#include "src/core/shading/features.h"
  EXPECT_EQ(countWarnings(s, "textures are ignored"), 1);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_state, DefaultsWithoutTheRootExtension) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {-1}, false, "state_defaults.gltf");
#include "src/core/shading/features.h"
  const SceneState& st = s.state;
#include "src/core/shading/features.h"
  EXPECT_TRUE(st.lighting);
#include "src/core/shading/features.h"
  expectNear(st.lightModelAmbient, {0.2, 0.2, 0.2, 1});
#include "src/core/shading/features.h"
  EXPECT_FALSE(st.localViewer);
#include "src/core/shading/features.h"
  EXPECT_FALSE(st.twoSide);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.specular, SpecularModel::Blinn);
#include "src/core/shading/features.h"
  EXPECT_FALSE(st.colorMaterial.enabled);
#include "src/core/shading/features.h"
  EXPECT_TRUE(st.normalize);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.provokingVertex, ProvokingVertex::Last);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.mode, FogMode::None);
#include "src/core/shading/features.h"
  expectNear(st.background, {0, 0, 0});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_state, EveryKeyIsRead) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.rootExtension() = {{"lighting", false},
#include "src/core/shading/features.h"
                       {"lightModel", {{"ambient", {0.1, 0.2, 0.3, 1}}, {"localViewer", true}, {"twoSide", true}}},
#include "src/core/shading/features.h"
                       {"specular", "phong"},
#include "src/core/shading/features.h"
                       {"colorMaterial", Json::object()},
#include "src/core/shading/features.h"
                       {"normalize", false},
#include "src/core/shading/features.h"
                       {"provokingVertex", "first"},
#include "src/core/shading/features.h"
                       {"fog", {{"mode", "linear"}, {"color", {0.5, 0.6, 0.7}}, {"start", 2}, {"end", 8},
#include "src/core/shading/features.h"
                                {"density", 0.5}, {"distance", "radial"}}},
#include "src/core/shading/features.h"
                       {"background", {0.1, 0.2, 0.3}}};
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {-1}, false, "state_all.gltf");
#include "src/core/shading/features.h"
  const SceneState& st = s.state;
#include "src/core/shading/features.h"
  EXPECT_FALSE(st.lighting);
#include "src/core/shading/features.h"
  expectNear(st.lightModelAmbient, {0.1, 0.2, 0.3, 1});
#include "src/core/shading/features.h"
  EXPECT_TRUE(st.localViewer);
#include "src/core/shading/features.h"
  EXPECT_TRUE(st.twoSide);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.specular, SpecularModel::Phong);
#include "src/core/shading/features.h"
  EXPECT_TRUE(st.colorMaterial.enabled);  // present = enabled, GL's default face and mode
#include "src/core/shading/features.h"
  EXPECT_EQ(st.colorMaterial.face, Face::FrontAndBack);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.colorMaterial.mode, ColorMaterialMode::AmbientAndDiffuse);
#include "src/core/shading/features.h"
  EXPECT_FALSE(st.normalize);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.provokingVertex, ProvokingVertex::First);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.mode, FogMode::Linear);
#include "src/core/shading/features.h"
  expectNear(st.fog.color, {0.5, 0.6, 0.7});
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.start, 2.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.end, 8.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.density, 0.5);
#include "src/core/shading/features.h"
  EXPECT_EQ(st.fog.distance, FogDistance::Radial);
#include "src/core/shading/features.h"
  expectNear(st.background, {0.1, 0.2, 0.3});
#include "src/core/shading/features.h"
  for (Feature f : {kFeatureLocalViewer, kFeatureTwoSide, kFeaturePhongSpecular, kFeatureFog,
#include "src/core/shading/features.h"
                    kFeatureUnnormalized, kFeatureColorMaterial})
#include "src/core/shading/features.h"
    EXPECT_TRUE(featuresOf(s).has(f)) << f;
#include "src/core/shading/features.h"
  EXPECT_FALSE(featuresOf(s).has(kFeatureLighting));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_state, FogModesAndDefaults) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.rootExtension()["fog"] = {{"mode", "depthcue"}, {"near", 1}, {"far", 5}, {"nearScale", 0.9}, {"farScale", 0.1}};
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {-1}, false, "fog_depthcue.gltf");
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.mode, FogMode::DepthCue);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.nearDistance, 1.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.farDistance, 5.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.nearScale, 0.9);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.farScale, 0.1);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.state.fog.distance, FogDistance::EyePlane);
#include "src/core/shading/features.h"
  GltfBuilder e;
#include "src/core/shading/features.h"
  e.rootExtension()["fog"] = {{"mode", "exp2"}};
#include "src/core/shading/features.h"
  const Scene x = loadWithMaterials(e, {-1}, false, "fog_exp2.gltf");
#include "src/core/shading/features.h"
  EXPECT_EQ(x.state.fog.mode, FogMode::Exp2);
#include "src/core/shading/features.h"
  EXPECT_EQ(x.state.fog.density, 1.0);
#include "src/core/shading/features.h"
  expectNear(x.state.fog.color, {0, 0, 0});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_state, UnknownKeysWarnAsLikelyTypos) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.rootExtension()["lightnig"] = false;
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {-1}, false, "typo.gltf");
#include "src/core/shading/features.h"
  EXPECT_TRUE(hasWarning(s, "'lightnig'"));
#include "src/core/shading/features.h"
  EXPECT_TRUE(s.state.lighting);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
// ---- polygons ----
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_polygons, FanTrianglesBecomePolygonsWithFirstVertexProvoking) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  b.rootExtension()["provokingVertex"] = "last";  // polygons take their first vertex anyway
#include "src/core/shading/features.h"
  // A pentagon (0..4) and a triangle (5..7), written as the fan triangles.
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -2, 2, 0, -2, 3, 1, -2, 1, 3, -2, -1, 1, -2,  //
#include "src/core/shading/features.h"
                             5, 0, -2, 6, 0, -2, 5, 1, -2});
#include "src/core/shading/features.h"
  const int ind = b.addIndices({0, 1, 2, 0, 2, 3, 0, 3, 4, 5, 6, 7});
#include "src/core/shading/features.h"
  const int counts = b.addIndices32({5, 3});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind},
#include "src/core/shading/features.h"
                                              {"extensions", {{kFF, {{"polygons", counts}}}}}}}))}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "polygons_fan.gltf");
#include "src/core/shading/features.h"
  const Mesh& m = s.meshes.at(0);
#include "src/core/shading/features.h"
  ASSERT_EQ(m.polygons.size(), 2u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[0].count, 5u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[0].firstTriangle, 0u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].first, 5u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].count, 3u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].firstTriangle, 3u);
#include "src/core/shading/features.h"
  const std::vector<std::uint32_t> expected = {0, 1, 2, 3, 4, 5, 6, 7};
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygonVertices, expected);
#include "src/core/shading/features.h"
  ASSERT_EQ(m.triangles.size(), 4u);
#include "src/core/shading/features.h"
  for (const Triangle& t : m.triangles) EXPECT_EQ(t.provoking, 0u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[2].v[1], 3u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[2].v[2], 4u);
#include "src/core/shading/features.h"
  EXPECT_TRUE(featuresOf(s).has(kFeaturePolygons));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_polygons, ConsecutiveVertexListsAreAcceptedToo) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  // A quad and a pentagon, each polygon's vertices listed once: 4 + 5 = 9 elements (the fan
#include "src/core/shading/features.h"
  // form would need 6 + 9 = 15).
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -2, 1, 0, -2, 1, 1, -2, 0, 1, -2,  //
#include "src/core/shading/features.h"
                             0, 0, -3, 2, 0, -3, 3, 1, -3, 1, 3, -3, -1, 1, -3});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
#include "src/core/shading/features.h"
                                              {"extensions", {{kFF, {{"polygons", b.addIndices32({4, 5})}}}}}}}))}});
#include "src/core/shading/features.h"
  const Mesh m = load(b, "polygons_consecutive.gltf").meshes.at(0);
#include "src/core/shading/features.h"
  ASSERT_EQ(m.polygons.size(), 2u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].first, 4u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].count, 5u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygons[1].firstTriangle, 2u);
#include "src/core/shading/features.h"
  ASSERT_EQ(m.triangles.size(), 2u + 3u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[4].v[0], 4u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[4].v[1], 7u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[4].v[2], 8u);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_polygons, MirroredNodeReversesPolygonsKeepingTheFirstVertex) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -2, 1, 0, -2, 1, 1, -2, 0, 1, -2});
#include "src/core/shading/features.h"
  const int ind = b.addIndices({0, 1, 2, 0, 2, 3});
#include "src/core/shading/features.h"
  b.addNode({{"scale", {-1, 1, 1}},
#include "src/core/shading/features.h"
             {"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind},
#include "src/core/shading/features.h"
                                              {"extensions", {{kFF, {{"polygons", b.addIndices32({4})}}}}}}}))}});
#include "src/core/shading/features.h"
  const Mesh m = load(b, "polygons_mirrored.gltf").meshes.at(0);
#include "src/core/shading/features.h"
  const std::vector<std::uint32_t> expected = {0, 3, 2, 1};
#include "src/core/shading/features.h"
  EXPECT_EQ(m.polygonVertices, expected);
#include "src/core/shading/features.h"
  for (const glm::dvec3& n : m.facetNormalsEye) expectNear(n, {0, 0, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
// Builds one polygon primitive (non-indexed, consecutive vertices) from 2D points at z = -2.
#include "src/core/shading/features.h"
GltfBuilder polygonScene(const std::vector<float>& xy) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  std::vector<float> pos;
#include "src/core/shading/features.h"
  for (std::size_t i = 0; i < xy.size(); i += 2) pos.insert(pos.end(), {xy[i], xy[i + 1], -2.f});
#include "src/core/shading/features.h"
  // The fan form through indices (a lone polygon's vertex count need not be a multiple of 3).
#include "src/core/shading/features.h"
  const std::uint16_t n = std::uint16_t(xy.size() / 2);
#include "src/core/shading/features.h"
  std::vector<std::uint16_t> fan;
#include "src/core/shading/features.h"
  for (std::uint16_t i = 1; i + 1 < n; ++i) fan.insert(fan.end(), {0, i, std::uint16_t(i + 1)});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", b.addVec3(pos)}}},
#include "src/core/shading/features.h"
                                              {"indices", b.addIndices(fan)},
#include "src/core/shading/features.h"
                                              {"extensions", {{kFF, {{"polygons", b.addIndices32({n})}}}}}}}))}});
#include "src/core/shading/features.h"
  return b;
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_polygons, StarPolygonIsRefusedAndCollinearVertexAccepted) {
#include "src/core/shading/features.h"
  // A pentagram: every turn is to the left, but the outline winds twice.
#include "src/core/shading/features.h"
  std::vector<float> star;
#include "src/core/shading/features.h"
  for (int k = 0; k < 5; ++k) {
#include "src/core/shading/features.h"
    const double a = 2 * M_PI * (2 * k) / 5;
#include "src/core/shading/features.h"
    star.insert(star.end(), {float(std::cos(a)), float(std::sin(a))});
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  const InputError e = loadError(polygonScene(star), "polygon_star.gltf");
#include "src/core/shading/features.h"
  EXPECT_EQ(e.where(), "meshes[0].primitives[0].extensions.SHADELAB_fixed_function.polygons");
#include "src/core/shading/features.h"
  EXPECT_NE(std::string(e.what()).find("wind"), std::string::npos) << e.what();
#include "src/core/shading/features.h"
  // A square with an extra vertex in the middle of one edge is still convex; so is a huge one.
#include "src/core/shading/features.h"
  EXPECT_NO_THROW(load(polygonScene({0, 0, 1, 0, 2, 0, 2, 2, 0, 2}), "polygon_collinear.gltf"));
#include "src/core/shading/features.h"
  EXPECT_NO_THROW(load(polygonScene({1e6f, 1e6f, 1e6f + 1, 1e6f, 1e6f + 1, 1e6f + 1, 1e6f, 1e6f + 1}),
#include "src/core/shading/features.h"
                       "polygon_far.gltf"));
#include "src/core/shading/features.h"
  // Clockwise (back-facing) convex polygons are fine.
#include "src/core/shading/features.h"
  EXPECT_NO_THROW(load(polygonScene({0, 0, 0, 1, 1, 1, 1, 0}), "polygon_cw.gltf"));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
// ---- exact surfaces ----
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_surfaces, EveryTypeIsReadInModelSpace) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int mesh = b.addMesh(Json::array({b.triangle()}));
  // A bilinear surface needs quads: a unit square as the triangle pair (0, 1, 2), (0, 2, 3).
  const int quad = b.addMesh(Json::array({{{"attributes", {{"POSITION", b.addVec3({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0})}}},
                                           {"indices", b.addIndices({0, 1, 2, 0, 2, 3})}}}));
#include "src/core/shading/features.h"
  auto node = [&](const Json& surface, int nodeMesh = -1) {
#include "src/core/shading/features.h"
    b.addNode({{"mesh", nodeMesh < 0 ? mesh : nodeMesh}, {"translation", {0, 0, -5}},
               {"extensions", {{kFF, {{"surface", surface}}}}}});
#include "src/core/shading/features.h"
  };
#include "src/core/shading/features.h"
  node({{"type", "sphere"}, {"center", {1, 2, 3}}, {"radius", 0.5}});
#include "src/core/shading/features.h"
  node({{"type", "cylinder"}, {"axis", {0, 0, 2}}, {"radius", 0.25}, {"height", 3}});
#include "src/core/shading/features.h"
  node({{"type", "torus"}, {"center", {0, 1, 0}}, {"major", 2}, {"minor", 0.5}});
#include "src/core/shading/features.h"
  node({{"type", "bilinear"}}, quad);
#include "src/core/shading/features.h"
  node({{"type", "subdivision"}});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", mesh}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "surfaces.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 6u);
#include "src/core/shading/features.h"
  const Surface& sp = *s.meshes[0].surface;
#include "src/core/shading/features.h"
  EXPECT_EQ(sp.type, Surface::Type::Sphere);
#include "src/core/shading/features.h"
  expectNear(sp.center, {1, 2, 3});
#include "src/core/shading/features.h"
  EXPECT_EQ(sp.radius, 0.5);
#include "src/core/shading/features.h"
  const Surface& cy = *s.meshes[1].surface;
#include "src/core/shading/features.h"
  EXPECT_EQ(cy.type, Surface::Type::Cylinder);
#include "src/core/shading/features.h"
  expectNear(cy.axis, {0, 0, 1});  // normalised
#include "src/core/shading/features.h"
  expectNear(cy.center, {0, 0, 0});
#include "src/core/shading/features.h"
  EXPECT_EQ(cy.radius, 0.25);
#include "src/core/shading/features.h"
  EXPECT_EQ(cy.height, 3.0);
#include "src/core/shading/features.h"
  const Surface& to = *s.meshes[2].surface;
#include "src/core/shading/features.h"
  EXPECT_EQ(to.type, Surface::Type::Torus);
#include "src/core/shading/features.h"
  expectNear(to.axis, {0, 1, 0});  // default axis
#include "src/core/shading/features.h"
  EXPECT_EQ(to.majorRadius, 2.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(to.minorRadius, 0.5);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes[3].surface->type, Surface::Type::Bilinear);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes[4].surface->type, Surface::Type::Subdivision);
#include "src/core/shading/features.h"
  EXPECT_FALSE(s.meshes[5].surface.has_value());
#include "src/core/shading/features.h"
  EXPECT_TRUE(featuresOf(s).has(kFeatureExactSurfaces));
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
// §2.2: a bilinear surface's quads may come as a strip's triangle pairs, and a mirrored node
// rewinds them without breaking the pairs. (tests/data/broken/ has the meshes refused.)
TEST(scene_surfaces, BilinearQuadsFromAStripOnPlainAndMirroredNodesLoad) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int strip = b.addMesh(Json::array(
      {{{"attributes", {{"POSITION", b.addVec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})}}}, {"mode", 5}}}));
  const Json bilinear = {{kFF, {{"surface", {{"type", "bilinear"}}}}}};
  b.addNode({{"mesh", strip}, {"translation", {0, 0, -5}}, {"extensions", bilinear}});
  b.addNode({{"mesh", strip}, {"translation", {0, 0, -5}}, {"scale", {-1, 1, 1}}, {"extensions", bilinear}});
  const Scene s = load(b, "bilinear_strip.gltf");
  ASSERT_EQ(s.meshes.size(), 2u);
  for (const Mesh& m : s.meshes) {
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_TRUE(quadOfTrianglePair(m.triangles[0], m.triangles[1]).has_value()) << m.name;
  }
}

// ---- feature mask ----
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_features, DiffuseOnlyDirectionalSceneNeedsNoSpecularAttenuationOrSpot) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  const int sun = b.addLight({{"type", "directional"}});
#include "src/core/shading/features.h"
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", sun}}}}}});
#include "src/core/shading/features.h"
  const int plain = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.2, 0.2, 1}}}}});
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {plain}, false, "features_diffuse.gltf");
#include "src/core/shading/features.h"
  EXPECT_TRUE(featuresOf(s).has(kFeatureLighting));
#include "src/core/shading/features.h"
  for (Feature f : {kFeatureSpecular, kFeatureAttenuation, kFeatureSpot, kFeaturePositional,
#include "src/core/shading/features.h"
                    kFeatureFog, kFeatureEmission, kFeatureVertexColor, kFeatureColorMaterial,
#include "src/core/shading/features.h"
                    kFeatureAreaLights, kFeaturePolygons, kFeatureExactSurfaces})
#include "src/core/shading/features.h"
    EXPECT_FALSE(featuresOf(s).has(f)) << featuresOf(s).describe();
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_features, SpecularSpotAndAttenuationAppearWhenUsed) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  const int spot = b.addLight({{"type", "spot"}, {"spot", Json::object()}});  // glTF spot: inverse square, 45 degrees
#include "src/core/shading/features.h"
  b.addNode({{"translation", {0, 0, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
#include "src/core/shading/features.h"
  const int shiny = b.addMaterial({{"extensions", {{kFF, {{"specular", {1, 1, 1, 1}}, {"shininess", 16}}}}}});
#include "src/core/shading/features.h"
  const Scene s = loadWithMaterials(b, {shiny}, false, "features_spot.gltf");
#include "src/core/shading/features.h"
  for (Feature f : {kFeatureSpecular, kFeatureAttenuation, kFeatureSpot, kFeaturePositional})
#include "src/core/shading/features.h"
    EXPECT_TRUE(featuresOf(s).has(f)) << featuresOf(s).describe();
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
}  // namespace
#include "src/core/shading/features.h"
}  // namespace shadelab
#include "src/core/shading/features.h"
