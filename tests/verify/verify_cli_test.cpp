// shadelab verify on the command line: exit codes (0 conformant, 1 within --tolerate, 2 not
// conformant or bad input, 3 channels, 4 unreadable), the printed diagnosis, --json written
// whole and --heatmap's content, the GPU-capture conversions (--flip-y, --channels RGB,
// --input-srgb), the scene as loaded with --camera and --scene-state, and images holding NaN
// and infinities.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/core/image/image_io.h"

#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "tests/verify/independent_mistakes.h"

namespace shadelab::test {
namespace {

std::string scene(const std::string& name) {
  return shellQuote(std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + name + ".gltf");
}

class VerifyCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = tempDir("verify-cli", TempDirState::Emptied); }
  std::string path(const std::string& name) const { return shellQuote((dir_ / name).string()); }
  std::filesystem::path dir_;
};

TEST_F(VerifyCli, CorrectImageExitsZeroAndAMistakeIsDiagnosed) {
  ASSERT_EQ(runShadelab("render " + scene("perspective-receding") + " --method gouraud --size 96x96 -o " +
                        path("good.png"))
                .exitCode,
            0);
  CommandResult good =
      runShadelab("verify " + scene("perspective-receding") + " " + path("good.png") + " --method gouraud");
  EXPECT_EQ(good.exitCode, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("CONFORMANT"), std::string::npos);

  ASSERT_EQ(runShadelab("render " + scene("perspective-receding") +
                        " --method gouraud --interp screen --size 96x96 -o " + path("affine.png"))
                .exitCode,
            0);
  CommandResult bad =
      runShadelab("verify " + scene("perspective-receding") + " " + path("affine.png") +
                  " --method gouraud --json " + path("v.json") + " --heatmap " + path("h.png"));
  EXPECT_EQ(bad.exitCode, 2) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("of the violating pixels match 'screen space interpolation'"), std::string::npos)
      << bad.out;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "v.json"));
  EXPECT_EQ(j["result"], "not-conformant");
  EXPECT_EQ(j["exit_code"], 2);
  EXPECT_GT(j["violating"].get<long>(), 0);
  EXPECT_EQ(j["diagnosis"]["entries"][0]["id"], "screen-space-interpolation");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "h.png"));

  // --allow-affine admits GL_FASTEST's affine colours.
  CommandResult fastest = runShadelab("verify " + scene("perspective-receding") + " " + path("affine.png") +
                                      " --method gouraud --allow-affine -q");
  EXPECT_EQ(fastest.exitCode, 0) << fastest.err;
  // --tolerate above the violating percentage: exit 1.
  CommandResult tolerated = runShadelab("verify " + scene("perspective-receding") + " " + path("affine.png") +
                                        " --method gouraud --no-diagnosis --tolerate 100 -q");
  EXPECT_EQ(tolerated.exitCode, 1) << tolerated.err;
}

TEST_F(VerifyCli, GpuCapturesAreConverted) {
  ASSERT_EQ(runShadelab("render " + scene("light-point") + " --method flat --size 64x64 -o " + path("f.png"))
                .exitCode,
            0);
  ASSERT_EQ(
      runCommand("oiiotool " + path("f.png") + " --flip --ch R,G,B,A=1.0 -o " + path("gl.png")).exitCode, 0);
  // RGBA without --channels RGB: exit 3, saying what to pass.
  CommandResult rgba =
      runShadelab("verify " + scene("light-point") + " " + path("gl.png") + " --method flat");
  EXPECT_EQ(rgba.exitCode, 3);
  EXPECT_NE(rgba.err.find("--channels RGB"), std::string::npos) << rgba.err;
  CommandResult ok = runShadelab("verify " + scene("light-point") + " " + path("gl.png") +
                                 " --method flat --channels RGB --flip-y -q");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  CommandResult flipped =
      runShadelab("verify " + scene("light-point") + " " + path("gl.png") + " --method flat --channels RGB");
  EXPECT_EQ(flipped.exitCode, 2);
  EXPECT_NE(flipped.out.find("'flipped rows'"), std::string::npos) << flipped.out;
}

TEST_F(VerifyCli, BadInputIsRefusedAndNothingIsWritten) {
  ASSERT_EQ(
      runShadelab("render " + scene("light-point") + " --method gouraud --size 32x32 -o " + path("g.png"))
          .exitCode,
      0);
  const std::string base = "verify " + scene("light-point") + " " + path("g.png");
  EXPECT_EQ(runShadelab("verify " + scene("light-point") + " " + path("missing.png") + " --method gouraud")
                .exitCode,
            4);
  CommandResult trace = runShadelab(base + " --method trace");
  EXPECT_EQ(trace.exitCode, 2);
  CommandResult tolerate = runShadelab(base + " --method gouraud --tolerate 101 --json " + path("t.json"));
  EXPECT_EQ(tolerate.exitCode, 2);
  EXPECT_NE(tolerate.err.find("--tolerate"), std::string::npos) << tolerate.err;
  CommandResult spp = runShadelab(base + " --method gouraud --spp 3 --json " + path("t.json"));
  EXPECT_EQ(spp.exitCode, 2);
  CommandResult broken =
      runShadelab("verify " + shellQuote(std::string(SHADELAB_TEST_DATA) + "/broken/json_empty_file.gltf") +
                  " " + path("g.png") + " --method gouraud --json " + path("t.json"));
  EXPECT_EQ(broken.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t.json"));
  CommandResult help = runShadelab("verify --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--tolerate"), std::string::npos);
}

