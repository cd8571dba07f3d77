// scene/retessellate.h: new tessellations of declared exact surfaces lie on the surface, carry
// its true normals in eye space, wind front faces outward (also under a mirroring transform),
// match the generator's own sphere at the same N, and leave what cannot be re-tessellated.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "src/analysis/generate/scenes.h"
#include "src/core/math/vecmath.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/scene/retessellate.h"
#include "src/core/util/error.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

Mesh surfaceMesh(const Surface& s, const glm::dmat4& eyeFromModel) {
  Mesh m;
  m.name = "mesh 'test'";
  m.eyeFromModel = eyeFromModel;
  m.normalEyeFromModel = normalMatrix(eyeFromModel);
  m.positionsEye = {glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
  m.normalsEye = {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1)};
  m.triangles = {{{0, 1, 2}, 2}};
  m.facetNormalsEye = {glm::dvec3(0, 0, 1)};
  m.surface = s;
  return m;
}

Scene sceneOf(std::vector<Mesh> meshes) {
  Scene s;
  s.meshes = std::move(meshes);
  return s;
}

// Every vertex on the surface (implicit distance), unit normals equal to the surface normal
// there, and every triangle's geometric normal outward.
void expectOnSurface(const Mesh& m, const std::function<double(const glm::dvec3&)>& distanceModel,
                     const std::function<glm::dvec3(const glm::dvec3&)>& normalModel) {
  const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
  ASSERT_EQ(m.normalsEye.size(), m.positionsEye.size());
  for (std::size_t i = 0; i < m.positionsEye.size(); ++i) {
    const glm::dvec3 pModel = transformPoint(modelFromEye, m.positionsEye[i]);
    EXPECT_NEAR(distanceModel(pModel), 0.0, 1e-12) << "vertex " << i;
    const glm::dvec3 want = glm::normalize(m.normalEyeFromModel * normalModel(pModel));
    EXPECT_NEAR(glm::length(m.normalsEye[i]), 1.0, 1e-12);
    EXPECT_GT(glm::dot(m.normalsEye[i], want), 1.0 - 1e-12) << "vertex " << i;
  }
  ASSERT_EQ(m.facetNormalsEye.size(), m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    const glm::dvec3 centroid =
        (m.positionsEye[tri.v[0]] + m.positionsEye[tri.v[1]] + m.positionsEye[tri.v[2]]) / 3.0;
    const glm::dvec3 outward = m.normalsEye[tri.v[0]] + m.normalsEye[tri.v[1]] + m.normalsEye[tri.v[2]];
    EXPECT_GT(glm::dot(m.facetNormalsEye[t], outward), 0.0) << "triangle " << t << " at " << centroid.x;
    EXPECT_NEAR(glm::length(m.facetNormalsEye[t]), 1.0, 1e-12) << "triangle " << t << " is degenerate";
  }
}

TEST(Retessellate, SphereLiesOnTheSurfaceWithOutwardFrontFaces) {
  Surface s;
  s.type = Surface::Type::Sphere;
  s.center = {0.5, -0.25, 1.0};
  s.radius = 2.0;
  const glm::dmat4 eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -8)) *
                                  glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 1, 0));
  RetessellationReport report;
  const Scene out = retessellate(sceneOf({surfaceMesh(s, eyeFromModel)}), 12, &report);
  EXPECT_EQ(report.retessellated, 1);
  EXPECT_TRUE(report.kept.empty());
  const Mesh& m = out.meshes[0];
  // 12 segments x 6 rings: two pole fans of 12 triangles, 4 bands of 24
  EXPECT_EQ(m.triangles.size(), 2u * 12 + 4u * 24);
  for (const Triangle& t : m.triangles) EXPECT_EQ(t.provoking, 2u);  // GL's last vertex
  expectOnSurface(
      m, [&](const glm::dvec3& p) { return glm::length(p - s.center) - s.radius; },
      [&](const glm::dvec3& p) { return glm::normalize(p - s.center); });
}

