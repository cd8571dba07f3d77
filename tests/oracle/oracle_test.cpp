// shadelab's scanline rasterizer against Mesa's fixed-function GL on the oracle scenes.
//
// For each scene and for flat and Gouraud shading (perspective-correct interpolation, one
// sample per pixel), both images are quantised to 8 bits and judged pixel by pixel by where the
// pixel lies relative to the scene's edges, projected to window coordinates as the rasterizer's
// set-up does (clipped, snapped; classifyPixels):
//  * a pixel whose centre is farther than one pixel from every projected edge must agree within
//    one step on every channel: only shading decides it (background pixels included);
//  * a pixel within one pixel of an edge may belong to another primitive (snapping and float
//    vertex arithmetic differ between implementations): those that differ by more than one step
//    are counted, printed and bounded, at most kNearEdgeShare of the pixels that either image
//    covers (pixels neither covers do not count toward the share);
//  * a pixel whose centre lies exactly on an edge goes to whichever polygon the fill rule picks
//    (GL 2.1 section 3.5.1 leaves the choice to the implementation): counted and printed; that
//    that the rasterizer can pick the driver's, and by default llvmpipe's, is
//    FillRuleOwnsTheSameEdgePixelsAsMesa.
// The bound holds on llvmpipe and softpipe (GALLIUM_DRIVER=softpipe; its fill rule differs, so
// its on-edge pixels do). On failure the worst pixels are printed and the two images and a
// difference image are written side by side to oracle_evidence/ in the test's build folder.
//
// Also here: Mesa-only checks on the same scenes (they draw, they are not empty, the strips and
// fans expanded to triangles draw exactly as GL's own strips and fans). Mesa's frame time is a
// benchmark, tests/bench/mesa_bench.cpp.
#include <gtest/gtest.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "src/core/image/image_io.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"
#include "tests/support/scene_builders.h"
#include "tests/oracle/probe_scenes.h"
#include "raster/rasterizer.h"
#include "raster/scene_traversal.h"
#include "raster/vertex_stage.h"

namespace shadelab::oracle {

using namespace test;  // tests/support/scene_builders.h

namespace {

struct Agreement {
  long pixels = 0, agreeing = 0, exact = 0;
  int maxDiff = 0;
  double fraction() const { return pixels ? double(agreeing) / double(pixels) : 0.0; }
};

int channelDiff(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c)
    d = std::max(d, std::abs(int(quantize8(a.at(x, y, c))) - int(quantize8(b.at(x, y, c)))));
  return d;
}

Agreement compare(const Image& a, const Image& b) {
  Agreement r;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const int d = channelDiff(a, b, x, y);
      ++r.pixels;
      if (d <= 1) ++r.agreeing;
      if (d == 0) ++r.exact;
      r.maxDiff = std::max(r.maxDiff, d);
    }
  return r;
}

// ---- where a pixel lies: on a projected edge, within a pixel of one, or inside ----

enum class Where : std::uint8_t { Inside, NearEdge, OnEdge };

// Every edge of every primitive the rasterizer sets up for `options`, as set-up leaves it:
// clipped, mapped to window coordinates and snapped (raster/setup.h), collected by the scene
// traversal's set-up hook (raster/scene_traversal.h) with no band scanned. Kept: the primitives
// it draws, and those it does not draw (culled back faces, zero area, no sample covered) that
// are thin enough, inradius below a pixel, that another implementation's arithmetic may draw
// them: every pixel such a primitive covers is within a pixel of its edges. (A slot of set-up
// reused after a primitive was clipped away keeps an earlier primitive of the same scene, whose
// edges are real ones.)
struct EdgeSegment {
  raster::RasterVertex a, b;
};

struct NoSink {
  template <typename Q>
  void sample(const raster::Primitive&, int, int, const Q*) {}
};

