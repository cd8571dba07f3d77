// LDR-FLIP properties: 0 for identical images, in [0, 1], grows with the distortion.
#include <gtest/gtest.h>

#include "src/analysis/compare/flip.h"
#include "tests/compare/test_util.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;

TEST(Flip, IdenticalIsZero) {
  const Image g = gradientImage(48, 40);
  const FlipResult f = computeFlip(g, g);
  EXPECT_EQ(f.mean, 0.0);
  EXPECT_EQ(f.max, 0.0);
  for (float v : f.map.data()) EXPECT_EQ(v, 0.0f);
}

TEST(Flip, GrowsWithNoiseAndStaysInRange) {
  const Image g = gradientImage(64, 64);
  double previous = 0.0;
  for (float amplitude : {0.01f, 0.05f, 0.2f, 0.5f}) {
    const FlipResult f = computeFlip(g, withNoise(g, amplitude));
    EXPECT_GT(f.mean, previous) << "amplitude " << amplitude;
    EXPECT_LE(f.max, 1.0);
    EXPECT_GE(f.weightedQuartile3, f.weightedMedian);
    EXPECT_GE(f.weightedMedian, f.weightedQuartile1);
    previous = f.mean;
  }
}

TEST(Flip, BlackVersusWhiteIsLarge) {
  const Image black = Image::rgb(32, 32, 0.0f), white = Image::rgb(32, 32, 1.0f);
  const FlipResult f = computeFlip(black, white);
  EXPECT_GT(f.mean, 0.8);
  EXPECT_LE(f.max, 1.0);
}

TEST(Flip, ColourShiftIsSeen) {
  const Image g = gradientImage(40, 40);
  Image t = g;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) t.at(x, y, 0) = std::min(1.0f, t.at(x, y, 0) + 0.2f);
  EXPECT_GT(computeFlip(g, t).mean, 0.05);
}

TEST(Flip, MatchesTheReferenceImplementation) {
  // Oracle: NVlabs/flip's FLIP.h (LDR, 67 ppd) on this exact pair, its input sRGB-decoded as
  // computeFlip does, gave mean 0.073770 and max 0.223533 (float arithmetic; ours is double).
  const Image g = gradientImage(64, 32);
  const FlipResult f = computeFlip(g, withNoise(g, 0.05f));
  EXPECT_NEAR(f.mean, 0.073770, 1e-4);
  EXPECT_NEAR(f.max, 0.223533, 1e-4);
}

TEST(Flip, WeightedPercentile) {
  // values 1, 1, 2: total 4; half the error (2) is reached at the second 1
  EXPECT_EQ(weightedPercentile({2.0f, 1.0f, 1.0f}, 0.5), 1.0);
  EXPECT_EQ(weightedPercentile({2.0f, 1.0f, 1.0f}, 0.75), 2.0);
  EXPECT_EQ(weightedPercentile({0.0f, 0.0f}, 0.5), 0.0);
}

}  // namespace
}  // namespace shadelab::compare
