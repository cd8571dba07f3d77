#include "src/analysis/compare/idiff.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::compare {

const char* verdictWord(DiffExit e) {
  switch (e) {
    case DiffExit::Pass: return "PASS";
    case DiffExit::Warning: return "WARNING";
    case DiffExit::Failure: return "FAILURE";
    case DiffExit::SizeMismatch: return "SIZE MISMATCH";
    case DiffExit::FileError: return "FILE ERROR";
  }
  return "?";
}

std::int64_t PixelMask::count() const {
  if (include.empty()) return std::int64_t(width) * height;
  std::int64_t n = 0;
  for (std::uint8_t b : include) n += b != 0;
  return n;
}

std::optional<std::string> incompatibility(const Image& ref, const Image& test) {
  if (ref.width() != test.width() || ref.height() != test.height())
    return "the images differ in size: " + std::to_string(ref.width()) + "x" + std::to_string(ref.height()) +
           " vs " + std::to_string(test.width()) + "x" + std::to_string(test.height());
  if (ref.channels() != test.channels())
    return "the images differ in channel count: " + std::to_string(ref.channels()) + " vs " +
           std::to_string(test.channels());
  return std::nullopt;
}

namespace {

// What one row contributes; rows are reduced in order so sums do not depend on scheduling.
struct RowStats {
  double sum = 0, sumSq = 0;
  float maxError = 0;
  int maxX = 0, maxChannel = 0;
  bool hasMax = false;
  float peak = 0;
  std::int64_t npixels = 0, nwarn = 0, nfail = 0, nonfinite = 0;
};

// Non-finite pairs idiff treats as equal: NaN with NaN, and (unlike idiff) infinities of the
// same sign only.
bool nonFiniteEqual(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b;  // both infinite here when they are equal and one is non-finite
}

void compareRow(const Image& ref, const Image& test, const Thresholds& t, const PixelMask& mask, int y,
                RowStats& r) {
  const int nc = ref.channels();
  for (int x = 0; x < ref.width(); ++x) {
    if (!mask.included(x, y)) continue;
    ++r.npixels;
    const float* a = ref.pixel(x, y);
    const float* b = test.pixel(x, y);
    bool warned = false, failed = false;
    for (int c = 0; c < nc; ++c) {
      const float av = a[c], bv = b[c];
      if (!std::isfinite(av) || !std::isfinite(bv)) {
        if (nonFiniteEqual(av, bv)) continue;
        ++r.nonfinite;
        warned = failed = true;
        if (!(r.hasMax && std::isinf(r.maxError))) {
          r.maxError = std::numeric_limits<float>::infinity();
          r.maxX = x;
          r.maxChannel = c;
          r.hasMax = true;
        }
        continue;
      }
      const float aabs = std::fabs(av), babs = std::fabs(bv);
      // idiff's lerp(aabs, babs, 0.5) in float
      const float meanAbs = 0.5f * aabs + 0.5f * babs;
      r.peak = std::max(r.peak, std::max(aabs, babs));
      const double f = double(std::fabs(av - bv));
      const double rel = meanAbs > 0.0f ? f / double(meanAbs) : 0.0;
      r.sum += f;
      r.sumSq += f * f;
      if (f > double(r.maxError)) {
        r.maxError = float(f);
        r.maxX = x;
        r.maxChannel = c;
        r.hasMax = true;
      }
      if (f > double(t.warn) && rel > double(t.warnRelative)) warned = true;
      if (f > double(t.fail) && rel > double(t.failRelative)) failed = true;
    }
    r.nwarn += warned;
    r.nfail += failed;
  }
}

}  // namespace

