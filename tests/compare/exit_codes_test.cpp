// `shadelab diff` exit codes and messages: 0 pass, 1 warning, 2 failure (or bad option),
// 3 size or channel mismatch, 4 missing or unreadable file; NaN pixels fail.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image_io.h"
#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, temp_dir.h

class DiffExitCodes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = tempDir("compare-exit");
    ref = (dir / "ref.exr").string();
    const Image g = gradientImage(24, 16);
    writeImage(ref, g);
    same = (dir / "same.exr").string();
    writeImage(same, g);
    noisy = (dir / "noisy.exr").string();
    writeImage(noisy, withNoise(g, 0.01f));
    small = (dir / "small.exr").string();
    writeImage(small, gradientImage(23, 16));
    fourChannels = (dir / "rgba.exr").string();
    writeImage(fourChannels, gradientImage(24, 16, 4));
    Image nan = g;
    nan.at(3, 2, 1) = std::nanf("");
    withNan = (dir / "nan.exr").string();
    writeImage(withNan, nan);
    garbage = (dir / "garbage.exr").string();
    std::ofstream(garbage) << "this is not an image";
  }
  CommandResult diff(const std::string& a, const std::string& b, const std::string& extra = "") {
    return runShadelab("diff " + shellQuote(a) + " " + shellQuote(b) + " " + extra, Stderr::Merged);
  }
  std::filesystem::path dir;
  std::string ref, same, noisy, small, fourChannels, withNan, garbage;
};

TEST_F(DiffExitCodes, Pass) {
  const CommandResult r = diff(ref, same);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos);
}

TEST_F(DiffExitCodes, Warning) {
  const CommandResult r = diff(ref, noisy, "--fail 0.5 --warn 0.001");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("WARNING"), std::string::npos);
}

TEST_F(DiffExitCodes, Failure) {
  const CommandResult r = diff(ref, noisy);
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("FAILURE"), std::string::npos);
}

TEST_F(DiffExitCodes, SizeMismatch) {
  const CommandResult r = diff(ref, small);
  EXPECT_EQ(r.exitCode, 3) << r.out;
  EXPECT_NE(r.out.find("24x16 vs 23x16"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, ChannelMismatch) {
  const CommandResult r = diff(ref, fourChannels);
  EXPECT_EQ(r.exitCode, 3) << r.out;
  EXPECT_NE(r.out.find("channel count"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, MissingFile) {
  const CommandResult r = diff(ref, (dir / "absent.exr").string());
  EXPECT_EQ(r.exitCode, 4) << r.out;
  EXPECT_NE(r.out.find("absent.exr: no such file"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, UnreadableFile) {
  const CommandResult r = diff(garbage, ref);
  EXPECT_EQ(r.exitCode, 4) << r.out;
  EXPECT_NE(r.out.find("garbage.exr: cannot read the image"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, MissingMaskFileIsAFileError) {
  const CommandResult r = diff(ref, same, "--mask " + shellQuote((dir / "nomask.png").string()));
  EXPECT_EQ(r.exitCode, 4) << r.out;
}

TEST_F(DiffExitCodes, MissingAovSideFileIsAFileErrorThatSaysHowToFix) {
  const CommandResult r = diff(ref, same, "--mask silhouette");
  EXPECT_EQ(r.exitCode, 4) << r.out;
  EXPECT_NE(r.out.find("--aov coverage,primid"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, BadOptionIsAFailureWithAMessage) {
  const CommandResult r = diff(ref, same, "--metric nonsense");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("unknown metric 'nonsense'"), std::string::npos) << r.out;
}

TEST_F(DiffExitCodes, NanPixelFailsAndIsReported) {
  const std::string json = (dir / "nan.json").string();
  const CommandResult r = diff(ref, withNan, "--fail 0.5 --warn 0.5 --json " + shellQuote(json));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("Max error  = inf @ (3, 2, G)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 values are NaN or infinite"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["nfail"].get<int>(), 1);
  EXPECT_EQ(j["max_error"].get<std::string>(), "inf");
  EXPECT_EQ(j["result"].get<std::string>(), "failure");
  // NaN against NaN is equal (as idiff)
  EXPECT_EQ(diff(withNan, withNan).exitCode, 0);
}

TEST_F(DiffExitCodes, NanLibraryBehaviour) {
  Image a = gradientImage(8, 8), b = a;
  b.at(1, 1, 0) = INFINITY;
  b.at(6, 5, 2) = std::nanf("");
  Thresholds t;
  t.fail = t.warn = 10.0f;
  const DiffStats s = compareImages(a, b, t);
  EXPECT_EQ(s.nfail, 2);
  EXPECT_EQ(s.nwarn, 2);
  EXPECT_EQ(s.nonfinite, 2);
  EXPECT_TRUE(std::isinf(s.maxError));
  EXPECT_EQ(s.maxX, 1);
  EXPECT_EQ(s.maxY, 1);
  EXPECT_TRUE(std::isfinite(s.meanError));  // the finite values only
  EXPECT_EQ(s.meanError, 0.0);
  Image c = a;
  c.at(1, 1, 0) = INFINITY;
  EXPECT_EQ(compareImages(b, c, t).nfail, 1);  // +inf vs +inf equal; the NaN still fails
}

TEST_F(DiffExitCodes, QuietPrintsOnlyFailure) {
  const CommandResult r = diff(ref, noisy, "-q");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out, "FAILURE\n");
}

}  // namespace
}  // namespace shadelab::compare
