// Embree reports an error raised inside a call only to the device's error function, so a
// render would otherwise return whatever the failed calls left behind. Every render and
// inspect checks the recorded error after tracing and fails with its code and message.
#include <gtest/gtest.h>

#include <embree3/rtcore.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "src/core/util/error.h"
#include "tests/support/scene_builders.h"
#include "tests/tracer/test_scenes.h"
#include "tracer/embree_scene.h"
#include "tracer/render_loop.h"

namespace shadelab::tracer {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

Scene sphereScene() {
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
  s.lights.push_back(l);
  return s;
}

// The message of the std::runtime_error `f` throws; "" if it throws none. An InputError
// would blame the user's file for Embree's failure, so it does not count.
template <typename F>
std::string runtimeErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return std::string("InputError, not an Embree error: ") + e.what();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(EmbreeError, NamesOfTheErrorCodes) {
  EXPECT_STREQ(embreeErrorName(RTC_ERROR_INVALID_OPERATION), "RTC_ERROR_INVALID_OPERATION");
  EXPECT_STREQ(embreeErrorName(RTC_ERROR_OUT_OF_MEMORY), "RTC_ERROR_OUT_OF_MEMORY");
  EXPECT_STREQ(embreeErrorName(99), "an unknown RTCError");
}

TEST(EmbreeError, AnErrorTheDeviceReportedFailsTraceAndInspectWithItsCodeAndMessage) {
  const Scene s = sphereScene();
  TraceOptions o;
  o.viewport = {8, 8};
  o.progress = false;
  o.geometry = Geometry::Mesh;
  const EmbreeScene es(s, false, 16);
  ASSERT_EQ(es.geometryCount(), 1u);
  ASSERT_EQ(es.geometry(0).kind, GeomKind::Triangles);
  EXPECT_EQ(runtimeErrorOf([&] { traceImage(s, o, es); }), "");
  EXPECT_EQ(runtimeErrorOf([&] { inspectPixel(s, o, es, 4, 4); }), "");

  // A real error, raised by Embree and reported through the device's error function, never
  // to the caller: a triangle mesh has no tessellation rate.
  rtcSetGeometryTessellationRate(es.geometry(0).geometry, 4.0f);

  std::string msg = runtimeErrorOf([&] { traceImage(s, o, es); });
  std::printf("%s\n", msg.c_str());
  EXPECT_EQ(msg.rfind("tracing the image: Embree error RTC_ERROR_INVALID_OPERATION (3): ", 0), 0u) << msg;
  EXPECT_GT(msg.size(),
            std::string("tracing the image: Embree error RTC_ERROR_INVALID_OPERATION (3): ").size())
      << "Embree's own message is missing: " << msg;
  msg = runtimeErrorOf([&] { inspectPixel(s, o, es, 4, 4); });
  EXPECT_EQ(msg.rfind("inspecting the pixel: Embree error RTC_ERROR_INVALID_OPERATION (3): ", 0), 0u) << msg;
}

}  // namespace
}  // namespace shadelab::tracer
