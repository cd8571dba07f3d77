#include "src/analysis/compare/flip.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "src/analysis/compare/ciede2000.h"
#include "src/core/util/check.h"

namespace shadelab::compare {

namespace {

constexpr double kQc = 0.7, kQf = 0.5, kPc = 0.4, kPt = 0.95, kGw = 0.082;

// Linear sRGB <-> XYZ (D65), IEC 61966-2-1; the white is the XYZ of RGB (1, 1, 1).
constexpr double kRgbToXyz[3][3] = {
    {0.4124564, 0.3575761, 0.1804375}, {0.2126729, 0.7151522, 0.0721750}, {0.0193339, 0.1191920, 0.9503041}};
constexpr double kXyzToRgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                    {-0.9692660, 1.8760108, 0.0415560},
                                    {0.0556434, -0.2040259, 1.0572252}};
constexpr double kWhite[3] = {0.4124564 + 0.3575761 + 0.1804375, 0.2126729 + 0.7151522 + 0.0721750,
                              0.0193339 + 0.1191920 + 0.9503041};

struct V3 {
  double x, y, z;
};
V3 mul(const double m[3][3], V3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

// YCxCz: the linear (no cube root) relative of CIELAB used for the CSF filtering.
V3 ycxczFromXyz(V3 c) {
  const double x = c.x / kWhite[0], y = c.y / kWhite[1], z = c.z / kWhite[2];
  return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}
V3 xyzFromYcxcz(V3 c) {
  const double y = (c.x + 16.0) / 116.0;
  return {(y + c.y / 500.0) * kWhite[0], y * kWhite[1], (y - c.z / 200.0) * kWhite[2]};
}
V3 labFromXyz(V3 c) {
  auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(c.x / kWhite[0]), fy = f(c.y / kWhite[1]), fz = f(c.z / kWhite[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}
V3 huntLabFromLinearRgb(V3 rgb) {
  const V3 lab = labFromXyz(mul(kRgbToXyz, rgb));
  return {lab.x, 0.01 * lab.x * lab.y, 0.01 * lab.x * lab.z};
}
double hyab(V3 a, V3 b) {
  return std::fabs(a.x - b.x) + std::hypot(a.y - b.y, a.z - b.z);
}

double decodeSrgb(float v) {
  double c = std::isnan(v) ? 0.0 : std::clamp(double(v), 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A 1D convolution along x or y with clamp-to-edge addressing, several kernels over one plane.
struct Plane {
  int w, h;
  std::vector<float> v;
  Plane(int w_, int h_) : w(w_), h(h_), v(std::size_t(w_) * std::size_t(h_)) {}
  float at(int x, int y) const {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return v[std::size_t(y) * std::size_t(w) + std::size_t(x)];
  }
  float& operator()(int x, int y) { return v[std::size_t(y) * std::size_t(w) + std::size_t(x)]; }
};

Plane convolve(const Plane& in, const std::vector<double>& kernel, bool alongX) {
  Plane out(in.w, in.h);
  const int r = int(kernel.size() / 2);
  tbb::parallel_for(tbb::blocked_range<int>(0, in.h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < in.w; ++x) {
        double s = 0;
        for (int i = -r; i <= r; ++i)
          s += kernel[std::size_t(i + r)] * (alongX ? in.at(x + i, y) : in.at(x, y + i));
        out(x, y) = float(s);
      }
  });
  return out;
}

// The CSF kernels of step 2, sampled every 1/ppd degree. The Gaussian in the paper's form
// a sqrt(pi/b) exp(-pi^2 x^2 / b); for the blue-yellow sum of two Gaussians each 1D factor
// carries the square root of its amplitude so the separable product has the 2D amplitude.
struct CsfKernels {
  std::vector<double> y, cx, cz1, cz2;
};
CsfKernels csfKernels(double ppd) {
  constexpr double pi = std::numbers::pi, pi2 = pi * pi;
  const double maxB = 0.04;
  const int r = int(std::ceil(3.0 * std::sqrt(maxB / (2.0 * pi2)) * ppd));
  CsfKernels k;
  auto gauss = [&](double x2, double a, double b) { return a * std::sqrt(pi / b) * std::exp(-pi2 * x2 / b); };
  double sy = 0, scx = 0, s1 = 0, s2 = 0;
  for (int i = -r; i <= r; ++i) {
    const double x = double(i) / ppd, x2 = x * x;
    k.y.push_back(gauss(x2, 1.0, 0.0047));
    k.cx.push_back(gauss(x2, 1.0, 0.0053));
    k.cz1.push_back(std::sqrt(34.1 * std::sqrt(pi / 0.04)) * std::exp(-pi2 * x2 / 0.04));
    k.cz2.push_back(std::sqrt(13.5 * std::sqrt(pi / 0.025)) * std::exp(-pi2 * x2 / 0.025));
    sy += k.y.back();
    scx += k.cx.back();
    s1 += k.cz1.back();
    s2 += k.cz2.back();
  }
  // Y and Cx sum to 1 in 2D; the two blue-yellow products sum to 1 together.
  const double sz = std::sqrt(s1 * s1 + s2 * s2);
  for (std::size_t i = 0; i < k.y.size(); ++i) {
    k.y[i] /= sy;
    k.cx[i] /= scx;
    k.cz1[i] /= sz;
    k.cz2[i] /= sz;
  }
  return k;
}

struct FeatureKernels {
  std::vector<double> g, dg, ddg;
};
FeatureKernels featureKernels(double ppd) {
  const double sigma = 0.5 * kGw * ppd;
  const int r = int(std::ceil(3.0 * sigma));
  FeatureKernels k;
  double sg = 0, dPos = 0, dNeg = 0, ddPos = 0, ddNeg = 0;
  for (int i = -r; i <= r; ++i) {
    const double x = i, g = std::exp(-(x * x) / (2.0 * sigma * sigma));
    const double dg = -x * g, ddg = (x * x / (sigma * sigma) - 1.0) * g;
    k.g.push_back(g);
    k.dg.push_back(dg);
    k.ddg.push_back(ddg);
    sg += g;
    (dg > 0 ? dPos : dNeg) += std::fabs(dg);
    (ddg > 0 ? ddPos : ddNeg) += std::fabs(ddg);
  }
  // Gaussian sums to 1; each derivative's positive lobes sum to 1 and negative lobes to -1.
  for (std::size_t i = 0; i < k.g.size(); ++i) {
    k.g[i] /= sg;
    k.dg[i] /= k.dg[i] > 0 ? dPos : dNeg;
    k.ddg[i] /= k.ddg[i] > 0 ? ddPos : ddNeg;
  }
  return k;
}

struct Opponent {
  Plane y, cx, cz;
  Opponent(int w, int h) : y(w, h), cx(w, h), cz(w, h) {}
};
Opponent toOpponent(const Image& img) {
  Opponent o(img.width(), img.height());
  const RgbChannels ch = rgbChannels(img);
  tbb::parallel_for(tbb::blocked_range<int>(0, img.height()), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const float* p = img.pixel(x, y);
        const V3 c =
            ycxczFromXyz(mul(kRgbToXyz, {decodeSrgb(p[ch.r]), decodeSrgb(p[ch.g]), decodeSrgb(p[ch.b])}));
        o.y(x, y) = float(c.x);
        o.cx(x, y) = float(c.y);
        o.cz(x, y) = float(c.z);
      }
  });
  return o;
}

// Step 2: CSF-filtered opponent colour, back in Hunt-adjusted CIELAB (step 3's input).
struct Filtered {
  Plane y, cx, cz;
};
Filtered csfFilter(const Opponent& o, const CsfKernels& k) {
  Plane y = convolve(convolve(o.y, k.y, true), k.y, false);
  Plane cx = convolve(convolve(o.cx, k.cx, true), k.cx, false);
  Plane cz = convolve(convolve(o.cz, k.cz1, true), k.cz1, false);
  const Plane cz2 = convolve(convolve(o.cz, k.cz2, true), k.cz2, false);
  for (std::size_t i = 0; i < cz.v.size(); ++i) cz.v[i] += cz2.v[i];
  return {std::move(y), std::move(cx), std::move(cz)};
}

// Step 4: edge and point strengths of the normalised achromatic channel.
struct Features {
  Plane edge, point;
};
Features features(const Plane& ycxczY, const FeatureKernels& k) {
  Plane yn(ycxczY.w, ycxczY.h);
  for (std::size_t i = 0; i < yn.v.size(); ++i) yn.v[i] = float((double(ycxczY.v[i]) + 16.0) / 116.0);
  const Plane dx = convolve(convolve(yn, k.dg, true), k.g, false);
  const Plane ddx = convolve(convolve(yn, k.ddg, true), k.g, false);
  const Plane gx = convolve(yn, k.g, true);
  const Plane dy = convolve(gx, k.dg, false);
  const Plane ddy = convolve(gx, k.ddg, false);
  Features f{Plane(yn.w, yn.h), Plane(yn.w, yn.h)};
  for (std::size_t i = 0; i < yn.v.size(); ++i) {
    f.edge.v[i] = float(std::hypot(double(dx.v[i]), double(dy.v[i])));
    f.point.v[i] = float(std::hypot(double(ddx.v[i]), double(ddy.v[i])));
  }
  return f;
}

}  // namespace

double weightedPercentile(std::vector<float> values, double share) {
  std::sort(values.begin(), values.end());
  double total = 0;
  for (float v : values) total += double(v);
  if (!(total > 0)) return 0.0;
  double running = 0;
  for (float v : values) {
    running += double(v);
    if (running >= share * total) return double(v);
  }
  return double(values.back());
}

FlipResult computeFlip(const Image& ref, const Image& test, const PixelMask& mask, double ppd) {
  SHADELAB_CHECK(ref.width() == test.width() && ref.height() == test.height());
  SHADELAB_CHECK(ppd > 0);
  const int w = ref.width(), h = ref.height();
  const CsfKernels csf = csfKernels(ppd);
  const FeatureKernels fk = featureKernels(ppd);
  const Opponent oRef = toOpponent(ref), oTest = toOpponent(test);
  const Filtered fRef = csfFilter(oRef, csf), fTest = csfFilter(oTest, csf);
  const Features featRef = features(oRef.y, fk), featTest = features(oTest.y, fk);

  const V3 greenHunt = huntLabFromLinearRgb({0, 1, 0}), blueHunt = huntLabFromLinearRgb({0, 0, 1});
  const double cmax = std::pow(hyab(greenHunt, blueHunt), kQc);
  const double pccmax = kPc * cmax;

  FlipResult result;
  result.map = Image(w, h, {"flip"}, 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        auto hunt = [&](const Filtered& f) {
          V3 rgb = mul(kXyzToRgb, xyzFromYcxcz({f.y.v[i], f.cx.v[i], f.cz.v[i]}));
          rgb = {std::clamp(rgb.x, 0.0, 1.0), std::clamp(rgb.y, 0.0, 1.0), std::clamp(rgb.z, 0.0, 1.0)};
          return huntLabFromLinearRgb(rgb);
        };
        double colour = std::pow(hyab(hunt(fRef), hunt(fTest)), kQc);
        colour =
            colour < pccmax ? colour * kPt / pccmax : kPt + (colour - pccmax) / (cmax - pccmax) * (1.0 - kPt);
        const double dEdge = std::fabs(double(featRef.edge.v[i]) - double(featTest.edge.v[i]));
        const double dPoint = std::fabs(double(featRef.point.v[i]) - double(featTest.point.v[i]));
        const double feature = std::pow(std::max(dEdge, dPoint) / std::numbers::sqrt2, kQf);
        result.map.at(x, y, 0) = float(std::pow(colour, 1.0 - feature));
      }
  });

  std::vector<float> included;
  included.reserve(std::size_t(w) * std::size_t(h));
  double sum = 0, mx = 0;
  for (int y = 0; y < h; ++y) {
    double rowSum = 0;
    for (int x = 0; x < w; ++x)
      if (mask.included(x, y)) {
        const float v = result.map.at(x, y, 0);
        included.push_back(v);
        rowSum += v;
        mx = std::max(mx, double(v));
      }
    sum += rowSum;
  }
  if (!included.empty()) {
    result.mean = sum / double(included.size());
    result.max = mx;
    result.weightedQuartile1 = weightedPercentile(included, 0.25);
    result.weightedMedian = weightedPercentile(included, 0.5);
    result.weightedQuartile3 = weightedPercentile(std::move(included), 0.75);
  }
  return result;
}

}  // namespace shadelab::compare
