// Materials (§3), root scene state (§5), polygons (§2.1), exact surfaces (§2.2) and the
// feature mask the loader computes.
#include <gtest/gtest.h>

#include "src/core/shading/features.h"
#include "tests/scene/loader_test_util.h"

namespace shadelab {
namespace {

using namespace test;

constexpr const char* kFF = "SHADELAB_fixed_function";

// One triangle primitive per material (-1: none), optionally with COLOR_0.
Scene loadWithMaterials(GltfBuilder& b, const std::vector<int>& materials, bool colors,
                        const std::string& name) {
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
  const int col = b.addVec4({1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1});
  Json prims = Json::array();
  for (int m : materials) {
    Json p = {{"attributes", {{"POSITION", pos}}}};
    if (colors) p["attributes"]["COLOR_0"] = col;
    if (m >= 0) p["material"] = m;
    prims.push_back(p);
  }
  b.addNode({{"mesh", b.addMesh(prims)}});
  return load(b, name);
}

TEST(scene_material, PlainGltfMapsBaseColorAndEmission) {
  GltfBuilder b;
  const int m = b.addMaterial({{"name", "paint"},
                               {"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}}},
                               {"emissiveFactor", {0.5, 0.6, 0.7}},
                               {"doubleSided", true}});
  const int bare = b.addMaterial(Json::object());
  const Scene s = loadWithMaterials(b, {m, bare, -1}, false, "mat_plain.gltf");
  const Material& p = s.materials.at(0);
  EXPECT_EQ(p.name, "paint");
  EXPECT_FALSE(p.hasExtension);
  EXPECT_TRUE(p.doubleSided);
  for (const MaterialFace* f : {&p.front, &p.back}) {
    expectNear(f->ambient, {0.1, 0.2, 0.3, 0.4});
    expectNear(f->diffuse, {0.1, 0.2, 0.3, 0.4});
    expectNear(f->specular, {0, 0, 0, 1});
    expectNear(f->emission, {0.5, 0.6, 0.7, 1});
    EXPECT_EQ(f->shininess, 0.0);
  }
  const Material& d = s.materials.at(1);  // glTF defaults: white, no emission, single-sided
  expectNear(d.front.diffuse, {1, 1, 1, 1});
  expectNear(d.front.emission, {0, 0, 0, 1});
  EXPECT_FALSE(d.doubleSided);
  // No material: the GL default material.
  EXPECT_EQ(s.meshes.at(2).material, -1);
  const Material& gl = materialOf(s, s.meshes[2]);
  expectNear(gl.front.ambient, {0.2, 0.2, 0.2, 1});
  expectNear(gl.front.diffuse, {0.8, 0.8, 0.8, 1});
  expectNear(gl.front.specular, {0, 0, 0, 1});
  expectNear(gl.front.emission, {0, 0, 0, 1});
  EXPECT_EQ(gl.front.shininess, 0.0);
}

// KHR_materials_emissive_strength multiplies a plain material's emissiveFactor (the file
// may list it in extensionsRequired); a fixed-function material takes its emission from its
// own extension, so there the strength is unused, with a warning.
TEST(scene_material, EmissiveStrengthScalesThePlainEmission) {
  GltfBuilder b;
  const Json strength = {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}};
  const int plain = b.addMaterial({{"emissiveFactor", {0.5, 0.25, 0.0}}, {"extensions", strength}});
  Json ff = strength;
  ff[kFF] = {{"emission", {0.1, 0.2, 0.3, 1.0}}};
  const int fixed = b.addMaterial({{"emissiveFactor", {0.5, 0.25, 0.0}}, {"extensions", ff}});
  b.doc["extensionsRequired"] = {"KHR_materials_emissive_strength"};
  const Scene s = loadWithMaterials(b, {plain, fixed}, false, "mat_emissive_strength.gltf");
  for (const MaterialFace* f : {&s.materials.at(0).front, &s.materials.at(0).back})
    expectNear(f->emission, {2.0, 1.0, 0.0, 1.0});
  expectNear(s.materials.at(1).front.emission, {0.1, 0.2, 0.3, 1.0});
  EXPECT_EQ(countWarnings(
                s, "materials[1].extensions.KHR_materials_emissive_strength.emissiveStrength is not used"),
            1);
  EXPECT_EQ(countWarnings(s, "materials[0].extensions.KHR_materials_emissive_strength"), 0);
}

TEST(scene_material, ExtensionFrontBackShorthandAndGlDefaults) {
  GltfBuilder b;
  const int both = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}},
                                  {"extensions",
                                   {{kFF,
                                     {{"front",
                                       {{"ambient", {0.2, 0, 0, 1}},
                                        {"diffuse", {1, 0, 0, 1}},
                                        {"specular", {1, 1, 1, 1}},
                                        {"shininess", 32}}},
                                      {"back", {{"diffuse", {0, 0, 1, 1}}}}}}}}});
  const int shorthand = b.addMaterial(
      {{"extensions",
        {{kFF, {{"diffuse", {0, 1, 0, 1}}, {"emission", {0.1, 0.1, 0.1, 1}}, {"shininess", 200}}}}}});
  const int empty = b.addMaterial({{"extensions", {{kFF, Json::object()}}}});
  const Scene s = loadWithMaterials(b, {both, shorthand, empty}, false, "mat_ext.gltf");
  const Material& m = s.materials.at(0);
  EXPECT_TRUE(m.hasExtension);
  expectNear(m.front.ambient, {0.2, 0, 0, 1});
  expectNear(m.front.diffuse, {1, 0, 0, 1});
  expectNear(m.front.specular, {1, 1, 1, 1});
  expectNear(m.front.emission, {0, 0, 0, 1});  // GL default
  EXPECT_EQ(m.front.shininess, 32.0);
  expectNear(m.back.diffuse, {0, 0, 1, 1});
  expectNear(m.back.ambient, {0.2, 0, 0, 1});  // from front
  expectNear(m.back.specular, {1, 1, 1, 1});
  EXPECT_EQ(m.back.shininess, 32.0);
  const Material& sh = s.materials.at(1);
  for (const MaterialFace* f : {&sh.front, &sh.back}) {
    expectNear(f->diffuse, {0, 1, 0, 1});
    expectNear(f->emission, {0.1, 0.1, 0.1, 1});
    expectNear(f->ambient, {0.2, 0.2, 0.2, 1});
    expectNear(f->specular, {0, 0, 0, 1});
    EXPECT_EQ(f->shininess, 200.0);  // beyond GL's 128 is allowed up to 1e6
  }
  const Material& e = s.materials.at(2);
  expectNear(e.front.ambient, {0.2, 0.2, 0.2, 1});
  expectNear(e.front.diffuse, {0.8, 0.8, 0.8, 1});
  expectNear(e.back.diffuse, {0.8, 0.8, 0.8, 1});
  EXPECT_TRUE(featuresOf(s).has(kFeatureEmission));
}

