// Every generated kind, written to a file and loaded back with the scene loader
// (scene/gltf_loader.h): what the generator means is what the renderers will get.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "src/analysis/generate/scenes.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "tests/generate/framing.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scene writeAndLoad(const nlohmann::json& gltf, const std::string& name) {
  const std::string path = (test::tempDir("generate-load") / (name + ".gltf")).string();
  writeTextFileAtomically(path, gltf.dump(1));
  Scene scene = loadScene(path);
  EXPECT_TRUE(scene.warnings.empty()) << name << ": " << (scene.warnings.empty() ? "" : scene.warnings[0]);
  return scene;
}

// Facts every generated scene loads with.
void expectCommon(const Scene& s, std::size_t vertices, std::size_t triangles) {
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.vertexCount(), vertices);
  EXPECT_EQ(s.triangleCount(), triangles);
  EXPECT_FALSE(s.camera.isDefault) << "the file's camera is used";
  EXPECT_EQ(s.camera.name, "camera");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_TRUE(s.materials[0].hasExtension);
  EXPECT_EQ(s.materials[0].front.specular, glm::dvec4(1.0));
  EXPECT_EQ(s.materials[0].front.shininess, 32.0);
  EXPECT_TRUE(s.meshes[0].hasVertexNormals());
}

// The object's centre sits on the view axis in front of the eye.
void expectCentred(const Scene& s, const glm::dvec3& centerWorld) {
  const glm::dvec3 cEye = glm::dvec3(s.meshes[0].eyeFromModel * glm::dvec4(centerWorld, 1.0));
  EXPECT_NEAR(cEye.x, 0.0, 1e-9);
  EXPECT_NEAR(cEye.y, 0.0, 1e-9);
  EXPECT_LT(cEye.z, 0.0);
}

using test::expectFramed;

TEST(GenerateLoadBack, DefaultCamerasFrameTheirObjects) {
  expectFramed(writeAndLoad(generate::makeSphereScene({}, {}), "frame_sphere"));
  expectFramed(writeAndLoad(generate::makeGridScene({}, {}), "frame_grid"));
  expectFramed(writeAndLoad(generate::makePolygonScene({}, {}), "frame_polygon"));
  expectFramed(writeAndLoad(generate::makeTVertexScene({}, {}), "frame_tvertex"));
  expectFramed(writeAndLoad(generate::makeStripScene({}, {}), "frame_strip"));
  generate::CommonOptions ortho;
  ortho.camera.orthoMag = glm::dvec2(1.2, 1.2);
  expectFramed(writeAndLoad(generate::makeSphereScene({}, ortho), "frame_ortho"));
}

TEST(GenerateLoadBack, RecedingFloorFillsTheLowerImageUpToTheHorizon) {
  const Scene s = writeAndLoad(generate::makeRecedingScene({}, {}), "frame_receding");
  const Viewport vp;
  // The eye looks slightly down at the floor's middle, so the far edge (near the horizon) lies
  // just above the image's middle; the floor runs out of the image at the bottom and the sides.
  double farY = -1e300;
  int inside = 0;
  for (const glm::dvec3& p : s.meshes[0].positionsEye) {
    if (!(p.z < -s.camera.znear)) continue;
    const glm::dvec3 w = windowFromEye(s.camera, vp, p);
    if (w.x >= 0 && w.x <= vp.width && w.y >= 0 && w.y <= vp.height) ++inside;
    farY = std::max(farY, w.y);
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(farY, 0.5 * vp.height);
  EXPECT_LT(farY, 0.6 * vp.height);
}

TEST(GenerateLoadBack, Sphere) {
  const Scene s = writeAndLoad(generate::makeSphereScene({}, {}), "sphere");
  expectCommon(s, 482, 960);
  const Mesh& m = s.meshes[0];
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Sphere);
  EXPECT_EQ(m.surface->radius, 1.0);
  expectCentred(s, glm::dvec3(0.0));
  EXPECT_EQ(s.camera.projection, Camera::Projection::Perspective);
  EXPECT_NEAR(s.camera.yfovRadians, kPi / 4.0, 1e-12);
  EXPECT_FALSE(s.camera.hasFarPlane());
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  // The default light travels along (-1,-1,-1); the default camera is unrotated, so GL's
  // position vector (toward the light) is (1,1,1)/sqrt(3) in eye space too.
  EXPECT_NEAR(glm::length(glm::dvec3(s.lights[0].positionEye) - glm::dvec3(1.0 / std::sqrt(3.0))), 0.0, 1e-9);
  EXPECT_EQ(s.lights[0].positionEye.w, 0.0);
  EXPECT_EQ(s.lights[0].attenuation, glm::dvec3(1, 0, 0));
  // Vertex normals agree with the exact sphere's normal at each vertex.
  const glm::dvec3 cEye = glm::dvec3(m.eyeFromModel * glm::dvec4(0, 0, 0, 1));
  for (std::size_t i = 0; i < m.positionsEye.size(); ++i)
    EXPECT_NEAR(glm::dot(m.normalsEye[i], glm::normalize(m.positionsEye[i] - cEye)), 1.0, 1e-6);
}

