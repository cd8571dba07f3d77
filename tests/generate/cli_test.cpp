// `shadelab scene` as users call it: help answers, a scene is written, a bad option exits 2
// with a message naming it and writes nothing.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

CommandRun shadelab(const std::string& args) {
  const fs::path log = fs::path(::testing::TempDir()) / "shadelab_generate_cli.log";
  const std::string command = std::string("\"") + SHADELAB_BINARY + "\" " + args + " > \"" +
                              log.string() + "\" 2>&1";
  CommandRun r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  return r;
}

fs::path outDir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "shadelab_generate_cli";
  fs::create_directories(dir);
  return dir;
}

TEST(generateCli, HelpAnswers) {
  const CommandRun scene = shadelab("scene --help");
  EXPECT_EQ(scene.status, 0);
  for (const char* kind : {"sphere", "grid", "polygon", "tvertex", "strip", "receding"})
    EXPECT_NE(scene.output.find(kind), std::string::npos) << kind;
  const CommandRun sphere = shadelab("scene sphere --help");
  EXPECT_EQ(sphere.status, 0);
  EXPECT_NE(sphere.output.find("--segments"), std::string::npos);
  EXPECT_NE(sphere.output.find("--light"), std::string::npos);
}

TEST(generateCli, WritesAScene) {
  const fs::path file = outDir() / "polygon.gltf";
  fs::remove(file);
  const CommandRun r = shadelab("scene polygon --vertices \"-1,-1;1,-1;1,1;-1,1\" --values 1,0,1,0 "
                         "--camera-pos 0,0,5 --light directional:0,0,-1 -o \"" + file.string() + "\"");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["nodes"][1]["translation"], nlohmann::json({0.0, 0.0, 5.0}));
}

TEST(generateCli, BadOptionsExitTwoAndWriteNothing) {
  const fs::path file = outDir() / "bad.gltf";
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
    const CommandRun r = shadelab(std::string(c.args) + " -o \"" + file.string() + "\"");
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.mentions), std::string::npos) << c.args << ": " << r.output;
    EXPECT_FALSE(fs::exists(file)) << c.args;
  }
  const CommandRun glb = shadelab("scene sphere -o \"" + (outDir() / "x.glb").string() + "\"");
  EXPECT_EQ(glb.status, 2);
  EXPECT_NE(glb.output.find(".gltf"), std::string::npos) << glb.output;
}

}  // namespace
