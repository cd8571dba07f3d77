// The exact surfaces a kind declares, rendered by the tracer's exact-geometry mode, against the
// same scene's fine tessellation drawn by the rasterizer (Phong): where both cover a pixel the
// colours agree within the tessellation's error (bounds below), and the two silhouettes cover
// the same pixels. With an object transform this shows the tracer intersects the surface where
// the node puts it and carries its normals by the normal matrix: the negative controls trace
// the surface 1% too large, or with the model matrix as normal matrix, and must fail.
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "src/analysis/generate/scenes.h"
#include "src/core/math/vecmath.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/render/render.h"
#include "tests/support/temp_dir.h"

namespace shadelab {
namespace {

constexpr int kSize = 64;

Scene load(const nlohmann::json& gltf, const std::string& name) {
  const std::string path = (test::tempDir("generate-exact") / (name + ".gltf")).string();
  writeTextFileAtomically(path, gltf.dump());
  return loadScene(path);
}

RenderOutput renderWith(const Scene& scene, render::Method method) {
  render::Request r;
  r.method = method;
  r.viewport = Viewport{kSize, kSize};
  r.threads = 1;
  r.progress = false;
  r.aovs.coverage = true;
  if (method == render::Method::Trace) r.trace.geometry = render::Geometry::Exact;
  return render::render(scene, r);
}

struct Agreement {
  int both = 0, onlyOne = 0, covered = 0;
  double maxDifference = 0.0, meanDifference = 0.0;
};

Agreement compare(const RenderOutput& a, const RenderOutput& b) {
  Agreement g;
  const int ca = a.aovs.channelIndex("coverage"), cb = b.aovs.channelIndex("coverage");
  EXPECT_GE(ca, 0);
  EXPECT_GE(cb, 0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool inA = a.aovs.at(x, y, ca) == 1.0f, inB = b.aovs.at(x, y, cb) == 1.0f;
      const bool anyA = a.aovs.at(x, y, ca) > 0.0f, anyB = b.aovs.at(x, y, cb) > 0.0f;
      g.covered += anyA || anyB;
      if (anyA != anyB) ++g.onlyOne;
      if (!(inA && inB)) continue;
      ++g.both;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(double(a.color.at(x, y, c)) - double(b.color.at(x, y, c)));
        g.maxDifference = std::max(g.maxDifference, d);
        g.meanDifference += d / 3.0;
      }
    }
  if (g.both > 0) g.meanDifference /= g.both;
  return g;
}

generate::CommonOptions moved() {
  generate::CommonOptions c;
  c.transform.translation = {0.3, -0.2, 0.1};
  c.transform.rotationDegrees = {40.0, 25.0, 0.0};
  c.transform.scale = {1.2, 0.8, 1.0};
  c.material.front.shininess = 8.0;  // a broad highlight: a fine mesh's Phong is then close to exact
  return c;
}

// What the comparison needs: the fine tessellation's Phong image differs from the exact
// surface's by the tessellation's own error, a sagitta of about r (pi / N)^2 / 2 (below a
// hundredth of a pixel here) and the normal interpolated across each facet (exact at its
// vertices). Measured: colour difference mean 1e-5 (cylinder) and 2e-4 (torus), max 1e-4 and
// 5e-3 (the torus's grazing inner rim), no pixel covered in one image only. The bounds leave a
// margin of about five on the mean and two on the maximum, and none for coverage beyond one
// pixel in a thousand: a 1% scale of the surface or a wrong normal matrix (the negative controls
// below) breaks them.
constexpr double kMaxMeanDifference = 0.001, kMaxDifference = 0.01, kMaxOnlyOneShare = 0.001;

bool agrees(const Agreement& g) {
  return g.onlyOne <= kMaxOnlyOneShare * g.covered && g.meanDifference < kMaxMeanDifference &&
         g.maxDifference < kMaxDifference;
}

void print(const std::string& name, const Agreement& g) {
  std::printf("%s: %d pixels covered in both, %d of %d in one only, colour difference mean %.5f max %.5f\n",
              name.c_str(), g.both, g.onlyOne, g.covered, g.meanDifference, g.maxDifference);
}

void expectAgreement(const nlohmann::json& gltf, const std::string& name) {
  const Scene scene = load(gltf, name);
  ASSERT_TRUE(scene.meshes[0].surface.has_value());
  const RenderOutput exact = renderWith(scene, render::Method::Trace);
  const RenderOutput mesh = renderWith(scene, render::Method::Phong);
  const Agreement g = compare(exact, mesh);
  print(name, g);
  EXPECT_GT(g.both, kSize * kSize / 8) << name << ": the object covers a good part of the image";
  // Silhouettes: a fine tessellation differs from the exact outline by far less than a pixel.
  EXPECT_LE(g.onlyOne, kMaxOnlyOneShare * g.covered) << name;
  EXPECT_LT(g.meanDifference, kMaxMeanDifference) << name;
  EXPECT_LT(g.maxDifference, kMaxDifference) << name;
}

TEST(GenerateExactRender, CylinderTracerMatchesRasterizerAfterTheTransform) {
  generate::CylinderOptions o;
  o.segments = 256;
  o.rings = 16;
  generate::CommonOptions c = moved();
  c.material.doubleSided = true;  // the open cylinder's inside shows through the top
  c.state.twoSide = true;
  expectAgreement(generate::makeCylinderScene(o, c), "cylinder");
}

TEST(GenerateExactRender, TorusTracerMatchesRasterizerAfterTheTransform) {
  generate::TorusOptions o;
  o.segments = 256;
  o.rings = 128;
  expectAgreement(generate::makeTorusScene(o, moved()), "torus");
}

// The test can fail: the exact surface where the node is not (the untransformed scene's
// surface against the transformed mesh) disagrees.
TEST(GenerateExactRender, AMisplacedSurfaceDisagrees) {
  generate::TorusOptions o;
  o.segments = 128;
  o.rings = 64;
  const Scene still = load(generate::makeTorusScene(o, {}), "torus_still");
  generate::CommonOptions c;
  c.transform.translation = {0.6, 0.0, 0.0};
  c.camera.position = glm::dvec3(0.0, 0.0, 3.76);  // the still scene's view
  c.camera.lookAt = glm::dvec3(0.0);
  const Scene movedScene = load(generate::makeTorusScene(o, c), "torus_moved");
  const Agreement g =
      compare(renderWith(still, render::Method::Trace), renderWith(movedScene, render::Method::Phong));
  std::printf("misplaced: %d of %d covered pixels in one image only\n", g.onlyOne, g.covered);
  EXPECT_GT(g.onlyOne, g.covered / 10);
  EXPECT_FALSE(agrees(g));
}

// Subtle negatives: the exact surface traced with a small mistake in its transform against the
// correct mesh must fail the criterion of expectAgreement. Each mistake is made in the loaded
// scene the tracer reads (Mesh::eyeFromModel, Mesh::normalEyeFromModel), as a tracer bug would.
void expectMistakeCaught(const nlohmann::json& gltf, const std::string& name) {
  const Scene scene = load(gltf, name);
  const RenderOutput mesh = renderWith(scene, render::Method::Phong);

  // The surface 1% larger about its own origin.
  Scene scaled = scene;
  scaled.meshes[0].eyeFromModel =
      scaled.meshes[0].eyeFromModel * glm::scale(glm::dmat4(1.0), glm::dvec3(1.01));
  scaled.meshes[0].normalEyeFromModel = normalMatrix(scaled.meshes[0].eyeFromModel);
  const Agreement a = compare(renderWith(scaled, render::Method::Trace), mesh);
  print(name + " traced 1% larger", a);
  EXPECT_FALSE(agrees(a)) << name << ": a 1% scale of the exact surface passes";

  // Normals carried by the model matrix itself instead of its inverse transpose (GL 2.1 section
  // 2.11.3): wrong under the non-uniform scale of moved().
  Scene wrongNormals = scene;
  wrongNormals.meshes[0].normalEyeFromModel = glm::dmat3(wrongNormals.meshes[0].eyeFromModel);
  const Agreement b = compare(renderWith(wrongNormals, render::Method::Trace), mesh);
  print(name + " traced with the model matrix as normal matrix", b);
  EXPECT_FALSE(agrees(b)) << name << ": a wrong normal matrix passes";
}

TEST(GenerateExactRender, ASlightlyScaledSurfaceOrAWrongNormalMatrixDisagrees) {
  generate::CylinderOptions cy;
  cy.segments = 256;
  cy.rings = 16;
  generate::CommonOptions c = moved();
  c.material.doubleSided = true;
  c.state.twoSide = true;
  expectMistakeCaught(generate::makeCylinderScene(cy, c), "cylinder_mistakes");
  generate::TorusOptions to;
  to.segments = 256;
  to.rings = 128;
  expectMistakeCaught(generate::makeTorusScene(to, moved()), "torus_mistakes");
}

}  // namespace
}  // namespace shadelab
