// Shading rules: provoking vertices (lists, strips, fans as the loader expands them), facing
// and culling, two-sided colours, fog, Phong with a zero interpolated normal, AOVs and spp.
#include <cmath>

#include <gtest/gtest.h>

#include "raster/rasterizer.h"
#include "src/core/shading/shading_context.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// Window position of an eye-space point.
glm::dvec2 windowOf(const Scene& s, const RasterOptions& o, const glm::dvec3& pEye) {
  return glm::dvec2(windowFromEye(s.camera, o.viewport, pEye));
}

glm::dvec3 at(const RenderOutput& out, const glm::dvec2& w) {
  return pixel(out, int(w.x), int(w.y));
}

// Flat shading takes Triangle::provoking's colour, for every provoking index and for lists,
// strips and fans expanded the way the loader expands them; clipping away the provoking vertex
// does not change it.
TEST(Provoking, ListsStripsFans) {
  const std::vector<glm::dvec3> p = {{-2, -1, -5}, {-1, 1, -5}, {0, -1, -5},
                                     {1, 1, -5},   {2, -1, -5}, {3, 1, -5}};
  std::vector<glm::dvec4> colors;
  for (int i = 0; i < 6; ++i) colors.push_back({i / 5.0, 1.0 - i / 5.0, (i % 2) * 0.5 + 0.25, 1.0});
  struct Case {
    std::string name;
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> positions;  // empty: p
  };
  std::vector<Case> cases;
  // Strip, GL's last-vertex convention: triangle i is (i, i+1, i+2), odd ones reordered to keep
  // CCW, provoking vertex i+2 wherever it lands.
  Case strip{"strip", {}, {}};
  for (std::uint32_t i = 0; i + 2 < 6; ++i) {
    if (i % 2 == 0)
      strip.triangles.push_back({{i, i + 1, i + 2}, 2});
    else
      strip.triangles.push_back({{i + 1, i, i + 2}, 2});
  }
  cases.push_back(strip);
  // The same strip under the first-vertex convention: provoking vertex i.
  Case stripFirst{"strip first", {}, {}};
  for (std::uint32_t i = 0; i + 2 < 6; ++i) {
    if (i % 2 == 0)
      stripFirst.triangles.push_back({{i, i + 1, i + 2}, 0});
    else
      stripFirst.triangles.push_back({{i + 1, i, i + 2}, 1});
  }
  cases.push_back(stripFirst);
  // Lists with each provoking index.
  for (std::uint32_t k = 0; k < 3; ++k)
    cases.push_back({"list " + std::to_string(k), {{{0, 2, 1}, k}, {{2, 4, 3}, k}}, {}});
  // Fans around vertex 0 over a half disc: triangle i is (0, i+1, i+2); provoking vertex i+2
  // (last) or i+1 (first: GL's first-vertex convention for fans is not the hub).
  std::vector<glm::dvec3> disc = {{0, -1, -5}};
  for (int i = 0; i < 5; ++i)
    disc.push_back(glm::dvec3(0, -1, -5) +
                   2.0 * glm::dvec3(std::cos(M_PI * i / 4), std::sin(M_PI * i / 4), 0));
  Case fanLast{"fan last", {}, disc}, fanFirst{"fan first", {}, disc};
  for (std::uint32_t i = 0; i + 2 < 6; ++i) {
    fanLast.triangles.push_back({{0, i + 1, i + 2}, 2});
    fanFirst.triangles.push_back({{0, i + 1, i + 2}, 1});
  }
  cases.push_back(fanLast);
  cases.push_back(fanFirst);
  for (Case& c : cases) {
    if (c.positions.empty()) c.positions = p;
    for (Triangle& t : c.triangles) {  // make every triangle front-facing (CCW on screen)
      const std::vector<glm::dvec3>& q = c.positions;
      if (glm::cross(q[t.v[1]] - q[t.v[0]], q[t.v[2]] - q[t.v[0]]).z < 0) {
        std::swap(t.v[0], t.v[1]);
        if (t.provoking < 2) t.provoking = 1 - t.provoking;
      }
    }
  }
  for (const Case& c : cases) {
    const std::vector<glm::dvec3>& p = c.positions;
    SCOPED_TRACE(c.name);
    Scene s = emptyScene();
    s.state.lighting = false;
    Mesh m = makeMesh(p, {}, {}, colors);  // six vertices, six colours, in every case
    m.triangles = c.triangles;
    computeFacetNormals(m);
    s.meshes.push_back(m);
    const RasterOptions o = options(96, 48, Shading::Flat);
    const RenderOutput out = render(s, o);
    for (const Triangle& t : c.triangles) {
      const glm::dvec3 centroid = (p[t.v[0]] + p[t.v[1]] + p[t.v[2]]) / 3.0;
      const glm::dvec3 expected(colors[t.v[t.provoking]]);
      const glm::dvec3 got = at(out, windowOf(s, o, centroid));
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-6);
    }
  }
}