TEST(scene_material, VertexColourDrivesOnlyPlainMaterialsWithoutColorMaterial) {
  {
    GltfBuilder b;
    const int plain = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}});
    const int ext = b.addMaterial({{"extensions", {{kFF, {{"diffuse", {1, 1, 1, 1}}}}}}});
    const Scene s = loadWithMaterials(b, {plain, ext, -1}, true, "vc_rule.gltf");
    EXPECT_TRUE(s.meshes[0].vertexColorDrivesMaterial);
    EXPECT_FALSE(s.meshes[1].vertexColorDrivesMaterial);
    EXPECT_FALSE(s.meshes[2].vertexColorDrivesMaterial);
    expectNear(s.meshes[0].colors[0], {0.5, 0, 0, 1});  // baseColorFactor * COLOR_0
    expectNear(s.meshes[2].colors[1], {0, 1, 0, 1});    // no material: factor 1
    EXPECT_TRUE(featuresOf(s).has(kFeatureColorMaterial));
    EXPECT_TRUE(featuresOf(s).has(kFeatureVertexColor));
  }
  {
    GltfBuilder b;
    b.rootExtension()["colorMaterial"] = {{"face", "front"}, {"mode", "diffuse"}};
    const int plain = b.addMaterial(Json::object());
    const Scene s = loadWithMaterials(b, {plain}, true, "vc_colormaterial.gltf");
    EXPECT_FALSE(s.meshes[0].vertexColorDrivesMaterial);
    EXPECT_TRUE(s.state.colorMaterial.enabled);
    EXPECT_EQ(s.state.colorMaterial.face, Face::Front);
    EXPECT_EQ(s.state.colorMaterial.mode, ColorMaterialMode::Diffuse);
  }
  {
    GltfBuilder b;
    const int plain = b.addMaterial(Json::object());
    const Scene s = loadWithMaterials(b, {plain}, false, "vc_none.gltf");
    EXPECT_FALSE(s.meshes[0].vertexColorDrivesMaterial);
    EXPECT_FALSE(featuresOf(s).has(kFeatureColorMaterial));
  }
}

