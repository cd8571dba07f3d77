// Geometry of the glTF loader: node transforms, accessors of every kind, topology expansion
// with GL winding and provoking vertices, normals, mirrored nodes.
#include <gtest/gtest.h>

#include "scene/gltf_loader.h"
#include "gltf_builder.h"
#include "util/error.h"

namespace shadelab {
namespace {

using test::GltfBuilder;
using test::Json;

constexpr double kEps = 1e-9;

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(scene_geometry, SingleTriangleWithoutCameraIsFramedByDefaultCamera) {
  GltfBuilder b;
  b.addNode({{"mesh", b.addMesh(Json::array({b.triangle()}), "Tri")}, {"name", "t"}});
  const Scene s = loadScene(b.write("smoke.gltf"));
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.name, "mesh 'Tri' (meshes[0].primitives[0]) on node 't' (nodes[0])");
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0].provoking, 2u);
  EXPECT_TRUE(s.camera.isDefault);
  EXPECT_EQ(s.sourceFile, b.write("smoke.gltf"));
  // The camera sits on +Z of the box centre (0.5, 0.5, 0): eye-space x, y of the centre are 0.
  const glm::dvec3 centreEye = (m.positionsEye[1] + m.positionsEye[2]) * 0.5;
  EXPECT_NEAR(centreEye.x, 0.0, kEps);
  EXPECT_NEAR(centreEye.y, 0.0, kEps);
  EXPECT_LT(centreEye.z, 0.0);
  // Facet normal faces the camera (+Z in eye space, CCW triangle).
  expectNear(m.facetNormalsEye[0], {0, 0, 1});
  bool warned = false;
  for (const auto& w : s.warnings) warned = warned || w.find("default perspective camera") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace shadelab
