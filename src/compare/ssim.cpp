#include "compare/ssim.h"

#include <cmath>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "compare/ciede2000.h"
#include "util/check.h"

namespace shadelab::compare {

namespace {

constexpr int kRadius = 5;  // 11x11 window
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;

// Separable Gaussian blur of several planes at once, window cut at the border and
// renormalised. Each output value depends only on its neighbourhood: deterministic.
void blurPlanes(std::vector<std::vector<double>>& planes, int w, int h) {
  double weight[2 * kRadius + 1];
  for (int i = -kRadius; i <= kRadius; ++i) weight[i + kRadius] = std::exp(-(i * i) / (2 * kSigma * kSigma));
  const std::size_t n = planes.size();
  std::vector<std::vector<double>> tmp(n, std::vector<double>(std::size_t(w) * std::size_t(h)));
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        double wsum = 0;
        std::vector<double> acc(n, 0.0);
        for (int i = -kRadius; i <= kRadius; ++i) {
          const int xx = x + i;
          if (xx < 0 || xx >= w) continue;
          const double wt = weight[i + kRadius];
          wsum += wt;
          for (std::size_t p = 0; p < n; ++p) acc[p] += wt * planes[p][std::size_t(y) * w + xx];
        }
        for (std::size_t p = 0; p < n; ++p) tmp[p][std::size_t(y) * w + x] = acc[p] / wsum;
      }
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        double wsum = 0;
        std::vector<double> acc(n, 0.0);
        for (int i = -kRadius; i <= kRadius; ++i) {
          const int yy = y + i;
          if (yy < 0 || yy >= h) continue;
          const double wt = weight[i + kRadius];
          wsum += wt;
          for (std::size_t p = 0; p < n; ++p) acc[p] += wt * tmp[p][std::size_t(yy) * w + x];
        }
        for (std::size_t p = 0; p < n; ++p) planes[p][std::size_t(y) * w + x] = acc[p] / wsum;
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
    std::vector<std::vector<double>> planes(5, std::vector<double>(np));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const double a = ref.at(x, y, refCh[c]), b = test.at(x, y, testCh[c]);
        planes[0][i] = a;
        planes[1][i] = b;
        planes[2][i] = a * a;
        planes[3][i] = b * b;
        planes[4][i] = a * b;
      }
    blurPlanes(planes, w, h);
    double sum = 0;
    std::int64_t count = 0;
    for (int y = 0; y < h; ++y) {
      double rowSum = 0;
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const double mx = planes[0][i], my = planes[1][i];
        const double vx = planes[2][i] - mx * mx, vy = planes[3][i] - my * my;
        const double cxy = planes[4][i] - mx * my;
        const double s = ((2 * mx * my + kC1) * (2 * cxy + kC2)) /
                         ((mx * mx + my * my + kC1) * (vx + vy + kC2));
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
