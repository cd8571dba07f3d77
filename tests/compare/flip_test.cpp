// LDR-FLIP: its properties (0 for identical images, in [0, 1], grows with the distortion) and its
// values against the authors' reference implementation on three pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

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

// Reference values: the authors' reference implementation of LDR-FLIP (NVlabs' FLIP.h, by
// Andersson et al., who wrote the 2020 paper; independent of shadelab's code), run by a small
// separate program on the same pairs: the images built with these formulas and the same
// std::mt19937 / uniform_real_distribution<float> noise (libstdc++), each value clamped to
// [0, 1] and decoded with FLIP.h's own sRGBToLinearRGB (the decoding computeFlip applies),
// FLIP::evaluate with useHDR false and Parameters::PPD set to 67 (its default is 67.02, from a
// 0.7 m wide 3840-pixel monitor at 0.7 m), then the mean and the max of the map. FLIP.h computes
// in float, computeFlip in double: they agree within 5e-5. The first pair's figures came with
// this test when FLIP was added; FLIP.h run so reproduces them to the last digit shown. The other
// two pairs were computed the same way.
TEST(Flip, MatchesTheReferenceImplementation) {
  const Image g = gradientImage(64, 32);
  const FlipResult f = computeFlip(g, withNoise(g, 0.05f));
  EXPECT_NEAR(f.mean, 0.073770, 1e-4);
  EXPECT_NEAR(f.max, 0.223533, 1e-4);

  const Image g2 = gradientImage(64, 64);
  const FlipResult strong = computeFlip(g2, withNoise(g2, 0.2f));
  EXPECT_NEAR(strong.mean, 0.210563, 1e-4);
  EXPECT_NEAR(strong.max, 0.589936, 1e-4);

  const Image g3 = gradientImage(40, 40);
  Image redder = g3;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) redder.at(x, y, 0) = std::min(1.0f, redder.at(x, y, 0) + 0.2f);
  const FlipResult shift = computeFlip(g3, redder);
  EXPECT_NEAR(shift.mean, 0.375274, 1e-4);
  EXPECT_NEAR(shift.max, 0.582314, 1e-4);
  std::printf("FLIP mean/max: noise 0.05 %.6f %.6f, noise 0.2 %.6f %.6f, red +0.2 %.6f %.6f\n", f.mean, f.max,
              strong.mean, strong.max, shift.mean, shift.max);
}

TEST(Flip, WeightedPercentile) {
  // values 1, 1, 2: total 4; half the error (2) is reached at the second 1
  EXPECT_EQ(weightedPercentile({2.0f, 1.0f, 1.0f}, 0.5), 1.0);
  EXPECT_EQ(weightedPercentile({2.0f, 1.0f, 1.0f}, 0.75), 2.0);
  EXPECT_EQ(weightedPercentile({0.0f, 0.0f}, 0.5), 0.0);
}

}  // namespace
}  // namespace shadelab::compare