TEST(Provoking, SurvivesClippingOfThatVertex) {
  Scene s = emptyScene();
  s.state.lighting = false;
  // Vertex 2 is behind the eye and provoking.
  Mesh m = makeMesh({{-1, -1, -3}, {1, -1, -3}, {0, -0.2, 2}}, {0, 1, 2}, {},
                    {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2, 0.4, 0.9, 1}});
  s.meshes.push_back(m);
  s.materials.push_back(Material{});
  s.materials[0].doubleSided = true;
  s.meshes[0].material = 0;
  const RasterOptions o = options(64, 64, Shading::Flat);
  const RenderOutput out = render(s, o);
  const glm::dvec3 c = at(out, windowOf(s, o, {0, -0.92, -2.5}));  // 0.45 a + 0.45 b + 0.1 c
  EXPECT_NEAR(c.x, 0.2, 1e-6);
  EXPECT_NEAR(c.y, 0.4, 1e-6);
  EXPECT_NEAR(c.z, 0.9, 1e-6);
}

// A clockwise (back-facing) quad with normals away from the viewer: culled for a single-sided
// material; drawn for a double-sided one, with the back material and -n under two-sided
// lighting and the front material and n without it.
TEST(Facing, CullingAndTwoSidedColours) {
  Mesh back = makeMesh({{-1, -1, -4}, {-1, 1, -4}, {1, 1, -4}, {1, -1, -4}}, {0, 1, 2, 0, 2, 3},
                       std::vector<glm::dvec3>(4, glm::dvec3(0, 0, -1)));
  for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
    for (int variant = 0; variant < 3; ++variant) {
      SCOPED_TRACE(std::to_string(int(sh)) + " variant " + std::to_string(variant));
      Scene s = emptyScene();
      s.lights.push_back(directionalLight({0.2, 0.1, 1.0}));
      Material mat;
      mat.front.diffuse = {0.1, 0.9, 0.1, 1};
      mat.back.diffuse = {0.9, 0.1, 0.1, 1};
      mat.back.ambient = {0.5, 0.0, 0.0, 1};
      mat.doubleSided = variant > 0;
      s.state.twoSide = variant == 2;
      s.materials.push_back(mat);
      s.meshes.push_back(back);
      s.meshes[0].material = 0;
      RasterOptions o = options(32, 32, sh);
      o.aovs.normal = true;
      const RenderOutput out = render(s, o);
      const glm::dvec3 c = pixel(out, 16, 16);
      if (variant == 0) {
        EXPECT_EQ(c, glm::dvec3(0.0));
        continue;
      }
      const auto params = makeLightingParams<double>(s, true);
      const Face face = variant == 2 ? Face::Back : Face::Front;
      const glm::dvec3 n = variant == 2 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 0, -1);
      const glm::dvec3 expected = gl::shade<gl::kAllFeatures>(
          params, resolveMaterial<double>(s, s.meshes[0], face, glm::dvec4(1.0)), {0, 0, -4}, n);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-6);
      EXPECT_NEAR(aov(out, "N.Z", 16, 16), n.z, 1e-6);
    }
}

