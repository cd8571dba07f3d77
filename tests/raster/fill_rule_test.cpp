// The fill rule and watertightness, on the exact integer span walker the renderer uses
// (raster::coverageCounts): tiled and closed meshes cover every sample exactly once.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "raster/scanline.h"

namespace shadelab::raster {
namespace {

using Polygons = std::vector<std::vector<glm::dvec2>>;

// A W x H grid of jittered vertices over [x0, x1] x [y0, y1], split into two triangles per cell
// with the diagonal alternating, so shared edges come at every slope.
Polygons jitteredGrid(int nx, int ny, double x0, double y0, double x1, double y1, double jitter,
                      unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<glm::dvec2> p((nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool border = i == 0 || j == 0 || i == nx || j == ny;
      const double dx = border ? 0.0 : u(rng), dy = border ? 0.0 : u(rng);
      p[j * (nx + 1) + i] = {x0 + (x1 - x0) * (i + dx) / nx, y0 + (y1 - y0) * (j + dy) / ny};
    }
  Polygons tris;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const glm::dvec2 a = p[j * (nx + 1) + i], b = p[j * (nx + 1) + i + 1];
      const glm::dvec2 c = p[(j + 1) * (nx + 1) + i + 1], d = p[(j + 1) * (nx + 1) + i];
      if ((i + j) % 2 == 0) {
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
      } else {
        tris.push_back({a, b, d});
        tris.push_back({b, c, d});
      }
    }
  return tris;
}

// Every sample whose centre lies strictly inside [x0, x1] x [y0, y1] is hit exactly once; every
// sample strictly outside is never hit.
void expectExactlyOnceInside(const std::vector<int>& counts, int w, int h, int k, double x0, double y0,
                             double x1, double y1) {
  int wrong = 0;
  for (int r = 0; r < h * k; ++r)
    for (int c = 0; c < w * k; ++c) {
      const double x = (c + 0.5) / k, y = (r + 0.5) / k;
      const int n = counts[std::size_t(r) * std::size_t(w * k) + std::size_t(c)];
      const bool inside = x > x0 && x < x1 && y > y0 && y < y1;
      const bool outside = x < x0 || x > x1 || y < y0 || y > y1;
      if ((inside && n != 1) || (outside && n != 0) || n > 1) {
        if (++wrong < 10) ADD_FAILURE() << "sample (" << c << ", " << r << ") hit " << n << " times";
      }
    }
  EXPECT_EQ(wrong, 0);
}

TEST(FillRule, JitteredGridCoversEverySampleOnce) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Polygons tris = jitteredGrid(40, 30, 3.3, 2.7, 93.1, 61.9, 0.25, seed);
    ASSERT_EQ(tris.size(), 2400u);
    const std::vector<int> counts = coverageCounts(tris, 100, 70, 8, 1);
    expectExactlyOnceInside(counts, 100, 70, 1, 3.3, 2.7, 93.1, 61.9);
  }
}

TEST(FillRule, SupersampledAndOtherSubpixelBits) {
  const Polygons tris = jitteredGrid(20, 20, 1.1, 1.3, 38.7, 37.9, 0.25, 7);
  for (int bits : {0, 4, 8, 12})
    for (int spp : {1, 4, 9}) {
      SCOPED_TRACE("bits " + std::to_string(bits) + " spp " + std::to_string(spp));
      const int k = int(std::lround(std::sqrt(double(spp))));
      const std::vector<int> counts = coverageCounts(tris, 40, 40, bits, spp);
      // The outline is snapped too: compare strictly inside / outside the snapped square.
      const double q = std::ldexp(1.0, -bits);
      auto s = [q](double v) { return std::round(v / q) * q; };
      expectExactlyOnceInside(counts, 40, 40, k, s(1.1), s(1.3), s(38.7), s(37.9));
    }
}