struct EdgeCollector {
  std::vector<EdgeSegment>* edges;
  bool wantsBand(int) const { return false; }
  NoSink makeSink(int) { return {}; }
  void setUp(const raster::Primitive& p) {
    const std::size_t n = p.vertices.size();
    if (n < 2) return;
    if (!p.visible()) {
      double twiceArea = 0, perimeter = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const raster::RasterVertex &a = p.vertices[i], &b = p.vertices[(i + 1) % n];
        twiceArea += a.x * b.y - b.x * a.y;
        perimeter += std::hypot(b.x - a.x, b.y - a.y);
      }
      if (!(std::abs(twiceArea) < perimeter)) return;  // inradius 2A / perimeter >= 1 pixel
    }
    for (std::size_t i = 0; i < n; ++i) edges->push_back({p.vertices[i], p.vertices[(i + 1) % n]});
  }
};

// Per pixel (file rows): OnEdge where its centre lies exactly on a snapped edge (the fill rule
// decides the owner, GL 2.1 section 3.5.1 leaves it to the implementation), NearEdge where the
// centre is within one pixel of an edge (an implementation's own snapping and float vertex
// arithmetic may move the edge across it), Inside elsewhere.
std::vector<Where> classifyPixels(const Scene& scene, const raster::RasterOptions& drawn) {
  raster::RasterOptions options = drawn;
  options.spp = 1;
  options.progress = false;
  // Mesa draws polygons as their fans: their diagonals are edges for it.
  options.polygons = raster::PolygonMode::Triangulate;
  const raster::SampleGrid grid = raster::sampleGridOf(options);
  std::vector<EdgeSegment> edges;
  EdgeCollector collector{&edges};
  const raster::VertexStage stage(scene, options);
  raster::traverseScene(scene, options, stage, collector);

  const int w = options.viewport.width, h = options.viewport.height;
  std::vector<Where> where(std::size_t(w) * std::size_t(h), Where::Inside);
  const std::int64_t half = grid.halfSampleUnits();  // a pixel centre is (2 i + 1) half units
  for (const EdgeSegment& e : edges) {
    const double dx = e.b.x - e.a.x, dy = e.b.y - e.a.y, length2 = dx * dx + dy * dy;
    const int i0 = std::max(0, int(std::floor(std::min(e.a.x, e.b.x) - 1.5)));
    const int i1 = std::min(w - 1, int(std::ceil(std::max(e.a.x, e.b.x) + 0.5)));
    const int j0 = std::max(0, int(std::floor(std::min(e.a.y, e.b.y) - 1.5)));
    const int j1 = std::min(h - 1, int(std::ceil(std::max(e.a.y, e.b.y) + 0.5)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = i + 0.5 - e.a.x, py = j + 0.5 - e.a.y;
        const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
        const double ex = px - t * dx, ey = py - t * dy;
        if (ex * ex + ey * ey > 1.0) continue;
        Where& cell = where[std::size_t(fileRowFromGlRow(j, h)) * std::size_t(w) + std::size_t(i)];
        // Exactly on the snapped edge (its ends included): the edge function at the centre is 0
        // and the centre lies between the ends, in integers.
        const raster::Int128 cx = (2 * raster::Int128(i) + 1) * half - e.a.fixed.x,
                             cy = (2 * raster::Int128(j) + 1) * half - e.a.fixed.y;
        const raster::Int128 ux = e.b.fixed.x - e.a.fixed.x, uy = e.b.fixed.y - e.a.fixed.y;
        const raster::Int128 along = ux * cx + uy * cy;
        if (ux * cy - uy * cx == 0 && along >= 0 && along <= ux * ux + uy * uy)
          cell = Where::OnEdge;
        else if (cell == Where::Inside)
          cell = Where::NearEdge;
      }
  }
  return where;
}

// Pixels Mesa covers: its image with the scene's background and with the complementary one
// agree exactly where geometry is drawn and differ where the clear colour shows.
std::vector<char> mesaCoverage(const Scene& scene, const Viewport& vp, bool flat, const Image& mesa) {
  Scene other = scene;
  other.state.background = glm::dvec3(1.0) - scene.state.background;
  const Image cleared = renderWithMesa(other, vp, flat);
  std::vector<char> covered(std::size_t(vp.width) * std::size_t(vp.height));
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x)
      covered[std::size_t(y) * std::size_t(vp.width) + std::size_t(x)] =
          channelDiff(mesa, cleared, x, y) == 0;
  return covered;
}

