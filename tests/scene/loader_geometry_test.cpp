// Geometry of the glTF loader: node transforms, accessors of every kind, topology expansion
// with GL winding and provoking vertices, normals, mirrored nodes, .glb.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "src/core/shading/features.h"
#include "tests/scene/loader_test_util.h"

namespace shadelab {
namespace {

using namespace test;

TEST(scene_geometry, SingleTriangleWithoutCameraIsFramedByDefaultCamera) {
  GltfBuilder b;
  b.addNode({{"mesh", b.addMesh(Json::array({b.triangle()}), "Tri")}, {"name", "t"}});
  const std::string path = b.write("smoke.gltf");
  const Scene s = loadScene(path);
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.name, "mesh 'Tri' (meshes[0].primitives[0]) on node 't' (nodes[0])");
  EXPECT_EQ(s.sourceFile, path);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0].provoking, 2u);
  EXPECT_FALSE(m.hasVertexNormals());
  EXPECT_FALSE(m.hasVertexColors());
  EXPECT_EQ(m.material, -1);
  expectNear(m.facetNormalsEye[0], {0, 0, 1});
}

TEST(scene_geometry, MatrixAndTrsNodesComposeIdentically) {
  // parent: translate (1, 2, 3), rotate 90 degrees about +Y, scale 2; child: translate (0, 1, 0).
  const glm::dmat4 parent = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                            glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 1, 0)) *
                            glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  std::vector<double> matrix;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) matrix.push_back(parent[c][r]);
  GltfBuilder b;
  addIdentityCamera(b);
  const int mesh = b.addMesh(Json::array({b.triangle()}));
  const double h = std::sqrt(0.5);
  const int childTrs = b.addNode({{"mesh", mesh}, {"translation", {0, 1, 0}}}, false);
  b.addNode({{"name", "trs"},
             {"translation", {1, 2, 3}},
             {"rotation", {0, h, 0, h}},
             {"scale", {2, 2, 2}},
             {"children", {childTrs}}});
  const int childM =
      b.addNode({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1}}}, false);
  b.addNode({{"name", "matrix"}, {"matrix", matrix}, {"children", {childM}}});
  const Scene s = load(b, "hierarchy.gltf");
  ASSERT_EQ(s.meshes.size(), 2u);
  const glm::dvec3 local[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const Mesh& m : s.meshes)
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 expected = glm::dvec3(parent * glm::dvec4(local[i] + glm::dvec3(0, 1, 0), 1.0));
      expectNear(m.positionsEye[std::size_t(i)], expected, 1e-6);
    }
  // Rotation by +90 degrees about Y sends local +X to world -Z.
  expectNear(s.meshes[0].positionsEye[1] - s.meshes[0].positionsEye[0], {0, 0, -2}, 1e-6);
  expectNear(glm::dvec3(s.meshes[0].eyeFromModel[3]), glm::dvec3(parent * glm::dvec4(0, 1, 0, 1)), 1e-6);
}