TEST(Retessellate, MirroringTransformStillWindsFrontFacesOutward) {
  Surface s;
  s.type = Surface::Type::Sphere;
  const glm::dmat4 mirrored = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5)) *
                              glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
  const Scene out = retessellate(sceneOf({surfaceMesh(s, mirrored)}), 8);
  expectOnSurface(
      out.meshes[0], [](const glm::dvec3& p) { return glm::length(p) - 1.0; },
      [](const glm::dvec3& p) { return glm::normalize(p); });
}

TEST(Retessellate, CylinderAndTorus) {
  Surface c;
  c.type = Surface::Type::Cylinder;
  c.center = {0, 1, 0};
  c.axis = glm::normalize(glm::dvec3(1, 1, 0));
  c.radius = 0.5;
  c.height = 3.0;
  Surface t;
  t.type = Surface::Type::Torus;
  t.axis = {0, 0, 1};
  t.majorRadius = 1.5;
  t.minorRadius = 0.3;
  const glm::dmat4 eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -6));
  const Scene out = retessellate(sceneOf({surfaceMesh(c, eyeFromModel), surfaceMesh(t, eyeFromModel)}), 10);
  ASSERT_EQ(out.meshes.size(), 2u);
  EXPECT_EQ(out.meshes[0].triangles.size(), 10u * 1 * 2);  // open: no caps
  EXPECT_EQ(out.meshes[1].triangles.size(), 10u * 5 * 2);
  const auto alongAxis = [&](const glm::dvec3& p) { return glm::dot(p - c.center, c.axis); };
  const auto radialC = [&](const glm::dvec3& p) { return p - c.center - alongAxis(p) * c.axis; };
  expectOnSurface(
      out.meshes[0], [&](const glm::dvec3& p) { return glm::length(radialC(p)) - c.radius; },
      [&](const glm::dvec3& p) { return glm::normalize(radialC(p)); });
  for (const glm::dvec3& pEye : out.meshes[0].positionsEye)
    EXPECT_LE(std::abs(alongAxis(pEye - glm::dvec3(0, 0, -6))), c.height / 2 + 1e-12);
  const auto tubeCentre = [&](const glm::dvec3& p) {
    const glm::dvec3 inPlane(p.x, p.y, 0.0);
    return t.majorRadius * glm::normalize(inPlane);
  };
  expectOnSurface(
      out.meshes[1], [&](const glm::dvec3& p) { return glm::length(p - tubeCentre(p)) - t.minorRadius; },
      [&](const glm::dvec3& p) { return glm::normalize(p - tubeCentre(p)); });
}

TEST(Retessellate, MatchesTheGeneratorsSphereAtTheSameSegmentCount) {
  const auto folder = test::tempDir("retessellate");
  const auto write = [&](int n) {
    generate::SphereOptions so;
    so.segments = n;
    so.rings = n / 2;
    const std::string path = (folder / ("sphere-" + std::to_string(n) + ".gltf")).string();
    std::ofstream(path) << generate::makeSphereScene(so, generate::CommonOptions{}).dump();
    return loadScene(path);
  };
  const Scene coarse = write(8), fine = write(24);
  ASSERT_TRUE(hasRetessellatableSurface(coarse));
  const Scene again = retessellate(coarse, 24);
  const Mesh& a = again.meshes[0];
  const Mesh& b = fine.meshes[0];
  EXPECT_EQ(a.triangles.size(), b.triangles.size());
  // The same points (the generator has one vertex per pole, this a repeated seam and poles).
  for (const glm::dvec3& p : b.positionsEye) {
    double nearest = INFINITY;
    for (const glm::dvec3& q : a.positionsEye) nearest = std::min(nearest, glm::length(p - q));
    EXPECT_LT(nearest, 1e-6);  // the file stores float positions
  }
  for (const glm::dvec3& q : a.positionsEye) {
    double nearest = INFINITY;
    for (const glm::dvec3& p : b.positionsEye) nearest = std::min(nearest, glm::length(p - q));
    EXPECT_LT(nearest, 1e-6);  // the file stores float positions
  }
  std::filesystem::remove_all(folder);
}

