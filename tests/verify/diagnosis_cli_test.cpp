// shadelab verify's diagnosis on the command line: --min-support and what the text and the JSON
// say for each status (diagnosed, not enough evidence), and a bad --min-support refused before
// anything is written.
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

class DiagnosisCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = tempDir("diagnosis-cli", TempDirState::Emptied); }
  std::string path(const std::string& name) const { return shellQuote((dir_ / name).string()); }
  std::filesystem::path dir_;
};

TEST_F(DiagnosisCli, MinSupportDecidesWhetherAFewPixelsAreEvidence) {
  // Flat shading where Gouraud is claimed: thousands of violating pixels, diagnosed.
  ASSERT_EQ(
      runShadelab("render " + scene("light-point") + " --method flat --size 64x64 -o " + path("flat.png"))
          .exitCode,
      0);
  CommandResult flat = runShadelab("verify " + scene("light-point") + " " + path("flat.png") +
                                   " --method gouraud --json " + path("flat.json"));
  EXPECT_EQ(flat.exitCode, 2) << flat.err;
  EXPECT_NE(flat.out.find("diagnosed (at least 10 pixels explained"), std::string::npos) << flat.out;
  EXPECT_NE(flat.out.find("of the violating pixels match 'flat vs smooth'"), std::string::npos) << flat.out;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "flat.json"));
  EXPECT_EQ(j["diagnosis"]["status"], "diagnosed");
  EXPECT_EQ(j["diagnosis"]["diagnosed"], "flat-vs-smooth");
  EXPECT_EQ(j["diagnosis"]["rule"]["min_support_pixels"], 10);

  // The same image with a support above its violating pixels: not enough evidence, saying how
  // many there are and how many are needed; still not conformant (exit 2).
  const long violating = j["violating"].get<long>();
  ASSERT_GT(violating, 10);
  CommandResult strict = runShadelab("verify " + scene("light-point") + " " + path("flat.png") +
                                     " --method gouraud --min-support " + std::to_string(violating + 1) +
                                     " --json " + path("strict.json"));
  EXPECT_EQ(strict.exitCode, 2) << strict.err;
  EXPECT_NE(strict.out.find("not enough evidence to diagnose: " + std::to_string(violating) +
                            " violating pixels, a diagnosis needs at least " + std::to_string(violating + 1)),
            std::string::npos)
      << strict.out;
  const nlohmann::json s = nlohmann::json::parse(readFile(dir_ / "strict.json"));
  EXPECT_EQ(s["diagnosis"]["status"], "not-enough-evidence");
  EXPECT_TRUE(s["diagnosis"]["diagnosed"].is_null());
  EXPECT_EQ(s["diagnosis"]["renders"], 0);
}

TEST_F(DiagnosisCli, ABadMinSupportIsRefused) {
  ASSERT_EQ(
      runShadelab("render " + scene("light-point") + " --method gouraud --size 32x32 -o " + path("g.png"))
          .exitCode,
      0);
  CommandResult zero = runShadelab("verify " + scene("light-point") + " " + path("g.png") +
                                   " --method gouraud --min-support 0 --json " + path("z.json"));
  EXPECT_EQ(zero.exitCode, 2);
  EXPECT_NE(zero.err.find("--min-support"), std::string::npos) << zero.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "z.json"));
  CommandResult help = runShadelab("verify --help");
  EXPECT_NE(help.out.find("--min-support"), std::string::npos);
}

}  // namespace
}  // namespace shadelab::test