TEST(scene_geometry, TrianglesStripsAndFansExpandWithGlWindingAndProvokingVertex) {
  for (const char* provoking : {"last", "first"}) {
    SCOPED_TRACE(provoking);
    const bool first = std::string(provoking) == "first";
    GltfBuilder b;
    addIdentityCamera(b);
    b.rootExtension()["provokingVertex"] = provoking;
    // A zigzag strip whose every triangle is counter-clockwise seen from +Z in GL order.
    const int strip = b.addVec3({0, 1, -5, 0, 0, -5, 1, 1, -5, 1, 0, -5, 2, 1, -5});
    const int fan = b.addVec3({0, 0, -5, 1, 0, -5, 1, 1, -5, 0, 1, -5});
    const int tris = b.addVec3({0, 0, -5, 1, 0, -5, 0, 1, -5, 1, 0, -5, 1, 1, -5, 0, 1, -5});
    b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", tris}}}},
                                               {{"attributes", {{"POSITION", strip}}}, {"mode", 5}},
                                               {{"attributes", {{"POSITION", fan}}}, {"mode", 6}}}))}});
    const Scene s = load(b, std::string("topology_") + provoking + ".gltf");
    ASSERT_EQ(s.meshes.size(), 3u);
    const Mesh& t = s.meshes[0];
    ASSERT_EQ(t.triangles.size(), 2u);
    EXPECT_EQ(t.triangles[1].v[0], 3u);
    EXPECT_EQ(t.triangles[1].provoking, first ? 0u : 2u);

    const Mesh& st = s.meshes[1];
    ASSERT_EQ(st.triangles.size(), 3u);
    const std::uint32_t expectStrip[3][3] = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}};
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(st.triangles[std::size_t(i)].v[c], expectStrip[i][c]);
      // last: vertex i + 2 (corner 2); first: vertex i, which the odd triangles hold at corner 1.
      const std::uint32_t p = st.triangles[std::size_t(i)].provoking;
      EXPECT_EQ(st.triangles[std::size_t(i)].v[p], first ? std::uint32_t(i) : std::uint32_t(i + 2));
      expectNear(st.facetNormalsEye[std::size_t(i)], {0, 0, 1});
    }
    const Mesh& f = s.meshes[2];
    ASSERT_EQ(f.triangles.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      const Triangle& tri = f.triangles[std::size_t(i)];
      EXPECT_EQ(tri.v[0], 0u);
      EXPECT_EQ(tri.v[1], std::uint32_t(i + 1));
      EXPECT_EQ(tri.v[2], std::uint32_t(i + 2));
      EXPECT_EQ(tri.v[tri.provoking], first ? std::uint32_t(i + 1) : std::uint32_t(i + 2));
      expectNear(f.facetNormalsEye[std::size_t(i)], {0, 0, 1});
    }
  }
}

TEST(scene_geometry, EveryIndexWidthGivesTheSameTriangles) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1});
  const int i8 = b.addIndices8({0, 1, 2, 0, 2, 3});
  const int i16 = b.addIndices({0, 1, 2, 0, 2, 3});
  const int i32 = b.addIndices32({0, 1, 2, 0, 2, 3});
  Json prims = Json::array();
  for (int ind : {i8, i16, i32}) prims.push_back({{"attributes", {{"POSITION", pos}}}, {"indices", ind}});
  b.addNode({{"mesh", b.addMesh(prims)}});
  const Scene s = load(b, "index_widths.gltf");
  ASSERT_EQ(s.meshes.size(), 3u);
  for (const Mesh& m : s.meshes) {
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[1].v[0], 0u);
    EXPECT_EQ(m.triangles[1].v[1], 2u);
    EXPECT_EQ(m.triangles[1].v[2], 3u);
  }
}

TEST(scene_geometry, ColourComponentTypesAreNormalizedAndScaledByBaseColor) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
  const int mat = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1, 1, 0.5}}}}});
  const int cf = b.addVec4({1, 0.5, 0.25, 1, 0, 0, 0, 0, 1, 1, 1, 1});
  const int cb = b.addData(std::vector<std::uint8_t>{255, 51, 0, 255, 0, 0, 0, 0, 255, 255, 255, 255}, 5121,
                           "VEC4", 4, true);
  const int cs = b.addData(std::vector<std::uint16_t>{65535, 13107, 0, 0, 0, 0, 65535, 65535, 65535}, 5123,
                           "VEC3", 3, true);
  Json prims = Json::array();
  for (int c : {cf, cb, cs})
    prims.push_back({{"attributes", {{"POSITION", pos}, {"COLOR_0", c}}}, {"material", mat}});
  b.addNode({{"mesh", b.addMesh(prims)}});
  const Scene s = load(b, "colour_types.gltf");
  ASSERT_EQ(s.meshes.size(), 3u);
  expectNear(s.meshes[0].colors[0], {0.5, 0.5, 0.25, 0.5});
  expectNear(s.meshes[1].colors[0], {0.5, 0.2, 0.0, 0.5});
  expectNear(s.meshes[1].colors[1], {0.0, 0.0, 0.0, 0.0});
  // VEC3: alpha 1, times baseColorFactor's alpha.
  expectNear(s.meshes[2].colors[0], {0.5, 0.2, 0.0, 0.5});
  expectNear(s.meshes[2].colors[2], {0.5, 1.0, 1.0, 0.5});
  for (const Mesh& m : s.meshes) EXPECT_TRUE(m.vertexColorDrivesMaterial);
}

