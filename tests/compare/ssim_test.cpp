// SSIM properties: 1 for an image with itself, symmetric, falls as distortions grow.
#include <gtest/gtest.h>

#include "src/analysis/compare/ssim.h"
#include "tests/compare/test_util.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;

TEST(Ssim, IdenticalIsExactlyOne) {
  const Image g = gradientImage(40, 30);
  const SsimResult s = computeSsim(g, g);
  EXPECT_EQ(s.mean, 1.0);
  for (float v : s.map.data()) EXPECT_EQ(v, 1.0f);
}

TEST(Ssim, FallsWithNoise) {
  const Image g = gradientImage(64, 48);
  double previous = 1.0;
  for (float amplitude : {0.01f, 0.03f, 0.1f, 0.3f}) {
    const double s = computeSsim(g, withNoise(g, amplitude)).mean;
    EXPECT_LT(s, previous) << "amplitude " << amplitude;
    EXPECT_GT(s, -1.0);
    previous = s;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(Ssim, SymmetricAndLuminanceShiftHurtsLessThanNoise) {
  const Image g = gradientImage(50, 50);
  Image shifted = g;
  for (float& v : shifted.data()) v += 0.02f;
  const Image noisy = withNoise(g, 0.1f);
  EXPECT_DOUBLE_EQ(computeSsim(g, noisy).mean, computeSsim(noisy, g).mean);
  // a small mean shift keeps the structure: SSIM stays near 1
  EXPECT_GT(computeSsim(g, shifted).mean, 0.99);
  EXPECT_GT(computeSsim(g, shifted).mean, computeSsim(g, noisy).mean);
}

TEST(Ssim, MaskPoolsOnlyIncludedPixels) {
  const Image g = gradientImage(40, 40);
  Image t = g;
  for (int y = 0; y < 40; ++y)
    for (int x = 30; x < 40; ++x)
      for (int c = 0; c < 3; ++c) t.at(x, y, c) = 0.0f;  // destroy the right quarter
  PixelMask left{40, 40, std::vector<std::uint8_t>(1600, 0)};
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 20; ++x) left.include[std::size_t(y) * 40 + std::size_t(x)] = 1;
  EXPECT_NEAR(computeSsim(g, t, left).mean, 1.0, 1e-9);
  EXPECT_LT(computeSsim(g, t).mean, 0.9);
}

}  // namespace
}  // namespace shadelab::compare
