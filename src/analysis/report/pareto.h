// The Pareto front of (cost, error) choices: a choice is on the front when no other is at least
// as cheap and at least as accurate and strictly better in one. Used by `tradeoff` to say
// which choice is cheapest for a given error.
#pragma once

#include <cstddef>
#include <vector>

namespace shadelab::report {

struct CostError {
  double cost = 0.0;   // e.g. wall seconds
  double error = 0.0;  // e.g. RMS error
};

// Indices of the points on the front, sorted by increasing cost (so decreasing error).
// Ties (equal cost and error) keep the first index only. Non-finite points are never on it.
std::vector<std::size_t> paretoFront(const std::vector<CostError>& points);

}  // namespace shadelab::report
