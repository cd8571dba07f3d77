// raster::probeSample against raster::render: the probe's colour and primitive at a pixel
// centre are the rendered pixel's, on every pixel of gallery scenes (silhouettes, shared edges,
// back faces, fog, native polygons, the background) for every method and evaluation; edges
// through pixel centres follow the fill rule; barycentrics sum to 1 and reproduce the
// interpolated attributes; coversPoint agrees with the span walker.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "raster/pixel_probe.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::raster {
namespace {

Scene gallery(const std::string& name, const Viewport& vp) {
  LoadOptions lo;
  lo.viewport = vp;
  return loadScene(std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + name + ".gltf", lo);
}

// What the framebuffer holds at the probed sample: the fragment's colour or the cleared
// background, both as floats.
glm::vec3 probedColor(const PixelProbe& p) {
  return p.covered ? p.color : glm::vec3(p.background);
}

// Every pixel centre of `scene` under `o`: colour (exactly) and primid as render() gives them.
void expectProbeMatchesRender(const Scene& scene, RasterOptions o, const std::string& what) {
  o.aovs.primid = true;  // adds no attribute, so the render is the one the probe replays
  const RenderOutput out = render(scene, o);
  int mismatches = 0, covered = 0, background = 0;
  for (int j = 0; j < o.viewport.height; ++j)
    for (int i = 0; i < o.viewport.width; ++i) {
      const PixelProbe p = probeSample(scene, o, {i + 0.5, j + 0.5});
      ASSERT_TRUE(p.onSampleGrid);
      const glm::vec3 want(testing::pixel(out, i, j));  // floats in the image: exact
      const float id = testing::aov(out, "primid", i, j);
      const bool same = probedColor(p) == want && (p.covered ? float(p.winner.primid) == id : id == -1.0f);
      if (!same && ++mismatches <= 5)
        ADD_FAILURE() << what << " pixel (" << i << ", GL row " << j << "): probe " << probedColor(p).x << " "
                      << probedColor(p).y << " " << probedColor(p).z << " primid "
                      << (p.covered ? int(p.winner.primid) : -1) << ", render " << want.x << " " << want.y
                      << " " << want.z << " primid " << id;
      (p.covered ? covered : background)++;
    }
  EXPECT_EQ(mismatches, 0) << what;
  EXPECT_GT(covered, 0) << what;
  (void)background;
}

struct Case {
  std::string scene;
  int size;
};

TEST(PixelProbe, MatchesRenderOnEveryPixel) {
  const Case cases[] = {{"term-diffuse", 24},
                        {"two-side-on", 20},
                        {"orientation-quad-45", 20},
                        {"fog-linear", 20},
                        {"tvertex-patch-lit", 20}};
  for (const Case& c : cases) {
    const Viewport vp{c.size, c.size};
    const Scene scene = gallery(c.scene, vp);
    for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong})
      for (Evaluation ev : {Evaluation::Incremental, Evaluation::Direct}) {
        RasterOptions o = testing::options(vp.width, vp.height, sh);
        o.evaluation = ev;
        expectProbeMatchesRender(
            scene, o, c.scene + " shading " + std::to_string(int(sh)) + " eval " + std::to_string(int(ev)));
      }
  }
}

TEST(PixelProbe, MatchesRenderWithOtherOptions) {
  const Viewport vp{20, 20};
  const Scene quad = gallery("orientation-quad-45", vp);
  RasterOptions o = testing::options(vp.width, vp.height, Shading::Gouraud);
  o.polygons = PolygonMode::Triangulate;
  expectProbeMatchesRender(quad, o, "triangulated polygons");
  o = testing::options(vp.width, vp.height, Shading::Gouraud);
  o.interpolation = Interpolation::Screen;
  expectProbeMatchesRender(gallery("perspective-receding", vp), o, "screen interpolation");
  o = testing::options(vp.width, vp.height, Shading::Phong);
  o.subpixelBits = 1;
  expectProbeMatchesRender(gallery("tvertex-patch", vp), o, "coarse snapping");
}

// Two triangles sharing a vertical edge through pixel centres (x_w = 8.5) and a horizontal one
// (y_w = 4.5): the fill rule gives each centre on an edge to exactly one of them, and the probe
// must name the same one the render drew.
TEST(PixelProbe, EdgesThroughPixelCentresFollowTheFillRule) {
  Scene s = testing::emptyScene();
  testing::useOrthographic(s, 8.0, 8.0);  // 16x16 pixels: x_w = x_eye + 8
  s.state.lighting = false;
  const double z = -1.0;
  const double e = 0.5;  // window 8.5 is eye 0.5
  auto colour = [](double r, double g, double b) { return glm::dvec4(r, g, b, 1.0); };
  s.meshes.push_back(
      test::makeMesh({{-6.0, -3.5, z}, {e, -3.5, z}, {e, 6.0, z}, {6.0, -3.5, z}, {6.0, 6.0, z}},
                     {0, 1, 2, 1, 3, 4, 1, 4, 2}, {},
                     {colour(1, 0, 0), colour(0, 1, 0), colour(0, 0, 1), colour(1, 1, 0), colour(0, 1, 1)}));
  for (Shading sh : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    const RasterOptions o = testing::options(16, 16, sh);
    expectProbeMatchesRender(s, o, "shared edges, shading " + std::to_string(int(sh)));
    // The centre (8.5, 4.5) lies on the vertex the three triangles share.
    const PixelProbe p = probeSample(s, o, {8.5, 4.5});
    EXPECT_TRUE(p.covered);
    EXPECT_EQ(p.fragments.size(), 1u);
  }
}

