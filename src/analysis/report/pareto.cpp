#include "src/analysis/report/pareto.h"

#include <algorithm>
#include <cmath>

namespace shadelab::report {

bool sameError(double a, double b, const ParetoResolution& r) {
  return std::abs(a - b) <= std::max(r.absolute, r.relative * std::max(std::abs(a), std::abs(b)));
}

std::vector<std::size_t> paretoFront(const std::vector<CostError>& points,
                                     const ParetoResolution& resolution) {
  const auto finite = [&](std::size_t i) {
    return std::isfinite(points[i].cost) && std::isfinite(points[i].error);
  };
  // j dominates i: at least as good in both, strictly better in one; an exact tie of cost with
  // equal errors goes to the first index, so one of the two stays.
  const auto dominates = [&](std::size_t j, std::size_t i) {
    const CostError &a = points[j], &b = points[i];
    const bool equalError = sameError(a.error, b.error, resolution);
    const bool errorNoWorse = equalError || a.error < b.error;
    if (a.cost > b.cost || !errorNoWorse) return false;
    if (a.cost < b.cost || !equalError) return true;
    return j < i;
  };
  std::vector<std::size_t> front;
  // The sweep has at most a few hundred points: the quadratic test is the definition itself.
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(i)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < points.size() && !dominated; ++j)
      dominated = j != i && finite(j) && dominates(j, i);
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].cost != points[b].cost) return points[a].cost < points[b].cost;
    return a < b;
  });
  return front;
}

}  // namespace shadelab::report
