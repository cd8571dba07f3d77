#include "src/analysis/compare/ciede2000.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "src/core/util/check.h"

namespace shadelab::compare {

namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kRadians = std::numbers::pi / 180.0;
constexpr double k25Pow7 = 6103515625.0;  // 25^7

double pow7(double x) {
  const double x2 = x * x;
  return x2 * x2 * x2 * x;
}

// Hue angle in degrees in [0, 360); 0 for a neutral colour (the paper's convention).
double hueDegrees(double b, double aPrime) {
  if (b == 0.0 && aPrime == 0.0) return 0.0;
  double h = std::atan2(b, aPrime) * kDegrees;
  if (h < 0.0) h += 360.0;
  return h;
}
}  // namespace

double deltaE2000(const Lab& c1, const Lab& c2) {
  // Step 1: a' rescaled by G so that near-neutral colours get their hue right.
  const double chroma1 = std::hypot(c1.a, c1.b), chroma2 = std::hypot(c2.a, c2.b);
  const double chromaMean7 = pow7(0.5 * (chroma1 + chroma2));
  const double G = 0.5 * (1.0 - std::sqrt(chromaMean7 / (chromaMean7 + k25Pow7)));
  const double a1 = (1.0 + G) * c1.a, a2 = (1.0 + G) * c2.a;
  const double C1 = std::hypot(a1, c1.b), C2 = std::hypot(a2, c2.b);
  const double h1 = hueDegrees(c1.b, a1), h2 = hueDegrees(c2.b, a2);

  // Step 2: differences. The hue difference takes the short way round the circle.
  const double dL = c2.L - c1.L;
  const double dC = C2 - C1;
  const double chromaProduct = C1 * C2;
  double dh = 0.0;
  if (chromaProduct != 0.0) {
    dh = h2 - h1;
    if (dh > 180.0)
      dh -= 360.0;
    else if (dh < -180.0)
      dh += 360.0;
  }
  const double dH = 2.0 * std::sqrt(chromaProduct) * std::sin(0.5 * dh * kRadians);

  // Step 3: weighting functions at the mean colour.
  const double Lmean = 0.5 * (c1.L + c2.L);
  const double Cmean = 0.5 * (C1 + C2);
  double hMean = h1 + h2;
  if (chromaProduct != 0.0) {
    if (std::fabs(h1 - h2) <= 180.0)
      hMean = 0.5 * (h1 + h2);
    else if (h1 + h2 < 360.0)
      hMean = 0.5 * (h1 + h2 + 360.0);
    else
      hMean = 0.5 * (h1 + h2 - 360.0);
  }
  const double T = 1.0 - 0.17 * std::cos((hMean - 30.0) * kRadians) +
                   0.24 * std::cos(2.0 * hMean * kRadians) + 0.32 * std::cos((3.0 * hMean + 6.0) * kRadians) -
                   0.20 * std::cos((4.0 * hMean - 63.0) * kRadians);
  const double dTheta = 30.0 * std::exp(-std::pow((hMean - 275.0) / 25.0, 2.0));
  const double Cmean7 = pow7(Cmean);
  const double RC = 2.0 * std::sqrt(Cmean7 / (Cmean7 + k25Pow7));
  const double Lm50sq = (Lmean - 50.0) * (Lmean - 50.0);
  const double SL = 1.0 + 0.015 * Lm50sq / std::sqrt(20.0 + Lm50sq);
  const double SC = 1.0 + 0.045 * Cmean;
  const double SH = 1.0 + 0.015 * Cmean * T;
  const double RT = -std::sin(2.0 * dTheta * kRadians) * RC;

  const double tL = dL / SL, tC = dC / SC, tH = dH / SH;
  return std::sqrt(std::max(0.0, tL * tL + tC * tC + tH * tH + RT * tC * tH));
}

Lab labFromDisplayRgb(double r, double g, double b) {
  auto decode = [](double v) {
    v = std::clamp(std::isnan(v) ? 0.0 : v, 0.0, 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double R = decode(r), Gl = decode(g), B = decode(b);
  // linear sRGB (D65) -> XYZ, IEC 61966-2-1
  const double X = 0.4124564 * R + 0.3575761 * Gl + 0.1804375 * B;
  const double Y = 0.2126729 * R + 0.7151522 * Gl + 0.0721750 * B;
  const double Z = 0.0193339 * R + 0.1191920 * Gl + 0.9503041 * B;
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(X / 0.95047), fy = f(Y / 1.0), fz = f(Z / 1.08883);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

RgbChannels rgbChannels(const Image& image) {
  const int r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
  if (r >= 0 && g >= 0 && b >= 0) return {r, g, b};
  if (image.channels() >= 3) return {0, 1, 2};
  return {0, 0, 0};
}

Image deltaE2000Map(const Image& ref, const Image& test) {
  SHADELAB_CHECK(ref.width() == test.width() && ref.height() == test.height());
  Image out(ref.width(), ref.height(), {"deltaE"});
  const RgbChannels cr = rgbChannels(ref), ct = rgbChannels(test);
  tbb::parallel_for(tbb::blocked_range<int>(0, ref.height()), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < ref.width(); ++x) {
        const float* p = ref.pixel(x, y);
        const float* q = test.pixel(x, y);
        const Lab a = labFromDisplayRgb(p[cr.r], p[cr.g], p[cr.b]);
        const Lab b = labFromDisplayRgb(q[ct.r], q[ct.g], q[ct.b]);
        out.at(x, y, 0) = float(deltaE2000(a, b));
      }
  });
  return out;
}

}  // namespace shadelab::compare