TEST(scene_material, TexturesGiveOneWarning) {
  GltfBuilder b;
  b.doc["images"] = Json::array({{{"uri", "missing.png"}}});
  b.doc["textures"] = Json::array({{{"source", 0}}});
  const int a = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  const int c = b.addMaterial({{"emissiveTexture", {{"index", 0}}}});
  const Scene s = loadWithMaterials(b, {a, c}, false, "textures.gltf");
  EXPECT_EQ(countWarnings(s, "textures are ignored"), 1);
}

TEST(scene_state, DefaultsWithoutTheRootExtension) {
  GltfBuilder b;
  const Scene s = loadWithMaterials(b, {-1}, false, "state_defaults.gltf");
  const SceneState& st = s.state;
  EXPECT_TRUE(st.lighting);
  expectNear(st.lightModelAmbient, {0.2, 0.2, 0.2, 1});
  EXPECT_FALSE(st.localViewer);
  EXPECT_FALSE(st.twoSide);
  EXPECT_EQ(st.specular, SpecularModel::Blinn);
  EXPECT_FALSE(st.colorMaterial.enabled);
  EXPECT_TRUE(st.normalize);
  EXPECT_EQ(st.provokingVertex, ProvokingVertex::Last);
  EXPECT_EQ(st.fog.mode, FogMode::None);
  expectNear(st.background, {0, 0, 0});
}

TEST(scene_state, EveryKeyIsRead) {
  GltfBuilder b;
  b.rootExtension() = {
      {"lighting", false},
      {"lightModel", {{"ambient", {0.1, 0.2, 0.3, 1}}, {"localViewer", true}, {"twoSide", true}}},
      {"specular", "phong"},
      {"colorMaterial", Json::object()},
      {"normalize", false},
      {"provokingVertex", "first"},
      {"fog",
       {{"mode", "linear"},
        {"color", {0.5, 0.6, 0.7}},
        {"start", 2},
        {"end", 8},
        {"density", 0.5},
        {"distance", "radial"}}},
      {"background", {0.1, 0.2, 0.3}}};
  const Scene s = loadWithMaterials(b, {-1}, false, "state_all.gltf");
  const SceneState& st = s.state;
  EXPECT_FALSE(st.lighting);
  expectNear(st.lightModelAmbient, {0.1, 0.2, 0.3, 1});
  EXPECT_TRUE(st.localViewer);
  EXPECT_TRUE(st.twoSide);
  EXPECT_EQ(st.specular, SpecularModel::Phong);
  EXPECT_TRUE(st.colorMaterial.enabled);  // present = enabled, GL's default face and mode
  EXPECT_EQ(st.colorMaterial.face, Face::FrontAndBack);
  EXPECT_EQ(st.colorMaterial.mode, ColorMaterialMode::AmbientAndDiffuse);
  EXPECT_FALSE(st.normalize);
  EXPECT_EQ(st.provokingVertex, ProvokingVertex::First);
  EXPECT_EQ(st.fog.mode, FogMode::Linear);
  expectNear(st.fog.color, {0.5, 0.6, 0.7});
  EXPECT_EQ(st.fog.start, 2.0);
  EXPECT_EQ(st.fog.end, 8.0);
  EXPECT_EQ(st.fog.density, 0.5);
  EXPECT_EQ(st.fog.distance, FogDistance::Radial);
  expectNear(st.background, {0.1, 0.2, 0.3});
  for (Feature f : {kFeatureLocalViewer, kFeatureTwoSide, kFeaturePhongSpecular, kFeatureFog,
                    kFeatureUnnormalized, kFeatureColorMaterial})
    EXPECT_TRUE(featuresOf(s).has(f)) << f;
  EXPECT_FALSE(featuresOf(s).has(kFeatureLighting));
}

