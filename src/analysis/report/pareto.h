// The Pareto front of (cost, error) choices, as `tradeoff` and the report draw it: which choice
// is cheapest for a given error.
//
// Domination: choice j dominates choice i when j is at least as good in both cost and error and
// strictly better in one. Errors are compared at a resolution (ParetoResolution): two errors
// closer than it are equal, because the sweep's errors come from renders whose last bits
// depend on float rounding (the float and double traces, Phong and Gouraud on a flat facet),
// and no claim about a renderer should rest on a difference that small. So a cheaper choice
// whose error is within the resolution of a dearer one dominates it, and of two choices with
// equal cost and equal error only the first is kept. Costs are compared exactly (the sweep
// passes medians over its repeats).
//
// What it does not do: statistics (the caller decides what cost stands for), more than two
// objectives.
#pragma once

#include <cstddef>
#include <vector>

namespace shadelab::report {

struct CostError {
  double cost = 0.0;   // e.g. median wall seconds
  double error = 0.0;  // e.g. RMS error
};

// Errors a and b are equal when |a - b| <= max(absolute, relative * max(|a|, |b|)).
struct ParetoResolution {
  double absolute = 1e-6;  // about 1/4000 of an 8-bit step
  double relative = 1e-3;  // 0.1 %
};

// True when `a` and `b` are equal errors at `resolution`.
bool sameError(double a, double b, const ParetoResolution& resolution = {});

// Indices of the points no other point dominates, sorted by increasing cost (so decreasing
// error). Non-finite points are never on it and dominate nothing.
std::vector<std::size_t> paretoFront(const std::vector<CostError>& points,
                                     const ParetoResolution& resolution = {});

}  // namespace shadelab::report
