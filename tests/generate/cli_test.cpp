// `shadelab scene` as users call it: help answers, a scene is written, a bad option exits 2
// with a message naming it and writes nothing.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using shadelab::test::CommandResult;
using shadelab::test::runShadelab;
using shadelab::test::Stderr;
using shadelab::test::tempDir;

TEST(GenerateCli, HelpAnswers) {
  const CommandResult scene = runShadelab("scene --help", Stderr::Merged);
  EXPECT_EQ(scene.exitCode, 0);
  for (const char* kind : {"sphere", "grid", "polygon", "tvertex", "strip", "receding", "cylinder", "torus",
                           "bilinear", "subdivision"})
    EXPECT_NE(scene.out.find(kind), std::string::npos) << kind;
  const CommandResult sphere = runShadelab("scene sphere --help", Stderr::Merged);
  EXPECT_EQ(sphere.exitCode, 0);
  EXPECT_NE(sphere.out.find("--segments"), std::string::npos);
  EXPECT_NE(sphere.out.find("--light"), std::string::npos);
}

TEST(GenerateCli, WritesAScene) {
  const fs::path file = tempDir("generate-cli") / "polygon.gltf";
  fs::remove(file);
  const CommandResult r = runShadelab(
      "scene polygon --vertices \"-1,-1;1,-1;1,1;-1,1\" --values 1,0,1,0 "
      "--camera-pos 0,0,5 --light directional:0,0,-1 -o \"" +
          file.string() + "\"",
      Stderr::Merged);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["nodes"][1]["translation"], nlohmann::json({0.0, 0.0, 5.0}));
}

TEST(GenerateCli, BadOptionsExitTwoAndWriteNothing) {
  const fs::path file = tempDir("generate-cli") / "bad.gltf";
  fs::remove(file);
  const struct {
    const char* args;
    const char* mentions;
  } cases[] = {
      {"scene sphere --segments 2", "--segments"},
      {"scene grid --cells 8", "--cells"},
      {"scene polygon --vertices \"0,0;0,1;1,0\"", "--vertices"},
      {"scene sphere --light sun:1,1,1", "--light"},
      {"scene strip --fog linear:1", "--fog"},
      {"scene receding --pattern dots", "--pattern"},
      {"scene tvertex --camera-pos 0,0", "--camera-pos"},
  };
  for (const auto& c : cases) {
    const CommandResult r =
        runShadelab(std::string(c.args) + " -o \"" + file.string() + "\"", Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.mentions), std::string::npos) << c.args << ": " << r.out;
    EXPECT_FALSE(fs::exists(file)) << c.args;
  }
  const CommandResult obj =
      runShadelab("scene sphere -o \"" + (tempDir("generate-cli") / "x.obj").string() + "\"", Stderr::Merged);
  EXPECT_EQ(obj.exitCode, 2);
  EXPECT_NE(obj.out.find(".glb"), std::string::npos) << obj.out;
}

TEST(GenerateCli, NewKindsTransformsAreaLightAndGlb) {
  const struct {
    const char* args;
    const char* mentions;
  } bad[] = {
      {"scene torus --minor 2 --major 1", "--minor"},
      {"scene cylinder --rings 0", "--rings"},
      {"scene bilinear --corners \"0,0,0;1,0,0;1,1,0\"", "--corners"},
      {"scene subdivision --size -1", "--size"},
      {"scene sphere --scale 0", "--scale"},
      {"scene grid --rotate 1,2", "--rotate"},
      {"scene grid --translate x,0,0", "--translate"},
      {"scene grid --area-light 0,0,1:0,1", "--area-light"},
      {"scene grid --area-light 0,0,1:1,1:0,4", "--area-light"},
  };
  const fs::path file = tempDir("generate-cli") / "bad2.glb";
  fs::remove(file);
  for (const auto& c : bad) {
    const CommandResult r =
        runShadelab(std::string(c.args) + " -o \"" + file.string() + "\"", Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.mentions), std::string::npos) << c.args << ": " << r.out;
    EXPECT_FALSE(fs::exists(file)) << c.args;
  }
  for (const char* kind : {"cylinder", "torus", "bilinear", "subdivision"}) {
    const fs::path out = tempDir("generate-cli") / (std::string(kind) + ".glb");
    fs::remove(out);
    const CommandResult r = runShadelab(
        std::string("scene ") + kind +
            " --rotate 30 --scale 2 --translate 0,1,0 --area-light 0,0,5:1,1 -o \"" + out.string() + "\"",
        Stderr::Merged);
    ASSERT_EQ(r.exitCode, 0) << kind << ": " << r.out;
    EXPECT_NE(r.out.find("1 light"), std::string::npos) << r.out;
    std::ifstream in(out, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF") << kind;
  }
  const CommandResult help = runShadelab("scene torus --help", Stderr::Merged);
  for (const char* flag :
       {"--major", "--minor", "--translate", "--rotate", "--scale", "--area-light", ".glb"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
}

}  // namespace