// The rule, per pixel of the two 8-bit images:
//  * every pixel farther than one pixel from every projected edge agrees within one step on
//    every channel (8-bit rounding of the same colour; GL 2.1 section 2.14.9 rounds to nearest),
//    background included: nothing but shading decides those pixels;
//  * the pixels within a pixel of an edge may differ (whose fragment it is: snapping and float
//    vertex arithmetic, section 2.1.1 and 3.5.1), but those that do are counted, printed and
//    bounded: at most kNearEdgeShare of the covered pixels (background, covered in neither
//    image, does not count);
//  * the pixels whose centre lies exactly on an edge belong to whichever polygon the
//    implementation's fill rule picks (section 3.5.1): counted and printed, not bounded.
// Measured on Mesa 22.3 (every oracle and probe scene, flat and Gouraud): no inside pixel
// beyond one step on either driver; near-edge pixels beyond one step: none on llvmpipe (same
// fill rule and 8 subpixel bits as the rasterizer), at most 0.03% of the covered pixels on
// softpipe (11 of 36972). The bound leaves a factor of three over softpipe.
constexpr double kNearEdgeShare = 0.001;

struct EdgeRule {
  long pixels = 0, covered = 0, near = 0, on = 0;
  long insideOff = 0, nearOff = 0, onOff = 0;  // more than one step apart
  int insideMax = 0, nearMax = 0;
  double nearShare() const { return covered ? double(nearOff) / double(covered) : 0.0; }
  bool passes() const { return insideOff == 0 && nearShare() <= kNearEdgeShare; }
};

EdgeRule judge(const Image& ours, const Image& mesa, const std::vector<Where>& where,
               const std::vector<char>& coveredOurs, const std::vector<char>& coveredMesa) {
  EdgeRule r;
  for (int y = 0; y < ours.height(); ++y)
    for (int x = 0; x < ours.width(); ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(ours.width()) + std::size_t(x);
      const int d = channelDiff(ours, mesa, x, y);
      ++r.pixels;
      r.covered += coveredOurs[i] || coveredMesa[i];
      switch (where[i]) {
        case Where::Inside:
          r.insideOff += d > 1;
          r.insideMax = std::max(r.insideMax, d);
          break;
        case Where::NearEdge:
          ++r.near;
          r.nearOff += d > 1;
          r.nearMax = std::max(r.nearMax, d);
          break;
        case Where::OnEdge:
          ++r.on;
          r.onOff += d > 1;
          break;
      }
    }
  return r;
}

// shadelab | Mesa | difference (black: equal; grey: 1/255; red ramp: larger, x8).
void writeEvidence(const std::string& stem, const Image& ours, const Image& mesa) {
  const int w = ours.width(), h = ours.height();
  Image side = Image::rgb(3 * w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = channelDiff(ours, mesa, x, y);
      for (int c = 0; c < 3; ++c) {
        side.at(x, y, c) = ours.at(x, y, c);
        side.at(w + x, y, c) = mesa.at(x, y, c);
      }
      float* p = side.pixel(2 * w + x, y);
      if (d == 1)
        p[0] = p[1] = p[2] = 0.25f;
      else if (d > 1)
        p[0] = std::min(1.0f, 0.3f + float(d) * 8.0f / 255.0f);
    }
  std::filesystem::create_directories("oracle_evidence");
  writeImage("oracle_evidence/" + stem + "_raster.png", ours);
  writeImage("oracle_evidence/" + stem + "_mesa.png", mesa);
  writeImage("oracle_evidence/" + stem + "_raster_mesa_diff.png", side);
  std::printf("evidence: %s/oracle_evidence/%s_raster_mesa_diff.png\n",
              std::filesystem::current_path().c_str(), stem.c_str());
}

