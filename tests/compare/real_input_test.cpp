// `shadelab diff` on images as GPUs and browsers hand them over: bottom-first rows
// (--flip-y), RGBA against RGB (--channels RGB), 16-bit PNGs, sRGB-encoded values
// (--input-srgb), and idiff's own single-dash command lines.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>

#include "src/core/image/image_io.h"
#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, temp_dir.h

CommandResult diff(const std::string& a, const std::string& b, const std::string& extra = "") {
  return runShadelab("diff " + extra + " " + shellQuote(a) + " " + shellQuote(b), Stderr::Merged);
}

TEST(RealInput, FlipYFlipsTheTestImageOnly) {
  const auto dir = tempDir("compare-flip");
  const Image g = gradientImage(20, 13);
  Image flipped = g;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      for (int c = 0; c < 3; ++c) flipped.at(x, y, c) = g.at(x, g.height() - 1 - y, c);
  const std::string r = (dir / "ref.exr").string(), t = (dir / "glread.exr").string();
  writeImage(r, g);
  writeImage(t, flipped);
  EXPECT_EQ(diff(r, t).exitCode, 2);
  const CommandResult out = diff(r, t, "--flip-y");
  EXPECT_EQ(out.exitCode, 0) << out.out;
  EXPECT_NE(out.out.find("Max error  = 0\n"), std::string::npos) << out.out;
  EXPECT_EQ(diff(t, r, "--flip-y").exitCode, 0);  // flipping TEST undoes it either way round
}

TEST(RealInput, ChannelsRgbComparesRgbaWithRgb) {
  const auto dir = tempDir("compare-channels");
  const Image rgb = gradientImage(16, 9);
  Image rgba = gradientImage(16, 9, 4);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 16; ++x) {
      for (int c = 0; c < 3; ++c) rgba.at(x, y, c) = rgb.at(x, y, c);
      rgba.at(x, y, 3) = 1.0f;
    }
  const std::string r = (dir / "ref.exr").string(), t = (dir / "browser.exr").string();
  writeImage(r, rgb);
  writeImage(t, rgba);
  EXPECT_EQ(diff(r, t).exitCode, 3);  // idiff's behaviour stays the default
  CommandResult out = diff(r, t, "--channels RGB");
  EXPECT_EQ(out.exitCode, 0) << out.out;
  out = diff(t, r, "--channels RGB");  // an RGBA reference too
  EXPECT_EQ(out.exitCode, 0) << out.out;
  Image changed = rgba;
  changed.at(4, 5, 1) += 0.25f;
  writeImage(t, changed);
  out = diff(r, t, "--channels RGB");
  EXPECT_EQ(out.exitCode, 2) << out.out;
  EXPECT_NE(out.out.find("@ (4, 5, G)"), std::string::npos) << out.out;
  EXPECT_EQ(diff(r, t, "--channels RG").exitCode, 2);  // not a choice
}

TEST(RealInput, SixteenBitPng) {
  const auto dir = tempDir("compare-png16");
  const std::string png = (dir / "capture.png").string(), exr = (dir / "ref.exr").string();
  const int w = 64, h = 4;
  std::vector<std::uint16_t> px(std::size_t(w * h * 3));
  Image ref = Image::rgb(w, h);
  for (std::size_t i = 0; i < px.size(); ++i) {
    px[i] = std::uint16_t((i * 1031u) % 65536u);
    ref.data()[i] = float(px[i]) / 65535.0f;
  }
  auto out = OIIO::ImageOutput::create(png);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(png, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT16)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
  ASSERT_TRUE(out->close());
  writeImage(exr, ref);
  const CommandResult r = diff(exr, png);
  EXPECT_EQ(r.exitCode, 0) << r.out;  // 8-bit reading would be off by up to 1/510
}

