// The kinds with exact surfaces (cylinder, torus, bilinear, subdivision), the object transform,
// area lights, GLB output and makeMeshScene, each written and loaded back with the scene loader
// (what the generator means is what the renderers get).
#include <cmath>
#include <cstring>
#include <functional>
#include <fstream>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "src/analysis/generate/gltf_writer.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"
#include "tests/generate/framing.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

using generate::CommonOptions;

std::string writeGltf(const nlohmann::json& gltf, const std::string& name) {
  const std::string path = (test::tempDir("generate-kinds") / (name + ".gltf")).string();
  writeTextFileAtomically(path, gltf.dump(1));
  return path;
}

std::string writeGlb(const nlohmann::json& gltf, const std::string& name) {
  const std::string path = (test::tempDir("generate-kinds") / (name + ".glb")).string();
  const generate::GltfParts parts = generate::splitEmbeddedBuffer(gltf);
  const std::vector<std::uint8_t> bytes = generate::encodeGlb(parts.json, parts.buffer);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

Scene load(const nlohmann::json& gltf, const std::string& name) {
  Scene scene = loadScene(writeGltf(gltf, name));
  EXPECT_TRUE(scene.warnings.empty()) << name << ": " << (scene.warnings.empty() ? "" : scene.warnings[0]);
  return scene;
}

glm::dvec3 eyePoint(const Mesh& m, const glm::dvec3& pModel) {
  return glm::dvec3(m.eyeFromModel * glm::dvec4(pModel, 1.0));
}

using test::expectFramed;

// The loaded vertex normals are the exact surface's normals at the vertices, in eye space.
void expectNormalsAgree(const Mesh& m, const std::function<glm::dvec3(const glm::dvec3&)>& exactModel) {
  const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
  for (std::size_t i = 0; i < m.positionsEye.size(); ++i) {
    const glm::dvec3 pModel = glm::dvec3(modelFromEye * glm::dvec4(m.positionsEye[i], 1.0));
    const glm::dvec3 nEye = glm::normalize(m.normalEyeFromModel * exactModel(pModel));
    ASSERT_NEAR(glm::dot(glm::normalize(m.normalsEye[i]), nEye), 1.0, 1e-6) << "vertex " << i;
  }
}

// ---- the new kinds ----

TEST(GenerateKinds, CylinderDeclaresItsSurface) {
  generate::CylinderOptions o;
  o.segments = 16;
  o.rings = 3;
  o.radius = 0.5;
  o.height = 3.0;
  const Scene s = load(generate::makeCylinderScene(o, {}), "cylinder");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positionsEye.size(), 16u * 4u);
  EXPECT_EQ(m.triangles.size(), 16u * 3u * 2u);
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Cylinder);
  EXPECT_EQ(m.surface->radius, 0.5);
  EXPECT_EQ(m.surface->height, 3.0);
  EXPECT_EQ(m.surface->axis, glm::dvec3(0, 1, 0));
  expectNormalsAgree(m, [](const glm::dvec3& p) { return glm::dvec3(p.x, 0.0, p.z); });
  expectFramed(s);
}

TEST(GenerateKinds, TorusDeclaresItsSurface) {
  generate::TorusOptions o;
  o.segments = 12;
  o.rings = 6;
  const Scene s = load(generate::makeTorusScene(o, {}), "torus");
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positionsEye.size(), 72u);
  EXPECT_EQ(m.triangles.size(), 144u);
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Torus);
  EXPECT_EQ(m.surface->majorRadius, 1.0);
  EXPECT_EQ(m.surface->minorRadius, 0.35);
  EXPECT_EQ(m.surface->axis, glm::dvec3(0, 0, 1));
  expectNormalsAgree(m, [](const glm::dvec3& p) {
    const glm::dvec3 ring = glm::normalize(glm::dvec3(p.x, p.y, 0.0));
    return p - ring;  // from the centre circle to the point
  });
  // Every vertex lies on the declared torus.
  const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
  for (const glm::dvec3& pEye : m.positionsEye) {
    const glm::dvec3 p = glm::dvec3(modelFromEye * glm::dvec4(pEye, 1.0));
    EXPECT_NEAR(glm::length(p - glm::normalize(glm::dvec3(p.x, p.y, 0.0))), 0.35, 1e-6);
  }
  expectFramed(s);
}