// The worst differing pixels, of those `where` selects (all when null).
void printWorstPixels(const Image& ours, const Image& mesa, int count,
                      const std::vector<Where>* where = nullptr, Where only = Where::Inside) {
  struct P {
    int d, x, y;
  };
  std::vector<P> all;
  for (int y = 0; y < ours.height(); ++y)
    for (int x = 0; x < ours.width(); ++x)
      if (!where || (*where)[std::size_t(y) * std::size_t(ours.width()) + std::size_t(x)] == only)
        if (int d = channelDiff(ours, mesa, x, y); d > 1) all.push_back({d, x, y});
  std::stable_sort(all.begin(), all.end(), [](const P& a, const P& b) { return a.d > b.d; });
  for (std::size_t i = 0; i < std::min<std::size_t>(all.size(), std::size_t(count)); ++i) {
    const P& p = all[i];
    auto q = [&](const Image& im, int c) { return int(quantize8(im.at(p.x, p.y, c))); };
    std::printf("  pixel (%d, file row %d): shadelab (%d,%d,%d) Mesa (%d,%d,%d) diff %d\n", p.x, p.y,
                q(ours, 0), q(ours, 1), q(ours, 2), q(mesa, 0), q(mesa, 1), q(mesa, 2), p.d);
  }
}

// The scene drawn by the rasterizer with `options` and by Mesa, judged by the edge rule; prints
// the figures, and on failure the worst pixels and the evidence.
EdgeRule judgeAgainstMesa(const std::string& label, const Scene& scene, raster::RasterOptions options,
                          bool flat, const raster::RasterOptions* edgesFrom = nullptr) {
  options.aovs.coverage = true;
  const RenderOutput out = raster::render(scene, options);
  const Image mesa = renderWithMesa(scene, options.viewport, flat);
  const int w = options.viewport.width, h = options.viewport.height;
  std::vector<char> ours(std::size_t(w) * std::size_t(h));
  const int cov = out.aovs.channelIndex("coverage");
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      ours[std::size_t(y) * std::size_t(w) + std::size_t(x)] = out.aovs.at(x, y, cov) > 0;
  const std::vector<Where> where = classifyPixels(scene, edgesFrom ? *edgesFrom : options);
  const EdgeRule r = judge(out.color, mesa, where, ours, mesaCoverage(scene, options.viewport, flat, mesa));
  std::printf(
      "[%s] %ld covered of %ld; inside edges: %ld off by >1/255 (max %d); within a pixel of an edge: %ld "
      "pixels, %ld off (%.3f%% of covered, max %d); on an edge: %ld pixels, %ld off\n",
      label.c_str(), r.covered, r.pixels, r.insideOff, r.insideMax, r.near, r.nearOff, 100.0 * r.nearShare(),
      r.nearMax, r.on, r.onOff);
  if (!r.passes()) {
    printWorstPixels(out.color, mesa, 12, &where, r.insideOff ? Where::Inside : Where::NearEdge);
    writeEvidence(label, out.color, mesa);
  }
  return r;
}

class oracle_raster_vs_mesa : public testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(oracle_raster_vs_mesa, AgreesInsideEdgesAndBoundsEdgePixels) {
  const auto& [name, flat] = GetParam();
  const std::vector<OracleScene> scenes = oracleScenes();
  const auto it =
      std::find_if(scenes.begin(), scenes.end(), [&](const OracleScene& s) { return s.name == name; });
  ASSERT_NE(it, scenes.end());
  raster::RasterOptions options;
  options.viewport = it->viewport;
  options.shading = flat ? raster::Shading::Flat : raster::Shading::Gouraud;
  options.interpolation = raster::Interpolation::Perspective;
  options.spp = 1;
  options.progress = false;
  // Mesa draws a polygon as its fan triangles (as it draws GL_POLYGON); so does the oracle, from
  // Mesh::triangles. The rasterizer's native polygons: oracle_raster_vs_mesa_known below.
  options.polygons = raster::PolygonMode::Triangulate;
  const EdgeRule r = judgeAgainstMesa(name + (flat ? "_flat" : "_gouraud"), it->scene, options, flat);
  EXPECT_EQ(r.insideOff, 0) << name << (flat ? " flat" : " gouraud")
                            << ": pixels away from every edge differ";
  EXPECT_LE(r.nearShare(), kNearEdgeShare) << name << (flat ? " flat" : " gouraud");
  EXPECT_GT(r.covered, r.pixels / 20) << name << ": the scene covers a good part of the image";
}

