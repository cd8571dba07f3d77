#include "src/analysis/report/pareto.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// The front a sweep printed before errors had a resolution: Phong at 0.82 ms beside Gouraud at
// 0.30 ms because its RMS was lower in the seventh digit, and a float trace beside the double
// one. Within the resolution the cheaper choice wins and the dearer is dominated.
TEST(Pareto, ErrorsWithinTheResolutionAreTies) {
  const std::vector<CostError> p = {{0.30e-3, 0.0123405},
                                    {0.82e-3, 0.0123401},  // gouraud, phong
                                    {9.0e-3, 0.0051000},
                                    {9.2e-3, 0.0050999}};  // trace double, float
  EXPECT_EQ(paretoFront(p), (std::vector<std::size_t>{0, 2}));
  // A real improvement (more than 0.1 %) at a higher cost stays on the front.
  const std::vector<CostError> q = {{1.0, 0.0100}, {2.0, 0.0098}};
  EXPECT_EQ(paretoFront(q), (std::vector<std::size_t>{0, 1}));
  // Below the absolute resolution everything is one error: the cheapest alone.
  const std::vector<CostError> zero = {{3.0, 0.0}, {1.0, 4e-7}, {2.0, 0.0}};
  EXPECT_EQ(paretoFront(zero), (std::vector<std::size_t>{1}));
}

TEST(Pareto, NoFrontPointIsDominatedAndEveryOtherIs) {
  // A deterministic scatter with many near-ties; the definition checked pairwise.
  std::vector<CostError> p;
  for (int i = 0; i < 60; ++i)
    p.push_back({1.0 + (i * 37 % 11), 0.01 * (1.0 + (i * 53 % 7)) * (1.0 + 1e-4 * (i % 3))});
  const std::vector<std::size_t> front = paretoFront(p);
  ASSERT_FALSE(front.empty());
  const auto dominates = [&](const CostError& a, const CostError& b) {
    const bool eq = sameError(a.error, b.error);
    return a.cost <= b.cost && (eq || a.error < b.error) && (a.cost < b.cost || !eq);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool on = std::find(front.begin(), front.end(), i) != front.end();
    bool dominated = false;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && dominates(p[j], p[i])) dominated = true;
    // A point off the front is dominated, or ties exactly with an earlier front point.
    if (on) {
      EXPECT_FALSE(dominated) << i;
    } else {
      bool tiesEarlier = false;
      for (std::size_t f : front)
        if (f < i && p[f].cost == p[i].cost && sameError(p[f].error, p[i].error)) tiesEarlier = true;
      EXPECT_TRUE(dominated || tiesEarlier) << i;
    }
  }
  for (std::size_t k = 1; k < front.size(); ++k) {
    EXPECT_LT(p[front[k - 1]].cost, p[front[k]].cost);
    EXPECT_LT(p[front[k]].error, p[front[k - 1]].error);
  }
}

}  // namespace
}  // namespace shadelab::report
