// Masks from files and from the coverage / primid AOVs.
#include <gtest/gtest.h>

#include "src/analysis/compare/masks.h"
#include "src/core/image/image_io.h"
#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"
#include "src/core/util/error.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, temp_dir.h

// A 12x8 AOV image: primid 0 left of x = 6, 1 right of it, inside rows 1..6; background -1
// with coverage 0; coverage 0.5 on the object's top row.
Image aov(bool shifted = false) {
  Image a(12, 8, {"primid", "coverage"}, 0.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 12; ++x) {
      const bool inside = y >= 1 && y <= 6 && x >= 1 && x <= (shifted ? 11 : 10);
      a.at(x, y, 0) = inside ? (x < 6 ? 0.0f : 1.0f) : -1.0f;
      a.at(x, y, 1) = inside ? (y == 1 ? 0.5f : 1.0f) : 0.0f;
    }
  return a;
}

TEST(Masks, Silhouette) {
  const PixelMask m = maskFromAovs(MaskKind::Silhouette, aov(), "r", aov(true), "t");
  EXPECT_TRUE(m.included(3, 1));   // partial coverage
  EXPECT_FALSE(m.included(3, 3));  // fully covered in both
  EXPECT_TRUE(m.included(11, 4));  // covered in test only
  EXPECT_FALSE(m.included(0, 0));  // empty in both
}

TEST(Masks, EdgesAndInterior) {
  const PixelMask e = maskFromAovs(MaskKind::Edges, aov(), "r", aov(), "t");
  EXPECT_TRUE(e.included(5, 4));  // primid 0 next to 1
  EXPECT_TRUE(e.included(6, 4));
  EXPECT_TRUE(e.included(1, 4));  // next to the background
  EXPECT_FALSE(e.included(3, 4));
  const PixelMask i = maskFromAovs(MaskKind::Interior, aov(), "r", aov(), "t");
  EXPECT_TRUE(i.included(3, 4));
  EXPECT_FALSE(i.included(4, 4));  // next to an edge pixel
  EXPECT_FALSE(i.included(3, 1));  // partial coverage
  EXPECT_FALSE(i.included(0, 0));
}

TEST(Masks, MissingChannelSaysHowToFix) {
  Image noCoverage(12, 8, {"primid"}, 0.0f);
  try {
    maskFromAovs(MaskKind::Edges, noCoverage, "ref.aov.exr", aov(), "t");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--aov coverage,primid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ref.aov.exr"), std::string::npos);
  }
}

TEST(Masks, SidePath) {
  EXPECT_EQ(aovSidePath("out/gouraud.exr"), "out/gouraud.aov.exr");
}

TEST(Masks, CliWithMaskFileAndAovs) {
  const auto dir = tempDir("compare-masks");
  Image ref = Image::rgb(12, 8, 0.5f), test = ref;
  test.at(0, 0, 0) = 0.9f;  // outside the mask below
  test.at(3, 4, 1) = 0.6f;  // inside
  const std::string r = (dir / "ref.exr").string(), t = (dir / "test.exr").string();
  writeImage(r, ref);
  writeImage(t, test);
  Image maskImage(12, 8, {"Y"}, 0.0f);
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 6; ++x) maskImage.at(x, y, 0) = 1.0f;
  const std::string mask = (dir / "mask.png").string();
  writeImage(mask, maskImage);
  CommandResult out = runShadelab(
      "diff " + shellQuote(r) + " " + shellQuote(t) + " --mask " + shellQuote(mask), Stderr::Merged);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.out.find("Max error  = 0.1 @ (3, 4, G)"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("1 pixels (6.25%) over"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("16 of 96 pixels"), std::string::npos) << out.out;

  writeImage((dir / "ref.aov.exr").string(), aov());
  writeImage((dir / "test.aov.exr").string(), aov());
  out = runShadelab("diff " + shellQuote(r) + " " + shellQuote(t) + " --mask interior", Stderr::Merged);
  EXPECT_EQ(out.exitCode, 2) << out.out;  // (3, 4) is interior
  EXPECT_NE(out.out.find("Max error  = 0.1 @ (3, 4, G)"), std::string::npos) << out.out;
  out = runShadelab("diff " + shellQuote(r) + " " + shellQuote(t) + " --mask edges", Stderr::Merged);
  EXPECT_EQ(out.exitCode, 0) << out.out;  // neither changed pixel is on an edge

  Image wrongSize(5, 5, {"Y"}, 1.0f);
  writeImage(mask, wrongSize);
  out = runShadelab("diff " + shellQuote(r) + " " + shellQuote(t) + " --mask " + shellQuote(mask),
                    Stderr::Merged);
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_NE(out.out.find("give a mask of the images' size"), std::string::npos) << out.out;
}

// A mask that selects no pixel would compare nothing and PASS; it is an error (exit 2) that
// says the mask is empty and what to do, for a named mask and for a mask file.
TEST(Masks, EmptyMaskIsAnError) {
  const auto dir = tempDir("compare-emptymask");
  Image ref = Image::rgb(12, 8, 0.5f), test = ref;
  test.at(3, 4, 1) = 0.9f;
  const std::string r = (dir / "ref.exr").string(), t = (dir / "test.exr").string();
  writeImage(r, ref);
  writeImage(t, test);
  // A dense mesh: every pixel its own triangle, so every pixel is an edge and none is interior.
  Image dense(12, 8, {"primid", "coverage"}, 1.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 12; ++x) dense.at(x, y, 0) = float(y * 12 + x);
  writeImage((dir / "ref.aov.exr").string(), dense);
  writeImage((dir / "test.aov.exr").string(), dense);
  CommandResult out =
      runShadelab("diff " + shellQuote(r) + " " + shellQuote(t) + " --mask interior", Stderr::Merged);
  EXPECT_EQ(out.exitCode, 2) << out.out;
  EXPECT_NE(out.out.find("interior mask is empty"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("larger --size"), std::string::npos) << out.out;
  EXPECT_EQ(out.out.find("PASS"), std::string::npos) << out.out;

  const std::string zero = (dir / "zero.png").string();
  writeImage(zero, Image(12, 8, {"Y"}, 0.0f));
  out = runShadelab("diff " + shellQuote(r) + " " + shellQuote(r) + " --mask " + shellQuote(zero),
                    Stderr::Merged);
  EXPECT_EQ(out.exitCode, 2) << out.out;  // even for identical images: nothing was compared
  EXPECT_NE(out.out.find("zero.png"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("the mask is empty"), std::string::npos) << out.out;
  EXPECT_NE(out.out.find("1 (white)"), std::string::npos) << out.out;
}

}  // namespace
}  // namespace shadelab::compare
