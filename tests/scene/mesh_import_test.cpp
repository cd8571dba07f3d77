// User meshes through the Open Asset Import Library (src/core/scene/mesh_import.h) and
// loadScene's mesh path with --scene-state (docs/MESH_INPUT.md), on the hand-written files of
// tests/data/meshes and on files the tests write.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "src/core/scene/mesh_import.h"
#include "src/render/render.h"
#include "tests/scene/loader_test_util.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {
namespace {

std::string meshFile(const std::string& name) {
  return std::string(SHADELAB_TEST_DATA) + "/meshes/" + name;
}

std::string writeMesh(const std::string& name, const std::string& text) {
  return writeFile(tempDir("mesh-import-tests") / name, text);
}

// The InputError loading `path` throws (fails the test if it loads).
InputError meshError(const std::string& path, const LoadOptions& o = {}) {
  try {
    (void)loadScene(path, o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded without an error";
  return InputError("", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A state file: one camera at (0, 0, 5) looking down -Z, one point light at (0, 3, 0), a
// fixed-function material and scene state, and a mesh of its own that must be ignored.
GltfBuilder stateFile() {
  GltfBuilder b;
  const int cam = b.addCamera({{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.5}}}});
  b.addNode({{"name", "front"}, {"camera", cam}, {"translation", {0.0, 0.0, 5.0}}});
  const int cam2 =
      b.addCamera({{"type", "orthographic"},
                   {"orthographic", {{"xmag", 2.0}, {"ymag", 2.0}, {"znear", 0.1}, {"zfar", 50.0}}}});
  b.addNode({{"name", "top"}, {"camera", cam2}, {"translation", {0.0, 0.0, 9.0}}});
  const int light = b.addLight({{"type", "point"}, {"color", {1.0, 0.5, 0.25}}});
  b.addNode({{"name", "bulb"},
             {"translation", {0.0, 3.0, 0.0}},
             {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  b.addMaterial({{"name", "red"},
                 {"extensions",
                  {{"SHADELAB_fixed_function",
                    {{"front",
                      {{"ambient", {0.1, 0.0, 0.0, 1.0}},
                       {"diffuse", {0.9, 0.1, 0.1, 1.0}},
                       {"specular", {0.5, 0.5, 0.5, 1.0}},
                       {"emission", {0.0, 0.0, 0.0, 1.0}},
                       {"shininess", 20.0}}}}}}}});
  b.rootExtension() = {{"lightModel", {{"twoSide", true}}},
                       {"fog", {{"mode", "linear"}, {"start", 1.0}, {"end", 20.0}}}};
  b.addNode({{"name", "ignored"}, {"mesh", b.addMesh(Json::array({b.triangle()}))}});
  return b;
}

// ---- each format: counts, normals, colours ----

TEST(mesh_import, ObjWithNormalsKeepsThem) {
  const std::vector<ImportedMesh> m = importMeshFile(meshFile("quad_normals.obj"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].name, "mesh 'quad'");
  EXPECT_EQ(m[0].indices.size(), 6u);
  EXPECT_EQ(m[0].positions.size(), 6u);  // assimp gives an OBJ one vertex per face corner
  ASSERT_EQ(m[0].normals.size(), m[0].positions.size());
  for (const glm::dvec3& n : m[0].normals) expectNear(n, {0.0, 0.0, 1.0});
  EXPECT_TRUE(m[0].colors.empty());
}

TEST(mesh_import, ObjWithoutNormalsGetsNoneAndFlatFacetNormals) {
  const std::vector<ImportedMesh> m = importMeshFile(meshFile("tetra.obj"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].indices.size(), 12u);
  EXPECT_TRUE(m[0].normals.empty());  // nothing generated
  const Scene s = loadScene(meshFile("tetra.obj"));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_FALSE(s.meshes[0].hasVertexNormals());
  EXPECT_EQ(s.triangleCount(), 4u);
  // Face "f 1 3 2" is the z = 0 face wound to face -Z.
  expectNear(s.meshes[0].facetNormalsEye[0], {0.0, 0.0, -1.0});
}

TEST(mesh_import, ObjObjectsAreSeparateMeshesAndPolygonsAreTriangulated) {
  const ImportedFile f = importMeshFileWithWarnings(meshFile("two_objects.obj"));
  ASSERT_EQ(f.meshes.size(), 2u);
  EXPECT_EQ(f.meshes[0].name, "mesh 'tri'");
  EXPECT_EQ(f.meshes[0].indices.size(), 3u);
  EXPECT_EQ(f.meshes[1].name, "mesh 'square'");
  EXPECT_EQ(f.meshes[1].indices.size(), 6u);  // the quad: two triangles
  ASSERT_EQ(f.warnings.size(), 1u);           // the line "l 4 6"
  EXPECT_TRUE(contains(f.warnings[0], "0 point(s) and 1 line(s) are dropped")) << f.warnings[0];
}

TEST(mesh_import, PlyColoursAsciiAndBinaryAgree) {
  for (const char* name : {"colors_ascii.ply", "colors_binary.ply"}) {
    SCOPED_TRACE(name);
    const std::vector<ImportedMesh> m = importMeshFile(meshFile(name));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].positions.size(), 4u);  // PLY keeps its vertices
    EXPECT_EQ(m[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_TRUE(m[0].normals.empty());
    ASSERT_EQ(m[0].colors.size(), 4u);
    expectNear(m[0].colors[0], {1.0, 0.0, 0.0, 1.0});
    expectNear(m[0].colors[1], {0.0, 1.0, 0.0, 1.0});
    expectNear(m[0].colors[2], {0.0, 0.0, 1.0, 1.0});
    expectNear(m[0].colors[3], {1.0, 1.0, 1.0, 1.0});
  }
}

TEST(mesh_import, StlAsciiAndBinaryAreTriangleSoupsWithoutNormals) {
  for (const char* name : {"tri_ascii.stl", "tri_binary.stl"}) {
    SCOPED_TRACE(name);
    const std::vector<ImportedMesh> m = importMeshFile(meshFile(name));
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].positions.size(), 6u);  // not welded
    EXPECT_EQ(m[0].indices.size(), 6u);
    EXPECT_TRUE(m[0].normals.empty());  // the facet normals (one is 0 0 0) are not vertex normals
    const Scene s = loadScene(meshFile(name));
    expectNear(s.meshes[0].facetNormalsEye[1], {0.0, 0.0, 1.0});
  }
}

TEST(mesh_import, OffLoads) {
  const std::string path = writeMesh("square.OFF", "OFF\n4 1 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n4 0 1 2 3\n");
  const std::vector<ImportedMesh> m = importMeshFile(path);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].positions.size(), 4u);
  EXPECT_EQ(m[0].indices.size(), 6u);
}

// ---- vertex positions by value, in every byte layout ----

// Four corners chosen to be exact in float32 and distinct in every coordinate, so a swapped
// axis, a dropped sign, a byte order read wrong or a vertex out of order shows.
const std::vector<glm::dvec3> kCorners = {
    {-1.5, 0.25, 2.0}, {3.75, -0.125, -4.5}, {0.5, 6.25, 1.0 / 1024.0}, {-7.0, -2.5, 0.375}};

std::string floatBytes(float v, bool bigEndian) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  std::string b(4, '\0');
  for (int i = 0; i < 4; ++i) b[std::size_t(bigEndian ? 3 - i : i)] = char((u >> (8 * i)) & 0xff);
  return b;
}

std::string intBytes(std::uint32_t u, int size, bool bigEndian) {
  std::string b(std::size_t(size), '\0');
  for (int i = 0; i < size; ++i) b[std::size_t(bigEndian ? size - 1 - i : i)] = char((u >> (8 * i)) & 0xff);
  return b;
}

// A binary PLY of kCorners and two triangles (0 1 2) (0 2 3), in either byte order.
std::string binaryPly(bool bigEndian) {
  std::string f = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  for (const glm::dvec3& c : kCorners)
    for (int a = 0; a < 3; ++a) f += floatBytes(float(c[a]), bigEndian);
  for (const std::uint32_t tri : {0x020100u, 0x030200u}) {  // the indices, a byte each
    f += intBytes(3, 1, bigEndian);
    for (int k = 0; k < 3; ++k) f += intBytes((tri >> (8 * k)) & 0xff, 4, bigEndian);
  }
  return f;
}

void expectExactly(const std::vector<glm::dvec3>& got, const std::vector<glm::dvec3>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], want[i]) << "vertex " << i;
}