TEST(GenerateKinds, BilinearIsTwistedAndPairsIntoQuads) {
  const Scene s = load(generate::makeBilinearScene({}, {}), "bilinear");
  const Mesh& m = s.meshes[0];
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Bilinear);
  EXPECT_TRUE(m.polygons.empty()) << "non-planar quads are triangle pairs, not polygons";
  EXPECT_EQ(m.triangles.size(), 128u);
  for (std::size_t t = 0; t < m.triangles.size(); t += 2)
    EXPECT_TRUE(quadOfTrianglePair(m.triangles[t], m.triangles[t + 1]).has_value()) << t;
  // Visibly non-planar: the default saddle's vertices leave the plane z = 0 by up to 0.5.
  double far = 0.0;
  const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
  for (const glm::dvec3& pEye : m.positionsEye)
    far = std::max(far, std::abs((modelFromEye * glm::dvec4(pEye, 1.0)).z));
  EXPECT_NEAR(far, 0.5, 1e-6);
  // The normals are the patch's: the default saddle is z = u + v - 2uv - 1/2 over x = 2u - 1,
  // y = 2v - 1, flat at its centre (u = v = 1/2), so the normal there is +Z.
  const std::size_t centre = 4 * 9 + 4;
  EXPECT_NEAR(glm::length(m.normalsEye[centre] - glm::dvec3(0, 0, 1)), 0.0, 1e-6);
  expectFramed(s);
}

TEST(GenerateKinds, BilinearCornersAreThePatchCorners) {
  generate::BilinearOptions o;
  o.corners[0] = {0, 0, 0};
  o.corners[1] = {2, 0, 0};
  o.corners[2] = {2, 1, 1};
  o.corners[3] = {0, 1, 0};
  o.cellsU = 1;
  o.cellsV = 1;
  const Scene s = load(generate::makeBilinearScene(o, {}), "bilinear_single");
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.positionsEye.size(), 4u);
  const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
  const int order[4] = {0, 1, 3, 2};  // grid order (u fastest): P00, P10, P01, P11
  for (int k = 0; k < 4; ++k) {
    const glm::dvec3 p = glm::dvec3(modelFromEye * glm::dvec4(m.positionsEye[order[k]], 1.0));
    EXPECT_NEAR(glm::length(p - o.corners[k]), 0.0, 1e-6) << k;
  }
}

TEST(GenerateKinds, SubdivisionCubeCage) {
  const Scene s = load(generate::makeSubdivisionScene({}, {}), "subdivision");
  const Mesh& m = s.meshes[0];
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Subdivision);
  EXPECT_EQ(m.positionsEye.size(), 8u) << "the faces share the cage's vertices";
  ASSERT_EQ(m.polygons.size(), 6u);
  for (const Polygon& p : m.polygons) EXPECT_EQ(p.count, 4u);
  // The cube's limit normals point along its diagonals.
  const glm::dvec3 c = eyePoint(m, glm::dvec3(0.0));
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_NEAR(glm::dot(m.normalsEye[i], glm::normalize(m.positionsEye[i] - c)), 1.0, 1e-9);
  expectFramed(s);
}

// ---- the object transform ----

CommonOptions transformed() {
  CommonOptions c;
  c.transform.translation = {1.0, -2.0, 0.5};
  c.transform.rotationDegrees = {30.0, 45.0, 10.0};
  c.transform.scale = {0.5, 2.0, 1.5};
  return c;
}

// The rotation the options mean: about X, then Y, then Z.
glm::dmat3 expectedRotation(const glm::dvec3& degrees) {
  const auto about = [](double deg, const glm::dvec3& axis) {
    return glm::mat3_cast(glm::angleAxis(glm::radians(deg), axis));
  };
  return about(degrees.z, {0, 0, 1}) * about(degrees.y, {0, 1, 0}) * about(degrees.x, {1, 0, 0});
}

