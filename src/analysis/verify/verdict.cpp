#include "src/analysis/verify/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::verify {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Conformant: return "conformant";
    case Outcome::WithinTolerance: return "within-tolerance";
    case Outcome::NotConformant: return "not-conformant";
  }
  return "?";
}

int exitCode(Outcome o) {
  return o == Outcome::Conformant ? 0 : o == Outcome::WithinTolerance ? 1 : 2;
}

Verdict judge(const Envelope& e, const Image& image, double tolerancePercent) {
  SHADELAB_CHECK_EQ(image.width(), e.width);
  SHADELAB_CHECK_EQ(image.height(), e.height);
  SHADELAB_CHECK_GE(image.channels(), 3);
  Verdict v;
  v.tolerancePercent = tolerancePercent;
  v.pixels = long(e.width) * long(e.height);
  v.excess.assign(std::size_t(v.pixels), 0.0f);
  // Values read from 8-bit files are k / 255 in float: allow their rounding error.
  constexpr double kSlack = 1e-3;
  std::vector<std::int8_t> channelOf(v.excess.size(), 0);
  const bool ranges = e.hasRanges();
  // How far outside one range's codes (low, high of R, G, B) the pixel is, worst channel.
  auto outside = [](const double* steps, const int* low, const int* high, int* channel) {
    double worst = 0;
    *channel = 0;
    for (int c = 0; c < 3; ++c) {
      const double out = std::max({double(low[c]) - steps[c], steps[c] - double(high[c]), 0.0});
      if (out > kSlack && out > worst) worst = out, *channel = c;
    }
    return worst;
  };
  auto stepsOf = [&](int x, int y, double* steps) {
    const float* p = image.pixel(x, y);
    for (int c = 0; c < 3; ++c) steps[c] = std::isfinite(p[c]) ? double(p[c]) * 255.0 : 1e9;
  };
  // The range nearest to the pixel's colour (traversal): its excess, channel and codes.
  auto nearest = [&](int x, int y, int* channel, int* low, int* high) {
    double steps[3];
    stepsOf(x, y, steps);
    double worst = std::numeric_limits<double>::infinity();
    for (const raster::ColorRange* r = e.ranges.begin(x, y); r != e.ranges.end(x, y); ++r) {
      int lo[3], hi[3], c = 0;
      rangeCodes(*r, lo, hi);
      const double out = outside(steps, lo, hi, &c);
      if (out < worst) {
        worst = out, *channel = c;
        std::copy(lo, lo + 3, low);
        std::copy(hi, hi + 3, high);
      }
    }
    return std::isfinite(worst) ? worst : 1e9;  // a pixel without ranges admits nothing
  };
  tbb::parallel_for(0, e.height, [&](int y) {
    for (int x = 0; x < e.width; ++x) {
      const std::size_t at = std::size_t(y) * std::size_t(e.width) + std::size_t(x);
      double worst = 0;
      int channel = 0;
      if (ranges) {
        // Admitted when inside any one range, on every channel at once.
        int low[3], high[3];
        worst = nearest(x, y, &channel, low, high);
      } else {
        double steps[3];
        stepsOf(x, y, steps);
        const int low[3] = {e.lowCode(x, y, 0), e.lowCode(x, y, 1), e.lowCode(x, y, 2)};
        const int high[3] = {e.highCode(x, y, 0), e.highCode(x, y, 1), e.highCode(x, y, 2)};
        worst = outside(steps, low, high, &channel);
      }
      v.excess[at] = float(worst);
      channelOf[at] = std::int8_t(channel);
    }
  });
  std::vector<std::size_t> violating;
  for (std::size_t i = 0; i < v.excess.size(); ++i)
    if (v.excess[i] > 0.0f) {
      violating.push_back(i);
      v.maxExcess = std::max(v.maxExcess, double(v.excess[i]));
    }
  v.violating = long(violating.size());
  // The largest excesses, largest first, then in file order.
  const std::size_t shown = std::min<std::size_t>(10, violating.size());
  std::partial_sort(violating.begin(), violating.begin() + long(shown), violating.end(),
                    [&](std::size_t a, std::size_t b) {
                      return v.excess[a] > v.excess[b] || (v.excess[a] == v.excess[b] && a < b);
                    });
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t i = violating[k];
    Violation w;
    w.x = int(i % std::size_t(e.width));
    w.y = int(i / std::size_t(e.width));
    w.channel = channelOf[i];
    w.excess = v.excess[i];
    w.value = image.at(w.x, w.y, w.channel);
    if (ranges) {
      int channel = 0, low[3], high[3];
      nearest(w.x, w.y, &channel, low, high);
      w.lowCode = low[w.channel];
      w.highCode = high[w.channel];
    } else {
      w.lowCode = e.lowCode(w.x, w.y, w.channel);
      w.highCode = e.highCode(w.x, w.y, w.channel);
    }
    v.worst.push_back(w);
  }
  v.violatingPercent = v.pixels ? 100.0 * double(v.violating) / double(v.pixels) : 0.0;
  v.outcome = v.violating == 0                         ? Outcome::Conformant
              : v.violatingPercent <= tolerancePercent ? Outcome::WithinTolerance
                                                       : Outcome::NotConformant;
  return v;
}

Image excessImage(const Verdict& v, int width, int height) {
  Image out(width, height, {"excess"});
  std::copy(v.excess.begin(), v.excess.end(), out.data().begin());
  return out;
}

}  // namespace shadelab::verify