// Flat and Gouraud interpolate the per-vertex fog coordinate and compute the factor per
// fragment (GL 2.1 section 3.10, as Mesa); Phong computes the coordinate per fragment. The eye-plane
// distance is linear in eye space, so the perspective-correct interpolated coordinate is the
// pixel's exact distance and every method must give the exact factor, for exp fog (not linear
// in the distance) as for linear fog.
TEST(Fog, FactorOfTheInterpolatedFogCoordinate) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0, 0, 1}));
  // A quad receding from z = -2 to z = -8 (its far end up on screen).
  s.meshes.push_back(makeMesh({{-1, -1, -2}, {1, -1, -2}, {1, 1, -8}, {-1, 1, -8}}, {0, 1, 2, 0, 2, 3}));
  s.state.fog.color = {0.0, 0.0, 1.0};
  for (FogMode mode : {FogMode::Linear, FogMode::Exp}) {
    s.state.fog.mode = mode;
    s.state.fog.start = 1.0;
    s.state.fog.end = 9.0;
    s.state.fog.density = 0.3;
    const gl::FogParams<double> fog = makeFogParams<double>(s.state.fog);
    for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
      RasterOptions o = options(64, 64, sh);
      o.evaluation = Evaluation::Direct;
      o.aovs.depth = true;
      const RenderOutput out = render(s, o);
      const int i = 32, j = 40;
      const EyeRay ray = eyeRayThroughWindow(s.camera, o.viewport, i + 0.5, j + 0.5);
      const RayHit h = intersect(ray, {-1, -1, -2}, {1, 1, -8}, {-1, 1, -8});
      const RayHit h2 = intersect(ray, {-1, -1, -2}, {1, -1, -2}, {1, 1, -8});
      const glm::dvec3 pEye = h.t > 0 ? h.pEye : h2.pEye;
      const double f = gl::fogFactor(fog, gl::fogDistance(fog, pEye));
      const glm::dvec3 c = pixel(out, i, j);
      EXPECT_NEAR(c.z - c.x, 1.0 - f, 2e-3) << int(mode) << " " << int(sh);  // blue grows with the fog
      EXPECT_GT(1.0 - f, 0.2);
    }
  }
}

TEST(Phong, ZeroInterpolatedNormalGivesAmbientAndEmissionNotNaN) {
  Scene s = emptyScene();
  s.lights.push_back(directionalLight({0, 0, 1}));
  // Normals +z on the left edge and -z on the right: zero halfway.
  s.meshes.push_back(makeMesh({{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}}, {0, 1, 2, 0, 2, 3},
                              {{0, 0, 1}, {0, 0, -1}, {0, 0, -1}, {0, 0, 1}}));
  Material m;
  m.front.emission = {0.1, 0.0, 0.0, 1};
  m.front.specular = {1, 1, 1, 1};
  m.front.shininess = 10;
  s.materials.push_back(m);
  s.meshes[0].material = 0;
  for (Evaluation ev : {Evaluation::Direct, Evaluation::Incremental}) {
    RasterOptions o = options(65, 65, Shading::Phong);  // odd: the centre column is x = 0
    o.evaluation = ev;
    const RenderOutput out = render(s, o);
    for (float v : out.color.data()) ASSERT_TRUE(std::isfinite(v));
    const glm::dvec3 right = pixel(out, 45, 32);
    EXPECT_NEAR(right.x, 0.14, 1e-6);  // n away from the light: ambient + emission exactly
    // All-zero vertex normals interpolate to exactly zero: ambient (0.2 * 0.2) + emission.
    Scene z = s;
    z.meshes[0].normalsEye.assign(4, glm::dvec3(0.0));
    const RenderOutput zero = render(z, o);
    const glm::dvec3 c = pixel(zero, 32, 32);
    EXPECT_NEAR(c.x, 0.04 + 0.1, 1e-6);
    EXPECT_NEAR(c.y, 0.04, 1e-6);
  }
}

