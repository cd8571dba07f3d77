// The rasterizer's variant switches (RasterOptions: ownership, fogInterpolation, windowOffset),
// which verify's envelope and catalogue render: each changes what it says and nothing else.
#include <gtest/gtest.h>

#include <random>

#include "raster/rasterizer.h"
#include "raster/scanline.h"
#include "src/core/util/error.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using Polygons = std::vector<std::vector<glm::dvec2>>;

// A grid of cells with vertices on pixel centres, two triangles per cell: every shared edge
// runs through sample centres.
Polygons centreGrid(int n) {
  Polygons tris;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 a{2.5 + 3 * i, 2.5 + 3 * j}, b{5.5 + 3 * i, 2.5 + 3 * j}, c{5.5 + 3 * i, 5.5 + 3 * j},
          d{2.5 + 3 * i, 5.5 + 3 * j};
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    }
  return tris;
}

TEST(EdgeOwnership, TheMirroredRuleIsWatertightToo) {
  const int w = 32;
  for (EdgeOwnership rule : {EdgeOwnership::LeftBottom, EdgeOwnership::RightTop}) {
    const std::vector<int> counts = coverageCounts(centreGrid(8), w, w, 8, 1, rule);
    for (int r = 0; r < w; ++r)
      for (int c = 0; c < w; ++c) {
        const double x = c + 0.5, y = r + 0.5;
        const int n = counts[std::size_t(r * w + c)];
        if (x > 2.5 && x < 26.5 && y > 2.5 && y < 26.5) {
          EXPECT_EQ(n, 1) << c << "," << r;
        }
        EXPECT_LE(n, 1) << c << "," << r;
      }
  }
}

TEST(EdgeOwnership, SamplesOnAnEdgeChangeOwner) {
  // One triangle with a vertical right edge through column 5's centres, a horizontal bottom
  // edge through row 2's and a diagonal left edge.
  const Polygons tri{{{2.5, 2.5}, {5.5, 2.5}, {5.5, 9.5}}};
  const std::vector<int> lb = coverageCounts(tri, 12, 12, 8, 1, EdgeOwnership::LeftBottom);
  const std::vector<int> rt = coverageCounts(tri, 12, 12, 8, 1, EdgeOwnership::RightTop);
  auto at = [](const std::vector<int>& v, int c, int r) { return v[std::size_t(r * 12 + c)]; };
  EXPECT_EQ(at(lb, 5, 5), 0);  // the right edge does not own its samples under LeftBottom
  EXPECT_EQ(at(rt, 5, 5), 1);  // it does under RightTop
  EXPECT_EQ(at(lb, 4, 2), 1);  // the bottom edge owns under LeftBottom
  EXPECT_EQ(at(rt, 4, 2), 0);
  EXPECT_EQ(at(lb, 4, 5), 1);  // interior: both
  EXPECT_EQ(at(rt, 4, 5), 1);
}

Scene litGrid() {
  Scene s = testing::emptyScene();
  s.lights.push_back(testing::directionalLight({0.3, 0.4, 1.0}));
  Material m;
  m.doubleSided = true;
  s.materials.push_back(m);
  s.meshes.push_back(test::quadMesh({.corner = {-2, -1, -2}, .u = {4, 0, 0}, .v = {0, 0, -8}}, 0));
  return s;
}

TEST(FogInterpolation, TheFactorDiffersWhereItIsNotLinearAndNotWhereItIs) {
  Scene s = litGrid();
  s.state.fog.mode = FogMode::Exp2;
  s.state.fog.density = 0.3;
  s.state.fog.color = {0.5, 0.5, 0.5};
  RasterOptions o = testing::options(64, 64);
  const RenderOutput coordinate = render(s, o);
  o.fogInterpolation = FogInterpolation::Factor;
  const RenderOutput factor = render(s, o);
  double most = 0;
  for (std::size_t i = 0; i < coordinate.color.data().size(); ++i)
    most = std::max(most, double(std::abs(coordinate.color.data()[i] - factor.color.data()[i])));
  EXPECT_GT(most, 0.01);
  // Linear fog far from its ends is linear in c: the two agree to rounding.
  s.state.fog.mode = FogMode::Linear;
  s.state.fog.start = 0.0;
  s.state.fog.end = 100.0;
  const RenderOutput linearC = render(s, testing::options(64, 64));
  const RenderOutput linearF = render(s, o);
  for (std::size_t i = 0; i < linearC.color.data().size(); ++i)
    EXPECT_NEAR(linearC.color.data()[i], linearF.color.data()[i], 1e-5);
}

TEST(WindowOffset, MovesTheImageAndIsValidated) {
  Scene s = litGrid();
  RasterOptions o = testing::options(64, 64, Shading::Flat);
  o.aovs.primid = true;
  const RenderOutput still = render(s, o);
  o.windowOffset = {1.0, 0.0};  // one whole pixel to the right
  const RenderOutput moved = render(s, o);
  int drawn = 0;
  for (int j = 0; j < 64; ++j)
    for (int x = 0; x < 64; ++x) drawn += testing::aov(still, "primid", x, j) >= 0.0f;
  EXPECT_GT(drawn, 500);
  for (int j = 0; j < 64; ++j)
    for (int x = 0; x + 1 < 64; ++x)
      EXPECT_EQ(testing::aov(still, "primid", x, j), testing::aov(moved, "primid", x + 1, j))
          << x << "," << j;
  o.windowOffset = {1.5, 0.0};
  EXPECT_THROW(validateOptions(o), InputError);
  o.windowOffset = {std::nan(""), 0.0};
  EXPECT_THROW(validateOptions(o), InputError);
}

}  // namespace
}  // namespace shadelab::raster
