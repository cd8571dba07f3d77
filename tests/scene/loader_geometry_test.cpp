// Geometry of the glTF loader: node transforms, accessors of every kind, topology expansion
#include "src/core/shading/features.h"
// with GL winding and provoking vertices, normals, mirrored nodes, .glb.
#include "src/core/shading/features.h"
#include <gtest/gtest.h>
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
#include <glm/gtc/matrix_transform.hpp>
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
TEST(scene_geometry, SingleTriangleWithoutCameraIsFramedByDefaultCamera) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({b.triangle()}), "Tri")}, {"name", "t"}});
#include "src/core/shading/features.h"
  const std::string path = b.write("smoke.gltf");
#include "src/core/shading/features.h"
  const Scene s = loadScene(path);
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 1u);
#include "src/core/shading/features.h"
  const Mesh& m = s.meshes[0];
#include "src/core/shading/features.h"
  EXPECT_EQ(m.name, "mesh 'Tri' (meshes[0].primitives[0]) on node 't' (nodes[0])");
#include "src/core/shading/features.h"
  EXPECT_EQ(s.sourceFile, path);
#include "src/core/shading/features.h"
  ASSERT_EQ(m.triangles.size(), 1u);
#include "src/core/shading/features.h"
  EXPECT_EQ(m.triangles[0].provoking, 2u);
#include "src/core/shading/features.h"
  EXPECT_FALSE(m.hasVertexNormals());
#include "src/core/shading/features.h"
  EXPECT_FALSE(m.hasVertexColors());
#include "src/core/shading/features.h"
  EXPECT_EQ(m.material, -1);
#include "src/core/shading/features.h"
  expectNear(m.facetNormalsEye[0], {0, 0, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, MatrixAndTrsNodesComposeIdentically) {
#include "src/core/shading/features.h"
  // parent: translate (1, 2, 3), rotate 90 degrees about +Y, scale 2; child: translate (0, 1, 0).
#include "src/core/shading/features.h"
  const glm::dmat4 parent = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
#include "src/core/shading/features.h"
                            glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 1, 0)) *
#include "src/core/shading/features.h"
                            glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
#include "src/core/shading/features.h"
  std::vector<double> matrix;
#include "src/core/shading/features.h"
  for (int c = 0; c < 4; ++c)
#include "src/core/shading/features.h"
    for (int r = 0; r < 4; ++r) matrix.push_back(parent[c][r]);
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int mesh = b.addMesh(Json::array({b.triangle()}));
#include "src/core/shading/features.h"
  const double h = std::sqrt(0.5);
#include "src/core/shading/features.h"
  const int childTrs = b.addNode({{"mesh", mesh}, {"translation", {0, 1, 0}}}, false);
#include "src/core/shading/features.h"
  b.addNode({{"name", "trs"}, {"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {2, 2, 2}},
#include "src/core/shading/features.h"
             {"children", {childTrs}}});
#include "src/core/shading/features.h"
  const int childM = b.addNode({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1}}}, false);
#include "src/core/shading/features.h"
  b.addNode({{"name", "matrix"}, {"matrix", matrix}, {"children", {childM}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "hierarchy.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 2u);
#include "src/core/shading/features.h"
  const glm::dvec3 local[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
#include "src/core/shading/features.h"
  for (const Mesh& m : s.meshes)
#include "src/core/shading/features.h"
    for (int i = 0; i < 3; ++i) {
#include "src/core/shading/features.h"
      const glm::dvec3 expected = glm::dvec3(parent * glm::dvec4(local[i] + glm::dvec3(0, 1, 0), 1.0));
#include "src/core/shading/features.h"
      expectNear(m.positionsEye[std::size_t(i)], expected, 1e-6);
#include "src/core/shading/features.h"
    }
#include "src/core/shading/features.h"
  // Rotation by +90 degrees about Y sends local +X to world -Z.
#include "src/core/shading/features.h"
  expectNear(s.meshes[0].positionsEye[1] - s.meshes[0].positionsEye[0], {0, 0, -2}, 1e-6);
#include "src/core/shading/features.h"
  expectNear(glm::dvec3(s.meshes[0].eyeFromModel[3]), glm::dvec3(parent * glm::dvec4(0, 1, 0, 1)), 1e-6);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, TrianglesStripsAndFansExpandWithGlWindingAndProvokingVertex) {
#include "src/core/shading/features.h"
  for (const char* provoking : {"last", "first"}) {
#include "src/core/shading/features.h"
    SCOPED_TRACE(provoking);
#include "src/core/shading/features.h"
    const bool first = std::string(provoking) == "first";
#include "src/core/shading/features.h"
    GltfBuilder b;
#include "src/core/shading/features.h"
    addIdentityCamera(b);
#include "src/core/shading/features.h"
    b.rootExtension()["provokingVertex"] = provoking;
#include "src/core/shading/features.h"
    // A zigzag strip whose every triangle is counter-clockwise seen from +Z in GL order.
#include "src/core/shading/features.h"
    const int strip = b.addVec3({0, 1, -5, 0, 0, -5, 1, 1, -5, 1, 0, -5, 2, 1, -5});
#include "src/core/shading/features.h"
    const int fan = b.addVec3({0, 0, -5, 1, 0, -5, 1, 1, -5, 0, 1, -5});
#include "src/core/shading/features.h"
    const int tris = b.addVec3({0, 0, -5, 1, 0, -5, 0, 1, -5, 1, 0, -5, 1, 1, -5, 0, 1, -5});
#include "src/core/shading/features.h"
    b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", tris}}}},
#include "src/core/shading/features.h"
                                               {{"attributes", {{"POSITION", strip}}}, {"mode", 5}},
#include "src/core/shading/features.h"
                                               {{"attributes", {{"POSITION", fan}}}, {"mode", 6}}}))}});
