#include "src/analysis/report/pareto.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace shadelab::report {

std::vector<std::size_t> paretoFront(const std::vector<CostError>& points) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::isfinite(points[i].cost) && std::isfinite(points[i].error)) order.push_back(i);
  // Cheapest first; among equal costs the most accurate first; then by index for stability.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].cost != points[b].cost) return points[a].cost < points[b].cost;
    if (points[a].error != points[b].error) return points[a].error < points[b].error;
    return a < b;
  });
  std::vector<std::size_t> front;
  double bestError = INFINITY;
  for (std::size_t i : order) {
    // Anything at least as costly as a kept point must be strictly more accurate.
    if (points[i].error < bestError) {
      front.push_back(i);
      bestError = points[i].error;
    }
  }
  return front;
}

}  // namespace shadelab::report
