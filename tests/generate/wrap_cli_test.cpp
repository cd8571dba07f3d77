// `shadelab scene wrap MESH`: a user's mesh written as a scene with the kinds' options. The
// scene loads back to the mesh's own geometry (the same triangles the mesh gives loadScene
// directly), in every output form (.gltf embedded, .gltf with an external .bin, .glb), with the
// options applied; bad meshes and bad combinations exit 2 and write nothing.
#include <filesystem>

#include <gtest/gtest.h>

#include "src/core/scene/gltf_loader.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using shadelab::test::CommandResult;
using shadelab::test::runShadelab;
using shadelab::test::shellQuote;
using shadelab::test::Stderr;
using shadelab::test::tempDir;
using shadelab::test::TempDirState;

const std::string kMeshes = std::string(SHADELAB_TEST_DATA) + "/meshes/";

// Positions in world space: the camera frames them differently in the two scenes, so the
// comparison undoes each scene's camera.
std::vector<glm::dvec3> worldPositions(const shadelab::Scene& s) {
  std::vector<glm::dvec3> out;
  for (const shadelab::Mesh& m : s.meshes)
    for (const glm::dvec3& p : m.positionsEye)
      out.push_back(glm::dvec3(s.camera.worldFromEye * glm::dvec4(p, 1.0)));
  return out;
}

TEST(SceneWrap, EveryOutputFormLoadsBackToTheMeshsGeometry) {
  const fs::path dir = tempDir("generate-wrap", TempDirState::Emptied);
  for (const char* mesh : {"quad_normals.obj", "colors_binary.ply", "tri_binary.stl", "two_objects.obj"}) {
    SCOPED_TRACE(mesh);
    const shadelab::Scene direct = shadelab::loadScene(kMeshes + mesh);
    for (const std::string out : {"w.gltf", "w.glb", "x.gltf"}) {
      SCOPED_TRACE(out);
      const std::string extra = out == "x.gltf" ? " --external-buffer" : "";
      const CommandResult r = runShadelab(
          "scene wrap " + shellQuote(kMeshes + mesh) + extra + " -o " + shellQuote((dir / out).string()),
          Stderr::Merged);
      ASSERT_EQ(r.exitCode, 0) << r.out;
      if (out == "x.gltf") {
        EXPECT_TRUE(fs::exists(dir / "x.bin"));
        EXPECT_NE(r.out.find("x.bin"), std::string::npos) << r.out;
      }
      const shadelab::Scene wrapped = shadelab::loadScene((dir / out).string());
      EXPECT_EQ(wrapped.triangleCount(), direct.triangleCount());
      const std::vector<glm::dvec3> a = worldPositions(direct), b = worldPositions(wrapped);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT(glm::length(a[i] - b[i]), 1e-5) << i;
      ASSERT_EQ(wrapped.meshes.size(), 1u);  // every mesh of the file in one primitive
      EXPECT_EQ(wrapped.meshes[0].hasVertexNormals(), direct.meshes[0].hasVertexNormals());
      EXPECT_EQ(wrapped.meshes[0].hasVertexColors(), direct.meshes[0].hasVertexColors());
    }
  }
}

TEST(SceneWrap, TheKindsOptionsApply) {
  const fs::path dir = tempDir("generate-wrap-options", TempDirState::Emptied);
  const std::string out = (dir / "o.gltf").string();
  ASSERT_EQ(
      runShadelab("scene wrap " + shellQuote(kMeshes + "tetra.obj") +
                  " --scale 2 --light point:0,1,2 --light point:1,1,2 --fog exp:0.3 --shininess 64 -o " +
                  shellQuote(out))
          .exitCode,
      0);
  const shadelab::Scene s = shadelab::loadScene(out);
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.state.fog.mode, shadelab::FogMode::Exp);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].front.shininess, 64.0);
  // The node scale: the tetrahedron's unit edges are 2 long in world space.
  const std::vector<glm::dvec3> p = worldPositions(s);
  double longest = 0;
  for (const glm::dvec3& a : p)
    for (const glm::dvec3& b : p) longest = std::max(longest, glm::length(a - b));
  EXPECT_NEAR(longest, 2.0 * std::sqrt(2.0), 1e-5);
}

TEST(SceneWrap, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = tempDir("generate-wrap-bad", TempDirState::Emptied);
  const std::string out = shellQuote((dir / "bad.gltf").string());
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{shellQuote(kMeshes + "bad_index.obj") + " -o " + out, "line 4: vertex index 99"},
        Case{shellQuote(kMeshes + "truncated_binary.ply") + " -o " + out, "truncated"},
        Case{shellQuote(std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf") + " -o " + out,
             "scene wrap reads .obj"},
        Case{shellQuote(kMeshes + "tetra.obj") + " --external-buffer -o " +
                 shellQuote((dir / "bad.glb").string()),
             "--external-buffer"},
        Case{shellQuote(kMeshes + "tetra.obj") + " --camera-pos 1,2 -o " + out, "--camera-pos"},
        Case{shellQuote(kMeshes + "tetra.obj") + " -o " + shellQuote((dir / "bad.obj").string()),
             "--output"}}) {
    const CommandResult r = runShadelab("scene wrap " + c.args, Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
