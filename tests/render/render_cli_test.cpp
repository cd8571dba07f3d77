// The commands behind the render front door (src/render/render.h): a refused request exits 2
// naming the option, leaves no output and does not read the scene.
#include <filesystem>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::render {
namespace {

TEST(render_request, CommandsRefuseBeforeAnyWork) {
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";
  const std::filesystem::path out = test::tempDir("render-request") / "out.png";
  struct Case {
    std::string args, option;
  } cases[] = {
      {"render " + scene + " --method gouraud --shadows -o " + out.string(), "--shadows"},
      {"render " + scene + " --method trace --interp screen -o " + out.string(), "--interp"},
      {"render " + scene + " --threads -1 -o " + out.string(), "--threads"},
      {"render " + scene + " --size 40000x16 -o " + out.string(), "--size"},
      {"render " + scene + " --spp 3 -o " + out.string(), "--spp"},
      // Refused before the scene is read: the file does not exist, yet the option is named.
      {"render /nonexistent.gltf --method flat --subpixel-bits 20 -o " + out.string(), "--subpixel-bits"},
      {"inspect /nonexistent.gltf --threads -1", "--threads"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::runShadelab(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

// --repeat N renders N frames in one process, writes the last and prints the first frame's
// time and the min/median of the others (every frame bit-identical, or the command fails).
TEST(render_repeat, PrintsFrameTimesAndWritesTheSameImage) {
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";
  const std::filesystem::path dir = test::tempDir("render-repeat");
  const test::CommandResult one = test::runShadelab("render " + scene + " --method gouraud --size 64x48 -o " +
                                                    (dir / "one.png").string());
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const test::CommandResult five = test::runShadelab(
      "render " + scene + " --method gouraud --size 64x48 --repeat 5 -o " + (dir / "five.png").string());
  ASSERT_EQ(five.exitCode, 0) << five.err;
  EXPECT_NE(five.err.find("frames: 5, first "), std::string::npos) << five.err;
  EXPECT_NE(five.err.find("the other 4: min "), std::string::npos) << five.err;
  EXPECT_NE(five.err.find("median "), std::string::npos) << five.err;
  EXPECT_EQ(one.err.find("frames:"), std::string::npos) << "a single frame prints no timing line";
  EXPECT_EQ(test::readFile(dir / "one.png"), test::readFile(dir / "five.png"));
  const test::CommandResult bad =
      test::runShadelab("render " + scene + " --method gouraud --repeat 0 -o " + (dir / "bad.png").string());
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--repeat"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

// The rasterizer's progress bar, paced by work units (SHADELAB_PROGRESS=always draws each move
// of the percentage, src/core/util/progress.h): a small scene at 64 samples per pixel is one
// chunk of primitives, yet the bar must move band by band while it runs (the renderer advances
// it after each band) rather than jump from the set-up's share to the end. No clock is
// involved: the count of redraws depends only on the bands.
TEST(render_progress, BarMovesBandByBandDuringARasterRender) {
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-specular-high.gltf";
  const std::filesystem::path dir = test::tempDir("render-progress");
  const test::CommandResult r =
      test::runCommand("SHADELAB_PROGRESS=always " + test::shellQuote(SHADELAB_BINARY) + " render " + scene +
                       " --method phong --spp 64 --size 96x96 --threads 1 -o " + (dir / "long.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<int> percents;
  for (std::size_t at = r.err.find("raster ["); at != std::string::npos;
       at = r.err.find("raster [", at + 1)) {
    const std::size_t close = r.err.find("] ", at);
    if (close == std::string::npos) break;
    percents.push_back(std::atoi(r.err.c_str() + close + 2));
  }
  ASSERT_FALSE(percents.empty()) << "no progress bar under SHADELAB_PROGRESS=always:\n" << r.err;
  EXPECT_EQ(percents.back(), 100) << r.err;
  int below100 = 0;
  for (int p : percents) below100 += p < 100;
  // The set-up's tenth, then one redraw per band whose share moves the percentage.
  EXPECT_GE(below100, 4) << "the bar should track the bands as they finish:\n" << r.err;
  for (std::size_t i = 1; i < percents.size(); ++i) EXPECT_GT(percents[i], percents[i - 1]) << r.err;
  // And by default, off a terminal, nothing.
  const test::CommandResult quiet = test::runCommand(test::shellQuote(SHADELAB_BINARY) + " render " + scene +
                                                     " --method phong --spp 64 --size 96x96 --threads 1 -o " +
                                                     (dir / "quiet.png").string());
  ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("raster ["), std::string::npos) << quiet.err;
  EXPECT_EQ(test::readFile(dir / "long.png"), test::readFile(dir / "quiet.png"));
}

TEST(render_progress, AnUnknownPacingIsRefusedNamingTheVariable) {
  const std::string scene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-specular-high.gltf";
  const std::filesystem::path dir = test::tempDir("render-progress-bad");
  const test::CommandResult r =
      test::runCommand("SHADELAB_PROGRESS=loud " + test::shellQuote(SHADELAB_BINARY) + " render " + scene +
                       " --method gouraud --size 16x16 -o " + (dir / "x.png").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("SHADELAB_PROGRESS"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("use auto, always or never"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace shadelab::render
