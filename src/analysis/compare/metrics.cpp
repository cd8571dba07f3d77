#include "src/analysis/compare/metrics.h"

#include <algorithm>
#include <cmath>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "src/analysis/compare/ciede2000.h"
#include "src/analysis/compare/flip.h"
#include "src/analysis/compare/ssim.h"
#include "src/core/util/check.h"

namespace shadelab::compare {

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names = {"abs", "rms", "psnr", "deltae2000", "ssim", "flip"};
  return names;
}

bool isMetricName(const std::string& name) {
  const auto& n = metricNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {

// Per-pixel map of channel differences: max |d| (abs) or sqrt(mean d^2) (rms).
Image differenceMap(const Image& ref, const Image& test, bool rms) {
  Image out(ref.width(), ref.height(), {rms ? "rms" : "abs"});
  const int nc = ref.channels();
  tbb::parallel_for(tbb::blocked_range<int>(0, ref.height()), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < ref.width(); ++x) {
        const float* a = ref.pixel(x, y);
        const float* b = test.pixel(x, y);
        double m = 0, sq = 0;
        for (int c = 0; c < nc; ++c) {
          const double d = std::fabs(double(a[c]) - double(b[c]));
          if (std::isnan(d)) {
            // NaN vs NaN is a match (idiff.h point 4); anything else non-finite is the worst
            if (!(std::isnan(a[c]) && std::isnan(b[c]))) m = sq = INFINITY;
            continue;
          }
          m = std::max(m, d);
          sq += d * d;
        }
        out.at(x, y, 0) = float(rms ? std::sqrt(sq / nc) : m);
      }
  });
  return out;
}

// Values of a map over the mask, for pooled statistics.
std::vector<float> maskedValues(const Image& map, const PixelMask& mask) {
  std::vector<float> v;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      if (mask.included(x, y)) v.push_back(map.at(x, y, 0));
  return v;
}

}  // namespace

MetricResult computeMetric(const std::string& name, const Image& ref, const Image& test,
                           const PixelMask& mask, const DiffStats& stats) {
  MetricResult r;
  r.name = name;
  if (name == "abs") {
    r.values = {{"mean", stats.meanError}, {"max", double(stats.maxError)}};
    r.errorMap = differenceMap(ref, test, false);
    r.mapTitle = "abs error";
  } else if (name == "rms") {
    r.values = {{"rms", stats.rmsError}};
    r.errorMap = differenceMap(ref, test, true);
    r.mapTitle = "rms error";
  } else if (name == "psnr") {
    r.values = {{"psnr", stats.psnr}, {"rms", stats.rmsError}};
    r.errorMap = differenceMap(ref, test, true);
    r.mapTitle = "rms error (psnr)";
  } else if (name == "deltae2000") {
    r.errorMap = deltaE2000Map(ref, test);
    std::vector<float> v = maskedValues(r.errorMap, mask);
    double sum = 0, mx = 0, p95 = 0;
    for (float e : v) {
      sum += e;
      mx = std::max(mx, double(e));
    }
    if (!v.empty()) {
      const std::size_t k = std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size()))) - 1);
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
      p95 = v[k];
    }
    r.values = {{"mean", v.empty() ? 0.0 : sum / double(v.size())}, {"max", mx}, {"p95", p95}};
    r.mapTitle = "ciede2000";
  } else if (name == "ssim") {
    SsimResult s = computeSsim(ref, test, mask);
    r.values = {{"mean", s.mean}, {"r", s.channelMean[0]}, {"g", s.channelMean[1]}, {"b", s.channelMean[2]}};
    r.errorMap = std::move(s.map);
    for (float& v : r.errorMap.data()) v = 1.0f - v;
    r.mapTitle = "1-ssim";
  } else if (name == "flip") {
    FlipResult f = computeFlip(ref, test, mask);
    r.values = {{"mean", f.mean},
                {"weighted_median", f.weightedMedian},
                {"weighted_q1", f.weightedQuartile1},
                {"weighted_q3", f.weightedQuartile3},
                {"max", f.max}};
    r.errorMap = std::move(f.map);
    r.mapTitle = "ldr-flip";
  } else {
    SHADELAB_CHECK(isMetricName(name));
  }
  return r;
}

}  // namespace shadelab::compare
