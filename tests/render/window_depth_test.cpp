// The windowdepth AOV (GL's depth buffer: window z in [0, 1], 1 where nothing is drawn) from
// both renderers through the front door.
#include <string>

#include <gtest/gtest.h>

#include "src/core/camera/camera.h"
#include "src/core/image/aov.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "src/render/render.h"

namespace shadelab::render {
namespace {

Scene sphere(const Viewport& vp) {
  LoadOptions lo;
  lo.viewport = vp;
  return loadScene(std::string(SHADELAB_SOURCE_DIR) + "/scenes/term-diffuse.gltf", lo);
}

Request request(Method m, const Viewport& vp) {
  Request r;
  r.method = m;
  r.viewport = vp;
  r.progress = false;
  if (m == Method::Trace) r.trace.geometry = Geometry::Mesh;  // the rasterizer's triangles
  return r;
}

float at(const Image& aovs, const char* channel, int x, int fileRow) {
  return aovs.at(x, fileRow, aovs.channelIndex(channel));
}

TEST(window_depth, ParsingAcceptsAndRejectsNames) {
  const AovRequest r = parseAovList("windowdepth");
  EXPECT_TRUE(r.windowDepth);
  EXPECT_TRUE(r.any());
  EXPECT_FALSE(r.depth);
  EXPECT_EQ(r.channelNames(), std::vector<std::string>{"windowdepth"});
  const AovRequest all = parseAovList("coverage,windowdepth,depth");
  EXPECT_EQ(all.channelNames(), (std::vector<std::string>{"Z", "coverage", "windowdepth"}));
  EXPECT_THROW(parseAovList("windowdepths"), InputError);
  EXPECT_THROW(parseAovList("window-depth"), InputError);
  try {
    parseAovList("zbuffer");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("windowdepth"), std::string::npos) << e.what();
  }
}

TEST(window_depth, RasterAgreesWithTheTracer) {
  const Viewport vp{32, 32};
  const Scene scene = sphere(vp);
  Request t = request(Method::Trace, vp), g = request(Method::Gouraud, vp);
  t.aovs.windowDepth = g.aovs.windowDepth = true;
  t.aovs.depth = g.aovs.depth = true;
  const RenderOutput traced = render(scene, t), raster = render(scene, g);
  for (const RenderOutput* out : {&traced, &raster}) {
    ASSERT_GE(out->aovs.channelIndex("windowdepth"), 0);
    // The background holds the cleared depth; every value is a depth-buffer value.
    EXPECT_EQ(at(out->aovs, "windowdepth", 0, 0), 1.0f);
    for (int y = 0; y < vp.height; ++y)
      for (int x = 0; x < vp.width; ++x) {
        const float z = at(out->aovs, "windowdepth", x, y);
        EXPECT_GE(z, 0.0f);
        EXPECT_LE(z, 1.0f);
      }
  }
  // An interior pixel: the same triangle, so the same depth but for snapping and float.
  const float zt = at(traced.aovs, "windowdepth", 16, 16), zr = at(raster.aovs, "windowdepth", 16, 16);
  EXPECT_LT(zt, 1.0f);
  EXPECT_GT(zt, 0.0f);
  EXPECT_NEAR(zr, zt, 1e-5);
  // And it is the window z of the eye-space point at the eye distance Z along the centre ray.
  const EyeRay ray = eyeRayThroughWindow(scene.camera, vp, 16.5, 15.5);
  const glm::dvec3 p = glm::normalize(ray.direction) * double(at(traced.aovs, "Z", 16, 16));
  EXPECT_NEAR(windowFromEye(scene.camera, vp, p).z, zt, 1e-6);
}

}  // namespace
}  // namespace shadelab::render
