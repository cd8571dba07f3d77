// The exact surfaces a kind declares, rendered by the tracer's exact-geometry mode, against the
// same scene's fine tessellation drawn by the rasterizer (Phong): where both cover a pixel the
// colours agree closely, and the two silhouettes agree but for a rim of edge pixels. With an
// object transform this shows the tracer intersects the surface where the node puts it.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "src/analysis/generate/scenes.h"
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

void expectAgreement(const nlohmann::json& gltf, const std::string& name) {
  const Scene scene = load(gltf, name);
  ASSERT_TRUE(scene.meshes[0].surface.has_value());
  const RenderOutput exact = renderWith(scene, render::Method::Trace);
  const RenderOutput mesh = renderWith(scene, render::Method::Phong);
  const Agreement g = compare(exact, mesh);
  std::printf("%s: %d pixels covered in both, %d of %d in one only, colour difference mean %.5f max %.5f\n",
              name.c_str(), g.both, g.onlyOne, g.covered, g.meanDifference, g.maxDifference);
  EXPECT_GT(g.both, kSize * kSize / 8) << name << ": the object covers a good part of the image";
  // Silhouettes: a fine tessellation differs from the exact outline by a fraction of a pixel,
  // so only edge pixels may be covered in one image and not the other.
  EXPECT_LT(g.onlyOne, g.covered / 10) << name;
  EXPECT_LT(g.meanDifference, 0.01) << name;
  EXPECT_LT(g.maxDifference, 0.08) << name;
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
}

}  // namespace
}  // namespace shadelab