TEST(scene_state, FogModesAndDefaults) {
  GltfBuilder b;
  b.rootExtension()["fog"] = {
      {"mode", "depthcue"}, {"near", 1}, {"far", 5}, {"nearScale", 0.9}, {"farScale", 0.1}};
  const Scene s = loadWithMaterials(b, {-1}, false, "fog_depthcue.gltf");
  EXPECT_EQ(s.state.fog.mode, FogMode::DepthCue);
  EXPECT_EQ(s.state.fog.nearDistance, 1.0);
  EXPECT_EQ(s.state.fog.farDistance, 5.0);
  EXPECT_EQ(s.state.fog.nearScale, 0.9);
  EXPECT_EQ(s.state.fog.farScale, 0.1);
  EXPECT_EQ(s.state.fog.distance, FogDistance::EyePlane);
  GltfBuilder e;
  e.rootExtension()["fog"] = {{"mode", "exp2"}};
  const Scene x = loadWithMaterials(e, {-1}, false, "fog_exp2.gltf");
  EXPECT_EQ(x.state.fog.mode, FogMode::Exp2);
  EXPECT_EQ(x.state.fog.density, 1.0);
  expectNear(x.state.fog.color, {0, 0, 0});
}

TEST(scene_state, UnknownKeysWarnAsLikelyTypos) {
  GltfBuilder b;
  b.rootExtension()["lightnig"] = false;
  const Scene s = loadWithMaterials(b, {-1}, false, "typo.gltf");
  EXPECT_TRUE(hasWarning(s, "'lightnig'"));
  EXPECT_TRUE(s.state.lighting);
}

// ---- polygons ----

TEST(scene_polygons, FanTrianglesBecomePolygonsWithFirstVertexProvoking) {
  GltfBuilder b;
  addIdentityCamera(b);
  b.rootExtension()["provokingVertex"] = "last";  // polygons take their first vertex anyway
  // A pentagon (0..4) and a triangle (5..7), written as the fan triangles.
  const int pos = b.addVec3({0, 0, -2, 2, 0, -2, 3, 1, -2, 1, 3, -2, -1, 1, -2,  //
                             5, 0, -2, 6, 0, -2, 5, 1, -2});
  const int ind = b.addIndices({0, 1, 2, 0, 2, 3, 0, 3, 4, 5, 6, 7});
  const int counts = b.addIndices32({5, 3});
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
                                              {"indices", ind},
                                              {"extensions", {{kFF, {{"polygons", counts}}}}}}}))}});
  const Scene s = load(b, "polygons_fan.gltf");
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.polygons.size(), 2u);
  EXPECT_EQ(m.polygons[0].count, 5u);
  EXPECT_EQ(m.polygons[0].firstTriangle, 0u);
  EXPECT_EQ(m.polygons[1].first, 5u);
  EXPECT_EQ(m.polygons[1].count, 3u);
  EXPECT_EQ(m.polygons[1].firstTriangle, 3u);
  const std::vector<std::uint32_t> expected = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(m.polygonVertices, expected);
  ASSERT_EQ(m.triangles.size(), 4u);
  for (const Triangle& t : m.triangles) EXPECT_EQ(t.provoking, 0u);
  EXPECT_EQ(m.triangles[2].v[1], 3u);
  EXPECT_EQ(m.triangles[2].v[2], 4u);
  EXPECT_TRUE(featuresOf(s).has(kFeaturePolygons));
}

