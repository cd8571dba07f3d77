#include "src/core/util/frame_times.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace shadelab {

FrameTimes summarizeFrameTimes(const std::vector<double>& seconds) {
  if (seconds.empty()) throw std::invalid_argument("summarizeFrameTimes: no frames");
  FrameTimes t;
  t.frames = seconds.size();
  t.first = seconds[0];
  std::vector<double> warm(seconds.size() > 1 ? seconds.begin() + 1 : seconds.begin(), seconds.end());
  std::sort(warm.begin(), warm.end());
  const std::size_t n = warm.size();
  t.warmMin = warm[0];
  t.warmMedian = n % 2 ? warm[n / 2] : 0.5 * (warm[n / 2 - 1] + warm[n / 2]);
  return t;
}

std::string describeFrameTimes(const std::vector<double>& seconds) {
  const FrameTimes t = summarizeFrameTimes(seconds);
  char line[256];
  if (t.frames == 1)
    std::snprintf(line, sizeof line, "frames: 1, %.2f ms", t.first * 1e3);
  else
    std::snprintf(line, sizeof line, "frames: %zu, first %.2f ms; the other %zu: min %.2f ms, median %.2f ms",
                  t.frames, t.first * 1e3, t.frames - 1, t.warmMin * 1e3, t.warmMedian * 1e3);
  return line;
}

}  // namespace shadelab
