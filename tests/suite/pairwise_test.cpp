// The pairwise design covers every pair of values of every two axes, is deterministic, stays
// near the lower bound, and the coverage check it is judged by does catch a missing pair.
#include <algorithm>

#include <gtest/gtest.h>

#include "src/analysis/suite/pairwise.h"

namespace shadelab::suite {
namespace {

std::string firstMissing(const std::vector<int>& sizes, const std::vector<DesignRow>& rows) {
  const auto missing = uncoveredPairs(sizes, rows);
  return missing.empty() ? "" : describePair(missing.front());
}

TEST(Pairwise, CoversEveryPairOfEveryShape) {
  const std::vector<std::vector<int>> shapes = {
      {2, 2},    {3, 3, 3},      {2, 2, 2, 2, 2, 2, 2}, {5, 3, 2, 4, 6}, {6, 4, 4, 3, 3, 2, 2, 2, 5, 1},
      {1, 1, 1}, {7, 2, 7, 2, 3}};
  for (const auto& sizes : shapes) {
    const std::vector<DesignRow> rows = pairwiseDesign(sizes);
    EXPECT_EQ(firstMissing(sizes, rows), "") << "axes of " << sizes.size();
    for (const DesignRow& row : rows) ASSERT_EQ(row.size(), sizes.size());
  }
}

TEST(Pairwise, FullProductForTwoAxes) {
  const std::vector<DesignRow> rows = pairwiseDesign({3, 4});
  EXPECT_EQ(rows.size(), 12u);
}

TEST(Pairwise, IsDeterministic) {
  const std::vector<int> sizes = {5, 3, 2, 4, 6, 3, 4, 2, 2, 4, 2};
  EXPECT_EQ(pairwiseDesign(sizes), pairwiseDesign(sizes));
}

TEST(Pairwise, StaysNearTheLowerBound) {
  // The lower bound is the product of the two largest axes; IPOG stays within a small factor.
  const std::vector<int> sizes = {5, 3, 2, 4, 6, 3, 4, 2, 2, 4, 2};
  const std::size_t rows = pairwiseDesign(sizes).size();
  EXPECT_GE(rows, 30u);
  EXPECT_LE(rows, 60u);
  // 13 binary axes: the optimum is 8 rows (Kleitman-Spencer); the greedy stays within twice it.
  EXPECT_LE(pairwiseDesign(std::vector<int>(13, 2)).size(), 16u);
}

TEST(Pairwise, TheCheckCatchesARemovedRow) {
  // A full product has each pair once: dropping any row leaves exactly its pairs uncovered.
  std::vector<DesignRow> rows = pairwiseDesign({2, 2});
  rows.erase(rows.begin());
  const auto missing = uncoveredPairs({2, 2}, rows);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(describePair(missing[0]), "axis 0 = 0 with axis 1 = 0");

  // In a real design some row holds a pair no other row does; without it, coverage fails.
  const std::vector<int> sizes = {5, 3, 2, 4, 6, 3, 4, 2, 2, 4, 2};
  const std::vector<DesignRow> design = pairwiseDesign(sizes);
  int essential = 0;
  for (std::size_t r = 0; r < design.size(); ++r) {
    std::vector<DesignRow> fewer = design;
    fewer.erase(fewer.begin() + long(r));
    if (!uncoveredPairs(sizes, fewer).empty()) ++essential;
  }
  EXPECT_GT(essential, 0);
}

}  // namespace
}  // namespace shadelab::suite
