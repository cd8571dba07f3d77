// shadelab inspect --pixel with a rasterizer method: the explanation's parts, the row orders,
// fractional points, and the refusals (exit 2 naming the option).
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

namespace shadelab::render {
namespace {

const std::string kScene = std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf";

std::string inspect(const std::string& args) {
  const test::CommandResult r =
      test::runShadelab("inspect " + test::shellQuote(kScene) + " --size 32x24 " + args);
  EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
  return r.out;
}

TEST(inspect_cli, RasterPixelIsExplained) {
  for (const char* method : {"flat", "gouraud", "phong"}) {
    const std::string out = inspect(std::string("--method ") + method + " --pixel 16,12");
    for (const char* part : {"sample: window (16.5, 11.5) in pixel (16, 12) file row, GL row 11",
                             "covered by:", "primid", "depth test (LESS", "vertices (window x, y, z_w, 1/w)",
                             "barycentrics", "perspective-correct", "interpolated (incremental",
                             "rasterizer colour", "ground truth (trace", "difference (rasterizer - truth)"})
      EXPECT_NE(out.find(part), std::string::npos) << method << ": no '" << part << "' in\n" << out;
  }
  EXPECT_NE(inspect("--method gouraud --pixel 16,12").find("lit front"), std::string::npos);
  EXPECT_NE(inspect("--method phong --pixel 16,12").find("nEye"), std::string::npos);
  const std::string background = inspect("--method gouraud --pixel 0,0");
  EXPECT_NE(background.find("no primitive covers the sample: background"), std::string::npos) << background;
}

TEST(inspect_cli, GlRowsAndFractionalPointsNameTheSameSample) {
  // File row 5 of 24 is GL row 18; its centre is the point (7.5, 18.5) in window coordinates,
  // which is 7.5,5.5 as a fractional file-row point.
  const std::string file = inspect("--method gouraud --pixel 7,5");
  EXPECT_EQ(inspect("--method gouraud --pixel 7,18 --gl-rows"), file);
  EXPECT_EQ(inspect("--method gouraud --pixel 7.5,5.5"), file);
  EXPECT_EQ(inspect("--method gouraud --pixel 7.5,18.5 --gl-rows"), file);
  const std::string off = inspect("--method gouraud --pixel 7.25,5.5");
  EXPECT_NE(off.find("sample: window (7.25, 18.5) in pixel (7, 5)"), std::string::npos) << off;
  EXPECT_NE(off.find("off the render's sample grid"), std::string::npos) << off;
  // The tracer's explanation takes --gl-rows too.
  const std::string traced = inspect("--pixel 16,12");
  EXPECT_EQ(inspect("--pixel 16,11 --gl-rows"), traced);
}

TEST(inspect_cli, BadPixelsAreRefused) {
  struct Case {
    std::string args, option;
  } cases[] = {
      {"--method gouraud --pixel 32,0", "--pixel"},
      {"--method gouraud --pixel 0,24 --gl-rows", "--pixel"},
      {"--method gouraud --pixel 3", "--pixel"},
      {"--method gouraud --pixel 3,x", "--pixel"},
      {"--method gouraud --pixel 3,4,5", "--pixel"},
      {"--method gouraud --pixel -1,4", "--pixel"},
      {"--method gouraud --pixel 3.5,0.0", "--pixel"},  // the top edge of the image: outside
      {"--pixel 3.5,4.5", "--pixel"},                   // the tracer explains pixel centres
      {"--method gouraud --pixel 3,4 --geometry exact", "--geometry"},
      {"--method gouraud", "--method"},
      {"--pixel 3,4 --interp screen", "--interp"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r =
        test::runShadelab("inspect " + test::shellQuote(kScene) + " --size 32x24 " + c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace shadelab::render

namespace shadelab::render {
namespace {

// The GL-limit warnings reach users through every command that loads a scene: inspect lists
// them, render and verify print them on stderr and still do their work.
TEST(scene_warnings_cli, NineLightsAreReportedByInspectRenderAndVerify) {
  const std::string dir = test::tempDir("cli-nine-lights", test::TempDirState::Emptied).string();
  const std::string scene = dir + "/nine.gltf", png = dir + "/nine.png";
  std::string lights;
  for (int i = 0; i < 9; ++i) lights += " --light point:" + std::to_string(i - 4) + ",0,2";
  ASSERT_EQ(test::runShadelab("scene grid --cells 2x2" + lights + " -o " + test::shellQuote(scene)).exitCode,
            0);
  const test::CommandResult inspected = test::runShadelab("inspect " + test::shellQuote(scene));
  EXPECT_EQ(inspected.exitCode, 0) << inspected.err;
  EXPECT_NE(inspected.out.find("warnings: 1"), std::string::npos) << inspected.out;
  EXPECT_NE(inspected.out.find("the scene has 9 lights; GL 2.1 guarantees only MAX_LIGHTS = 8"),
            std::string::npos)
      << inspected.out;
  const test::CommandResult rendered = test::runShadelab(
      "render " + test::shellQuote(scene) + " --method gouraud --size 16x16 -o " + test::shellQuote(png));
  EXPECT_EQ(rendered.exitCode, 0) << rendered.err;
  EXPECT_NE(rendered.err.find("warning: " + scene + ": nodes["), std::string::npos) << rendered.err;
  EXPECT_NE(rendered.err.find("MAX_LIGHTS"), std::string::npos) << rendered.err;
  const test::CommandResult verified = test::runShadelab("verify " + test::shellQuote(scene) + " " +
                                                         test::shellQuote(png) + " --method gouraud -q");
  EXPECT_NE(verified.err.find("MAX_LIGHTS"), std::string::npos) << verified.err;
}

}  // namespace
}  // namespace shadelab::render