std::vector<std::string> sceneNames() {
  std::vector<std::string> names;
  for (const OracleScene& s : oracleScenes()) names.push_back(s.name);
  return names;
}

std::string paramName(const testing::TestParamInfo<oracle_raster_vs_mesa::ParamType>& info) {
  return std::get<0>(info.param) + (std::get<1>(info.param) ? "_flat" : "_gouraud");
}

INSTANTIATE_TEST_SUITE_P(oracle, oracle_raster_vs_mesa,
                         testing::Combine(testing::ValuesIn(sceneNames()), testing::Bool()), paramName);

// Edges exactly through pixel centres: a quarter of the scene's pixels are decided by the fill
// rule alone (GL 2.1 section 3.5.1 leaves the owner of a shared edge's samples to the
// implementation). The driver's rule must be one of the rasterizer's two ownerships
// (raster/scanline.h), pixel for pixel, and on llvmpipe the default one: llvmpipe gives the
// samples to left and bottom edges, softpipe (into OSMesa's buffer) to right and top ones.
TEST(oracle_raster_vs_mesa, FillRuleOwnsTheSameEdgePixelsAsMesa) {
  OracleScene o;
  for (const OracleScene& s : oracleScenes())
    if (s.name == "fill_rule_pixel_centre_edges") o = s;
  ASSERT_FALSE(o.scene.meshes.empty());
  const Image mesa = renderWithMesa(o.scene, o.viewport, true);
  std::vector<raster::EdgeOwnership> matching;
  for (raster::EdgeOwnership ownership :
       {raster::EdgeOwnership::LeftBottom, raster::EdgeOwnership::RightTop}) {
    raster::RasterOptions options;
    options.viewport = o.viewport;
    options.shading = raster::Shading::Flat;
    options.ownership = ownership;
    options.progress = false;
    const bool leftBottom = ownership == raster::EdgeOwnership::LeftBottom;
    const Image ours = raster::render(o.scene, options).color;
    const Agreement a = compare(ours, mesa);
    std::printf("[fill rule %s vs %s] %ld of %ld pixels within 1/255\n",
                leftBottom ? "left-bottom" : "right-top", mesaDescription().c_str(), a.agreeing, a.pixels);
    if (a.agreeing == a.pixels) matching.push_back(ownership);  // within 1/255: 8-bit rounding
    if (leftBottom && a.agreeing != a.pixels) writeEvidence("fill_rule_left_bottom", ours, mesa);
  }
  ASSERT_EQ(matching.size(), 1u) << "the driver's fill rule is neither of the rasterizer's ownerships";
  if (mesaDescription().find("llvmpipe") != std::string::npos) {
    EXPECT_EQ(matching[0], raster::RasterOptions{}.ownership) << "the default ownership must be llvmpipe's";
  }
}

// Native polygons (the rasterizer's default) against Mesa's fan: flat shading takes the first
// vertex either way and must agree; Gouraud interpolation over a polygon is the
// implementation's choice in GL 2.1, so that figure is printed, not required.
TEST(oracle_raster_vs_mesa_known, NativePolygonsAgreeFlatAndDifferGouraud) {
  OracleScene o;
  for (const OracleScene& s : oracleScenes())
    if (s.name == "polygons_native_vs_fan") o = s;
  ASSERT_FALSE(o.scene.meshes.empty());
  for (bool flat : {true, false}) {
    raster::RasterOptions options;
    options.viewport = o.viewport;
    options.shading = flat ? raster::Shading::Flat : raster::Shading::Gouraud;
    options.polygons = raster::PolygonMode::Native;
    options.progress = false;
    if (flat) {
      const EdgeRule r = judgeAgainstMesa("native_polygons_flat", o.scene, options, true);
      EXPECT_EQ(r.insideOff, 0);
      EXPECT_LE(r.nearShare(), kNearEdgeShare);
    } else {
      const Agreement a =
          compare(raster::render(o.scene, options).color, renderWithMesa(o.scene, o.viewport, false));
      std::printf("[native polygons vs Mesa's fan, gouraud] %.4f%% of pixels within 1/255, max diff %d/255\n",
                  100.0 * a.fraction(), a.maxDiff);
    }
  }
}

