// Interpolation: perspective-correct against the exact eye-space parameter, screen-affine
// against the analytic worst-case error, and the float drift of incremental evaluation against
// the direct plane equations over 16k-sample spans.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "raster/rasterizer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

using namespace testing;
using namespace test;  // tests/support/scene_builders.h

// A floor strip y = -0.3, x in [-0.3, 0.3], from depth w0 (red 0) to depth w1 (red 1).
Scene recedingStrip(double w0, double w1) {
  Scene s = emptyScene();
  s.camera.aspectRatio = 1.0;  // square frustum on a tall image: the strip fills the middle column
  s.state.lighting = false;
  s.meshes.push_back(makeMesh({{-0.3, -0.3, -w0}, {0.3, -0.3, -w0}, {0.3, -0.3, -w1}, {-0.3, -0.3, -w1}},
                              {0, 1, 2, 0, 2, 3}, {},
                              {{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}}));
  return s;
}

struct ColumnErrors {
  double maxError = 0.0;
  int samples = 0;
};

// Red along the middle column against the exact eye-space parameter of the ray's hit.
ColumnErrors columnErrors(const Scene& s, const RenderOutput& out, const Viewport& vp, double w0, double w1) {
  ColumnErrors e;
  const int i = vp.width / 2;
  for (int j = 0; j < vp.height; ++j) {
    const EyeRay ray = eyeRayThroughWindow(s.camera, vp, i + 0.5, j + 0.5);
    if (!(ray.direction.y < 0)) continue;
    const double t = -0.3 / ray.direction.y;
    const double depth = -(ray.origin + t * ray.direction).z;
    if (depth <= w0 * 1.001 || depth >= w1 * 0.999) continue;
    const double exact = (depth - w0) / (w1 - w0);
    e.maxError = std::max(e.maxError, std::abs(pixel(out, i, j).x - exact));
    ++e.samples;
  }
  return e;
}

TEST(Interpolation, PerspectiveCorrectMatchesTheEyeSpaceParameter) {
  const double w0 = 1.5, w1 = 12.0;
  const Scene s = recedingStrip(w0, w1);
  for (Evaluation ev : {Evaluation::Direct, Evaluation::Incremental}) {
    RasterOptions o = options(64, 512);
    o.evaluation = ev;
    // 16 subpixel bits: the snapped vertices move by < 2^-17 pixel, so what is measured is the
    // interpolation, not the snapping (8 bits move the ends enough for ~1e-4 here).
    o.subpixelBits = 16;
    const RenderOutput out = render(s, o);
    const ColumnErrors e = columnErrors(s, out, o.viewport, w0, w1);
    EXPECT_GT(e.samples, 80);
    // Direct: double planes, float colour storage. Incremental: float DDA over < 512 rows.
    std::printf("perspective %s: max error against the eye-space parameter %.3g\n",
                ev == Evaluation::Direct ? "direct" : "incremental", e.maxError);
    EXPECT_LT(e.maxError, ev == Evaluation::Direct ? 2e-6 : 2e-5) << int(ev);
  }
}

// For a segment with end depths w0, w1 (r = w1 / w0) the screen-affine parameter s and the
// true parameter t differ by at most (sqrt(r) - 1) / (sqrt(r) + 1), reached inside the segment.
TEST(Interpolation, ScreenErrorIsTheAnalyticWorstCase) {
  for (double r : {2.0, 8.0, 30.0}) {
    const double w0 = 1.5, w1 = w0 * r;
    const Scene s = recedingStrip(w0, w1);
    RasterOptions o = options(64, 1024);
    o.interpolation = Interpolation::Screen;
    o.evaluation = Evaluation::Direct;
    const RenderOutput out = render(s, o);
    const ColumnErrors e = columnErrors(s, out, o.viewport, w0, w1);
    const double bound = (std::sqrt(r) - 1.0) / (std::sqrt(r) + 1.0);
    std::printf("r = %g: screen max error %.6f, analytic %.6f (%d samples)\n", r, e.maxError, bound,
                e.samples);
    EXPECT_LE(e.maxError, bound + 1e-5);
    EXPECT_GE(e.maxError, bound - 2e-3);
  }
}

// Incremental float evaluation against direct double evaluation on spans of 16384 samples.
// Stated bound: each float addition rounds by at most half an ulp of the running value, so
// after n steps the drift is below n * 2^-24 * max|q| (about 1e-3 for n = 16384 and values in
// [0, 1]), plus the start's rounding. The measured drift is printed.
TEST(Interpolation, IncrementalDriftOverLongSpansIsBounded) {
  const int width = 16384, height = 4;
  for (Interpolation in : {Interpolation::Screen, Interpolation::Perspective})
    for (bool receding : {false, true}) {
      Scene s = emptyScene();
      s.state.lighting = false;
      // Spans the whole width (visible half-width at depth 1 is aspect * tan(22.5 deg) = 848).
      const double zr = receding ? -3.0 : -1.0;
      s.meshes.push_back(makeMesh({{-1000, -1, -1}, {1000, -1, zr}, {1000, 1, zr}, {-1000, 1, -1}},
                                  {0, 1, 2, 0, 2, 3}, {},
                                  {{0, 0.3, 1, 1}, {1, 0.3, 0, 1}, {1, 0.7, 0, 1}, {0, 0.7, 1, 1}}));
      RasterOptions o = options(width, height);
      o.interpolation = in;
      o.evaluation = Evaluation::Direct;
      const RenderOutput direct = render(s, o);
      o.evaluation = Evaluation::Incremental;
      const RenderOutput incremental = render(s, o);
      double drift = 0.0;
      int covered = 0;
      for (std::size_t i = 0; i < direct.color.data().size(); ++i) {
        drift = std::max(drift, double(std::abs(direct.color.data()[i] - incremental.color.data()[i])));
        covered += direct.color.data()[i] != 0.0f;
      }
      std::printf("%s%s: max |incremental - direct| over 16384-sample spans = %.3g\n",
                  in == Interpolation::Screen ? "screen" : "perspective", receding ? ", receding" : "",
                  drift);
      EXPECT_GT(covered, width * height);  // the spans do run the whole width
      EXPECT_LE(drift, 16384.0 * std::ldexp(1.0, -24) + 1e-6);
      EXPECT_GT(drift, 0.0);  // float accumulation does drift: the test measures something
    }
}

}  // namespace
}  // namespace shadelab::raster