TEST(mesh_import, BinaryPlyPositionsByValueInBothByteOrders) {
  for (const bool bigEndian : {false, true}) {
    SCOPED_TRACE(bigEndian ? "binary_big_endian" : "binary_little_endian");
    const std::string path = writeMesh(bigEndian ? "be.ply" : "le.ply", binaryPly(bigEndian));
    const std::vector<ImportedMesh> m = importMeshFile(path);
    ASSERT_EQ(m.size(), 1u);
    expectExactly(m[0].positions, kCorners);
    EXPECT_EQ(m[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    // Through the loader too: the mesh path keeps the file's vertices (object space = the file's).
    EXPECT_EQ(loadScene(path).triangleCount(), 2u);
  }
}

TEST(mesh_import, AsciiPlyAndOffPositionsByValue) {
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  std::string off = "OFF\n4 2 0\n";
  for (const glm::dvec3& c : kCorners) {
    char line[96];
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", c.x, c.y, c.z);
    ply += line;
    off += line;
  }
  ply += "3 0 1 2\n3 0 2 3\n";
  off += "3 0 1 2\n3 0 2 3\n";
  for (const auto& [name, text] : {std::pair{"corners.ply", ply}, std::pair{"corners.off", off}}) {
    SCOPED_TRACE(name);
    const std::vector<ImportedMesh> m = importMeshFile(writeMesh(name, text));
    ASSERT_EQ(m.size(), 1u);
    expectExactly(m[0].positions, kCorners);
    EXPECT_EQ(m[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  }
}

TEST(mesh_import, StlPositionsByValueAsciiAndBinary) {
  // The two triangles as an STL soup: corners 0 1 2, then 0 2 3, facet normals left zero.
  const std::vector<int> order = {0, 1, 2, 0, 2, 3};
  std::string ascii = "solid corners\n";
  std::string binary(80, ' ');
  binary += intBytes(2, 4, false);
  for (int t = 0; t < 2; ++t) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    for (int a = 0; a < 3; ++a) binary += floatBytes(0.0f, false);
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& c = kCorners[std::size_t(order[std::size_t(3 * t + k)])];
      char line[96];
      std::snprintf(line, sizeof line, "   vertex %.9g %.9g %.9g\n", c.x, c.y, c.z);
      ascii += line;
      for (int a = 0; a < 3; ++a) binary += floatBytes(float(c[a]), false);
    }
    ascii += "  endloop\n endfacet\n";
    binary += intBytes(0, 2, false);  // the attribute byte count
  }
  ascii += "endsolid corners\n";
  std::vector<glm::dvec3> soup;
  for (int i : order) soup.push_back(kCorners[std::size_t(i)]);
  for (const auto& [name, text] :
       {std::pair{"corners_ascii.stl", ascii}, std::pair{"corners_binary.stl", binary}}) {
    SCOPED_TRACE(name);
    const std::vector<ImportedMesh> m = importMeshFile(writeMesh(name, text));
    ASSERT_EQ(m.size(), 1u);
    // An STL is a soup: a vertex per corner, in file order, each index its own.
    ASSERT_EQ(m[0].indices.size(), 6u);
    std::vector<glm::dvec3> corners;
    for (std::uint32_t i : m[0].indices) corners.push_back(m[0].positions[i]);
    expectExactly(corners, soup);
  }
}

// ---- PLY triangle strips (element tristrips, -1 restarts): decoded by shadelab ----

// A ribbon of 12 vertices, 2k at (k, 1, 0) and 2k + 1 at (k, 0, 0), so that the strip
// 0 1 2 3 ... winds counter-clockwise seen from +Z. Two strip lists: the first restarts after
// one triangle (0 1 2 -1 2 3 4 5: after the restart, (2, 3, 4) is an even triangle again); the
// second joins two runs with the usual zero-area stitch (7 7 8 8), whose four degenerate
// triangles are dropped while still counting for the parity.
const std::vector<std::vector<int>> kStripLists = {{0, 1, 2, -1, 2, 3, 4, 5},
                                                   {4, 5, 6, 7, 7, 8, 8, 9, 10, 11}};
// The triangles GL_TRIANGLE_STRIP draws from them, odd ones stored (t+1, t, t+2).
const std::vector<std::uint32_t> kStripTriangles = {0, 1, 2, 2, 3, 4, 4,  3,  5, 4, 5,
                                                    6, 6, 5, 7, 8, 9, 10, 10, 9, 11};
// Which of them are odd in their run (their first vertex is corner 1).
const std::vector<bool> kStripOdd = {false, false, true, false, true, false, true};

glm::dvec3 ribbonVertex(int i) {
  return {double(i / 2), i % 2 == 0 ? 1.0 : 0.0, 0.0};
}

std::string stripPlyHeader(const std::string& format, const std::string& countType) {
  return "ply\nformat " + format +
         " 1.0\nelement vertex 12\nproperty float x\nproperty float y\nproperty float z\n"
         "element tristrips 2\nproperty list " +
         countType + " int vertex_indices\nend_header\n";
}

std::string asciiStripPly() {
  std::string f = stripPlyHeader("ascii", "int");
  for (int i = 0; i < 12; ++i) {
    const glm::dvec3 p = ribbonVertex(i);
    f += std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " 0\n";
  }
  for (const std::vector<int>& list : kStripLists) {
    f += std::to_string(list.size());
    for (int v : list) f += " " + std::to_string(v);
    f += "\n";
  }
  return f;
}

std::string binaryStripPly(bool bigEndian) {
  std::string f = stripPlyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", "uchar");
  for (int i = 0; i < 12; ++i)
    for (int a = 0; a < 3; ++a) f += floatBytes(float(ribbonVertex(i)[a]), bigEndian);
  for (const std::vector<int>& list : kStripLists) {
    f += intBytes(std::uint32_t(list.size()), 1, bigEndian);
    for (int v : list) f += intBytes(std::uint32_t(v), 4, bigEndian);  // -1 as its 32 bits
  }
  return f;
}

TEST(mesh_import, PlyTriangleStripsAreDecodedWithGlWindingAndRestarts) {
  const std::pair<const char*, std::string> files[] = {{"strips_ascii.ply", asciiStripPly()},
                                                       {"strips_le.ply", binaryStripPly(false)},
                                                       {"strips_be.ply", binaryStripPly(true)}};
  std::vector<glm::dvec3> ribbon;
  for (int i = 0; i < 12; ++i) ribbon.push_back(ribbonVertex(i));
  for (const auto& [name, text] : files) {
    SCOPED_TRACE(name);
    const std::string path = writeMesh(name, text);
    const std::vector<ImportedMesh> m = importMeshFile(path);
    ASSERT_EQ(m.size(), 1u);
    expectExactly(m[0].positions, ribbon);
    EXPECT_EQ(m[0].indices, kStripTriangles);
    // Every triangle keeps the strip's counter-clockwise orientation: facet normal +Z.
    const Scene scene = loadScene(path);
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.triangleCount(), 7u);
    const glm::dvec3 plusZEye =
        glm::normalize(transformVector(glm::inverse(scene.camera.worldFromEye), glm::dvec3(0.0, 0.0, 1.0)));
    for (std::size_t t = 0; t < 7; ++t) expectNear(scene.meshes[0].facetNormalsEye[t], plusZEye);
    // Flat shading: vertex t+2 (corner 2) last; vertex t (corner 0, or 1 when odd) first.
    LoadOptions firstVertex;
    firstVertex.adjustState = [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; };
    const Scene first = loadScene(path, firstVertex);
    for (std::size_t t = 0; t < 7; ++t) {
      EXPECT_EQ(scene.meshes[0].triangles[t].provoking, 2u) << "triangle " << t;
      EXPECT_EQ(first.meshes[0].triangles[t].provoking, kStripOdd[t] ? 1u : 0u) << "triangle " << t;
    }
  }
}

TEST(mesh_import, ExtensionsAreCaseInsensitive) {
  EXPECT_TRUE(isMeshFilePath("a/B.OBJ"));
  EXPECT_TRUE(isMeshFilePath("x.Ply"));
  EXPECT_TRUE(isMeshFilePath("x.stl"));
  EXPECT_TRUE(isMeshFilePath("x.off"));
  EXPECT_FALSE(isMeshFilePath("x.gltf"));
  EXPECT_FALSE(isMeshFilePath("x.glb"));
  EXPECT_FALSE(isMeshFilePath("obj"));
}

// ---- loadScene: the defaults ----

TEST(mesh_scene, DefaultsAreFramingCameraOneDirectionalLightGlMaterialDefaultState) {
  const Scene s = loadScene(meshFile("quad_normals.obj"));
  EXPECT_TRUE(s.camera.isDefault);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  // Toward the light: world (1, 1, 1) normalised; the default camera does not rotate.
  expectNear(glm::dvec3(s.lights[0].positionEye), glm::normalize(glm::dvec3(1.0, 1.0, 1.0)));
  EXPECT_EQ(s.lights[0].positionEye.w, 0.0);
  expectNear(s.lights[0].ambient, {0.0, 0.0, 0.0, 1.0});
  expectNear(s.lights[0].diffuse, {1.0, 1.0, 1.0, 1.0});
  EXPECT_TRUE(s.materials.empty());
  EXPECT_EQ(s.meshes[0].material, -1);
  EXPECT_TRUE(s.state.lighting);
  EXPECT_FALSE(s.state.twoSide);
  EXPECT_TRUE(hasWarning(s, "no --scene-state given"));
  EXPECT_TRUE(hasWarning(s, "using a default perspective camera"));
}

TEST(mesh_scene, HiddenVertexColoursAreWarnedAbout) {
  const Scene s = loadScene(meshFile("colors_ascii.ply"));
  EXPECT_TRUE(s.meshes[0].hasVertexColors());
  EXPECT_TRUE(hasWarning(s, "they do not show"));
}

TEST(mesh_scene, CameraNameWithoutStateFileIsRefused) {
  LoadOptions o;
  o.cameraName = "front";
  const InputError e = meshError(meshFile("quad_normals.obj"), o);
  EXPECT_EQ(e.where(), "--camera");
  EXPECT_TRUE(contains(e.problem(), "--scene-state")) << e.what();
}

// The OBJ quad with normals against the same quad written as glTF (4 shared vertices), both
// without camera, lit by the same state file's light: the same triangles, and the same image.
TEST(mesh_scene, ObjRendersLikeTheSameMeshAsGltf) {
  GltfBuilder g;
  const std::vector<float> pos{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const std::vector<float> nrm{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  g.addNode({{"mesh", g.addMesh(Json::array(
                          {{{"attributes", {{"POSITION", g.addVec3(pos)}, {"NORMAL", g.addVec3(nrm)}}},
                            {"indices", g.addIndices({0, 1, 2, 0, 2, 3})}}}))}});
  GltfBuilder st;
  const int light = st.addLight({{"type", "directional"}});
  st.addNode({{"name", "sun"},
              {"rotation", {-0.2, 0.1, 0.0, 0.97}},
              {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  st.rootExtension() = {{"specularModel", "blinn"}};
  LoadOptions o;
  o.viewport = {24, 16};
  o.sceneStatePath = st.write("quad_state.gltf");
  const Scene fromGltf = loadScene(g.write("quad.gltf"), o);
  const Scene fromObj = loadScene(meshFile("quad_normals.obj"), o);
  ASSERT_EQ(fromObj.triangleCount(), fromGltf.triangleCount());
  ASSERT_EQ(fromObj.lights.size(), 1u);
  ASSERT_EQ(fromGltf.lights.size(), 1u);
  expectNear(fromObj.lights[0].positionEye, fromGltf.lights[0].positionEye);
  expectNear(glm::dvec3(fromObj.camera.worldFromEye[3]), glm::dvec3(fromGltf.camera.worldFromEye[3]));
  const Mesh& a = fromObj.meshes[0];
  const Mesh& b = fromGltf.meshes[0];
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      expectNear(a.positionsEye[a.triangles[t].v[c]], b.positionsEye[b.triangles[t].v[c]], 0.0);
      expectNear(a.cornerNormalEye(t, c), b.cornerNormalEye(t, c), 0.0);
    }
  for (render::Method m : {render::Method::Gouraud, render::Method::Phong, render::Method::Trace}) {
    render::Request r;
    r.method = m;
    r.viewport = o.viewport;
    r.progress = false;
    const RenderOutput ia = render::render(fromObj, r), ib = render::render(fromGltf, r);
    int lit = 0;
    for (int y = 0; y < o.viewport.height; ++y)
      for (int x = 0; x < o.viewport.width; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          EXPECT_EQ(ia.color.at(x, y, ch), ib.color.at(x, y, ch)) << x << "," << y;
          lit += ia.color.at(x, y, ch) > 0.0f;
        }
    EXPECT_GT(lit, 0) << "the quad is drawn and lit";
  }
}

// ---- --scene-state ----

TEST(mesh_scene, StateFileGivesCameraLightsMaterialAndState) {
  LoadOptions o;
  o.sceneStatePath = stateFile().write("state.gltf");
  const Scene s = loadScene(meshFile("colors_ascii.ply"), o);
  EXPECT_FALSE(s.camera.isDefault);
  EXPECT_EQ(s.camera.name, "front");
  expectNear(glm::dvec3(s.camera.worldFromEye[3]), {0.0, 0.0, 5.0});
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  expectNear(s.lights[0].positionEye, {0.0, 3.0, -5.0, 1.0});  // eye space of "front"
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "red");
  expectNear(s.materials[0].front.diffuse, {0.9, 0.1, 0.1, 1.0});
  EXPECT_EQ(s.meshes.size(), 1u);  // the state file's own triangle is not drawn
  EXPECT_EQ(s.meshes[0].material, 0);
  EXPECT_TRUE(s.state.twoSide);
  EXPECT_EQ(s.state.fog.mode, FogMode::Linear);
  EXPECT_FALSE(hasWarning(s, "no --scene-state given"));
  expectNear(s.meshes[0].positionsEye[0], {-1.0, -1.0, -5.0});
}

TEST(mesh_scene, StateFileCameraByName) {
  LoadOptions o;
  o.sceneStatePath = stateFile().write("state.gltf");
  o.cameraName = "top";
  const Scene s = loadScene(meshFile("quad_normals.obj"), o);
  EXPECT_EQ(s.camera.name, "top");
  EXPECT_EQ(s.camera.projection, Camera::Projection::Orthographic);
  o.cameraName = "nope";
  const InputError e = meshError(meshFile("quad_normals.obj"), o);
  EXPECT_EQ(e.file(), o.sceneStatePath);
  EXPECT_TRUE(contains(e.problem(), "'front', 'top'")) << e.what();
}

TEST(mesh_scene, StateFileWithoutCameraFramesTheInputMesh) {
  GltfBuilder st;
  st.rootExtension() = {{"lighting", false}};
  LoadOptions o;
  o.sceneStatePath = st.write("no_camera_state.gltf");
  const Scene s = loadScene(meshFile("quad_normals.obj"), o);
  const Scene d = loadScene(meshFile("quad_normals.obj"));
  EXPECT_TRUE(s.camera.isDefault);
  expectNear(glm::dvec3(s.camera.worldFromEye[3]), glm::dvec3(d.camera.worldFromEye[3]));
  EXPECT_TRUE(s.lights.empty());  // the state file's lights: none
  EXPECT_FALSE(s.state.lighting);
  EXPECT_FALSE(hasWarning(s, "has no lights"));  // lighting is off
  GltfBuilder lit;
  lit.rootExtension() = {{"lighting", true}};
  o.sceneStatePath = lit.write("no_lights_state.gltf");
  EXPECT_TRUE(hasWarning(loadScene(meshFile("quad_normals.obj"), o), "has no lights and lighting is on"));
}

TEST(mesh_scene, StateFileOnGltfInputKeepsGeometryAndMaterials) {
  GltfBuilder g;
  const int mat = g.addMaterial({{"name", "own"}});
  Json prim = g.triangle();
  prim["material"] = mat;
  g.addNode({{"mesh", g.addMesh(Json::array({prim}))}});
  addIdentityCamera(g, "own-camera");
  const int light = g.addLight({{"type", "directional"}});
  g.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  LoadOptions o;
  o.sceneStatePath = stateFile().write("state.gltf");
  const Scene s = loadScene(g.write("own.gltf"), o);
  EXPECT_EQ(s.camera.name, "front");
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Point);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "own");
  EXPECT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(s.state.twoSide);
  expectNear(s.meshes[0].positionsEye[1], {1.0, 0.0, -5.0});
}

TEST(mesh_scene, AdjustStateAppliesOnTopOfTheStateFile) {
  LoadOptions o;
  o.sceneStatePath = stateFile().write("state.gltf");
  o.adjustState = [](SceneState& st) { st.provokingVertex = ProvokingVertex::First; };
  const Scene s = loadScene(meshFile("quad_normals.obj"), o);
  EXPECT_TRUE(s.state.twoSide);
  EXPECT_EQ(s.meshes[0].triangles[0].provoking, 0u);
}

TEST(mesh_scene, StateFileErrorsNameTheStateFileAndPath) {
  GltfBuilder st;
  st.rootExtension() = {{"lightModel", {{"ambient", {0.1, 0.2}}}}};
  LoadOptions o;
  o.sceneStatePath = st.write("bad_state.gltf");
  const InputError e = meshError(meshFile("quad_normals.obj"), o);
  EXPECT_EQ(e.file(), o.sceneStatePath);
  EXPECT_EQ(e.where(), "extensions.SHADELAB_fixed_function.lightModel.ambient");
  o.sceneStatePath = meshFile("no-such-state.gltf");
  const InputError missing = meshError(meshFile("quad_normals.obj"), o);
  EXPECT_EQ(missing.file(), o.sceneStatePath);
  EXPECT_TRUE(contains(missing.problem(), "cannot open")) << missing.what();
}

}  // namespace
}  // namespace shadelab::test
