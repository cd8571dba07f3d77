// `shadelab artefacts` end to end: the JSON it writes, its exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "test_util.h"

namespace {

int runShadelab(const std::string& args) {
  const std::string cmd = std::string(SHADELAB_BINARY) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The exit code, and stdout and stderr together in `output`.
int runShadelab(const std::string& args, std::string& output) {
  const std::string cmd = std::string(SHADELAB_BINARY) + " " + args + " 2>&1";
  output.clear();
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ArtefactsCommand, PerspectiveWritesItsJsonAndExitsZero) {
  const std::string dir = freshDir("cli");
  ASSERT_EQ(runShadelab("artefacts perspective --size 96x96 --lengths 1,4 -o " + dir), 0);
  std::ifstream in(dir + "/perspective.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("kind"), "perspective");
  ASSERT_EQ(j.at("series").size(), 2u);
  for (const auto& p : j.at("series")) {
    EXPECT_TRUE(p.contains("r"));
    EXPECT_TRUE(p.contains("measured"));
    EXPECT_TRUE(p.contains("bound"));
  }
  EXPECT_TRUE(std::ifstream(dir + "/perspective_L1_screen.png").good());
}

TEST(ArtefactsCommand, BadInputExitsTwo) {
  const std::string dir = freshDir("bad");
  EXPECT_EQ(runShadelab("artefacts perspective --lengths 1,-2 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts nosuchkind -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts perspective --size 12 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts perspective --bogus -o " + dir), 2);
  // another kind's option is refused, not silently ignored
  EXPECT_EQ(runShadelab("artefacts perspective --angles 3 -o " + dir), 2);
  EXPECT_EQ(runShadelab("artefacts orientation --angles 1 -o " + dir), 2);
}

// The render parameters are refused with the limits and the words of `shadelab render`
// (render::validate), before the output folder exists: nothing is created, nothing rendered.
TEST(ArtefactsCommand, BadRenderParametersExitTwoNamingTheOptionAndCreateNothing) {
  const std::string out = freshDir("parent") + "/out";
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--threads -1", "--threads"},
           {"--threads 100000", "--threads"},
           {"--size 0x64", "--size"},
           {"--size 12", "--size"}}) {
    std::string output;
    EXPECT_EQ(runShadelab("artefacts perspective " + args + " -o " + out, output), 2) << args;
    EXPECT_NE(output.find(option), std::string::npos) << args << ": " << output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

// A kind's own options are validated before the output folder exists too.
TEST(ArtefactsCommand, BadKindOptionsCreateNothing) {
  const std::string out = freshDir("parent") + "/out";
  EXPECT_EQ(runShadelab("artefacts perspective --lengths 1,-2 -o " + out), 2);
  EXPECT_EQ(runShadelab("artefacts orientation --angles 1 -o " + out), 2);
  EXPECT_EQ(runShadelab("artefacts tvertex --t-position 1.5 -o " + out), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// tvertex's snapping bits are the rasterizer's option, with render's limits (0 to 16).
TEST(ArtefactsCommand, TVertexSubpixelBitsHaveTheRasterizersLimits) {
  const std::string out = freshDir("parent") + "/out";
  std::string output;
  EXPECT_EQ(runShadelab("artefacts tvertex --subpixel-bits 17 -o " + out, output), 2);
  EXPECT_NE(output.find("--subpixel-bits"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runShadelab("artefacts tvertex --size 64x64 --no-images --subpixel-bits 16 -o " + out), 0);
}

}  // namespace