TEST(PixelProbe, BarycentricsSumToOneAndReproduceTheVertexValues) {
  const Viewport vp{24, 24};
  const Scene scene = gallery("term-diffuse", vp);
  for (Interpolation in : {Interpolation::Perspective, Interpolation::Screen})
    for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
      RasterOptions o = testing::options(vp.width, vp.height, sh);
      o.interpolation = in;
      o.evaluation = Evaluation::Direct;
      int checked = 0;
      for (int j = 0; j < vp.height; j += 3)
        for (int i = 0; i < vp.width; i += 3)
          for (const glm::dvec2 at : {glm::dvec2(i + 0.5, j + 0.5), glm::dvec2(i + 0.25, j + 0.8)}) {
            const PixelProbe p = probeSample(scene, o, at);
            if (!p.covered) continue;
            ASSERT_TRUE(p.hasBarycentrics);
            ASSERT_EQ(p.vertices.size(), 3u);
            const glm::dvec3 b =
                in == Interpolation::Perspective ? p.perspectiveBarycentric : p.screenBarycentric;
            EXPECT_NEAR(p.screenBarycentric.x + p.screenBarycentric.y + p.screenBarycentric.z, 1.0, 1e-12);
            EXPECT_NEAR(b.x + b.y + b.z, 1.0, 1e-12);
            for (int k = 0; k < 3; ++k) EXPECT_GE(p.screenBarycentric[k], -1e-9);
            auto mix = [&](auto get) {
              return b.x * get(p.vertices[0]) + b.y * get(p.vertices[1]) + b.z * get(p.vertices[2]);
            };
            const glm::dvec3 sb = p.screenBarycentric;
            EXPECT_NEAR(sb.x * p.vertices[0].z + sb.y * p.vertices[1].z + sb.z * p.vertices[2].z, p.depth,
                        1e-9);
            if (sh == Shading::Gouraud) {
              const glm::dvec3 c =
                  mix([&](const ProbeVertex& v) { return p.backFaceColors ? v.colorBack : v.colorFront; });
              for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], p.interpolatedColor[k], 1e-9);
            } else {
              const glm::dvec3 q = mix([](const ProbeVertex& v) { return v.pEye; });
              for (int k = 0; k < 3; ++k) EXPECT_NEAR(q[k], p.pEye[k], 1e-9);
            }
            ++checked;
          }
      EXPECT_GT(checked, 20);
    }
}

TEST(PixelProbe, FractionalPointsAreEvaluatedWhereTheyAre) {
  const Viewport vp{24, 24};
  const Scene scene = gallery("term-diffuse", vp);
  RasterOptions o = testing::options(vp.width, vp.height, Shading::Gouraud);
  o.evaluation = Evaluation::Direct;
  const PixelProbe centre = probeSample(scene, o, {12.5, 12.5});
  const PixelProbe off = probeSample(scene, o, {12.25, 12.5});
  ASSERT_TRUE(centre.covered && off.covered);
  EXPECT_TRUE(centre.onSampleGrid);
  EXPECT_FALSE(off.onSampleGrid);
  EXPECT_EQ(off.window, glm::dvec2(12.25, 12.5));
  // Off the grid the plane is evaluated at the point itself: at 12.25 the depth differs.
  EXPECT_NE(off.depth, centre.depth);
  // A point on a pixel's edge is still a point: covered by one primitive, not both.
  const PixelProbe edge = probeSample(scene, o, {12.0, 12.0});
  EXPECT_TRUE(edge.covered);
  EXPECT_THROW(probeSample(scene, o, {24.0, 1.0}), InputError);
  EXPECT_THROW(probeSample(scene, o, {-0.01, 1.0}), InputError);
}

TEST(PixelProbe, NoCoverageShowsTheBackground) {
  const Viewport vp{24, 24};
  const Scene scene = gallery("term-diffuse", vp);
  const PixelProbe p = probeSample(scene, testing::options(vp.width, vp.height), {0.5, 0.5});
  EXPECT_FALSE(p.covered);
  EXPECT_TRUE(p.fragments.empty());
  EXPECT_EQ(p.background, scene.state.background);
}

// coversPoint at sample centres, exact (scale 0) and through the quantised path (scale
// kProbeScaleBits), agrees with SpanWalker on random snapped triangles, edges on centres included.
TEST(PixelProbe, CoversPointAgreesWithTheSpanWalker) {
  std::mt19937 rng(7);
  SampleGrid g;
  g.width = 12;
  g.height = 12;
  g.k = 1;
  g.subpixelBits = 1;  // coarse: many edges through sample centres
  std::uniform_int_distribution<int> coord(-4, 28);
  int checked = 0, inside = 0;
  for (int t = 0; t < 400; ++t) {
    FixedPoint v[3];
    for (FixedPoint& p : v) p = {g.snap(coord(rng) * 0.5), g.snap(coord(rng) * 0.5)};
    Int128 area = twiceSignedArea(v, 3);
    if (area == 0) continue;
    if (area < 0) std::swap(v[1], v[2]);
    SpanWalker walker(g, v, 3);
    for (int r = 0; r < g.rows(); ++r) {
      const Span s = (r >= walker.firstRow() && r <= walker.lastRow()) ? walker.span(r) : Span{};
      for (int c = 0; c < g.columns(); ++c) {
        const bool want = c >= s.begin && c < s.end;
        const Int128 u = g.halfSampleUnits();
        const Int128 px = (2 * Int128(c) + 1) * u, py = (2 * Int128(r) + 1) * u;
        ASSERT_EQ(coversPoint(v, 3, px, py, 0), want) << t << " " << c << " " << r;
        ASSERT_EQ(coversPoint(v, 3, px << kProbeScaleBits, py << kProbeScaleBits, kProbeScaleBits), want);
        ++checked;
        inside += want;
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(checked, 10000);
}

}  // namespace
}  // namespace shadelab::raster
