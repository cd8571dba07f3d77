// Heatmaps: the map uses the colour map, the colour bar runs from the map's first to its last
// colour, and the numbers and title are burnt in.
#include <gtest/gtest.h>

#include "src/analysis/compare/heatmap.h"
#include "src/core/image/image_io.h"
#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, temp_dir.h

bool sameColor(const Image& img, int x, int y, const std::array<float, 3>& c, float tol = 0.5f / 255.0f) {
  for (int k = 0; k < 3; ++k)
    if (std::fabs(img.at(x, y, k) - c[std::size_t(k)]) > tol) return false;
  return true;
}

TEST(Heatmap, ColormapEndsAreMatplotlibs) {
  const auto m0 = colormapColor(Colormap::Magma, 0.0), m1 = colormapColor(Colormap::Magma, 1.0);
  EXPECT_FLOAT_EQ(m0[0], 0.001462f);
  EXPECT_FLOAT_EQ(m1[2], 0.749504f);
  const auto v = colormapColor(Colormap::Viridis, 0.5);  // between entries 127 and 128
  EXPECT_NEAR(v[1], 0.565, 0.003);
  EXPECT_EQ(colormapColor(Colormap::Gray, 0.25)[1], 0.25f);
  // perceptually ordered: lightness rises monotonically along magma
  double previous = -1;
  for (int i = 0; i <= 16; ++i) {
    const auto c = colormapColor(Colormap::Magma, i / 16.0);
    const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(y, previous);
    previous = y;
  }
}

TEST(Heatmap, LayoutBarAndText) {
  Image err(120, 60, {"e"}, 0.0f);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 120; ++x) err.at(x, y, 0) = float(x) / 119.0f * 0.5f;
  HeatmapLayout L;
  const Image pic = renderHeatmap(err, {Colormap::Viridis, 0, "abs error"}, {}, &L);
  EXPECT_EQ(L.scaleMax, 0.5);
  EXPECT_GE(pic.width(), 120);
  EXPECT_GT(pic.height(), 60 + 20);
  // the map: left is the bottom colour, right the top
  EXPECT_TRUE(sameColor(pic, 0, 10, colormapColor(Colormap::Viridis, 0.0)));
  EXPECT_TRUE(sameColor(pic, 119, 10, colormapColor(Colormap::Viridis, 1.0)));
  // the bar below the map
  const int ym = (L.barY0 + L.barY1) / 2;
  EXPECT_TRUE(sameColor(pic, L.barX0, ym, colormapColor(Colormap::Viridis, 0.0)));
  EXPECT_TRUE(sameColor(pic, L.barX1 - 1, ym, colormapColor(Colormap::Viridis, 1.0)));
  // text pixels in the title row and the label row
  auto brightIn = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < pic.width(); ++x) n += pic.at(x, y, 0) > 0.9f && pic.at(x, y, 2) > 0.9f;
    return n;
  };
  EXPECT_GT(brightIn(L.titleY, L.titleY + 7 * L.glyphScale), 50);
  EXPECT_GT(brightIn(L.labelsY, L.labelsY + 7 * L.glyphScale), 30);
}

TEST(Heatmap, TextRendersGlyphs) {
  Image img = Image::rgb(40, 10, 0.0f);
  const int end = drawText(img, 1, 1, "1.5e-06", 1, {1, 1, 1});
  EXPECT_EQ(end, 1 + 7 * 6);
  int lit = 0;
  for (float v : img.data()) lit += v > 0.5f;
  EXPECT_GT(lit, 3 * 40);
  EXPECT_EQ(textWidth("abc", 2), (3 * 6 - 1) * 2);
  EXPECT_EQ(tickLabel(0.000123456), "0.000123");
  EXPECT_EQ(tickLabel(1.5e-6), "1.5e-06");
}

TEST(Heatmap, WrittenByTheCli) {
  const auto dir = tempDir("compare-heatmap");
  const Image g = gradientImage(64, 32);
  const std::string a = (dir / "a.exr").string(), b = (dir / "b.exr").string(),
                    out = (dir / "h.png").string();
  writeImage(a, g);
  writeImage(b, withNoise(g, 0.05f));
  for (const std::string metric : {"abs", "deltae2000", "ssim", "flip"}) {
    std::filesystem::remove(out);
    const CommandResult r =
        runShadelab("diff " + shellQuote(a) + " " + shellQuote(b) + " --metric " + metric + " --heatmap " +
                    shellQuote(out) + " --colormap inferno --scale 0.2");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    ASSERT_TRUE(std::filesystem::exists(out)) << metric;
    const Image pic = readImage(out);
    EXPECT_GE(pic.width(), 64);
    EXPECT_GT(pic.height(), 32);
    // the top-right of the bar is inferno's top colour (quantised to 8 bits)
    const auto top = colormapColor(Colormap::Inferno, 1.0);
    bool found = false;
    for (int y = 32; y < pic.height() && !found; ++y)
      for (int x = 0; x < pic.width() && !found; ++x) found = sameColor(pic, x, y, top, 1.0f / 255.0f);
    EXPECT_TRUE(found) << metric;
  }
}

TEST(Heatmap, MaskedOutPixelsAreGrey) {
  Image err(10, 10, {"e"}, 0.3f);
  PixelMask m{10, 10, std::vector<std::uint8_t>(100, 1)};
  m.include[0] = 0;
  const Image pic = renderHeatmap(err, {Colormap::Magma, 1.0, "x"}, m);
  EXPECT_EQ(pic.at(0, 0, 0), pic.at(0, 0, 2));
  EXPECT_TRUE(sameColor(pic, 1, 0, colormapColor(Colormap::Magma, 0.3)));
}

}  // namespace
}  // namespace shadelab::compare
