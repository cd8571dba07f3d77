// The render front door (src/render/render.h): one set of limits and messages, options of the
// other method refused, and nothing rendered or written before a request is valid. The commands'
// refusals, which run the shadelab binary, are in render_cli_test.cpp.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "src/core/util/error.h"
#include "src/render/render.h"

namespace shadelab::render {
namespace {

// The message of the InputError validate() throws, or "" when it accepts the request.
std::string refusal(const Request& r) {
  try {
    validate(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(render_request, DefaultsAreValidForEveryMethod) {
  for (Method m : {Method::Trace, Method::Flat, Method::Gouraud, Method::Phong}) {
    Request r;
    r.method = m;
    EXPECT_EQ(refusal(r), "") << methodName(m);
  }
}

TEST(render_request, MethodNamesRoundTrip) {
  for (Method m : {Method::Trace, Method::Flat, Method::Gouraud, Method::Phong})
    EXPECT_EQ(parseMethod(methodName(m)), m);
  EXPECT_THROW(parseMethod("wireframe"), InputError);
}

TEST(render_request, OptionsOfTheOtherMethodAreRefusedByName) {
  Request gouraud;
  gouraud.method = Method::Gouraud;
  gouraud.trace.shadows = true;
  EXPECT_NE(refusal(gouraud).find("--shadows"), std::string::npos) << refusal(gouraud);
  EXPECT_NE(refusal(gouraud).find("trace only"), std::string::npos) << refusal(gouraud);

  Request trace;
  trace.raster.interpolation = Interpolation::Screen;
  EXPECT_NE(refusal(trace).find("--interp"), std::string::npos) << refusal(trace);
  trace.raster = {};
  trace.raster.subpixelBits = 8;  // even the default value, when given, does not apply
  EXPECT_NE(refusal(trace).find("--subpixel-bits"), std::string::npos) << refusal(trace);

  // Each method's own options are accepted.
  Request phong;
  phong.method = Method::Phong;
  phong.raster.interpolation = Interpolation::Screen;
  phong.raster.polygons = PolygonMode::Triangulate;
  EXPECT_EQ(refusal(phong), "");
  Request exact;
  exact.trace.geometry = Geometry::Exact;
  exact.trace.shadows = true;
  EXPECT_EQ(refusal(exact), "");
}

TEST(render_request, OneSetOfLimitsForBothRenderers) {
  for (Method m : {Method::Trace, Method::Gouraud}) {
    Request r;
    r.method = m;
    r.viewport = {kMaxViewportSide, 1};
    EXPECT_EQ(refusal(r), "") << methodName(m);
    r.viewport = {kMaxViewportSide + 1, 1};
    EXPECT_NE(refusal(r).find("--size"), std::string::npos) << methodName(m);
    r.viewport = {0, 16};
    EXPECT_NE(refusal(r).find("--size"), std::string::npos) << methodName(m);
    r.viewport = {16, 16};
    r.spp = 3;
    EXPECT_NE(refusal(r).find("--spp"), std::string::npos) << methodName(m);
    r.spp = 16;
    r.threads = -1;
    const std::string threads = refusal(r);
    EXPECT_NE(threads.find("--threads"), std::string::npos) << threads;
    EXPECT_LT(threads.size(), 200u) << "one line, not a numeric range dump: " << threads;
    r.threads = kMaxThreads + 1;
    EXPECT_NE(refusal(r).find("--threads"), std::string::npos);
  }
}

TEST(render_request, MethodOptionRangesComeFromTheirRenderer) {
  Request r;
  r.method = Method::Flat;
  r.raster.subpixelBits = 17;
  EXPECT_NE(refusal(r).find("--subpixel-bits"), std::string::npos);
  Request t;
  t.trace.areaTolerance = 0.0;
  EXPECT_NE(refusal(t).find("--area-tolerance"), std::string::npos);
  t.trace.areaTolerance = {};
  t.trace.subdivisionLevel = 0;
  EXPECT_NE(refusal(t).find("--subdivision-level"), std::string::npos);
}

TEST(render_request, TheRenderersGetTheRequestedOptions) {
  Request r;
  r.method = Method::Phong;
  r.viewport = {40, 30};
  r.spp = 4;
  r.threads = 2;
  r.raster.interpolation = Interpolation::Screen;
  r.raster.subpixelBits = 4;
  const raster::RasterOptions o = rasterOptions(r);
  EXPECT_EQ(o.shading, raster::Shading::Phong);
  EXPECT_EQ(o.viewport.width, 40);
  EXPECT_EQ(o.viewport.height, 30);
  EXPECT_EQ(o.spp, 4);
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.interpolation, Interpolation::Screen);
  EXPECT_EQ(o.evaluation, raster::RasterOptions{}.evaluation);
  EXPECT_EQ(o.subpixelBits, 4);
  Request t;
  t.trace.precision = Precision::Float;
  EXPECT_EQ(traceOptions(t).precision, Precision::Float);
  EXPECT_EQ(traceOptions(t).geometry, tracer::TraceOptions{}.geometry);
}

}  // namespace
}  // namespace shadelab::render
