// The shadelab command on user meshes: render and inspect read .obj/.ply/.stl, --scene-state
// applies, and a broken mesh exits 2 with the file and line (docs/MESH_INPUT.md).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {
namespace {

std::string meshFile(const std::string& name) {
  return shellQuote(std::string(SHADELAB_TEST_DATA) + "/meshes/" + name);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(mesh_cli, RenderObjWritesThePng) {
  const std::filesystem::path out = tempDir("mesh-cli", TempDirState::Emptied) / "out.png";
  const CommandResult r = runShadelab("render " + meshFile("quad_normals.obj") + " -o " +
                                      shellQuote(out.string()) + " --size 32x24");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(out));
  EXPECT_TRUE(contains(r.err, "no --scene-state given")) << r.err;
}

TEST(mesh_cli, InspectPlyPrintsTheCounts) {
  const CommandResult r = runShadelab("inspect " + meshFile("colors_binary.ply") + " --size 32x32");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "2 triangles")) << r.out;
  EXPECT_TRUE(contains(r.out, "no --scene-state given")) << r.out;
}

TEST(mesh_cli, SceneStateFlagOnRenderAndInspect) {
  const std::filesystem::path dir = tempDir("mesh-cli");
  const std::string state = writeFile(dir / "state.gltf", R"({"asset": {"version": "2.0"},
    "extensionsUsed": ["SHADELAB_fixed_function"],
    "extensions": {"SHADELAB_fixed_function": {"lighting": false}},
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
    "nodes": [{"name": "eye", "camera": 0, "translation": [0, 0, 4]}],
    "scenes": [{"nodes": [0]}]})");
  const CommandResult r = runShadelab("inspect " + meshFile("tri_ascii.stl") + " --scene-state " +
                                      shellQuote(state) + " --camera eye");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "eye")) << r.out;
  EXPECT_FALSE(contains(r.err, "no --scene-state given")) << r.err;
  const CommandResult bad =
      runShadelab("render " + meshFile("tri_ascii.stl") + " -o " + shellQuote((dir / "x.png").string()) +
                  " --scene-state " + shellQuote(state) + " --camera nope");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(contains(bad.err, "error: " + state + ": nodes: no camera node is named 'nope'")) << bad.err;
}

TEST(mesh_cli, BrokenObjExitsTwoWithTheLine) {
  const std::filesystem::path out = tempDir("mesh-cli", TempDirState::Emptied) / "bad.png";
  const CommandResult r =
      runShadelab("render " + meshFile("bad_index.obj") + " -o " + shellQuote(out.string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "shadelab render: error: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "bad_index.obj: line 4: vertex index 99")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(mesh_cli, HelpTextsNameTheMeshFormats) {
  for (const char* cmd : {"render", "inspect", "verify", "report", "tradeoff"}) {
    const CommandResult r = runShadelab(std::string(cmd) + " --help");
    EXPECT_TRUE(contains(r.out, ".obj")) << cmd << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "--scene-state")) << cmd << ": " << r.out;
  }
}

}  // namespace
}  // namespace shadelab::test
