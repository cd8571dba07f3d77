// Artefact measures on synthetic inputs whose answers are known.
#include "src/analysis/artefacts/measures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab::artefacts {
namespace {

Image disc(int size, double cx, double cy, double r) {
  Image img(size, size, {"coverage"});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      img.at(x, y, 0) = dx * dx + dy * dy <= r * r ? 1.0f : 0.0f;
    }
  return img;
}

TEST(ArtefactMeasures, AnalyticBounds) {
  EXPECT_DOUBLE_EQ(perspectiveErrorBound(1.0), 0.0);
  EXPECT_DOUBLE_EQ(perspectiveErrorBound(4.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(perspectiveErrorBound(0.25), 1.0 / 3.0);  // symmetric in the ends
  EXPECT_NEAR(polygonalSilhouetteBound(100.0, 4), 100.0 * (1.0 - std::sqrt(0.5)), 1e-12);
  EXPECT_LT(polygonalSilhouetteBound(1.0, 64), polygonalSilhouetteBound(1.0, 8));
}

TEST(ArtefactMeasures, HausdorffOfConcentricDiscsIsTheirRadiusDifference) {
  const Image a = disc(128, 64, 64, 40), b = disc(128, 64, 64, 30);
  EXPECT_NEAR(hausdorffDistance(a, 0, b, 0), 10.0, 1.0);
  EXPECT_DOUBLE_EQ(hausdorffDistance(a, 0, a, 0), 0.0);
  const Image shifted = disc(128, 70, 64, 40);
  EXPECT_NEAR(hausdorffDistance(a, 0, shifted, 0), 6.0, 1.0);
  const Image empty(128, 128, {"coverage"});
  EXPECT_TRUE(std::isinf(hausdorffDistance(a, 0, empty, 0)));
  EXPECT_DOUBLE_EQ(hausdorffDistance(empty, 0, empty, 0), 0.0);
}

TEST(ArtefactMeasures, CracksAndDoubleHits) {
  Image count(4, 1, {"n"}), expected(4, 1, {"m"});
  const float n[] = {1, 0, 2, 1};
  const float m[] = {1, 1, 1, 0};
  for (int x = 0; x < 4; ++x) {
    count.at(x, 0, 0) = n[x];
    expected.at(x, 0, 0) = m[x];
  }
  const CoverageDefects d = coverageDefects(count, 0, expected, 0);
  EXPECT_EQ(d.cracks, 1u);
  EXPECT_EQ(d.doubleHits, 1u);
  EXPECT_EQ(d.covered, 2u);
}

TEST(ArtefactMeasures, SlopeJumpIsZeroOnARampAndSeesAKink) {
  const std::vector<double> ramp = {0, 1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(slopeJump(ramp, 2), 0.0);
  const std::vector<double> kink = {0, 1, 2, 2.5, 3};
  EXPECT_DOUBLE_EQ(slopeJump(kink, 2), -0.5);
}

TEST(ArtefactMeasures, DifferenceOfGaussiansRespondsToKinksNotRamps) {
  std::vector<double> ramp(64), kink(64);
  for (int i = 0; i < 64; ++i) {
    ramp[std::size_t(i)] = 0.01 * i;
    kink[std::size_t(i)] = i < 32 ? 0.01 * i : 0.32 + 0.03 * (i - 32);
  }
  const auto dr = differenceOfGaussians(ramp, 2.0), dk = differenceOfGaussians(kink, 2.0);
  EXPECT_NEAR(dr[32], 0.0, 1e-12);  // linear in the interior: both blurs agree
  EXPECT_GT(std::abs(dk[32]), 1e-3);
}

TEST(ArtefactMeasures, SpreadOfAQuadsCentreAcrossRotations) {
  // Vertex values (1, 0, 1, 0): the centre takes 1 or 0 depending on the scan direction.
  const std::vector<std::vector<double>> centre = {{1.0, 0.5}, {0.0, 0.5}, {1.0, 0.5}};
  const auto s = spreadAcross(centre);
  EXPECT_DOUBLE_EQ(s[0], 1.0);
  EXPECT_DOUBLE_EQ(s[1], 0.0);
}

TEST(ArtefactMeasures, ProfilesClampToTheImage) {
  Image img(5, 3, {"v"});
  for (int x = 0; x < 5; ++x) img.at(x, 1, 0) = float(x);
  EXPECT_EQ(rowProfile(img, 1, 0, -2, 10), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(columnProfile(img, 2, 0, 0, 2), (std::vector<double>{0, 2, 0}));
}

}  // namespace
}  // namespace shadelab::artefacts
