#include "src/analysis/report/pareto.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab::report {
namespace {

TEST(Pareto, KeepsOnlyUndominatedChoicesCheapestFirst) {
  //                                 0         1         2          3         4         5
  const std::vector<CostError> p = {{1, 0.5}, {2, 0.6}, {2, 0.2}, {4, 0.05}, {3, 0.2}, {0.5, 0.9}};
  // 1 is dominated by 0 (cheaper and better); 4 by 2 (cheaper, equal error).
  EXPECT_EQ(paretoFront(p), (std::vector<std::size_t>{5, 0, 2, 3}));
}

TEST(Pareto, IgnoresNonFiniteAndDuplicates) {
  const std::vector<CostError> p = {{1, 0.5}, {1, 0.5}, {NAN, 0.0}, {2, INFINITY}, {3, 0.1}};
  EXPECT_EQ(paretoFront(p), (std::vector<std::size_t>{0, 4}));
  EXPECT_TRUE(paretoFront({}).empty());
}

}  // namespace
}  // namespace shadelab::report