TEST(GenerateTransform, NodeTrsIsWrittenAndTheCameraFramesTheResult) {
  const CommonOptions c = transformed();
  const nlohmann::json gltf = generate::makeTorusScene({}, c);
  const nlohmann::json& node = gltf["nodes"][0];
  EXPECT_EQ(node["translation"], (nlohmann::json{1.0, -2.0, 0.5}));
  EXPECT_EQ(node["scale"], (nlohmann::json{0.5, 2.0, 1.5}));
  ASSERT_EQ(node["rotation"].size(), 4u);
  const Scene s = load(gltf, "torus_transformed");
  const Mesh& m = s.meshes[0];
  // The loader's world-from-model is T R S of the options.
  const glm::dmat4 worldFromEye = s.camera.worldFromEye;
  const glm::dmat4 worldFromModel = worldFromEye * m.eyeFromModel;
  const glm::dmat3 r = expectedRotation(c.transform.rotationDegrees);
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      EXPECT_NEAR(worldFromModel[col][row], r[col][row] * c.transform.scale[col], 1e-9) << col << row;
  for (int row = 0; row < 3; ++row) EXPECT_NEAR(worldFromModel[3][row], c.transform.translation[row], 1e-9);
  // The surface stays in the node's frame, and the mesh's vertices still lie on it there.
  EXPECT_EQ(m.surface->majorRadius, 1.0);
  expectFramed(s);
}

TEST(GenerateTransform, ExactSurfacesMoveWithTheNode) {
  const CommonOptions c = transformed();
  for (const char* kind : {"sphere", "cylinder", "torus"}) {
    const nlohmann::json gltf = std::string(kind) == "sphere"     ? generate::makeSphereScene({}, c)
                                : std::string(kind) == "cylinder" ? generate::makeCylinderScene({}, c)
                                                                  : generate::makeTorusScene({}, c);
    const Scene s = load(gltf, std::string(kind) + "_moved");
    const Mesh& m = s.meshes[0];
    ASSERT_TRUE(m.surface.has_value()) << kind;
    // Every vertex, carried back to the model frame by the loader's own transform, lies on the
    // declared surface: the surface moves with the node as the mesh does.
    const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
    for (const glm::dvec3& pEye : m.positionsEye) {
      const glm::dvec3 p = glm::dvec3(modelFromEye * glm::dvec4(pEye, 1.0));
      double off = 0.0;
      if (m.surface->type == Surface::Type::Sphere) off = glm::length(p) - 1.0;
      if (m.surface->type == Surface::Type::Cylinder) off = std::hypot(p.x, p.z) - 1.0;
      if (m.surface->type == Surface::Type::Torus)
        off = glm::length(p - glm::normalize(glm::dvec3(p.x, p.y, 0.0))) - 0.35;
      ASSERT_NEAR(off, 0.0, 1e-6) << kind;
    }
    // The camera looks at the transformed centre.
    const glm::dvec3 centre = eyePoint(m, glm::dvec3(0.0));
    EXPECT_NEAR(centre.x, 0.0, 1e-9) << kind;
    EXPECT_NEAR(centre.y, 0.0, 1e-9) << kind;
    expectFramed(s);
  }
}

TEST(GenerateTransform, ScaleWithoutNormalizeKeepsScaledNormals) {
  CommonOptions c;
  c.transform.scale = glm::dvec3(0.5);
  c.state.normalize = false;
  const Scene off = load(generate::makeSphereScene({}, c), "scaled_off");
  // The inverse transpose of 0.5 I is 2 I: GL without GL_NORMALIZE lights with normals of length 2.
  for (const glm::dvec3& n : off.meshes[0].normalsEye) EXPECT_NEAR(glm::length(n), 2.0, 1e-6);
  c.state.normalize = true;
  const Scene on = load(generate::makeSphereScene({}, c), "scaled_on");
  for (const glm::dvec3& n : on.meshes[0].normalsEye) EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
  expectFramed(on);
}

TEST(GenerateTransform, IdentityWritesNoTrs) {
  const nlohmann::json gltf = generate::makeGridScene({}, {});
  EXPECT_FALSE(gltf["nodes"][0].contains("translation"));
  EXPECT_FALSE(gltf["nodes"][0].contains("rotation"));
  EXPECT_FALSE(gltf["nodes"][0].contains("scale"));
}

