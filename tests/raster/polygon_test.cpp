// Native polygons: the scanline scheme's result depends on the polygon's orientation on
// screen; a triangle's does not; triangulated polygons draw their fan.
#include <cmath>

#include <gtest/gtest.h>

#include "raster/rasterizer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// A square of half-diagonal 0.8 around the origin at z = -1, rotated by `degrees` on screen,
// vertex values (red) `values` in CCW order, as one native polygon (plus its fan triangles).
Scene rotatedPolygon(const std::vector<double>& values, double degrees) {
  Scene s = emptyScene();
  useOrthographic(s, 1.0, 1.0);
  s.state.lighting = false;
  const int n = int(values.size());
  std::vector<glm::dvec3> p;
  std::vector<glm::dvec4> c;
  for (int i = 0; i < n; ++i) {
    const double a = (degrees + 45.0 + 360.0 * i / n) * M_PI / 180.0;
    p.push_back({0.8 * std::cos(a), 0.8 * std::sin(a), -1.0});
    c.push_back({values[std::size_t(i)], 0.0, 0.0, 1.0});
  }
  std::vector<std::uint32_t> fan;
  for (int i = 1; i + 1 < n; ++i) fan.insert(fan.end(), {0, std::uint32_t(i), std::uint32_t(i + 1)});
  Mesh m = makeMesh(p, fan, {}, c);
  for (int i = 0; i < n; ++i) m.polygonVertices.push_back(std::uint32_t(i));
  m.polygons.push_back({0, std::uint32_t(n), 0});
  s.meshes.push_back(m);
  return s;
}

double centreValue(const Scene& s, PolygonMode mode, Evaluation ev) {
  RasterOptions o = options(65, 65);  // the centre pixel's sample is the origin
  o.polygons = mode;
  o.evaluation = ev;
  return pixel(render(s, o), 32, 32).x;
}

TEST(NativePolygon, QuadCentreDependsOnScreenOrientation) {
  for (Evaluation ev : {Evaluation::Direct, Evaluation::Incremental}) {
    const std::vector<double> v = {1, 0, 1, 0};
    // Axis-aligned (corners at 45 deg): every row meets one 1-0 edge on each side: 0.5.
    const double upright = centreValue(rotatedPolygon(v, 0.0), PolygonMode::Native, ev);
    // A diamond (corners on the axes): the centre row runs between two corners, both 0 (or 1).
    const double diamond = centreValue(rotatedPolygon(v, 45.0), PolygonMode::Native, ev);
    const double diamond2 = centreValue(rotatedPolygon(v, -45.0), PolygonMode::Native, ev);
    EXPECT_NEAR(upright, 0.5, 1e-3);
    EXPECT_NEAR(std::min(diamond, diamond2), 0.0, 1e-3);
    EXPECT_NEAR(std::max(diamond, diamond2), 1.0, 1e-3);
  }
}

TEST(NativePolygon, TriangleDoesNotDependOnOrientation) {
  const std::vector<double> v = {1, 0, 0.25};
  double lo = 1e9, hi = -1e9;
  for (double deg = 0; deg < 360; deg += 17) {
    const Scene s = rotatedPolygon(v, deg);
    const double c = centreValue(s, PolygonMode::Native, Evaluation::Direct);
    // The native scheme reproduces the triangle's plane (same snapped vertices).
    EXPECT_NEAR(c, centreValue(s, PolygonMode::Triangulate, Evaluation::Direct), 1e-6) << deg;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  // The centroid value is the mean, 5/12, whatever the rotation, to the vertex snapping
  // (2^-9 pixel on a 50-pixel triangle).
  EXPECT_NEAR(lo, 5.0 / 12.0, 2e-4);
  EXPECT_NEAR(hi, 5.0 / 12.0, 2e-4);
}

TEST(NativePolygon, TriangulateDrawsTheFan) {
  const std::vector<double> v = {1, 0, 1, 0};
  // The fan's diagonal runs through the centre from vertex 0 (1) to vertex 2 (1): 1 there, in
  // any orientation.
  for (double deg : {0.0, 45.0, 10.0})
    EXPECT_NEAR(centreValue(rotatedPolygon(v, deg), PolygonMode::Triangulate, Evaluation::Direct), 1.0, 1e-3);
}

TEST(NativePolygon, HexagonCoversWhatItsFanCovers) {
  const Scene s = rotatedPolygon({1, 0, 1, 0, 0.5, 0.2}, 13.0);
  RasterOptions o = options(64, 64);
  std::vector<int> nativeHits, fanHits;
  o.sampleHitCounts = &nativeHits;
  render(s, o);
  o.polygons = PolygonMode::Triangulate;
  o.sampleHitCounts = &fanHits;
  render(s, o);
  EXPECT_EQ(nativeHits, fanHits);
  int covered = 0;
  for (int n : nativeHits) {
    EXPECT_LE(n, 1);
    covered += n;
  }
  EXPECT_GT(covered, 1000);
}

}  // namespace
}  // namespace shadelab::raster
