// Catmull-Clark cages through Embree's subdivision geometry: the limit surface is traced, its
// normal comes from rtcInterpolate's derivatives.
#include <gtest/gtest.h>

#include "tests/support/scene_builders.h"
#include "tests/tracer/test_scenes.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// A cube cage of half-size 1 around `c`, faces counter-clockwise seen from outside.
Mesh cubeCage(const glm::dvec3& c) {
  Mesh m;
  m.name = "cage";
  m.material = 0;
  for (int i = 0; i < 8; ++i)
    m.positionsEye.push_back(c + glm::dvec3((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1));
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    Polygon p;
    p.first = std::uint32_t(m.polygonVertices.size());
    p.count = 4;
    p.firstTriangle = std::uint32_t(m.triangles.size());
    m.polygons.push_back(p);
    for (std::uint32_t v : f) m.polygonVertices.push_back(v);
    m.triangles.push_back({{f[0], f[1], f[2]}, 2});
    m.triangles.push_back({{f[0], f[2], f[3]}, 2});
  }
  computeFacetNormals(m);
  Surface s;
  s.type = Surface::Type::Subdivision;
  m.surface = s;
  return m;
}

TEST(Subdivision, CubeCageLimitSurface) {
  Scene s;
  s.camera.projection = Camera::Projection::Orthographic;
  s.camera.xmag = s.camera.ymag = 1.5;
  s.materials.push_back(makeMaterial({0.1, 0.1, 0.1}, {0.8, 0.8, 0.8}, {0, 0, 0}, 0));
  s.meshes.push_back(cubeCage({0, 0, -5}));
  Light l;
  l.positionEye = glm::dvec4(0, 0, 1, 0);
  s.lights.push_back(l);
  TraceOptions o;
  o.viewport = {31, 31};
  o.progress = false;
  o.aovs.normal = o.aovs.coverage = o.aovs.depth = true;
  const RenderOutput exact = render(s, o);
  EXPECT_NE(exact.summary.find("subdivision level 16"), std::string::npos) << exact.summary;
  o.geometry = Geometry::Mesh;
  const RenderOutput mesh = render(s, o);
  const int cov = exact.aovs.channelIndex("coverage"), nz = exact.aovs.channelIndex("N.Z");
  int exactCovered = 0, meshCovered = 0;
  for (int y = 0; y < 31; ++y)
    for (int x = 0; x < 31; ++x) {
      if (exact.aovs.at(x, y, cov) > 0) {
        ++exactCovered;
        const float* a = exact.aovs.pixel(x, y);
        const int n0 = exact.aovs.channelIndex("N.X");
        const double len =
            std::sqrt(double(a[n0]) * a[n0] + double(a[n0 + 1]) * a[n0 + 1] + double(a[n0 + 2]) * a[n0 + 2]);
        EXPECT_NEAR(len, 1.0, 1e-6);
        EXPECT_GT(a[nz], 0.0f);  // seen from the front
      }
      if (mesh.aovs.at(x, y, cov) > 0) ++meshCovered;
    }
  // The limit surface lies strictly inside the cage: it covers less than the cube's square.
  EXPECT_GT(exactCovered, 100);
  EXPECT_LT(exactCovered, meshCovered);
  // By symmetry the face centre's limit normal is the face normal, and its limit point lies
  // between the cage face (z = -4) and the centre.
  EXPECT_NEAR(exact.aovs.at(15, 15, nz), 1.0, 1e-5);
  const double depth = exact.aovs.at(15, 15, exact.aovs.channelIndex("Z"));
  EXPECT_GT(depth, 4.0);
  EXPECT_LT(depth, 5.0);
  // The tessellation rate refines the same limit surface: levels 8 and 32 agree closely.
  o.geometry = Geometry::Auto;
  o.subdivisionLevel = 8;
  const RenderOutput coarse = render(s, o);
  o.subdivisionLevel = 32;
  const RenderOutput fine = render(s, o);
  double sum = 0.0;
  for (std::size_t i = 0; i < coarse.color.data().size(); ++i)
    sum += std::abs(double(coarse.color.data()[i]) - fine.color.data()[i]);
  EXPECT_LT(sum / coarse.color.data().size(), 1e-2);
}

}  // namespace
}  // namespace shadelab::tracer
