// shadelab verify on the command line: exit codes (0 conformant, 1 within --tolerate, 2 not
// conformant or bad input, 3 channels, 4 unreadable), the printed diagnosis, --json and
// --heatmap written whole, and the GPU-capture conversions (--flip-y, --channels RGB).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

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

}  // namespace
}  // namespace shadelab::test