TEST(GenerateTransform, KindDefaultsMoveWithTheObject) {
  // tvertex's point light above the T vertex and receding's camera move with the node.
  CommonOptions c;
  c.transform.translation = {5.0, 0.0, 0.0};
  const Scene t = load(generate::makeTVertexScene({}, c), "tvertex_moved");
  const Scene t0 = load(generate::makeTVertexScene({}, {}), "tvertex_still");
  const glm::dvec3 light = glm::dvec3(t.camera.worldFromEye * t.lights[0].positionEye);
  const glm::dvec3 light0 = glm::dvec3(t0.camera.worldFromEye * t0.lights[0].positionEye);
  EXPECT_NEAR(glm::length(light - light0 - glm::dvec3(5, 0, 0)), 0.0, 1e-9);
  const Scene r = load(generate::makeRecedingScene({}, c), "receding_moved");
  const Scene r0 = load(generate::makeRecedingScene({}, {}), "receding_still");
  for (std::size_t i = 0; i < r.meshes[0].positionsEye.size(); ++i)
    ASSERT_NEAR(glm::length(r.meshes[0].positionsEye[i] - r0.meshes[0].positionsEye[i]), 0.0, 1e-6);
}

TEST(GenerateTransform, BadScaleNamesTheOption) {
  CommonOptions c;
  c.transform.scale = {1.0, 0.0, 1.0};
  try {
    generate::makeSphereScene({}, c);
    FAIL() << "a zero scale was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--scale");
  }
}

// ---- area lights ----

TEST(GenerateAreaLight, FacesTheObjectAndReplacesTheDefaultLight) {
  CommonOptions c;
  c.transform.translation = {0.0, 1.0, 0.0};
  generate::AreaLightSpec a;
  a.position = {2.0, 3.0, 1.0};
  a.size = {1.0, 0.5};
  a.emulation = {3, 2};
  c.areaLights = {a};
  c.lights.attenuation = glm::dvec3(1.0, 0.0, 0.5);
  const Scene s = load(generate::makeGridScene({}, c), "area");
  EXPECT_TRUE(s.lights.empty()) << "no default punctual light beside an area light";
  ASSERT_EQ(s.areaLights.size(), 1u);
  const AreaLight& l = s.areaLights[0];
  EXPECT_EQ(l.emulationM, 3);
  EXPECT_EQ(l.emulationN, 2);
  EXPECT_NEAR(glm::length(l.uEye), 1.0, 1e-9);
  EXPECT_NEAR(glm::length(l.vEye), 0.5, 1e-9);
  EXPECT_EQ(l.pointLight.attenuation, glm::dvec3(1.0, 0.0, 0.5));
  // It shines (-Z) at the object's transformed centre, (0, 1, 0) in world space.
  const glm::dvec3 centreEye =
      glm::dvec3(glm::inverse(s.camera.worldFromEye) * glm::dvec4(0.0, 1.0, 0.0, 1.0));
  EXPECT_NEAR(glm::dot(l.normalEye, glm::normalize(centreEye - l.centerEye)), 1.0, 1e-9);
  const glm::dvec3 posEye = glm::dvec3(glm::inverse(s.camera.worldFromEye) * glm::dvec4(a.position, 1.0));
  EXPECT_NEAR(glm::length(l.centerEye - posEye), 0.0, 1e-9);

  // With --light given too, both are there.
  c.lights.lights = {generate::LightSpec{}};
  const Scene both = load(generate::makeGridScene({}, c), "area_and_light");
  EXPECT_EQ(both.lights.size(), 1u);
  EXPECT_EQ(both.areaLights.size(), 1u);
}

TEST(GenerateAreaLight, OnTheObjectsCentreIsRefused) {
  CommonOptions c;
  generate::AreaLightSpec a;
  a.position = {0.0, 0.0, 0.0};
  c.areaLights = {a};
  try {
    generate::makeSphereScene({}, c);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--area-light");
  }
}

// ---- GLB ----