TEST(GenerateLoadBack, GridWithSpotAndOrtho) {
  generate::CommonOptions c;
  generate::LightSpec spot;
  spot.type = LightType::Spot;
  spot.position = {0, 0, 3};
  spot.direction = {0, 0, -1};
  spot.spotCutoffDegrees = 20;
  spot.spotExponent = 5;
  c.lights.lights = {spot};
  c.lights.attenuation = glm::dvec3(1, 0.5, 0.0);
  c.camera.orthoMag = glm::dvec2(1.5, 1.5);
  generate::GridOptions o;
  o.cellsU = 4;
  o.cellsV = 2;
  const Scene s = writeAndLoad(generate::makeGridScene(o, c), "grid");
  expectCommon(s, 15, 16);
  EXPECT_EQ(s.camera.projection, Camera::Projection::Orthographic);
  EXPECT_EQ(s.camera.xmag, 1.5);
  expectCentred(s, glm::dvec3(0.0));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, LightType::Spot);
  EXPECT_EQ(l.spotCutoffDegrees, 20.0);
  EXPECT_EQ(l.spotExponent, 5.0);
  EXPECT_EQ(l.attenuation, glm::dvec3(1, 0.5, 0));
  EXPECT_NEAR(glm::length(l.spotDirectionEye - glm::dvec3(0, 0, -1)), 0.0, 1e-9);
  for (const auto& n : s.meshes[0].normalsEye) EXPECT_NEAR(glm::length(n - glm::dvec3(0, 0, 1)), 0.0, 1e-9);
}

TEST(GenerateLoadBack, PolygonWithValues) {
  generate::PolygonOptions o;
  o.sides = 5;
  o.values = {1, 0, 1, 0, 0.5};
  const Scene s = writeAndLoad(generate::makePolygonScene(o, {}), "polygon");
  expectCommon(s, 5, 3);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.polygons.size(), 1u);
  EXPECT_EQ(m.polygons[0].count, 5u);
  ASSERT_TRUE(m.hasVertexColors());
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(m.colors[i].x, o.values[i], 1e-7);
  EXPECT_TRUE(s.state.colorMaterial.enabled);
  EXPECT_EQ(s.state.colorMaterial.mode, ColorMaterialMode::AmbientAndDiffuse);
}

TEST(GenerateLoadBack, TVertexPointLight) {
  const Scene s = writeAndLoad(generate::makeTVertexScene({}, {}), "tvertex");
  expectCommon(s, 8, 6);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  EXPECT_EQ(s.lights[0].positionEye.w, 1.0);
  expectCentred(s, glm::dvec3(0.0));
}

TEST(GenerateLoadBack, StripBilinearFacets) {
  const Scene s = writeAndLoad(generate::makeStripScene({}, {}), "strip");
  expectCommon(s, 18, 16);
  const Mesh& m = s.meshes[0];
  ASSERT_TRUE(m.surface.has_value());
  EXPECT_EQ(m.surface->type, Surface::Type::Bilinear);
  ASSERT_EQ(m.polygons.size(), 8u);
  for (const Polygon& p : m.polygons) EXPECT_EQ(p.count, 4u);
  // The loader's facet normals keep the shape the vertex normals lose.
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    EXPECT_GT(glm::length(m.facetNormalsEye[t] - m.normalsEye[m.triangles[t].v[0]]), 0.1);
}

TEST(GenerateLoadBack, RecedingStateAndFog) {
  generate::CommonOptions c;
  c.state.fog.mode = FogMode::Linear;
  c.state.fog.start = 1;
  c.state.fog.end = 30;
  c.state.fog.color = {0.5, 0.5, 0.5};
  c.state.provokingVertex = ProvokingVertex::First;
  c.state.twoSide = true;
  c.state.specular = SpecularModel::Phong;
  c.camera.zfar = 100.0;
  const Scene s = writeAndLoad(generate::makeRecedingScene({}, c), "receding");
  expectCommon(s, 205, 320);
  EXPECT_TRUE(s.meshes[0].hasVertexColors());
  EXPECT_EQ(s.state.fog.mode, FogMode::Linear);
  EXPECT_EQ(s.state.fog.end, 30.0);
  EXPECT_EQ(s.state.fog.color, glm::dvec3(0.5));
  EXPECT_EQ(s.state.provokingVertex, ProvokingVertex::First);
  EXPECT_TRUE(s.state.twoSide);
  EXPECT_EQ(s.state.specular, SpecularModel::Phong);
  EXPECT_EQ(s.camera.zfar, 100.0);
  // Grazing: the floor's normal is nearly perpendicular to the view axis.
  EXPECT_LT(std::abs(s.meshes[0].normalsEye[0].z), std::sin(5.0 * kPi / 180.0));
}

}  // namespace
}  // namespace shadelab
