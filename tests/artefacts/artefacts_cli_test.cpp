// `shadelab artefacts` end to end: the JSON it writes, its exit codes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace {

using shadelab::test::CommandResult;
using shadelab::test::runShadelab;
using shadelab::test::Stderr;
using shadelab::test::tempDir;
using shadelab::test::TempDirState;

TEST(ArtefactsCommand, PerspectiveWritesItsJsonAndExitsZero) {
  const std::string dir = tempDir("artefacts-cli", TempDirState::Emptied).string();
  ASSERT_EQ(runShadelab("artefacts perspective --size 96x96 --lengths 1,4 -o " + dir).exitCode, 0);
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
  const std::string dir = tempDir("artefacts-bad", TempDirState::Emptied).string();
  EXPECT_EQ(runShadelab("artefacts perspective --lengths 1,-2 -o " + dir).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts nosuchkind -o " + dir).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts perspective --size 12 -o " + dir).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts perspective --bogus -o " + dir).exitCode, 2);
  // another kind's option is refused, not silently ignored
  EXPECT_EQ(runShadelab("artefacts perspective --angles 3 -o " + dir).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts orientation --angles 1 -o " + dir).exitCode, 2);
}

// The render parameters are refused with the limits and the words of `shadelab render`
// (render::validate), before the output folder exists: nothing is created, nothing rendered.
TEST(ArtefactsCommand, BadRenderParametersExitTwoNamingTheOptionAndCreateNothing) {
  const std::string out = tempDir("artefacts-parent", TempDirState::Emptied).string() + "/out";
  for (const auto& [args, option] :
       std::vector<std::pair<std::string, std::string>>{{"--threads -1", "--threads"},
                                                        {"--threads 100000", "--threads"},
                                                        {"--size 0x64", "--size"},
                                                        {"--size 12", "--size"}}) {
    const CommandResult r = runShadelab("artefacts perspective " + args + " -o " + out, Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

// A kind's own options are validated before the output folder exists too.
TEST(ArtefactsCommand, BadKindOptionsCreateNothing) {
  const std::string out = tempDir("artefacts-parent", TempDirState::Emptied).string() + "/out";
  EXPECT_EQ(runShadelab("artefacts perspective --lengths 1,-2 -o " + out).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts orientation --angles 1 -o " + out).exitCode, 2);
  EXPECT_EQ(runShadelab("artefacts tvertex --t-position 1.5 -o " + out).exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// tvertex's snapping bits are the rasterizer's option, with render's limits (0 to 16).
TEST(ArtefactsCommand, TVertexSubpixelBitsHaveTheRasterizersLimits) {
  const std::string out = tempDir("artefacts-parent", TempDirState::Emptied).string() + "/out";
  const CommandResult r = runShadelab("artefacts tvertex --subpixel-bits 17 -o " + out, Stderr::Merged);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.out.find("--subpixel-bits"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runShadelab("artefacts tvertex --size 64x64 --no-images --subpixel-bits 16 -o " + out).exitCode,
            0);
}

// tvertex at roll 90 (the seam vertical in the image) measures the seam and says how many
// samples along it it measured; a seam too short to sample exits 2 with a message and a JSON
// that says it was not measurable, never "0 samples, jump 0, exit 0".
TEST(ArtefactsCommand, TVertexMeasuresAVerticalSeamAndRefusesAnUnmeasurableOne) {
  const std::string dir = tempDir("artefacts-tvertex", TempDirState::Emptied).string();
  const CommandResult r =
      runShadelab("artefacts tvertex --size 128x128 --no-images --camera-roll 90 -o " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("samples along the seam"), std::string::npos) << r.out;
  std::ifstream in(dir + "/tvertex.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("seam").at("measurable").get<bool>());
  EXPECT_GT(j.at("seam").at("samples").get<int>(), 40);
  EXPECT_GT(j.at("seam").at("gouraud").at("max_jump").get<double>(), 0.4);
  EXPECT_NEAR(j.at("seam").at("gouraud").at("at_t_vertex").get<double>(),
              j.at("seam").at("predicted").at("at_t_vertex").get<double>(), 0.002);

  const std::string small = tempDir("artefacts-tvertex-small", TempDirState::Emptied).string();
  const CommandResult s = runShadelab("artefacts tvertex --size 24x24 --no-images -o " + small);
  EXPECT_EQ(s.exitCode, 2) << s.out << s.err;
  EXPECT_NE(s.err.find("not measurable"), std::string::npos) << s.err;
  std::ifstream sin(small + "/tvertex.json");
  ASSERT_TRUE(sin.good());
  const nlohmann::json sj = nlohmann::json::parse(sin);
  EXPECT_FALSE(sj.at("seam").at("measurable").get<bool>());
  EXPECT_TRUE(sj.at("seam").at("gouraud").at("max_jump").is_null());
}

}  // namespace