#include "src/core/shading/features.h"
    const Scene s = load(b, std::string("topology_") + provoking + ".gltf");
#include "src/core/shading/features.h"
    ASSERT_EQ(s.meshes.size(), 3u);
#include "src/core/shading/features.h"
    const Mesh& t = s.meshes[0];
#include "src/core/shading/features.h"
    ASSERT_EQ(t.triangles.size(), 2u);
#include "src/core/shading/features.h"
    EXPECT_EQ(t.triangles[1].v[0], 3u);
#include "src/core/shading/features.h"
    EXPECT_EQ(t.triangles[1].provoking, first ? 0u : 2u);
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
    const Mesh& st = s.meshes[1];
#include "src/core/shading/features.h"
    ASSERT_EQ(st.triangles.size(), 3u);
#include "src/core/shading/features.h"
    const std::uint32_t expectStrip[3][3] = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}};
#include "src/core/shading/features.h"
    for (int i = 0; i < 3; ++i) {
#include "src/core/shading/features.h"
      for (int c = 0; c < 3; ++c) EXPECT_EQ(st.triangles[std::size_t(i)].v[c], expectStrip[i][c]);
#include "src/core/shading/features.h"
      // last: vertex i + 2 (corner 2); first: vertex i, which the odd triangles hold at corner 1.
#include "src/core/shading/features.h"
      const std::uint32_t p = st.triangles[std::size_t(i)].provoking;
#include "src/core/shading/features.h"
      EXPECT_EQ(st.triangles[std::size_t(i)].v[p], first ? std::uint32_t(i) : std::uint32_t(i + 2));
#include "src/core/shading/features.h"
      expectNear(st.facetNormalsEye[std::size_t(i)], {0, 0, 1});
#include "src/core/shading/features.h"
    }
#include "src/core/shading/features.h"
    const Mesh& f = s.meshes[2];
#include "src/core/shading/features.h"
    ASSERT_EQ(f.triangles.size(), 2u);
#include "src/core/shading/features.h"
    for (int i = 0; i < 2; ++i) {
#include "src/core/shading/features.h"
      const Triangle& tri = f.triangles[std::size_t(i)];
#include "src/core/shading/features.h"
      EXPECT_EQ(tri.v[0], 0u);
#include "src/core/shading/features.h"
      EXPECT_EQ(tri.v[1], std::uint32_t(i + 1));
#include "src/core/shading/features.h"
      EXPECT_EQ(tri.v[2], std::uint32_t(i + 2));
#include "src/core/shading/features.h"
      EXPECT_EQ(tri.v[tri.provoking], first ? std::uint32_t(i + 1) : std::uint32_t(i + 2));
#include "src/core/shading/features.h"
      expectNear(f.facetNormalsEye[std::size_t(i)], {0, 0, 1});
#include "src/core/shading/features.h"
    }
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, EveryIndexWidthGivesTheSameTriangles) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1});
#include "src/core/shading/features.h"
  const int i8 = b.addIndices8({0, 1, 2, 0, 2, 3});
#include "src/core/shading/features.h"
  const int i16 = b.addIndices({0, 1, 2, 0, 2, 3});
#include "src/core/shading/features.h"
  const int i32 = b.addIndices32({0, 1, 2, 0, 2, 3});