TEST(GenerateGlb, ContainerLayout) {
  const nlohmann::json gltf = generate::makeStripScene({}, {});
  const generate::GltfParts parts = generate::splitEmbeddedBuffer(gltf);
  EXPECT_FALSE(parts.json["buffers"][0].contains("uri"));
  EXPECT_EQ(parts.json["buffers"][0]["byteLength"].get<std::size_t>(), parts.buffer.size());
  const std::vector<std::uint8_t> glb = generate::encodeGlb(parts.json, parts.buffer);
  const auto u32 = [&glb](std::size_t at) {
    return std::uint32_t(glb[at]) | std::uint32_t(glb[at + 1]) << 8 | std::uint32_t(glb[at + 2]) << 16 |
           std::uint32_t(glb[at + 3]) << 24;
  };
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), glb.size());
  const std::uint32_t jsonLength = u32(12);
  EXPECT_EQ(jsonLength % 4, 0u);
  EXPECT_EQ(u32(16), 0x4E4F534Au);  // "JSON"
  const std::string text(glb.begin() + 20, glb.begin() + 20 + jsonLength);
  EXPECT_EQ(nlohmann::json::parse(text), parts.json) << "space padding parses away";
  const std::size_t bin = 20 + jsonLength;
  EXPECT_EQ(u32(bin + 4), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(u32(bin) % 4, 0u);
  EXPECT_EQ(bin + 8 + u32(bin), glb.size());
  EXPECT_EQ(0, std::memcmp(glb.data() + bin + 8, parts.buffer.data(), parts.buffer.size()));
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t k = 0; k < a.meshes.size(); ++k) {
    const Mesh &ma = a.meshes[k], &mb = b.meshes[k];
    EXPECT_EQ(ma.positionsEye, mb.positionsEye);
    EXPECT_EQ(ma.normalsEye, mb.normalsEye);
    EXPECT_EQ(ma.colors, mb.colors);
    EXPECT_EQ(ma.eyeFromModel, mb.eyeFromModel);
    ASSERT_EQ(ma.triangles.size(), mb.triangles.size());
    for (std::size_t t = 0; t < ma.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(ma.triangles[t].v[c], mb.triangles[t].v[c]);
    EXPECT_EQ(ma.polygons.size(), mb.polygons.size());
    EXPECT_EQ(ma.surface.has_value(), mb.surface.has_value());
  }
  EXPECT_EQ(a.camera.worldFromEye, b.camera.worldFromEye);
  EXPECT_EQ(a.camera.yfovRadians, b.camera.yfovRadians);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i)
    EXPECT_EQ(a.lights[i].positionEye, b.lights[i].positionEye);
  ASSERT_EQ(a.areaLights.size(), b.areaLights.size());
  for (std::size_t i = 0; i < a.areaLights.size(); ++i)
    EXPECT_EQ(a.areaLights[i].centerEye, b.areaLights[i].centerEye);
  EXPECT_EQ(a.materials.size(), b.materials.size());
  EXPECT_EQ(a.state.normalize, b.state.normalize);
}

TEST(GenerateGlb, LoadsAsTheSameSceneAsTheGltf) {
  CommonOptions c = transformed();
  generate::AreaLightSpec a;
  c.areaLights = {a};
  c.lights.lights = {generate::LightSpec{}};
  const std::vector<std::pair<std::string, nlohmann::json>> scenes = {
      {"polygon", generate::makePolygonScene({}, c)},
      {"subdivision", generate::makeSubdivisionScene({}, c)},
      {"receding", generate::makeRecedingScene({}, {})}};
  for (const auto& [name, gltf] : scenes) {
    SCOPED_TRACE(name);
    const Scene fromGltf = loadScene(writeGltf(gltf, "same_" + name));
    const Scene fromGlb = loadScene(writeGlb(gltf, "same_" + name));
    EXPECT_TRUE(fromGlb.warnings.empty()) << (fromGlb.warnings.empty() ? "" : fromGlb.warnings[0]);
    expectSameScene(fromGltf, fromGlb);
  }
}

// ---- makeMeshScene ----

generate::MeshGeometry twoTriangles() {
  generate::MeshGeometry g;
  g.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  g.indices = {0, 1, 2, 0, 2, 3};
  g.name = "square";
  return g;
}

TEST(GenerateMeshScene, MinimalMeshLoadsWithFacetNormals) {
  const Scene s = load(generate::makeMeshScene(twoTriangles(), {}), "mesh_plain");
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_FALSE(m.hasVertexNormals()) << "no NORMAL: facet normals (glTF)";
  EXPECT_FALSE(m.hasVertexColors());
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_NE(m.name.find("square"), std::string::npos) << m.name;
  // The camera frames it like any kind: the centre (0.5, 0.5, 0) on the view axis.
  const glm::dvec3 c = eyePoint(m, {0.5, 0.5, 0.0});
  EXPECT_NEAR(c.x, 0.0, 1e-9);
  EXPECT_NEAR(c.y, 0.0, 1e-9);
  expectFramed(s);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
}

