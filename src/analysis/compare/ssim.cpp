#include "src/analysis/compare/ssim.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "src/analysis/compare/ciede2000.h"
#include "src/core/util/check.h"

namespace shadelab::compare {

namespace {

constexpr int kRadius = 5;  // 11x11 window
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;

// Separable Gaussian blur of one plane, window cut at the border and renormalised. Each
// output value depends only on its neighbourhood, so the result is the same for any
// scheduling. Planes are float (memory: 4096^2 images), sums are double.
void blurPlane(std::vector<float>& plane, std::vector<float>& tmp, int w, int h) {
  double weight[2 * kRadius + 1];
  for (int i = -kRadius; i <= kRadius; ++i) weight[i + kRadius] = std::exp(-(i * i) / (2 * kSigma * kSigma));
  tmp.resize(plane.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        double wsum = 0, acc = 0;
        for (int i = std::max(-kRadius, -x); i <= std::min(kRadius, w - 1 - x); ++i) {
          wsum += weight[i + kRadius];
          acc += weight[i + kRadius] * double(plane[std::size_t(y) * std::size_t(w) + std::size_t(x + i)]);
        }
        tmp[std::size_t(y) * std::size_t(w) + std::size_t(x)] = float(acc / wsum);
      }
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        double wsum = 0, acc = 0;
        for (int i = std::max(-kRadius, -y); i <= std::min(kRadius, h - 1 - y); ++i) {
          wsum += weight[i + kRadius];
          acc += weight[i + kRadius] * double(tmp[std::size_t(y + i) * std::size_t(w) + std::size_t(x)]);
        }
        plane[std::size_t(y) * std::size_t(w) + std::size_t(x)] = float(acc / wsum);
      }
  });
}

}  // namespace

SsimResult computeSsim(const Image& ref, const Image& test, const PixelMask& mask) {
  SHADELAB_CHECK(ref.width() == test.width() && ref.height() == test.height());
  const int w = ref.width(), h = ref.height();
  const std::size_t np = std::size_t(w) * std::size_t(h);
  const RgbChannels cr = rgbChannels(ref), ct = rgbChannels(test);
  const int refCh[3] = {cr.r, cr.g, cr.b}, testCh[3] = {ct.r, ct.g, ct.b};
  const int nChannels = (cr.r == cr.g && cr.g == cr.b) ? 1 : 3;

  SsimResult result;
  result.map = Image(w, h, {"ssim"}, 0.0f);
  std::vector<double> mapSum(np, 0.0);
  for (int c = 0; c < nChannels; ++c) {
    // planes: x, y, x^2, y^2, xy -> after blurring: mu_x, mu_y, E[x^2], E[y^2], E[xy]
    std::vector<std::vector<float>> planes(5, std::vector<float>(np));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const double a = ref.at(x, y, refCh[c]), b = test.at(x, y, testCh[c]);
        planes[0][i] = float(a);
        planes[1][i] = float(b);
        planes[2][i] = float(a * a);
        planes[3][i] = float(b * b);
        planes[4][i] = float(a * b);
      }
    std::vector<float> tmp;
    for (auto& p : planes) blurPlane(p, tmp, w, h);
    double sum = 0;
    std::int64_t count = 0;
    for (int y = 0; y < h; ++y) {
      double rowSum = 0;
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const double mx = planes[0][i], my = planes[1][i];
        const double vx = double(planes[2][i]) - mx * mx, vy = double(planes[3][i]) - my * my;
        const double cxy = double(planes[4][i]) - mx * my;
        const double s =
            ((2 * mx * my + kC1) * (2 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
        mapSum[i] += s;
        if (mask.included(x, y)) {
          rowSum += s;
          ++count;
        }
      }
      sum += rowSum;
    }
    result.channelMean[c] = count ? sum / double(count) : 1.0;
  }
  for (int c = nChannels; c < 3; ++c) result.channelMean[c] = result.channelMean[0];
  double sum = 0;
  std::int64_t count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      const double s = mapSum[i] / nChannels;
      result.map.at(x, y, 0) = float(s);
      if (mask.included(x, y)) {
        sum += s;
        ++count;
      }
    }
  result.mean = count ? sum / double(count) : 1.0;
  return result;
}

}  // namespace shadelab::compare