TEST(Retessellate, KeepsWhatItCannotRedoAndSaysWhy) {
  Surface bilinear;
  bilinear.type = Surface::Type::Bilinear;
  Surface sphere;
  Mesh coloured = surfaceMesh(sphere, glm::dmat4(1.0));
  coloured.colors = {glm::dvec4(1, 0, 0, 1), glm::dvec4(0, 1, 0, 1), glm::dvec4(0, 0, 1, 1)};
  Mesh uniform = surfaceMesh(sphere, glm::dmat4(1.0));
  uniform.colors.assign(3, glm::dvec4(0.25, 0.5, 0.75, 1.0));
  Mesh plain = surfaceMesh(sphere, glm::dmat4(1.0));
  plain.surface.reset();
  const Scene in = sceneOf({surfaceMesh(bilinear, glm::dmat4(1.0)), coloured, uniform, plain});
  RetessellationReport report;
  const Scene out = retessellate(in, 6, &report);
  EXPECT_EQ(report.retessellated, 1);
  ASSERT_EQ(report.kept.size(), 2u);
  EXPECT_NE(report.kept[0].find("bilinear"), std::string::npos) << report.kept[0];
  EXPECT_NE(report.kept[1].find("vertex colours differ"), std::string::npos) << report.kept[1];
  EXPECT_EQ(out.meshes[0].triangles.size(), 1u);
  EXPECT_EQ(out.meshes[1].triangles.size(), 1u);
  EXPECT_EQ(out.meshes[3].triangles.size(), 1u);
  const Mesh& u = out.meshes[2];
  EXPECT_GT(u.triangles.size(), 1u);
  ASSERT_EQ(u.colors.size(), u.positionsEye.size());
  for (const glm::dvec4& c : u.colors) EXPECT_EQ(c, glm::dvec4(0.25, 0.5, 0.75, 1.0));
  EXPECT_FALSE(hasRetessellatableSurface(sceneOf({surfaceMesh(bilinear, glm::dmat4(1.0)), plain})));
}

TEST(Retessellate, KeepsFacetShadingPolygonsAndTheProvokingVertex) {
  Surface sphere;
  Mesh facets = surfaceMesh(sphere, glm::dmat4(1.0));
  facets.normalsEye.clear();
  Mesh quads = surfaceMesh(sphere, glm::dmat4(1.0));
  quads.polygonVertices = {0, 1, 2};
  quads.polygons = {{0, 3, 0}};
  Scene in = sceneOf({facets, quads});
  in.state.provokingVertex = ProvokingVertex::First;
  const Scene out = retessellate(in, 8);
  EXPECT_FALSE(out.meshes[0].hasVertexNormals());
  for (const Triangle& t : out.meshes[0].triangles) EXPECT_EQ(t.provoking, 0u);
  const Mesh& q = out.meshes[1];
  // 8 x 4: 16 pole triangles and 16 planar quads
  ASSERT_EQ(q.polygons.size(), 32u);
  EXPECT_EQ(
      std::count_if(q.polygons.begin(), q.polygons.end(), [](const Polygon& p) { return p.count == 4; }), 16);
  EXPECT_EQ(q.triangles.size(), 16u + 2u * 16u);
  for (const Polygon& p : q.polygons) {
    if (p.count != 4) continue;
    const glm::dvec3* v[4];
    for (int k = 0; k < 4; ++k) v[k] = &q.positionsEye[q.polygonVertices[p.first + k]];
    const glm::dvec3 n = glm::normalize(glm::cross(*v[1] - *v[0], *v[2] - *v[0]));
    EXPECT_NEAR(glm::dot(*v[3] - *v[0], n), 0.0, 1e-12) << "a quad of latitude rings is planar";
  }
}

TEST(Retessellate, RejectsFewerThanThreeSegments) {
  Surface sphere;
  EXPECT_THROW(retessellate(sceneOf({surfaceMesh(sphere, glm::dmat4(1.0))}), 2), InputError);
}

}  // namespace
}  // namespace shadelab