// The polygons extension takes counts of any unsigned integer width (§2.1), not only 32 bits.
TEST(scene_polygons, CountsOfEveryUnsignedWidthGiveTheSamePolygons) {
  for (const int width : {8, 16, 32}) {
    SCOPED_TRACE(width);
    GltfBuilder b;
    addIdentityCamera(b);
    const int pos = b.addVec3({0, 0, -2, 2, 0, -2, 2, 2, -2, 0, 2, -2, 5, 0, -2, 6, 0, -2, 5, 1, -2});
    const int ind = b.addIndices({0, 1, 2, 0, 2, 3, 4, 5, 6});
    const int counts =
        width == 8 ? b.addIndices8({4, 3}) : (width == 16 ? b.addIndices({4, 3}) : b.addIndices32({4, 3}));
    b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
                                                {"indices", ind},
                                                {"extensions", {{kFF, {{"polygons", counts}}}}}}}))}});
    const Scene s = load(b, "polygon_counts_" + std::to_string(width) + ".gltf");
    const Mesh& m = s.meshes.at(0);
    ASSERT_EQ(m.polygons.size(), 2u);
    EXPECT_EQ(m.polygons[0].count, 4u);
    EXPECT_EQ(m.polygons[1].count, 3u);
  }
  // Counts are whole numbers: a normalized accessor (4 read as 4 / 255) is refused as such.
  GltfBuilder b;
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -2, 2, 0, -2, 2, 2, -2, 0, 2, -2});
  const int ind = b.addIndices({0, 1, 2, 0, 2, 3});
  const std::uint8_t four = 4;
  const int counts = b.addAccessor(b.addView(&four, 1), 5121, 1, "SCALAR", true);
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
                                              {"indices", ind},
                                              {"extensions", {{kFF, {{"polygons", counts}}}}}}}))}});
  const InputError e = loadError(b, "polygon_counts_normalized.gltf");
  EXPECT_EQ(e.where(), "meshes[0].primitives[0].extensions.SHADELAB_fixed_function.polygons");
  EXPECT_NE(e.problem().find("SCALAR of normalized unsigned byte; polygons must be a SCALAR accessor of "
                             "unsigned byte, unsigned short or unsigned int (not normalized)"),
            std::string::npos)
      << e.what();
}

TEST(scene_polygons, ConsecutiveVertexListsAreAcceptedToo) {
  GltfBuilder b;
  addIdentityCamera(b);
  // A quad and a pentagon, each polygon's vertices listed once: 4 + 5 = 9 elements (the fan
  // form would need 6 + 9 = 15).
  const int pos = b.addVec3({0, 0, -2, 1, 0, -2, 1, 1, -2, 0, 1, -2,  //
                             0, 0, -3, 2, 0, -3, 3, 1, -3, 1, 3, -3, -1, 1, -3});
  b.addNode({{"mesh",
              b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
                                      {"extensions", {{kFF, {{"polygons", b.addIndices32({4, 5})}}}}}}}))}});
  const Mesh m = load(b, "polygons_consecutive.gltf").meshes.at(0);
  ASSERT_EQ(m.polygons.size(), 2u);
  EXPECT_EQ(m.polygons[1].first, 4u);
  EXPECT_EQ(m.polygons[1].count, 5u);
  EXPECT_EQ(m.polygons[1].firstTriangle, 2u);
  ASSERT_EQ(m.triangles.size(), 2u + 3u);
  EXPECT_EQ(m.triangles[4].v[0], 4u);
  EXPECT_EQ(m.triangles[4].v[1], 7u);
  EXPECT_EQ(m.triangles[4].v[2], 8u);
}

