// `shadelab render --method trace` as a user runs it: --geometry exact on a scene that declares
// no exact surface says so (and still renders), and stays quiet on one that declares a sphere.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exitCode = -1;
  std::string stderrText;
};

CommandRun renderExact(const std::string& scene) {
  const fs::path dir = fs::temp_directory_path() / ("shadelab-render-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path err = dir / "stderr.txt", image = dir / "out.png";
  const std::string cmd = std::string(SHADELAB_BINARY) + " render " + std::string(SHADELAB_SOURCE_DIR) + "/scenes/" +
                          scene + " --method trace --geometry exact --size 16x16 -o " + image.string() + " 2>" +
                          err.string();
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  r.stderrText = s.str();
  EXPECT_TRUE(fs::exists(image)) << cmd;
  fs::remove_all(dir);
  return r;
}

TEST(RenderCommand, ExactGeometryOnAPlainMeshWarns) {
  const CommandRun plain = renderExact("perspective-receding.gltf");
  EXPECT_EQ(plain.exitCode, 0);
  EXPECT_NE(plain.stderrText.find("declares no exact surface"), std::string::npos) << plain.stderrText;
  const CommandRun sphere = renderExact("term-diffuse.gltf");
  EXPECT_EQ(sphere.exitCode, 0);
  EXPECT_EQ(sphere.stderrText.find("warning"), std::string::npos) << sphere.stderrText;
}

}  // namespace