// A grid whose vertices sit exactly on pixel centres: every edge passes through sample
// positions, horizontal and vertical edges lie on sample rows and columns, and the diagonal
// edges hit samples exactly; the whole closed square [0.5, 40.5]^2 counts each sample once
// except the boundary, which follows the fill rule (left and bottom in, right and top out: llvmpipe's rule in
// GL's row order).
TEST(FillRule, VerticesOnPixelCentres) {
  Polygons tris;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const glm::dvec2 a{i + 0.5, j + 0.5}, b{i + 1.5, j + 0.5}, c{i + 1.5, j + 1.5}, d{i + 0.5, j + 1.5};
      if ((i * 7 + j * 3) % 2) {
        tris.push_back({a, b, c});
        tris.push_back({c, d, a});
      } else {
        tris.push_back({b, d, a});  // clockwise: drawn all the same (no culling here)
        tris.push_back({b, c, d});
      }
    }
  const std::vector<int> counts = coverageCounts(tris, 44, 44, 8, 1);
  for (int r = 0; r < 44; ++r)
    for (int c = 0; c < 44; ++c) {
      // Left column x = 0.5 (left edge) is in, right column x = 40.5 out; bottom row y = 0.5 in
      // (a bottom edge: llvmpipe's rule in GL's row order), top row y = 40.5 out (a top edge).
      const bool in = c >= 0 && c < 40 && r >= 0 && r < 40;
      EXPECT_EQ(counts[r * 44 + c], in ? 1 : 0) << "pixel " << c << ", " << r;
    }
}

// A fan around a centre: every slope from 0 to 2 pi meets at a vertex inside a pixel and on a
// pixel centre.
TEST(FillRule, FanAtEverySlope) {
  for (glm::dvec2 centre : {glm::dvec2{50.5, 50.5}, glm::dvec2{50.37, 49.81}}) {
    Polygons tris;
    const int n = 997;
    for (int i = 0; i < n; ++i) {
      const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
      tris.push_back({centre, centre + 40.0 * glm::dvec2(std::cos(a0), std::sin(a0)),
                      centre + 40.0 * glm::dvec2(std::cos(a1), std::sin(a1))});
    }
    const std::vector<int> counts = coverageCounts(tris, 101, 101, 8, 1);
    int inside = 0;
    for (int r = 0; r < 101; ++r)
      for (int c = 0; c < 101; ++c) {
        const int n2 = counts[r * 101 + c];
        EXPECT_LE(n2, 1) << c << ", " << r;
        const double d = glm::length(glm::dvec2(c + 0.5, r + 0.5) - centre);
        if (d < 39.0) {
          EXPECT_EQ(n2, 1) << c << ", " << r;
          ++inside;
        }
      }
    EXPECT_GT(inside, 4000);
  }
}

TEST(FillRule, TinyTrianglesAndHugeOnes) {
  // 0.01-pixel triangles tiling a 3 x 3 pixel square around sample centres.
  const Polygons tiny = jitteredGrid(300, 300, 10.0, 10.0, 13.0, 13.0, 0.25, 11);
  expectExactlyOnceInside(coverageCounts(tiny, 24, 24, 8, 1), 24, 24, 1, 10.0, 10.0, 13.0, 13.0);
  // Two triangles a million pixels across, sharing a diagonal through the viewport.
  const Polygons huge = {{{-1e6, -1e6}, {1e6, -0.9e6}, {0.9e6, 1e6}},
                         {{-1e6, -1e6}, {0.9e6, 1e6}, {-1.1e6, 1e6}}};
  const std::vector<int> counts = coverageCounts(huge, 64, 64, 8, 1);
  for (int n : counts) EXPECT_EQ(n, 1);
}

TEST(FillRule, SliverProducesNoDoubleHitsWithItsNeighbours) {
  // A sliver one hundredth of a pixel thick between two large triangles.
  const glm::dvec2 a{1.0, 1.0}, b{60.0, 30.0}, b2{60.0, 30.01};
  const Polygons tris = {{a, b, {60.0, 1.0}},
                         {a, b2, b},
                         {a, {1.0, 60.0}, b2},
                         {b2, {1.0, 60.0}, {60.0, 60.0}},
                         {b, b2, {60.0, 60.0}}};
  const std::vector<int> counts = coverageCounts(tris, 64, 64, 8, 1);
  expectExactlyOnceInside(counts, 64, 64, 1, 1.0, 1.0, 60.0, 60.0);
}

}  // namespace
}  // namespace shadelab::raster
