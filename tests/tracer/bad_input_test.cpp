// Bad input is refused up front with a message naming the option and the fix, and a surface
// cage the tracer cannot build is refused by the loader before the tracer sees it;
// inspectPixel reports every term of the centre sample.
#include <gtest/gtest.h>

#include <filesystem>

#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/support/scene_builders.h"
#include "tests/tracer/test_scenes.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

Scene simpleScene() {
  Scene s;
  s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5}, 10));
  s.meshes.push_back(sphereMesh({.radius = 1.0,
                                 .stacks = 8,
                                 .slices = 16,
                                 .style = SphereStyle::OpenPoles,
                                 .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -4)),
                                 .exactSurface = true},
                                0));
  Light l;
  l.positionEye = glm::dvec4(1, 2, 0, 1);
  l.attenuation = {1, 0.1, 0};
  s.lights.push_back(l);
  s.state.fog.mode = FogMode::Linear;
  s.state.fog.start = 1;
  s.state.fog.end = 10;
  return s;
}

template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.where() + ": " + e.problem();
  }
  return "";
}

TEST(BadInput, SamplesAreaToleranceAndSubdivisionLevel) {
  const Scene s = simpleScene();
  TraceOptions o;
  o.viewport = {8, 8};
  o.progress = false;
  o.spp = 3;
  std::string msg = inputErrorOf([&] { render(s, o); });
  EXPECT_NE(msg.find("--spp"), std::string::npos) << msg;
  EXPECT_NE(msg.find("k*k"), std::string::npos) << msg;
  o.spp = 1;
  o.areaTolerance = 1e-12;
  msg = inputErrorOf([&] { render(s, o); });
  EXPECT_NE(msg.find("--area-tolerance"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot be met"), std::string::npos) << msg;
  o.areaTolerance = 1e-4;
  o.subdivisionLevel = 0;
  msg = inputErrorOf([&] { render(s, o); });
  EXPECT_NE(msg.find("--subdivision-level"), std::string::npos) << msg;
  o.subdivisionLevel = 16;
  msg = inputErrorOf([&] { inspectPixel(s, o, 8, 0); });
  EXPECT_NE(msg.find("--pixel"), std::string::npos) << msg;
}

// A surface cage the tracer cannot build (docs/SCENE_FORMAT.md §2.2: a bilinear mesh that is not
// made of quads, a subdivision cage without faces) never reaches it: loadScene refuses each
// such file of the broken corpus, naming the file and the JSON path.
TEST(BadInput, CagesTheTracerCannotBuildAreRefusedByTheLoader) {
  const std::filesystem::path broken = std::filesystem::path(SHADELAB_TEST_DATA) / "broken";
  const std::string surface = ".extensions.SHADELAB_fixed_function.surface";
  const struct {
    const char* file;
    std::string where;
  } cases[] = {
      {"surface_bilinear_odd_triangles.gltf", "nodes[1]" + surface},
      {"surface_bilinear_triangles_do_not_pair.gltf", "nodes[1]" + surface},
      {"surface_bilinear_polygon_not_quad.gltf", "nodes[0]" + surface},
      // No file can hold a faceless cage: every primitive needs a triangle.
      {"surface_subdivision_no_faces.gltf", "meshes[1].primitives[0].attributes.POSITION"},
  };
  TraceOptions o;
  o.viewport = {8, 8};
  o.progress = false;
  for (const auto& c : cases) {
    const std::string path = (broken / c.file).string();
    try {
      const Scene s = loadScene(path);
      render(s, o);  // with such a cage, the tracer's SHADELAB_CHECK would abort here
      ADD_FAILURE() << c.file << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.where(), c.where) << e.what();
      if (c.where.find("surface") != std::string::npos) {
        EXPECT_NE(e.problem().find("quad"), std::string::npos) << e.what();
      }
    }
  }
}

// Built by hand, bypassing the loader, such a cage is a bug in the caller: the tracer's
// CHECK aborts rather than report it as bad input.
TEST(BadInputDeathTest, HandBuiltBilinearMeshWithoutQuadsFailsTheTracersCheck) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // Embree and TBB start threads
  Scene s = simpleScene();
  Mesh& m = s.meshes[0];
  m.surface->type = Surface::Type::Bilinear;
  m.triangles.pop_back();  // odd count: cannot pair into quads
  m.facetNormalsEye.pop_back();
  TraceOptions o;
  o.viewport = {8, 8};
  o.progress = false;
  EXPECT_DEATH(render(s, o), "internal error.*CHECK");
}

TEST(Inspect, EveryTermOfTheCentreSample) {
  const Scene s = simpleScene();
  TraceOptions o;
  o.viewport = {9, 9};
  o.progress = false;
  std::vector<glm::dvec3> color;
  o.colorDouble = &color;
  render(s, o);
  const std::string text = inspectPixel(s, o, 4, 4);
  for (const char* word : {"hit: sphere", "pEye", "nEye", "facing front", "material 'test'", "light 0", "att",
                           "spot", "nDotL", "ambient", "diffuse", "specular", "contribution", "unclamped",
                           "clamped", "fog: distance", "factor", "colour"})
    EXPECT_NE(text.find(word), std::string::npos) << word << "\n" << text;
  char expected[128];
  std::snprintf(expected, sizeof expected, "colour (%.9g, %.9g, %.9g)", color[40].x, color[40].y,
                color[40].z);
  EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  const std::string miss = inspectPixel(s, o, 0, 0);
  EXPECT_NE(miss.find("no hit: background"), std::string::npos) << miss;
}

}  // namespace
}  // namespace shadelab::tracer