#include "src/core/shading/features.h"
  Json prims = Json::array();
#include "src/core/shading/features.h"
  for (int ind : {i8, i16, i32}) prims.push_back({{"attributes", {{"POSITION", pos}}}, {"indices", ind}});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(prims)}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "index_widths.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 3u);
#include "src/core/shading/features.h"
  for (const Mesh& m : s.meshes) {
#include "src/core/shading/features.h"
    ASSERT_EQ(m.triangles.size(), 2u);
#include "src/core/shading/features.h"
    EXPECT_EQ(m.triangles[1].v[0], 0u);
#include "src/core/shading/features.h"
    EXPECT_EQ(m.triangles[1].v[1], 2u);
#include "src/core/shading/features.h"
    EXPECT_EQ(m.triangles[1].v[2], 3u);
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, ColourComponentTypesAreNormalizedAndScaledByBaseColor) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
#include "src/core/shading/features.h"
  const int mat = b.addMaterial({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1, 1, 0.5}}}}});
#include "src/core/shading/features.h"
  const int cf = b.addVec4({1, 0.5, 0.25, 1, 0, 0, 0, 0, 1, 1, 1, 1});
#include "src/core/shading/features.h"
  const int cb = b.addData(std::vector<std::uint8_t>{255, 51, 0, 255, 0, 0, 0, 0, 255, 255, 255, 255},
#include "src/core/shading/features.h"
                           5121, "VEC4", 4, true);
#include "src/core/shading/features.h"
  const int cs = b.addData(std::vector<std::uint16_t>{65535, 13107, 0, 0, 0, 0, 65535, 65535, 65535},
#include "src/core/shading/features.h"
                           5123, "VEC3", 3, true);
#include "src/core/shading/features.h"
  Json prims = Json::array();
#include "src/core/shading/features.h"
  for (int c : {cf, cb, cs})
#include "src/core/shading/features.h"
    prims.push_back({{"attributes", {{"POSITION", pos}, {"COLOR_0", c}}}, {"material", mat}});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(prims)}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "colour_types.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 3u);
#include "src/core/shading/features.h"
  expectNear(s.meshes[0].colors[0], {0.5, 0.5, 0.25, 0.5});
#include "src/core/shading/features.h"
  expectNear(s.meshes[1].colors[0], {0.5, 0.2, 0.0, 0.5});
#include "src/core/shading/features.h"
  expectNear(s.meshes[1].colors[1], {0.0, 0.0, 0.0, 0.0});
#include "src/core/shading/features.h"
  // VEC3: alpha 1, times baseColorFactor's alpha.
#include "src/core/shading/features.h"
  expectNear(s.meshes[2].colors[0], {0.5, 0.2, 0.0, 0.5});
#include "src/core/shading/features.h"
  expectNear(s.meshes[2].colors[2], {0.5, 1.0, 1.0, 0.5});
#include "src/core/shading/features.h"
  for (const Mesh& m : s.meshes) EXPECT_TRUE(m.vertexColorDrivesMaterial);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, InterleavedViewWithByteStride) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  // Per vertex: position (3 floats), normal (3 floats), and 8 bytes of padding: stride 32.
#include "src/core/shading/features.h"
  std::vector<float> data;
#include "src/core/shading/features.h"
  const float p[3][3] = {{0, 0, -2}, {1, 0, -2}, {0, 1, -2}};
#include "src/core/shading/features.h"
  for (int i = 0; i < 3; ++i) {
#include "src/core/shading/features.h"
    data.insert(data.end(), {p[i][0], p[i][1], p[i][2], 0.f, float(i), 1.f, -7.f, -7.f});
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
  const int view = b.addView(data.data(), data.size() * sizeof(float), 32);
#include "src/core/shading/features.h"
  const int pos = b.addAccessor(view, 5126, 3, "VEC3");
#include "src/core/shading/features.h"
  const int nrm = b.addAccessor(view, 5126, 3, "VEC3", false, 12);
#include "src/core/shading/features.h"
  b.rootExtension()["normalize"] = false;
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}))}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "interleaved.gltf");
#include "src/core/shading/features.h"
  const Mesh& m = s.meshes.at(0);
#include "src/core/shading/features.h"
  expectNear(m.positionsEye[1], {1, 0, -2});
#include "src/core/shading/features.h"
  expectNear(m.positionsEye[2], {0, 1, -2});