// The random probe scenes of mesa_model_test.cpp (every light type, attenuation, spots, local
// viewer, two-sided lighting with back faces, colour material in every mode and face, the glTF
// rule, unlit, normalize off, the three fogs), drawn whole by the rasterizer and by Mesa.
TEST(oracle_raster_vs_mesa_probes, RandomFixedFunctionStatesAgreeInsideEdges) {
  struct Named {
    const char* name;
    ProbeConfig config;
  };
  std::vector<Named> configs;
  auto add = [&](const char* name, auto setup) {
    ProbeConfig c;
    setup(c);
    configs.push_back({name, c});
  };
  add("directional", [](ProbeConfig& c) { c.directional = 3; });
  add("point_attenuation", [](ProbeConfig& c) {
    c.point = 3;
    c.attenuation = true;
  });
  add("spot", [](ProbeConfig& c) {
    c.spot = 4;
    c.attenuation = true;
  });
  add("local_viewer", [](ProbeConfig& c) {
    c.directional = 1;
    c.point = 2;
    c.localViewer = true;
  });
  add("two_side", [](ProbeConfig& c) {
    c.directional = 1;
    c.point = 2;
    c.twoSide = true;
    c.backFacing = true;
    c.emission = true;
  });
  add("color_material", [](ProbeConfig& c) {
    c.point = 2;
    c.vertexColors = true;
    c.colorMaterial = true;
    c.twoSide = true;
    c.backFacing = true;
  });
  add("gltf_rule", [](ProbeConfig& c) {
    c.directional = 2;
    c.vertexColors = true;
    c.gltfRule = true;
    c.twoSide = true;
    c.backFacing = true;
  });
  add("unlit", [](ProbeConfig& c) {
    c.lighting = false;
    c.vertexColors = true;
  });
  add("unnormalized", [](ProbeConfig& c) {
    c.directional = 1;
    c.point = 2;
    c.unnormalized = true;
  });
  add("fog_exp2", [](ProbeConfig& c) {
    c.directional = 1;
    c.point = 1;
    c.fog = FogMode::Exp2;
  });
  add("everything", [](ProbeConfig& c) {
    c.directional = 2;
    c.point = 3;
    c.spot = 3;
    c.attenuation = true;
    c.localViewer = true;
    c.twoSide = true;
    c.backFacing = true;
    c.vertexColors = true;
    c.colorMaterial = true;
    c.emission = true;
    c.fog = FogMode::Exp;
  });
  Random r(4242);
  for (const Named& n : configs)
    for (int k = 0; k < 3; ++k) {
      std::vector<Probe> probes;
      const Scene s = probeScene(r, n.config, &probes);
      for (bool flat : {true, false}) {
        raster::RasterOptions options;
        options.viewport = Viewport{kSize, kSize};
        options.shading = flat ? raster::Shading::Flat : raster::Shading::Gouraud;
        options.interpolation = raster::Interpolation::Perspective;
        options.spp = 1;
        options.progress = false;
        const std::string label =
            std::string("probes_") + n.name + "_" + std::to_string(k) + (flat ? "_flat" : "_gouraud");
        const EdgeRule rule = judgeAgainstMesa(label, s, options, flat);
        EXPECT_EQ(rule.insideOff, 0) << label << ": pixels away from every edge differ";
        EXPECT_LE(rule.nearShare(), kNearEdgeShare) << label;
      }
    }
}

