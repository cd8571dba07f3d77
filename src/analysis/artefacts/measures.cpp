#include "src/analysis/artefacts/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/core/util/check.h"

namespace shadelab::artefacts {

double perspectiveErrorBound(double r) {
  if (r < 1.0) r = 1.0 / r;
  const double s = std::sqrt(r);
  return (s - 1.0) / (s + 1.0);
}

double polygonalSilhouetteBound(double radius, int segments) {
  return radius * (1.0 - std::cos(M_PI / double(segments)));
}

namespace {

bool inside(const Image& img, int c, int x, int y) {
  return img.at(x, y, c) > 0.5f;
}

// Boundary pixels: inside pixels with at least one 4-neighbour outside (or at the border).
std::vector<char> boundary(const Image& img, int c) {
  const int w = img.width(), h = img.height();
  std::vector<char> b(std::size_t(w) * std::size_t(h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!inside(img, c, x, y)) continue;
      const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1 || !inside(img, c, x - 1, y) ||
                        !inside(img, c, x + 1, y) || !inside(img, c, x, y - 1) || !inside(img, c, x, y + 1);
      b[std::size_t(y) * std::size_t(w) + std::size_t(x)] = edge;
    }
  return b;
}

// Exact squared Euclidean distance transform of a 1-D sampled function (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas). Unreached samples carry a large finite value,
// so the envelope needs no special case for them.
void distance1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = int(f.size());
  std::vector<int> v(static_cast<std::size_t>(n));
  std::vector<double> z(std::size_t(n) + 1);
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      const int p = v[std::size_t(k)];
      s = ((f[std::size_t(q)] + double(q) * q) - (f[std::size_t(p)] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[std::size_t(k)]) {  // z[0] = -inf ends this at k = 0
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[std::size_t(k)] = q;
    z[std::size_t(k)] = s;
    z[std::size_t(k) + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[std::size_t(k) + 1] < q) ++k;
    const int p = v[std::size_t(k)];
    d[std::size_t(q)] = double(q - p) * (q - p) + f[std::size_t(p)];
  }
}

// Squared distance from every pixel to the nearest set pixel of `seed`.
std::vector<double> squaredDistanceTo(const std::vector<char>& seed, int w, int h) {
  // Larger than any squared distance inside the image.
  const double unreached = 4.0 * (double(w) * w + double(h) * h) + 1.0;
  std::vector<double> grid(seed.size());
  for (std::size_t i = 0; i < seed.size(); ++i) grid[i] = seed[i] ? 0.0 : unreached;
  std::vector<double> f, d;
  f.resize(std::size_t(h));
  d.resize(std::size_t(h));
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[std::size_t(y)] = grid[std::size_t(y) * w + x];
    distance1d(f, d);
    for (int y = 0; y < h; ++y) grid[std::size_t(y) * w + x] = d[std::size_t(y)];
  }
  f.resize(std::size_t(w));
  d.resize(std::size_t(w));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f[std::size_t(x)] = grid[std::size_t(y) * w + x];
    distance1d(f, d);
    for (int x = 0; x < w; ++x) grid[std::size_t(y) * w + x] = d[std::size_t(x)];
  }
  return grid;
}

}  // namespace

double hausdorffDistance(const Image& a, int ca, const Image& b, int cb) {
  SHADELAB_CHECK_EQ(a.width(), b.width());
  SHADELAB_CHECK_EQ(a.height(), b.height());
  const int w = a.width(), h = a.height();
  const std::vector<char> ba = boundary(a, ca), bb = boundary(b, cb);
  const bool emptyA = std::none_of(ba.begin(), ba.end(), [](char v) { return v != 0; });
  const bool emptyB = std::none_of(bb.begin(), bb.end(), [](char v) { return v != 0; });
  if (emptyA && emptyB) return 0.0;
  if (emptyA || emptyB) return std::numeric_limits<double>::infinity();
  const std::vector<double> toA = squaredDistanceTo(ba, w, h), toB = squaredDistanceTo(bb, w, h);
  double worst = 0.0;
  for (std::size_t i = 0; i < ba.size(); ++i) {
    if (ba[i]) worst = std::max(worst, toB[i]);
    if (bb[i]) worst = std::max(worst, toA[i]);
  }
  return std::sqrt(worst);
}

CoverageDefects coverageDefects(const Image& count, int cc, const Image& expected, int ce) {
  SHADELAB_CHECK_EQ(count.width(), expected.width());
  SHADELAB_CHECK_EQ(count.height(), expected.height());
  CoverageDefects d;
  for (int y = 0; y < count.height(); ++y)
    for (int x = 0; x < count.width(); ++x) {
      const float n = count.at(x, y, cc);
      if (n > 1.5f) ++d.doubleHits;
      if (!inside(expected, ce, x, y)) continue;
      if (n < 0.5f)
        ++d.cracks;
      else
        ++d.covered;
    }
  return d;
}

std::vector<double> rowProfile(const Image& image, int row, int channel, int x0, int x1) {
  std::vector<double> p;
  for (int x = std::max(0, x0); x <= std::min(x1, image.width() - 1); ++x)
    p.push_back(image.at(x, row, channel));
  return p;
}

std::vector<double> columnProfile(const Image& image, int column, int channel, int y0, int y1) {
  std::vector<double> p;
  for (int y = std::max(0, y0); y <= std::min(y1, image.height() - 1); ++y)
    p.push_back(image.at(column, y, channel));
  return p;
}

double slopeJump(const std::vector<double>& p, std::size_t i) {
  SHADELAB_CHECK(i >= 1 && i + 1 < p.size());
  return (p[i + 1] - p[i]) - (p[i] - p[i - 1]);
}

std::vector<double> differenceOfGaussians(const std::vector<double>& profile, double sigma) {
  auto blur = [&](double s) {
    const int radius = std::max(1, int(std::ceil(3.0 * s)));
    std::vector<double> kernel(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k)
      sum += kernel[std::size_t(k + radius)] = std::exp(-0.5 * k * k / (s * s));
    const int n = int(profile.size());
    std::vector<double> out(profile.size(), 0.0);
    for (int i = 0; i < n; ++i) {
      double acc = 0.0;
      for (int k = -radius; k <= radius; ++k)
        acc += kernel[std::size_t(k + radius)] * profile[std::size_t(std::clamp(i + k, 0, n - 1))];
      out[std::size_t(i)] = acc / sum;
    }
    return out;
  };
  const std::vector<double> narrow = blur(sigma), wide = blur(1.6 * sigma);
  std::vector<double> dog(profile.size());
  for (std::size_t i = 0; i < dog.size(); ++i) dog[i] = narrow[i] - wide[i];
  return dog;
}

std::vector<double> spreadAcross(const std::vector<std::vector<double>>& values) {
  if (values.empty()) return {};
  std::vector<double> lo = values[0], hi = values[0];
  for (const auto& v : values) {
    SHADELAB_CHECK_EQ(v.size(), lo.size());
    for (std::size_t p = 0; p < v.size(); ++p) {
      lo[p] = std::min(lo[p], v[p]);
      hi[p] = std::max(hi[p], v[p]);
    }
  }
  for (std::size_t p = 0; p < lo.size(); ++p) hi[p] -= lo[p];
  return hi;
}

}  // namespace shadelab::artefacts