TEST(RealInput, InputSrgbDecodesWithGlsFormula) {
  const auto dir = tempDir("compare-srgb");
  // 0.04 lies between 0.03928 (the older threshold) and GL's 0.04045: only the exact formula
  // puts it on the linear segment. Alpha stays as it is.
  const float encoded[] = {0.0f, 0.04f, 0.0405f, 0.2f, 0.5f, 1.0f};
  Image enc(6, 1, {"R", "G", "B", "A"}), lin(6, 1, {"R", "G", "B", "A"});
  for (int x = 0; x < 6; ++x) {
    const double e = encoded[x];
    const double l = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
    for (int c = 0; c < 3; ++c) {
      enc.at(x, 0, c) = float(e);
      lin.at(x, 0, c) = float(l);
    }
    enc.at(x, 0, 3) = lin.at(x, 0, 3) = 0.5f;
  }
  const std::string e = (dir / "encoded.exr").string(), l = (dir / "linear.exr").string();
  writeImage(e, enc);
  writeImage(l, enc);  // REF encoded too: --input-srgb decodes both
  writeImage((dir / "truth.exr").string(), lin);
  EXPECT_EQ(diff(l, e, "--input-srgb").exitCode, 0);
  // The decoded REF equals the linear values: compare the decode's result to them through
  // the difference image (REF - TEST with TEST = 0 is REF decoded).
  Image zero(6, 1, {"R", "G", "B", "A"}, 0.0f);
  writeImage((dir / "zero.exr").string(), zero);
  const std::string decoded = (dir / "decoded.exr").string();
  diff(e, (dir / "zero.exr").string(), "--input-srgb --diff-image " + shellQuote(decoded));
  const CommandResult r = diff((dir / "truth.exr").string(), decoded);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(diff((dir / "truth.exr").string(), e).exitCode, 2);  // undecoded differs
}

// An idiff command line runs unchanged and gives idiff's verdict and difference image.
TEST(RealInput, IdiffCommandLineWorksUnchanged) {
  const auto dir = tempDir("compare-idiffargs");
  const Image g = gradientImage(24, 16);
  const std::string r = (dir / "ref.exr").string(), t = (dir / "test.exr").string();
  writeImage(r, g);
  writeImage(t, withNoise(g, 0.01f));
  struct Case {
    std::string args;
    int expected;
  };
  const Case cases[] = {
      {"-fail 0.005 -failpercent 1 -warn 0.001 -a", 2},
      {"-fail 0.02 -warn 0.02 -hardfail 0.5 -v", 0},
      {"-fail 0.02 -warn 0.001 -warnpercent 100 -hardwarn 0.5", 0},
      {"-fail 0.005 -warn 0.02 -allowfailures 1000 -failrelative 0", 0},
      {"-fail 0.005 -failpercent 100 -warn 0.001 -warnrelative 0 -hardwarn 0.001", 1},
      {"-q -fail 0.005", 2},
  };
  for (const Case& c : cases) {
    const CommandResult ours = diff(r, t, c.args);
    EXPECT_EQ(ours.exitCode, c.expected) << c.args << "\n" << ours.out;
    const CommandResult theirs =
        runCommand(std::string(SHADELAB_IDIFF) + " " + c.args + " " + shellQuote(r) + " " + shellQuote(t));
    EXPECT_EQ(ours.exitCode, theirs.exitCode) << c.args << "\n" << theirs.out;
  }
  // -o / -abs / -scale: the same difference image as idiff's.
  const std::string mine = (dir / "mine.exr").string(), idiffs = (dir / "idiff.exr").string();
  const std::string args = " -fail 0.02 -o ";
  for (const char* extra : {"", "-abs", "-abs -scale 4", "-scale 0.5"}) {
    diff(r, t, std::string(extra) + args + shellQuote(mine));
    runCommand(std::string(SHADELAB_IDIFF) + " " + extra + args + shellQuote(idiffs) + " " + shellQuote(r) +
               " " + shellQuote(t));
    const CommandResult same = diff(idiffs, mine);
    EXPECT_EQ(same.exitCode, 0) << extra << "\n" << same.out;
  }
  // -od: no image when the images are equal.
  const std::string none = (dir / "none.exr").string();
  EXPECT_EQ(diff(r, r, "-od -o " + shellQuote(none)).exitCode, 0);
  EXPECT_FALSE(std::filesystem::exists(none));
  // -p is accepted and says it is not implemented.
  const CommandResult p = diff(r, r, "-p");
  EXPECT_EQ(p.exitCode, 0) << p.out;
  EXPECT_NE(p.out.find("not implemented"), std::string::npos) << p.out;
  // Other commands are left alone: -o is render's own option there.
  EXPECT_NE(runShadelab("render -fail 1", Stderr::Merged).exitCode, 0);
}

}  // namespace
}  // namespace shadelab::compare
