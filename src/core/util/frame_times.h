// The figures of a timing run of N frames of one scene in one process (`shadelab render
// --repeat`, `shadelab-mesa --repeat`, `make bench`): the first frame apart (cold caches,
// first-touch page faults, one-time uploads), then the minimum and the median of the warm
// ones. One format for both renderers, so the bench script reads them alike.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

struct FrameTimes {
  double first = 0.0;    // seconds
  double warmMin = 0.0;  // of frames 2..N (the first when N = 1)
  double warmMedian = 0.0;
  std::size_t frames = 0;
};

// Throws std::invalid_argument on an empty list.
FrameTimes summarizeFrameTimes(const std::vector<double>& seconds);

// "frames: N, first F ms; the other N-1: min M ms, median D ms" (or "frames: 1, F ms").
std::string describeFrameTimes(const std::vector<double>& seconds);

}  // namespace shadelab
