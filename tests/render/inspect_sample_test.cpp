// The front door's rasterizer explanation of a sample (inspectRasterSample): its colour is the
// rendered pixel's and its ground truth the traced pixel's, and a trace request or a point
// outside the image is refused.
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "src/core/camera/camera.h"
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
  return r;
}

TEST(inspect_raster_sample, MatchesTheRenderedImagesAndTheTruth) {
  const Viewport vp{24, 24};
  const Scene scene = sphere(vp);
  for (Method m : {Method::Flat, Method::Gouraud, Method::Phong}) {
    const Request r = request(m, vp);
    const RenderOutput raster = render(scene, r);
    const RenderOutput truth = render(scene, request(Method::Trace, vp));  // the tracer's defaults
    for (const auto& [x, fileRow] :
         {std::pair{12, 12}, std::pair{0, 0}, std::pair{5, 12}, std::pair{18, 7}}) {
      const int glRow = fileRowFromGlRow(fileRow, vp.height);
      const RasterSampleReport rep = inspectRasterSample(scene, r, x + 0.5, glRow + 0.5);
      const float* want = raster.color.pixel(x, fileRow);
      const glm::vec3 got = rep.probe.covered ? rep.probe.color : glm::vec3(rep.probe.background);
      const float* trueColor = truth.color.pixel(x, fileRow);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(got[c], want[c]) << methodName(m) << " " << x << "," << fileRow;
        EXPECT_EQ(rep.truth.color[c], trueColor[c]) << methodName(m) << " " << x << "," << fileRow;
      }
    }
  }
  EXPECT_THROW(inspectRasterSample(scene, request(Method::Trace, vp), 1.5, 1.5), InputError);
  EXPECT_THROW(inspectRasterSample(scene, request(Method::Gouraud, vp), 24.5, 1.5), InputError);
}

}  // namespace
}  // namespace shadelab::render