TEST_F(VerifyCli, OneAndTwoChannelImagesExitThreeEvenWithChannelsRgb) {
  ASSERT_EQ(runShadelab("render " + scene("light-point") + " --method flat --size 32x32 -o " + path("f.png"))
                .exitCode,
            0);
  const Image rgb = readImage((dir_ / "f.png").string());
  for (const std::vector<std::string>& channels :
       {std::vector<std::string>{"R"}, std::vector<std::string>{"R", "G"}}) {
    // The render's first channels alone, as a grey or grey-and-alpha capture would hold them.
    Image fewer(rgb.width(), rgb.height(), channels);
    for (int y = 0; y < rgb.height(); ++y)
      for (int x = 0; x < rgb.width(); ++x)
        for (int c = 0; c < fewer.channels(); ++c) fewer.at(x, y, c) = rgb.at(x, y, c);
    const std::string name = "c" + std::to_string(channels.size()) + ".png";
    writeImage((dir_ / name).string(), fewer);
    ASSERT_EQ(readImage((dir_ / name).string()).channels(), int(channels.size()));
    CommandResult r = runShadelab("verify " + scene("light-point") + " " + path(name) +
                                  " --method flat --channels RGB --json " + path("c.json"));
    EXPECT_EQ(r.exitCode, 3) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("has " + std::to_string(channels.size()) + " channel(s)"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "c.json"));
  }
}

TEST_F(VerifyCli, AnSrgbEncodedImageIsConformantWithInputSrgbAndDiagnosedWithout) {
  // The float render encoded here with IEC 61966-2-1's closed form, stored as EXR so that no
  // 8-bit rounding of the encoded values stands between the decode and the envelope.
  ASSERT_EQ(runShadelab("render " + scene("term-diffuse") + " --method gouraud --size 64x64 -o " +
                        path("linear.exr"))
                .exitCode,
            0);
  const Image linear = readImage((dir_ / "linear.exr").string());
  writeImage((dir_ / "srgb.exr").string(), verify::independent::srgbEncodedByClosedForm(linear));
  const std::string base = "verify " + scene("term-diffuse") + " " + path("srgb.exr") + " --method gouraud";
  CommandResult decoded = runShadelab(base + " --input-srgb -q");
  EXPECT_EQ(decoded.exitCode, 0) << decoded.err;
  CommandResult encoded = runShadelab(base + " --json " + path("s.json"));
  EXPECT_EQ(encoded.exitCode, 2) << encoded.err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "s.json"));
  EXPECT_EQ(j["diagnosis"]["diagnosed"], "srgb-encoded");
}

// A copy of light-point with a second camera node, "oblique", to the right of and above the
// first, turned toward the grid.
std::string withObliqueCamera(const std::filesystem::path& dir) {
  nlohmann::json g =
      nlohmann::json::parse(readFile(std::string(SHADELAB_SOURCE_DIR) + "/scenes/light-point.gltf"));
  nlohmann::json node = {{"camera", 0}, {"name", "oblique"}};
  // A quarter of a radian about -Y, then a tenth about +X: the grid moves left and down in view.
  const double a = 0.125, b = 0.05;
  const glm::dvec4 qy(0.0, std::sin(a), 0.0, std::cos(a)), qx(-std::sin(b), 0.0, 0.0, std::cos(b));
  const glm::dvec4 q(qy.w * qx.x + qy.x * qx.w + qy.y * qx.z - qy.z * qx.y,
                     qy.w * qx.y - qy.x * qx.z + qy.y * qx.w + qy.z * qx.x,
                     qy.w * qx.z + qy.x * qx.y - qy.y * qx.x + qy.z * qx.w,
                     qy.w * qx.w - qy.x * qx.x - qy.y * qx.y - qy.z * qx.z);
  node["rotation"] = {q.x, q.y, q.z, q.w};
  node["translation"] = {1.0, 0.4, 3.9};
  g["nodes"].push_back(node);
  g["scenes"][0]["nodes"].push_back(g["nodes"].size() - 1);
  const std::filesystem::path out = dir / "two-cameras.gltf";
  writeFile(out, g.dump());
  return shellQuote(out.string());
}