TEST(scene_polygons, MirroredNodeReversesPolygonsKeepingTheFirstVertex) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -2, 1, 0, -2, 1, 1, -2, 0, 1, -2});
  const int ind = b.addIndices({0, 1, 2, 0, 2, 3});
  b.addNode(
      {{"scale", {-1, 1, 1}},
       {"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}},
                                        {"indices", ind},
                                        {"extensions", {{kFF, {{"polygons", b.addIndices32({4})}}}}}}}))}});
  const Mesh m = load(b, "polygons_mirrored.gltf").meshes.at(0);
  const std::vector<std::uint32_t> expected = {0, 3, 2, 1};
  EXPECT_EQ(m.polygonVertices, expected);
  for (const glm::dvec3& n : m.facetNormalsEye) expectNear(n, {0, 0, 1});
}

// Builds one polygon primitive (non-indexed, consecutive vertices) from 2D points at z = -2.
GltfBuilder polygonScene(const std::vector<float>& xy) {
  GltfBuilder b;
  addIdentityCamera(b);
  std::vector<float> pos;
  for (std::size_t i = 0; i < xy.size(); i += 2) pos.insert(pos.end(), {xy[i], xy[i + 1], -2.f});
  // The fan form through indices (a lone polygon's vertex count need not be a multiple of 3).
  const std::uint16_t n = std::uint16_t(xy.size() / 2);
  std::vector<std::uint16_t> fan;
  for (std::uint16_t i = 1; i + 1 < n; ++i) fan.insert(fan.end(), {0, i, std::uint16_t(i + 1)});
  b.addNode(
      {{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", b.addVec3(pos)}}},
                                        {"indices", b.addIndices(fan)},
                                        {"extensions", {{kFF, {{"polygons", b.addIndices32({n})}}}}}}}))}});
  return b;
}

TEST(scene_polygons, StarPolygonIsRefusedAndCollinearVertexAccepted) {
  // A pentagram: every turn is to the left, but the outline winds twice.
  std::vector<float> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * M_PI * (2 * k) / 5;
    star.insert(star.end(), {float(std::cos(a)), float(std::sin(a))});
  }
  const InputError e = loadError(polygonScene(star), "polygon_star.gltf");
  EXPECT_EQ(e.where(), "meshes[0].primitives[0].extensions.SHADELAB_fixed_function.polygons");
  EXPECT_NE(std::string(e.what()).find("wind"), std::string::npos) << e.what();
  // A square with an extra vertex in the middle of one edge is still convex; so is a huge one.
  EXPECT_NO_THROW(load(polygonScene({0, 0, 1, 0, 2, 0, 2, 2, 0, 2}), "polygon_collinear.gltf"));
  EXPECT_NO_THROW(load(polygonScene({1e6f, 1e6f, 1e6f + 1, 1e6f, 1e6f + 1, 1e6f + 1, 1e6f, 1e6f + 1}),
                       "polygon_far.gltf"));
  // Clockwise (back-facing) convex polygons are fine.
  EXPECT_NO_THROW(load(polygonScene({0, 0, 0, 1, 1, 1, 1, 0}), "polygon_cw.gltf"));
}

// ---- exact surfaces ----