TEST(Aovs, PrimidCoverageAndSupersampling) {
  Scene s = emptyScene();
  useOrthographic(s, 8.0, 8.0);  // 16 x 16 pixels: one eye unit per pixel
  s.state.background = {1.0, 1.0, 1.0};
  s.state.lighting = false;
  s.meshes.push_back(quadMesh({.corner = {-6.0, -2.0, -1.0},
                               .u = {4.0, 0, 0},
                               .v = {0, 4.0, 0},
                               .vertexNormals = false}));  // triangles 0, 1
  s.meshes.push_back(quadMesh({.corner = {0.5, -2.0, -1.0},
                               .u = {5.0, 0, 0},
                               .v = {0, 4.0, 0},
                               .vertexNormals = false}));  // triangles 2, 3: x from 0.5 to 5.5
  s.meshes[0].colors.assign(4, glm::dvec4(0.0, 0.0, 0.0, 1.0));
  s.meshes[1].colors.assign(4, glm::dvec4(0.0, 0.0, 0.0, 1.0));
  RasterOptions o = options(16, 16);
  o.spp = 4;
  o.aovs.primid = o.aovs.coverage = o.aovs.depth = true;
  const RenderOutput out = render(s, o);
  // Pixel 8 spans x in [8, 9] in window space = eye x [0, 1]: the second quad starts at 0.5,
  // so exactly the two right samples (x = 8.75) of each row are covered.
  EXPECT_FLOAT_EQ(aov(out, "coverage", 8, 8), 0.5f);
  EXPECT_NEAR(pixel(out, 8, 8).x, 0.5, 1e-6);  // half black, half white background
  EXPECT_FLOAT_EQ(aov(out, "coverage", 10, 8), 1.0f);
  EXPECT_FLOAT_EQ(aov(out, "coverage", 0, 0), 0.0f);
  EXPECT_EQ(aov(out, "primid", 0, 0), -1.0f);
  EXPECT_TRUE(std::isinf(aov(out, "Z", 0, 0)));
  const float id = aov(out, "primid", 10, 8);
  EXPECT_TRUE(id == 2.0f || id == 3.0f) << id;
  const float id0 = aov(out, "primid", 4, 8);
  EXPECT_TRUE(id0 == 0.0f || id0 == 1.0f) << id0;
  EXPECT_NEAR(aov(out, "Z", 10, 8), std::sqrt(1.0 + 2.0 * 2.0 + 0.0), 1.0);
}

}  // namespace
}  // namespace shadelab::raster

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// Gouraud at a vertex is the shared model's colour of that vertex: a fan around a hub vertex
// that sits exactly on a pixel centre, under a spot-lit, attenuated, specular local-viewer
// model, and with two-sided lighting on the back of the fan.
TEST(Gouraud, VertexColourIsTheSharedModel) {
  Scene s = emptyScene();
  useOrthographic(s, 1.0, 1.0);
  s.state.localViewer = true;
  Light l;
  l.positionEye = {0.3, 0.8, 1.0, 1.0};
  l.attenuation = {1.0, 0.2, 0.05};
  l.spotDirectionEye = glm::normalize(glm::dvec3(-0.2, -0.6, -1.0));
  l.spotCutoffDegrees = 60;
  l.spotExponent = 3;
  l.specular = {1, 1, 1, 1};
  s.lights.push_back(l);
  Material m;
  m.front.specular = {0.7, 0.6, 0.5, 1};
  m.front.shininess = 12;
  m.back.diffuse = {0.3, 0.9, 0.2, 1};
  m.doubleSided = true;
  s.materials.push_back(m);
  // Pixel (i, j) of a 65 x 65 image has its centre at eye (x, y) = ((i + 0.5) / 32.5 - 1, ...).
  auto eyeOfPixel = [](int i) { return (i + 0.5) / 32.5 - 1.0; };
  const glm::dvec3 hub(eyeOfPixel(30), eyeOfPixel(27), -2.0);
  const glm::dvec3 hubNormal = glm::normalize(glm::dvec3(0.3, -0.2, 1.0));
  std::vector<glm::dvec3> p = {hub}, n = {hubNormal};
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * M_PI * i / 6;
    p.push_back(hub + glm::dvec3(0.5 * std::cos(a), 0.5 * std::sin(a), -0.3 * std::cos(2 * a)));
    n.push_back(glm::normalize(glm::dvec3(std::cos(a), std::sin(a), 1.5)));
  }
  std::vector<std::uint32_t> idx;
  for (std::uint32_t i = 0; i < 6; ++i) idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % 6});
  for (bool flip : {false, true}) {
    Scene t = s;
    t.state.twoSide = flip;
    Mesh mesh = makeMesh(p, idx, n);
    if (flip)  // the fan seen from behind: clockwise on screen
      for (Triangle& tri : mesh.triangles) std::swap(tri.v[1], tri.v[2]);
    computeFacetNormals(mesh);
    mesh.material = 0;
    t.meshes = {mesh};
    const RenderOutput out = render(t, options(65, 65, Shading::Gouraud));
    const auto params = makeLightingParams<double>(t, true);
    const Face face = flip ? Face::Back : Face::Front;
    const glm::dvec3 expected =
        gl::shade<gl::kAllFeatures>(params, resolveMaterial<double>(t, t.meshes[0], face, glm::dvec4(1.0)),
                                    hub, flip ? -hubNormal : hubNormal);
    const glm::dvec3 c = pixel(out, 30, 27);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], expected[i], 1e-6) << flip;
    EXPECT_GT(expected.x + expected.y + expected.z, 0.1);
  }
}

}  // namespace
}  // namespace shadelab::raster