#include "src/core/shading/features.h"
  expectNear(m.normalsEye[2], {0, 2, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, SparseAccessorsSubstituteValues) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const std::vector<float> base = {0, 0, -1, 1, 0, -1, 0, 1, -1};
#include "src/core/shading/features.h"
  const int baseView = b.addView(base.data(), base.size() * 4);
#include "src/core/shading/features.h"
  const std::vector<std::uint16_t> idx = {1};
#include "src/core/shading/features.h"
  const int idxView = b.addView(idx.data(), 2);
#include "src/core/shading/features.h"
  const std::vector<float> val = {5, 6, -7};
#include "src/core/shading/features.h"
  const int valView = b.addView(val.data(), 12);
#include "src/core/shading/features.h"
  Json sparse = {{"count", 1},
#include "src/core/shading/features.h"
                 {"indices", {{"bufferView", idxView}, {"componentType", 5123}}},
#include "src/core/shading/features.h"
                 {"values", {{"bufferView", valView}}}};
#include "src/core/shading/features.h"
  const int withView = b.addAccessor(baseView, 5126, 3, "VEC3");
#include "src/core/shading/features.h"
  b.doc["accessors"][std::size_t(withView)]["sparse"] = sparse;
#include "src/core/shading/features.h"
  // No bufferView: zeros, then the sparse values.
#include "src/core/shading/features.h"
  const int zeros = b.addAccessor(-1, 5126, 3, "VEC3");
#include "src/core/shading/features.h"
  b.doc["accessors"][std::size_t(zeros)]["sparse"] = sparse;
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", withView}}}},
#include "src/core/shading/features.h"
                                             {{"attributes", {{"POSITION", zeros}}}}}))}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "sparse.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 2u);
#include "src/core/shading/features.h"
  expectNear(s.meshes[0].positionsEye[0], {0, 0, -1});
#include "src/core/shading/features.h"
  expectNear(s.meshes[0].positionsEye[1], {5, 6, -7});
#include "src/core/shading/features.h"
  expectNear(s.meshes[0].positionsEye[2], {0, 1, -1});
#include "src/core/shading/features.h"
  expectNear(s.meshes[1].positionsEye[0], {0, 0, 0});
#include "src/core/shading/features.h"
  expectNear(s.meshes[1].positionsEye[1], {5, 6, -7});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, NormalsRenormalisedOnlyWhenNormalizeIsOn) {
#include "src/core/shading/features.h"
  for (bool normalize : {true, false}) {
#include "src/core/shading/features.h"
    GltfBuilder b;
#include "src/core/shading/features.h"
    addIdentityCamera(b);
#include "src/core/shading/features.h"
    if (!normalize) b.rootExtension()["normalize"] = false;
#include "src/core/shading/features.h"
    const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1});
#include "src/core/shading/features.h"
    const int nrm = b.addVec3({0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f});
#include "src/core/shading/features.h"
    b.addNode({{"scale", {1, 1, 2}},
#include "src/core/shading/features.h"
               {"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}}}))}});
#include "src/core/shading/features.h"
    const Scene s = load(b, normalize ? "normalize_on.gltf" : "normalize_off.gltf");
#include "src/core/shading/features.h"
    const Mesh& m = s.meshes.at(0);
#include "src/core/shading/features.h"
    // Inverse transpose of diag(1, 1, 2) is diag(1, 1, 1/2).
#include "src/core/shading/features.h"
    if (normalize) {
#include "src/core/shading/features.h"
      expectNear(m.normalsEye[0], {0, 0, 1});
#include "src/core/shading/features.h"
      expectNear(m.normalsEye[2], glm::normalize(glm::dvec3(0.6f, 0, 0.4f)), 1e-7);
#include "src/core/shading/features.h"
    } else {
#include "src/core/shading/features.h"
      expectNear(m.normalsEye[0], {0, 0, 0.5});
#include "src/core/shading/features.h"
      expectNear(m.normalsEye[2], {double(0.6f), 0, double(0.8f) / 2}, 1e-7);
#include "src/core/shading/features.h"
    }
#include "src/core/shading/features.h"
    EXPECT_EQ(featuresOf(s).has(kFeatureUnnormalized), !normalize);
#include "src/core/shading/features.h"
    expectNear(m.normalEyeFromModel * glm::dvec3(0, 0, 1), {0, 0, 0.5});
#include "src/core/shading/features.h"
    expectNear(m.facetNormalsEye[0], {0, 0, 1});  // always unit
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, MirroredNodeKeepsFrontFacesCounterClockwise) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  b.addNode({{"scale", {-1, 1, 1}}, {"translation", {0, 0, -3}},
#include "src/core/shading/features.h"
             {"mesh", b.addMesh(Json::array({b.triangle()}))}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "mirrored.gltf");
#include "src/core/shading/features.h"
  const Mesh& m = s.meshes.at(0);
#include "src/core/shading/features.h"
  const Triangle& t = m.triangles.at(0);
#include "src/core/shading/features.h"
  EXPECT_EQ(t.v[0], 0u);
#include "src/core/shading/features.h"
  EXPECT_EQ(t.v[1], 2u);
#include "src/core/shading/features.h"
  EXPECT_EQ(t.v[2], 1u);
#include "src/core/shading/features.h"
  EXPECT_EQ(t.v[t.provoking], 2u);  // still the last vertex of the glTF triangle
#include "src/core/shading/features.h"
  expectNear(m.facetNormalsEye[0], {0, 0, 1});
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, MeshInstancedOnTwoNodesGivesTwoMeshes) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int mesh = b.addMesh(Json::array({b.triangle()}), "Shared");
#include "src/core/shading/features.h"
  b.addNode({{"name", "a"}, {"mesh", mesh}, {"translation", {0, 0, -2}}});
#include "src/core/shading/features.h"
  b.addNode({{"name", "b"}, {"mesh", mesh}, {"translation", {0, 0, -4}}});
#include "src/core/shading/features.h"
  const Scene s = load(b, "instanced.gltf");
#include "src/core/shading/features.h"
  ASSERT_EQ(s.meshes.size(), 2u);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes[0].nodeIndex, 1);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes[1].nodeIndex, 2);