TEST(scene_surfaces, EveryTypeIsReadInModelSpace) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int mesh = b.addMesh(Json::array({b.triangle()}));
  // A bilinear surface needs quads: a unit square as the triangle pair (0, 1, 2), (0, 2, 3).
  const int quad =
      b.addMesh(Json::array({{{"attributes", {{"POSITION", b.addVec3({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0})}}},
                              {"indices", b.addIndices({0, 1, 2, 0, 2, 3})}}}));
  auto node = [&](const Json& surface, int nodeMesh = -1) {
    b.addNode({{"mesh", nodeMesh < 0 ? mesh : nodeMesh},
               {"translation", {0, 0, -5}},
               {"extensions", {{kFF, {{"surface", surface}}}}}});
  };
  node({{"type", "sphere"}, {"center", {1, 2, 3}}, {"radius", 0.5}});
  node({{"type", "cylinder"}, {"axis", {0, 0, 2}}, {"radius", 0.25}, {"height", 3}});
  node({{"type", "torus"}, {"center", {0, 1, 0}}, {"major", 2}, {"minor", 0.5}});
  node({{"type", "bilinear"}}, quad);
  node({{"type", "subdivision"}});
  b.addNode({{"mesh", mesh}});
  const Scene s = load(b, "surfaces.gltf");
  ASSERT_EQ(s.meshes.size(), 6u);
  const Surface& sp = *s.meshes[0].surface;
  EXPECT_EQ(sp.type, Surface::Type::Sphere);
  expectNear(sp.center, {1, 2, 3});
  EXPECT_EQ(sp.radius, 0.5);
  const Surface& cy = *s.meshes[1].surface;
  EXPECT_EQ(cy.type, Surface::Type::Cylinder);
  expectNear(cy.axis, {0, 0, 1});  // normalised
  expectNear(cy.center, {0, 0, 0});
  EXPECT_EQ(cy.radius, 0.25);
  EXPECT_EQ(cy.height, 3.0);
  const Surface& to = *s.meshes[2].surface;
  EXPECT_EQ(to.type, Surface::Type::Torus);
  expectNear(to.axis, {0, 1, 0});  // default axis
  EXPECT_EQ(to.majorRadius, 2.0);
  EXPECT_EQ(to.minorRadius, 0.5);
  EXPECT_EQ(s.meshes[3].surface->type, Surface::Type::Bilinear);
  EXPECT_EQ(s.meshes[4].surface->type, Surface::Type::Subdivision);
  EXPECT_FALSE(s.meshes[5].surface.has_value());
  EXPECT_TRUE(featuresOf(s).has(kFeatureExactSurfaces));
}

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

TEST(scene_features, DiffuseOnlyDirectionalSceneNeedsNoSpecularAttenuationOrSpot) {
  GltfBuilder b;
  const int sun = b.addLight({{"type", "directional"}});
  b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", sun}}}}}});
  const int plain = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.2, 0.2, 1}}}}});
  const Scene s = loadWithMaterials(b, {plain}, false, "features_diffuse.gltf");
  EXPECT_TRUE(featuresOf(s).has(kFeatureLighting));
  for (Feature f : {kFeatureSpecular, kFeatureAttenuation, kFeatureSpot, kFeaturePositional, kFeatureFog,
                    kFeatureEmission, kFeatureVertexColor, kFeatureColorMaterial, kFeatureAreaLights,
                    kFeaturePolygons, kFeatureExactSurfaces})
    EXPECT_FALSE(featuresOf(s).has(f)) << featuresOf(s).describe();
}

TEST(scene_features, SpecularSpotAndAttenuationAppearWhenUsed) {
  GltfBuilder b;
  const int spot =
      b.addLight({{"type", "spot"}, {"spot", Json::object()}});  // glTF spot: inverse square, 45 degrees
  b.addNode({{"translation", {0, 0, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
  const int shiny = b.addMaterial({{"extensions", {{kFF, {{"specular", {1, 1, 1, 1}}, {"shininess", 16}}}}}});
  const Scene s = loadWithMaterials(b, {shiny}, false, "features_spot.gltf");
  for (Feature f : {kFeatureSpecular, kFeatureAttenuation, kFeatureSpot, kFeaturePositional})
    EXPECT_TRUE(featuresOf(s).has(f)) << featuresOf(s).describe();
}

}  // namespace
}  // namespace shadelab
