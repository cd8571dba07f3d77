// Bad input is refused up front with a message naming the option and the fix; inspectPixel
// reports every term of the centre sample.
#include <gtest/gtest.h>

#include "test_scenes.h"
#include "tracer/tracer.h"
#include "src/core/util/error.h"

namespace shadelab::tracer {
namespace {

using namespace testing;

Scene simpleScene() {
  Scene s;
  s.materials.push_back(makeMaterial({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5}, 10));
  s.meshes.push_back(makeSphereMesh({0, 0, 0}, 1.0, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -4)), 16, 8));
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

TEST(BadInput, BilinearSurfaceWithoutQuads) {
  Scene s = simpleScene();
  Mesh& m = s.meshes[0];
  m.surface->type = Surface::Type::Bilinear;
  m.triangles.pop_back();  // odd count: cannot pair into quads
  m.facetNormalsEye.pop_back();
  TraceOptions o;
  o.viewport = {8, 8};
  o.progress = false;
  const std::string msg = inputErrorOf([&] { render(s, o); });
  EXPECT_NE(msg.find("bilinear"), std::string::npos) << msg;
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
  for (const char* word : {"hit: sphere", "pEye", "nEye", "facing front", "material 'test'", "light 0",
                           "att", "spot", "nDotL", "ambient", "diffuse", "specular", "contribution",
                           "unclamped", "clamped", "fog: distance", "factor", "colour"})
    EXPECT_NE(text.find(word), std::string::npos) << word << "\n" << text;
  char expected[128];
  std::snprintf(expected, sizeof expected, "colour (%.9g, %.9g, %.9g)", color[40].x, color[40].y, color[40].z);
  EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  const std::string miss = inspectPixel(s, o, 0, 0);
  EXPECT_NE(miss.find("no hit: background"), std::string::npos) << miss;
}

}  // namespace
}  // namespace shadelab::tracer