// The rule can fail, and then leaves its evidence: the rasterizer's flat shading against Mesa's
// Gouraud shading of the same scene differs inside triangles.
TEST(oracle_scenes, ComparisonFailsAndLeavesEvidenceOnDifferentImages) {
  const OracleScene s = oracleScenes()[0];
  raster::RasterOptions options;
  options.viewport = s.viewport;
  options.shading = raster::Shading::Flat;
  options.polygons = raster::PolygonMode::Triangulate;
  options.progress = false;
  const EdgeRule r = judgeAgainstMesa("selftest_flat_vs_gouraud", s.scene, options, /*flat=*/false);
  EXPECT_FALSE(r.passes());
  EXPECT_GT(r.insideOff, 100);
  EXPECT_TRUE(std::filesystem::exists("oracle_evidence/selftest_flat_vs_gouraud_raster_mesa_diff.png"));
}

// The rule sees a shading shortcut that changes no edge: fog factors computed per vertex and
// interpolated (FogInterpolation::Factor) instead of GL 2.1 section 3.10's per-fragment factor of
// the interpolated fog coordinate, on the large fogged triangles made to show it.
TEST(oracle_scenes, ComparisonCatchesPerVertexFogFactors) {
  for (const OracleScene& s : oracleScenes()) {
    if (s.name != "fog_exp2_large_triangles" && s.name != "fog_linear_clamped_large_triangles") continue;
    raster::RasterOptions options;
    options.viewport = s.viewport;
    options.shading = raster::Shading::Gouraud;
    options.polygons = raster::PolygonMode::Triangulate;
    options.fogInterpolation = raster::FogInterpolation::Factor;
    options.progress = false;
    const EdgeRule r = judgeAgainstMesa("selftest_per_vertex_fog_" + s.name, s.scene, options, false);
    EXPECT_GT(r.insideOff, 100) << s.name;
  }
}

// Every oracle scene draws in Mesa without a GL error and shows more than the background.
// SHADELAB_ORACLE_DUMP=folder also writes each Mesa image there, to look at.
TEST(oracle_scenes, DrawInMesaAndAreNotEmpty) {
  const std::vector<OracleScene> scenes = oracleScenes();
  const char* dump = std::getenv("SHADELAB_ORACLE_DUMP");
  ASSERT_GE(scenes.size(), 6u);
  for (const OracleScene& s : scenes) {
    for (bool flat : {true, false}) {
      const Image img = renderWithMesa(s.scene, s.viewport, flat);
      if (dump)
        writeImage(std::string(dump) + "/mesa_" + s.name + (flat ? "_flat.png" : "_gouraud.png"), img);
      long covered = 0;
      const glm::dvec3 bg = s.scene.state.background;
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
          bool differs = false;
          for (int c = 0; c < 3; ++c)
            differs |= std::abs(int(quantize8(img.at(x, y, c))) - int(quantize8(float(bg[c])))) > 1;
          covered += differs;
        }
      const double fraction = double(covered) / double(img.width() * img.height());
      std::printf("[%s %s] %.1f%% of pixels not background\n", s.name.c_str(), flat ? "flat" : "gouraud",
                  100.0 * fraction);
      EXPECT_GT(fraction, 0.05) << s.name;
    }
  }
}

// The two-sided scene's culled shell has a magenta back material that must never be drawn,
// while the double-sided shell's blue back material must be (its inside is in view).
TEST(oracle_scenes, TwoSideSceneShowsBackMaterialOnlyWhereDoubleSided) {
  Scene s;
  for (const OracleScene& o : oracleScenes())
    if (o.name == "two_side_culling") s = o.scene;
  ASSERT_FALSE(s.meshes.empty());
  const Viewport vp{320, 240};
  // Lit only by emission, the faces are told apart by colour: front black, back its emission.
  s.lights.clear();
  s.state.lightModelAmbient = {0, 0, 0, 1};
  s.state.background = {0, 0, 0};
  for (Material& m : s.materials) {
    m.front.emission = {0, 0, 0, 1};
    m.back.emission = {0, 0, 0, 1};
  }
  s.materials[1].back.emission = {1, 0, 1, 1};  // culled shell
  s.materials[0].back.emission = {0, 0, 1, 1};  // double-sided shell
  const Image img = renderWithMesa(s, vp, true);
  long magenta = 0, blue = 0;
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x) {
      const float* p = img.pixel(x, y);
      if (p[0] > 0.5f && p[2] > 0.5f) ++magenta;
      if (p[0] < 0.1f && p[2] > 0.5f) ++blue;
    }
  EXPECT_EQ(magenta, 0);
  EXPECT_GT(blue, 200);
}