TEST(GenerateMeshScene, NormalsColoursTransformAndAreaLight) {
  generate::MeshGeometry g = twoTriangles();
  g.normals.assign(4, glm::dvec3(0, 0, 1));
  g.colors = {{1, 0, 0, 1}, {0, 1, 0, 0.5}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  CommonOptions c;
  c.transform.rotationDegrees = {0.0, 0.0, 90.0};
  c.transform.scale = glm::dvec3(2.0);
  c.areaLights = {generate::AreaLightSpec{}};
  const Scene s = load(generate::makeMeshScene(g, c), "mesh_full");
  const Mesh& m = s.meshes[0];
  ASSERT_TRUE(m.hasVertexNormals());
  ASSERT_TRUE(m.hasVertexColors());
  EXPECT_NEAR(m.colors[1].w, 0.5, 1e-7);
  EXPECT_TRUE(s.state.colorMaterial.enabled) << "vertex colours show through colour material";
  EXPECT_EQ(s.areaLights.size(), 1u);
  EXPECT_TRUE(s.lights.empty());
  // Rotated 90 degrees about +Z and scaled by 2: model (1, 0, 0) goes to world (0, 2, 0).
  const glm::dvec3 w = glm::dvec3(s.camera.worldFromEye * glm::dvec4(m.positionsEye[1], 1.0));
  EXPECT_NEAR(glm::length(w - glm::dvec3(0, 2, 0)), 0.0, 1e-6);
  expectFramed(s);
}

TEST(GenerateMeshScene, UnindexedTriangles) {
  generate::MeshGeometry g;
  g.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const nlohmann::json gltf = generate::makeMeshScene(g, {});
  EXPECT_FALSE(gltf["meshes"][0]["primitives"][0].contains("indices"));
  const Scene s = load(gltf, "mesh_unindexed");
  EXPECT_EQ(s.meshes[0].triangles.size(), 1u);
}

TEST(GenerateMeshScene, StripFanAndPolygons) {
  // The square as a strip (0, 1, 3, 2: two counter-clockwise triangles), as a fan, and as one
  // polygon of the polygons extension.
  generate::MeshGeometry strip = twoTriangles();
  strip.indices = {0, 1, 3, 2};
  strip.mode = 5;
  const nlohmann::json stripGltf = generate::makeMeshScene(strip, {});
  EXPECT_EQ(stripGltf["meshes"][0]["primitives"][0]["mode"], 5);
  EXPECT_EQ(load(stripGltf, "mesh_strip").meshes[0].triangles.size(), 2u);
  generate::MeshGeometry fan = twoTriangles();
  fan.indices = {0, 1, 2, 3};
  fan.mode = 6;
  EXPECT_EQ(load(generate::makeMeshScene(fan, {}), "mesh_fan").meshes[0].triangles.size(), 2u);
  generate::MeshGeometry polygon = twoTriangles();
  polygon.polygonCounts = {4};
  const Scene p = load(generate::makeMeshScene(polygon, {}), "mesh_polygon");
  EXPECT_EQ(p.meshes[0].polygons.size(), 1u);
}

TEST(GenerateMeshScene, MalformedGeometryIsAnInputError) {
  const auto where = [](const generate::MeshGeometry& g) {
    try {
      generate::makeMeshScene(g, {});
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  generate::MeshGeometry g = twoTriangles();
  g.indices.push_back(7);
  EXPECT_EQ(where(g), "indices");
  g.indices.insert(g.indices.end(), {1, 2});
  EXPECT_EQ(where(g), "indices[6]");
  g = twoTriangles();
  g.normals = {{0, 0, 1}};
  EXPECT_EQ(where(g), "normals");
  g = twoTriangles();
  g.colors.assign(3, glm::dvec4(1.0));
  EXPECT_EQ(where(g), "colors");
  g = twoTriangles();
  g.positions[2].y = std::nan("");
  EXPECT_EQ(where(g), "positions[2]");
  g = twoTriangles();
  g.mode = 1;
  EXPECT_EQ(where(g), "mode");
  g = twoTriangles();
  g.polygonCounts = {3};
  EXPECT_EQ(where(g), "polygonCounts");
  g.mode = 5;
  EXPECT_EQ(where(g), "polygonCounts");
  EXPECT_EQ(where(generate::MeshGeometry{}), "positions");
}

}  // namespace
}  // namespace shadelab