TEST(scene_geometry, InterleavedViewWithByteStride) {
  GltfBuilder b;
  addIdentityCamera(b);
  // Per vertex: position (3 floats), normal (3 floats), and 8 bytes of padding: stride 32.
  std::vector<float> data;
  const float p[3][3] = {{0, 0, -2}, {1, 0, -2}, {0, 1, -2}};
  for (int i = 0; i < 3; ++i) {
    data.insert(data.end(), {p[i][0], p[i][1], p[i][2], 0.f, float(i), 1.f, -7.f, -7.f});
  }
  const int view = b.addView(data.data(), data.size() * sizeof(float), 32);
  const int pos = b.addAccessor(view, 5126, 3, "VEC3");
  const int nrm = b.addAccessor(view, 5126, 3, "VEC3", false, 12);
  b.rootExtension()["normalize"] = false;
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}))}});
  const Scene s = load(b, "interleaved.gltf");
  const Mesh& m = s.meshes.at(0);
  expectNear(m.positionsEye[1], {1, 0, -2});
  expectNear(m.positionsEye[2], {0, 1, -2});
  expectNear(m.normalsEye[2], {0, 2, 1});
}

TEST(scene_geometry, SparseAccessorsSubstituteValues) {
  GltfBuilder b;
  addIdentityCamera(b);
  const std::vector<float> base = {0, 0, -1, 1, 0, -1, 0, 1, -1};
  const int baseView = b.addView(base.data(), base.size() * 4);
  const std::vector<std::uint16_t> idx = {1};
  const int idxView = b.addView(idx.data(), 2);
  const std::vector<float> val = {5, 6, -7};
  const int valView = b.addView(val.data(), 12);
  Json sparse = {{"count", 1},
                 {"indices", {{"bufferView", idxView}, {"componentType", 5123}}},
                 {"values", {{"bufferView", valView}}}};
  const int withView = b.addAccessor(baseView, 5126, 3, "VEC3");
  b.doc["accessors"][std::size_t(withView)]["sparse"] = sparse;
  // No bufferView: zeros, then the sparse values.
  const int zeros = b.addAccessor(-1, 5126, 3, "VEC3");
  b.doc["accessors"][std::size_t(zeros)]["sparse"] = sparse;
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", withView}}}},
                                             {{"attributes", {{"POSITION", zeros}}}}}))}});
  const Scene s = load(b, "sparse.gltf");
  ASSERT_EQ(s.meshes.size(), 2u);
  expectNear(s.meshes[0].positionsEye[0], {0, 0, -1});
  expectNear(s.meshes[0].positionsEye[1], {5, 6, -7});
  expectNear(s.meshes[0].positionsEye[2], {0, 1, -1});
  expectNear(s.meshes[1].positionsEye[0], {0, 0, 0});
  expectNear(s.meshes[1].positionsEye[1], {5, 6, -7});
}

