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
  for (const char* kind : {"sphere", "grid", "polygon", "tvertex", "strip", "receding"})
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
  const CommandResult glb =
      runShadelab("scene sphere -o \"" + (tempDir("generate-cli") / "x.glb").string() + "\"", Stderr::Merged);
  EXPECT_EQ(glb.exitCode, 2);
  EXPECT_NE(glb.out.find(".gltf"), std::string::npos) << glb.out;
}

}  // namespace
