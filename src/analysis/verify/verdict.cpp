#include "src/analysis/verify/verdict.h"

#include <algorithm>
#include <cmath>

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
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      Violation worst;
      worst.x = x;
      worst.y = y;
      for (int c = 0; c < 3; ++c) {
        const float value = image.at(x, y, c);
        const double steps = std::isfinite(value) ? double(value) * 255.0 : 1e9;
        const int lo = e.lowCode(x, y, c), hi = e.highCode(x, y, c);
        const double out = std::max({double(lo) - steps, steps - double(hi), 0.0});
        if (out > kSlack && out > worst.excess) {
          worst.excess = out;
          worst.channel = c;
          worst.value = value;
          worst.lowCode = lo;
          worst.highCode = hi;
        }
      }
      if (worst.excess <= 0) continue;
      ++v.violating;
      v.excess[std::size_t(y) * std::size_t(e.width) + std::size_t(x)] = float(worst.excess);
      v.maxExcess = std::max(v.maxExcess, worst.excess);
      v.worst.push_back(worst);
      std::sort(v.worst.begin(), v.worst.end(), [](const Violation& a, const Violation& b) {
        return a.excess > b.excess || (a.excess == b.excess && (a.y < b.y || (a.y == b.y && a.x < b.x)));
      });
      if (v.worst.size() > 10) v.worst.pop_back();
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
