// RasterOptions::onlyRows: the rows asked for are drawn exactly as a full render draws them
// (bit for bit), although set-up and lighting skip what only the other bands would draw; the
// bands holding no wanted row keep the background.
#include <gtest/gtest.h>

#include <cstring>

#include "raster/rasterizer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// Every way a primitive reaches set-up: a lit sphere with vertex normals (the vertex cache),
// a floor of facet-normal triangles through the near plane (per corner, clipped), one with
// vertex normals (cached and clipped), and a native polygon; fogged and two-sided.
Scene mixedScene() {
  Scene s = emptyScene();
  s.state.twoSide = true;
  s.state.fog.mode = FogMode::Linear;
  s.state.fog.start = 2;
  s.state.fog.end = 12;
  s.state.fog.color = {0.3, 0.35, 0.4};
  Light l;
  l.positionEye = {2, 3, 1, 1};
  s.lights.push_back(l);
  Material m;
  m.front.specular = {0.5, 0.5, 0.5, 1};
  m.front.shininess = 20;
  m.doubleSided = true;
  s.materials.push_back(m);
  s.meshes.push_back(sphereMesh({.center = {-0.4, 0.2, -3.5}, .radius = 1.0, .stacks = 24, .slices = 48}, 0));
  std::vector<glm::dvec3> floor;
  std::vector<std::uint32_t> idx;
  constexpr int kCells = 9;
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i)
      floor.push_back({-6.0 + 12.0 * i / kCells, -1.2, 2.0 - 22.0 * j / kCells});
  for (std::uint32_t j = 0; j < kCells; ++j)
    for (std::uint32_t i = 0; i < kCells; ++i) {
      const std::uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 2, d = a + kCells + 1;
      idx.insert(idx.end(), {a, b, c, a, c, d});
    }
  Mesh f = makeMesh(floor, idx);
  f.material = 0;
  s.meshes.push_back(f);
  // The same floor lower down with vertex normals (cached, and clipped where it crosses).
  for (glm::dvec3& q : floor) q.y = -1.7;
  Mesh g = makeMesh(floor, idx, std::vector<glm::dvec3>(floor.size(), glm::dvec3(0.3, 0.9, 0.3)));
  g.material = 0;
  s.meshes.push_back(g);
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 6; ++i) {
    const double a = 2.0 * M_PI * i / 6.0 + 0.3;
    p.push_back({1.1 + 0.7 * std::cos(a), -0.2 + 0.9 * std::sin(a), -2.8});
  }
  Mesh h = makeMesh(p, {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5});
  for (std::uint32_t i = 0; i < 6; ++i) h.polygonVertices.push_back(i);
  h.polygons.push_back({0, 6, 0});
  h.material = 0;
  s.meshes.push_back(h);
  return s;
}

bool sameRow(const Image& a, const Image& b, int fileRow) {
  return std::memcmp(a.pixel(0, fileRow), b.pixel(0, fileRow), sizeof(float) * std::size_t(a.width()) * 3) ==
         0;
}

TEST(OnlyRows, WantedRowsAreTheFullRendersBitForBit) {
  const Scene s = mixedScene();
  constexpr int kW = 97, kH = 83;  // 11 bands of 8 rows; the last (file rows 0 to 2) partial
  // Few bands (at most a quarter: the vertices only other bands use are not lit either) and
  // more (only set-up skips), each with the partial band.
  const std::vector<std::vector<int>> rowSets = {{1, 60}, {1, 20, 40, 60, kH - 1}};
  for (const std::vector<int>& wanted : rowSets)
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
      for (int spp : {1, 4}) {
        RasterOptions o = options(kW, kH, shading);
        o.spp = spp;
        const Image full = render(s, o).color;
        o.onlyRows.assign(kH, 0);
        for (int row : wanted) o.onlyRows[std::size_t(row)] = 1;
        const Image some = render(s, o).color;
        int drawn = 0, background = 0;
        for (int y = 0; y < kH; ++y) {
          const int band = (kH - 1 - y) / 8;
          bool scanned = false;
          for (int row : wanted) scanned = scanned || (kH - 1 - row) / 8 == band;
          if (scanned) {
            EXPECT_TRUE(sameRow(some, full, y))
                << "row " << y << ", shading " << int(shading) << ", spp " << spp;
            ++drawn;
          } else {
            for (int x = 0; x < kW; ++x)
              for (int c = 0; c < 3; ++c)
                ASSERT_EQ(some.at(x, y, c), float(s.state.background[c])) << x << ", " << y;
            ++background;
          }
        }
        EXPECT_EQ(drawn, 3 + 8 * int(wanted.size() - 1));
        EXPECT_GT(background, 0);
      }
  // The rows compared hold more than the background (the test cannot pass on an empty image).
  const Image full = render(s, options(kW, kH)).color;
  const Image empty = render(emptyScene(), options(kW, kH)).color;
  for (int row : {20, 40, 60}) EXPECT_FALSE(sameRow(full, empty, row)) << row;
}

}  // namespace
}  // namespace shadelab::raster