TEST(scene_geometry, NormalsRenormalisedOnlyWhenNormalizeIsOn) {
  for (bool normalize : {true, false}) {
    GltfBuilder b;
    addIdentityCamera(b);
    if (!normalize) b.rootExtension()["normalize"] = false;
    const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
    const int nrm = b.addVec3({0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f});
    b.addNode({{"scale", {1, 1, 2}},
               {"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}))}});
    const Scene s = load(b, normalize ? "normalize_on.gltf" : "normalize_off.gltf");
    const Mesh& m = s.meshes.at(0);
    // Inverse transpose of diag(1, 1, 2) is diag(1, 1, 1/2).
    if (normalize) {
      expectNear(m.normalsEye[0], {0, 0, 1});
      expectNear(m.normalsEye[2], glm::normalize(glm::dvec3(0.6f, 0, 0.4f)), 1e-7);
    } else {
      expectNear(m.normalsEye[0], {0, 0, 0.5});
      expectNear(m.normalsEye[2], {double(0.6f), 0, double(0.8f) / 2}, 1e-7);
    }
    EXPECT_EQ(featuresOf(s).has(kFeatureUnnormalized), !normalize);
    expectNear(m.normalEyeFromModel * glm::dvec3(0, 0, 1), {0, 0, 0.5});
    expectNear(m.facetNormalsEye[0], {0, 0, 1});  // always unit
  }
}

TEST(scene_geometry, MirroredNodeKeepsFrontFacesCounterClockwise) {
  GltfBuilder b;
  addIdentityCamera(b);
  b.addNode(
      {{"scale", {-1, 1, 1}}, {"translation", {0, 0, -3}}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
  const Scene s = load(b, "mirrored.gltf");
  const Mesh& m = s.meshes.at(0);
  const Triangle& t = m.triangles.at(0);
  EXPECT_EQ(t.v[0], 0u);
  EXPECT_EQ(t.v[1], 2u);
  EXPECT_EQ(t.v[2], 1u);
  EXPECT_EQ(t.v[t.provoking], 2u);  // still the last vertex of the glTF triangle
  expectNear(m.facetNormalsEye[0], {0, 0, 1});
}

TEST(scene_geometry, MeshInstancedOnTwoNodesGivesTwoMeshes) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int mesh = b.addMesh(Json::array({b.triangle()}), "Shared");
  b.addNode({{"name", "a"}, {"mesh", mesh}, {"translation", {0, 0, -2}}});
  b.addNode({{"name", "b"}, {"mesh", mesh}, {"translation", {0, 0, -4}}});
  const Scene s = load(b, "instanced.gltf");
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].nodeIndex, 1);
  EXPECT_EQ(s.meshes[1].nodeIndex, 2);
  EXPECT_NEAR(s.meshes[0].positionsEye[0].z, -2, kEps);
  EXPECT_NEAR(s.meshes[1].positionsEye[0].z, -4, kEps);
  EXPECT_EQ(s.meshes[1].name, "mesh 'Shared' (meshes[0].primitives[0]) on node 'b' (nodes[2])");
}

TEST(scene_geometry, GlbAndGltfLoadTheSameScene) {
  GltfBuilder b;
  addIdentityCamera(b);
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1, 2, 2, -1});
  const int ind = b.addIndices8({0, 1, 2, 1, 3, 2});
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind}}}))}});
  const Scene a = loadScene(b.write("same.gltf"));
  const Scene g = loadScene(b.writeGlb("same.glb"));
  ASSERT_EQ(g.meshes.size(), 1u);
  ASSERT_EQ(g.meshes[0].positionsEye.size(), a.meshes[0].positionsEye.size());
  for (std::size_t i = 0; i < a.meshes[0].positionsEye.size(); ++i)
    expectNear(g.meshes[0].positionsEye[i], a.meshes[0].positionsEye[i], 0.0);
  EXPECT_EQ(g.meshes[0].triangles.size(), 2u);
  EXPECT_EQ(g.meshes[0].triangles[1].v[1], 3u);
}

TEST(scene_geometry, CommittedBaseScenesLoad) {
  const std::string dir = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/scenes/";
  for (const char* f : {"base_everything.gltf", "base_everything.glb"}) {
    SCOPED_TRACE(f);
    const Scene s = loadScene(dir + f);
    EXPECT_EQ(s.meshes.size(), 3u);
    EXPECT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.areaLights.size(), 1u);
    EXPECT_EQ(s.camera.name, "cam");
    // Its only finding: the area light's 2 x 4 emulation and 2 lights are more than GL's 8.
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("the scene has 10 lights (8 of them the m x n emulation"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace shadelab