// appendStrip/appendFan expand as GL does: the same vertices drawn as GL_TRIANGLE_STRIP and
// GL_TRIANGLE_FAN by Mesa itself give the identical flat-shaded image (provoking vertex and
// winding included).
TEST(oracle_scenes, ExpandedStripsAndFansMatchGlsOwn) {
  Scene s;
  s.camera = oracleCamera();
  s.state.lighting = false;
  Material m;
  m.name = "one-sided";
  m.doubleSided = false;  // culling on: a wrong winding would show
  s.materials.push_back(m);
  Mesh mesh;
  mesh.name = "strip and fan";
  mesh.material = 0;
  std::vector<std::uint32_t> strip, fan;
  for (int i = 0; i < 10; ++i) {
    const double x = -1.6 + 0.35 * i, y = (i % 2 == 0) ? -0.2 : -0.9;  // counter-clockwise
    strip.push_back(addVertex(mesh, {x, y, -3.0 - 0.1 * i}, {0, 0, 1}, [i](const glm::dvec3&) {
      return glm::dvec4((i * 37 % 11) / 10.0, (i * 53 % 7) / 6.0, i / 9.0, 1);
    }));
  }
  fan.push_back(
      addVertex(mesh, {0.0, 0.7, -3.0}, {0, 0, 1}, [](const glm::dvec3&) { return glm::dvec4(1, 1, 1, 1); }));
  for (int i = 0; i < 7; ++i) {
    const double a = 0.5 * i;
    fan.push_back(
        addVertex(mesh, {0.9 * std::cos(a), 0.7 + 0.5 * std::sin(a), -3.0}, {0, 0, 1},
                  [i](const glm::dvec3&) { return glm::dvec4(i / 6.0, 1 - i / 6.0, (i % 3) / 2.0, 1); }));
  }
  appendStrip(mesh, strip);
  appendFan(mesh, fan);
  computeFacetNormals(mesh);
  s.meshes.push_back(mesh);
  const Viewport vp{128, 128};
  const Image expanded = renderWithMesa(s, vp, true);

  // GL's own strips and fans, same state.
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<unsigned char> buf(std::size_t(vp.width) * vp.height * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, vp.width, vp.height));
  glViewport(0, 0, vp.width, vp.height);
  glDisable(GL_DITHER);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  const glm::dmat4 p = s.camera.clipFromEye(vp);
  GLdouble pm[16];
  for (int c = 0; c < 16; ++c) pm[c] = p[c / 4][c % 4];
  glLoadMatrixd(pm);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (auto [mode, idx] :
       {std::pair{GLenum(GL_TRIANGLE_STRIP), &strip}, std::pair{GLenum(GL_TRIANGLE_FAN), &fan}}) {
    glBegin(mode);
    for (std::uint32_t v : *idx) {
      glColor4d(mesh.colors[v].x, mesh.colors[v].y, mesh.colors[v].z, 1.0);
      glVertex3d(mesh.positionsEye[v].x, mesh.positionsEye[v].y, mesh.positionsEye[v].z);
    }
    glEnd();
  }
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaDestroyContext(ctx);
  long differing = 0, covered = 0;
  for (int j = 0; j < vp.height; ++j)
    for (int i = 0; i < vp.width; ++i) {
      const unsigned char* q = &buf[(std::size_t(j) * vp.width + i) * 4];
      const float* e = expanded.pixel(i, fileRowFromGlRow(j, vp.height));
      bool diff = false;
      for (int c = 0; c < 3; ++c) diff |= quantize8(e[c]) != q[c];
      differing += diff;
      covered += (q[0] | q[1] | q[2]) != 0;
    }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(covered, 1000);
}

}  // namespace
}  // namespace shadelab::oracle