#include "src/core/shading/features.h"
  EXPECT_NEAR(s.meshes[0].positionsEye[0].z, -2, kEps);
#include "src/core/shading/features.h"
  EXPECT_NEAR(s.meshes[1].positionsEye[0].z, -4, kEps);
#include "src/core/shading/features.h"
  EXPECT_EQ(s.meshes[1].name, "mesh 'Shared' (meshes[0].primitives[0]) on node 'b' (nodes[2])");
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, GlbAndGltfLoadTheSameScene) {
#include "src/core/shading/features.h"
  GltfBuilder b;
#include "src/core/shading/features.h"
  addIdentityCamera(b);
#include "src/core/shading/features.h"
  const int pos = b.addVec3({0, 0, -1, 1, 0, -1, 0, 1, -1, 2, 2, -1});
#include "src/core/shading/features.h"
  const int ind = b.addIndices8({0, 1, 2, 1, 3, 2});
#include "src/core/shading/features.h"
  b.addNode({{"mesh", b.addMesh(Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind}}}))}});
#include "src/core/shading/features.h"
  const Scene a = loadScene(b.write("same.gltf"));
#include "src/core/shading/features.h"
  const Scene g = loadScene(b.writeGlb("same.glb"));
#include "src/core/shading/features.h"
  ASSERT_EQ(g.meshes.size(), 1u);
#include "src/core/shading/features.h"
  ASSERT_EQ(g.meshes[0].positionsEye.size(), a.meshes[0].positionsEye.size());
#include "src/core/shading/features.h"
  for (std::size_t i = 0; i < a.meshes[0].positionsEye.size(); ++i)
#include "src/core/shading/features.h"
    expectNear(g.meshes[0].positionsEye[i], a.meshes[0].positionsEye[i], 0.0);
#include "src/core/shading/features.h"
  EXPECT_EQ(g.meshes[0].triangles.size(), 2u);
#include "src/core/shading/features.h"
  EXPECT_EQ(g.meshes[0].triangles[1].v[1], 3u);
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
TEST(scene_geometry, CommittedBaseScenesLoad) {
#include "src/core/shading/features.h"
  const std::string dir = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/scenes/";
#include "src/core/shading/features.h"
  for (const char* f : {"base_everything.gltf", "base_everything.glb"}) {
#include "src/core/shading/features.h"
    SCOPED_TRACE(f);
#include "src/core/shading/features.h"
    const Scene s = loadScene(dir + f);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.meshes.size(), 3u);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.lights.size(), 2u);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.areaLights.size(), 1u);
#include "src/core/shading/features.h"
    EXPECT_EQ(s.camera.name, "cam");
#include "src/core/shading/features.h"
    EXPECT_TRUE(s.warnings.empty());
#include "src/core/shading/features.h"
  }
#include "src/core/shading/features.h"
}
#include "src/core/shading/features.h"

#include "src/core/shading/features.h"
}  // namespace
#include "src/core/shading/features.h"
}  // namespace shadelab
#include "src/core/shading/features.h"