DiffStats compareImages(const Image& ref, const Image& test, const Thresholds& t, const PixelMask& mask) {
  SHADELAB_CHECK(!incompatibility(ref, test));
  SHADELAB_CHECK(mask.empty() || (mask.width == ref.width() && mask.height == ref.height()));
  std::vector<RowStats> rows(std::size_t(ref.height()));
  tbb::parallel_for(tbb::blocked_range<int>(0, ref.height()), [&](const tbb::blocked_range<int>& range) {
    for (int y = range.begin(); y != range.end(); ++y)
      compareRow(ref, test, t, mask, y, rows[std::size_t(y)]);
  });

  DiffStats s;
  double sum = 0, sumSq = 0;
  float peak = 1.0f;
  bool infMax = false;
  for (int y = 0; y < ref.height(); ++y) {
    const RowStats& r = rows[std::size_t(y)];
    sum += r.sum;
    sumSq += r.sumSq;
    peak = std::max(peak, r.peak);
    s.npixels += r.npixels;
    s.nwarn += r.nwarn;
    s.nfail += r.nfail;
    s.nonfinite += r.nonfinite;
    // strict ">" keeps the first maximum in file order; an infinite one wins over finite ones
    if (r.hasMax && !infMax && (r.maxError > s.maxError || std::isinf(r.maxError))) {
      s.maxError = r.maxError;
      s.maxX = r.maxX;
      s.maxY = y;
      s.maxChannel = r.maxChannel;
      infMax = std::isinf(r.maxError);
    }
  }
  const double nvalues = double(std::max<std::int64_t>(s.npixels, 1)) * double(ref.channels());
  s.meanError = sum / nvalues;
  s.rmsError = std::sqrt(sumSq / nvalues);
  s.peak = peak;
  s.psnr = 20.0 * std::log10(double(peak) / s.rmsError);  // +inf when RMS is 0
  return s;
}

DiffExit judge(const DiffStats& s, const Thresholds& t) {
  const double n = double(s.npixels);
  const bool hardFailed = double(s.maxError) > double(t.hardFail) || std::isnan(s.maxError);
  const bool countFailed = s.nfail > t.allowFailures && double(s.nfail) > double(t.failPercent) / 100.0 * n;
  if (hardFailed || countFailed) return DiffExit::Failure;
  if (double(s.nwarn) > double(t.warnPercent) / 100.0 * n || double(s.maxError) > double(t.hardWarn))
    return DiffExit::Warning;
  return DiffExit::Pass;
}

std::string formatShortest(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  if (v == 0.0f) return std::signbit(v) ? "-0" : "0";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  const std::string sci(buf, res.ptr);
  // sci = [-]d[.ddd]e(+|-)XX
  const std::size_t e = sci.find('e');
  std::string mant = sci.substr(0, e);
  const int exp10 = std::atoi(sci.c_str() + e + 1);
  const bool neg = mant[0] == '-';
  if (neg) mant.erase(0, 1);
  std::string digits;
  for (char ch : mant)
    if (ch != '.') digits += ch;
  std::string out = neg ? "-" : "";
  if (exp10 < -4 || exp10 >= 16) {
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    char eb[16];
    std::snprintf(eb, sizeof eb, "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
    return out + eb;
  }
  if (exp10 < 0) return out + "0." + std::string(std::size_t(-exp10 - 1), '0') + digits;
  const std::size_t intDigits = std::size_t(exp10) + 1;
  if (digits.size() <= intDigits) return out + digits + std::string(intDigits - digits.size(), '0');
  return out + digits.substr(0, intDigits) + "." + digits.substr(intDigits);
}

std::string formatG(double v, int precision) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string formatIdiffReport(const DiffStats& s, const Thresholds& t, const Image& ref, const Image& test) {
  std::string out;
  out += "  Mean error = " + formatG(s.meanError) + "\n";
  out += "  RMS error = " + formatG(s.rmsError) + "\n";
  out += "  Peak SNR = " + formatG(s.psnr) + "\n";
  out += "  Max error  = " + formatG(s.maxError);
  if (s.maxError != 0) {
    out += " @ (" + std::to_string(s.maxX) + ", " + std::to_string(s.maxY) + ", " +
           ref.channelNames()[std::size_t(s.maxChannel)] + ")  values are ";
    for (int c = 0; c < ref.channels(); ++c)
      out += (c ? ", " : "") + formatShortest(ref.at(s.maxX, s.maxY, c));
    out += " vs ";
    for (int c = 0; c < test.channels(); ++c)
      out += (c ? ", " : "") + formatShortest(test.at(s.maxX, s.maxY, c));
  }
  out += "\n";
  out += "  " + std::to_string(s.nwarn) + " pixels (" + formatG(s.warnPercent(), 3) + "%) over " +
         formatShortest(t.warn) + "\n";
  out += "  " + std::to_string(s.nfail) + " pixels (" + formatG(s.failPercent(), 3) + "%) over " +
         formatShortest(t.fail) + "\n";
  return out;
}

}  // namespace shadelab::compare