TEST_F(VerifyCli, CameraAndSceneStateAreTheScenesVerifyJudgesAgainst) {
  // --camera: the image drawn through the second camera verifies only when verify is told so.
  const std::string two = withObliqueCamera(dir_);
  ASSERT_EQ(runShadelab("render " + two + " --camera oblique --method gouraud --size 64x64 -o " +
                        path("oblique.png"))
                .exitCode,
            0);
  CommandResult told =
      runShadelab("verify " + two + " " + path("oblique.png") + " --method gouraud --camera oblique -q");
  EXPECT_EQ(told.exitCode, 0) << told.err;
  CommandResult first = runShadelab("verify " + two + " " + path("oblique.png") + " --method gouraud -q");
  EXPECT_EQ(first.exitCode, 2) << first.err;
  CommandResult unknown =
      runShadelab("verify " + two + " " + path("oblique.png") + " --method gouraud --camera nowhere -q");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("nowhere"), std::string::npos) << unknown.err;

  // --scene-state: light-point's grid lit by light-directional's light and state.
  const std::string state = " --scene-state " + scene("light-directional");
  ASSERT_EQ(runShadelab("render " + scene("light-point") + state + " --method gouraud --size 64x64 -o " +
                        path("state.png"))
                .exitCode,
            0);
  CommandResult withState = runShadelab("verify " + scene("light-point") + " " + path("state.png") +
                                        " --method gouraud -q" + state);
  EXPECT_EQ(withState.exitCode, 0) << withState.err;
  CommandResult without =
      runShadelab("verify " + scene("light-point") + " " + path("state.png") + " --method gouraud -q");
  EXPECT_EQ(without.exitCode, 2) << without.err;
}

TEST_F(VerifyCli, NanAndInfinitePixelsAreViolations) {
  ASSERT_EQ(runShadelab("render " + scene("light-point") + " --method flat --size 32x32 -o " + path("f.exr"))
                .exitCode,
            0);
  Image image = readImage((dir_ / "f.exr").string());
  image.at(3, 4, 0) = std::numeric_limits<float>::quiet_NaN();
  image.at(10, 11, 1) = std::numeric_limits<float>::infinity();
  image.at(20, 21, 2) = -std::numeric_limits<float>::infinity();
  writeImage((dir_ / "bad.exr").string(), image);
  ASSERT_TRUE(std::isnan(readImage((dir_ / "bad.exr").string()).at(3, 4, 0)));
  CommandResult r = runShadelab("verify " + scene("light-point") + " " + path("bad.exr") +
                                " --method flat -q --json " + path("n.json"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "n.json"));
  EXPECT_EQ(j["violating"], 3);
  std::set<std::pair<int, int>> worst;
  for (const auto& w : j["worst"]) worst.insert({w["x"].get<int>(), w["y"].get<int>()});
  EXPECT_EQ(worst, (std::set<std::pair<int, int>>{{3, 4}, {10, 11}, {20, 21}}));
}

TEST_F(VerifyCli, TheHeatmapShowsTheViolationsWhereTheyAre) {
  ASSERT_EQ(
      runShadelab("render " + scene("light-point") + " --method gouraud --size 64x48 -o " + path("g.png"))
          .exitCode,
      0);
  // A 5 x 3 block of magenta at (30..34, 20..22): violating there, nowhere else.
  Image marked = readImage((dir_ / "g.png").string());
  for (int y = 20; y < 23; ++y)
    for (int x = 30; x < 35; ++x) {
      marked.at(x, y, 0) = marked.at(x, y, 2) = 1.0f;
      marked.at(x, y, 1) = 0.0f;
    }
  writeImage((dir_ / "m.png").string(), marked);
  CommandResult r = runShadelab("verify " + scene("light-point") + " " + path("m.png") +
                                " --method gouraud --no-diagnosis -q --json " + path("h.json") +
                                " --heatmap " + path("h.png"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "h.json"));
  EXPECT_EQ(j["violating"], 15);
  const Image map = readImage((dir_ / "h.png").string());
  // The map at the image's own size in the top-left corner, the legend below it, the canvas at
  // least 260 pixels wide (heatmap.h).
  ASSERT_GE(map.width(), 260);
  ASSERT_GT(map.height(), 48);
  auto codes = [&](int x, int y) {
    return std::array<int, 3>{int(std::lround(map.at(x, y, 0) * 255.0)),
                              int(std::lround(map.at(x, y, 1) * 255.0)),
                              int(std::lround(map.at(x, y, 2) * 255.0))};
  };
  // Magma's first and last entries (matplotlib's table: 0.001462, 0.000466, 0.013866 and
  // 0.987053, 0.991438, 0.749504) in 8 bits: no excess, and the scale's maximum, the worst pixel.
  const std::array<int, 3> none{0, 0, 4}, top{252, 253, 191};
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool block = x >= 30 && x < 35 && y >= 20 && y < 23;
      if (block) {
        EXPECT_NE(codes(x, y), none) << x << ", " << y;
      } else {
        EXPECT_EQ(codes(x, y), none) << x << ", " << y;
      }
    }
  EXPECT_EQ(codes(j["worst"][0]["x"].get<int>(), j["worst"][0]["y"].get<int>()), top);
}

}  // namespace
}  // namespace shadelab::test
