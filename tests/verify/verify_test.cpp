// shadelab verify against the rasterizer's own images: a correct image (any evaluation, any
// thread count) verifies with zero violating pixels. The catalogue's mistakes are in
// diagnosis_test.cpp, Mesa's images in tests/oracle (verify_mesa_test.cpp). Scenes: the
// gallery (scenes/), small sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"
#include "tests/verify/verify_fixtures.h"

namespace shadelab::verify {
namespace {

using namespace testing;

TEST(VerifyOwnImages, TheRasterizersDefaultImagesAreConformant) {
  const std::vector<std::string> scenes{"light-point",          "light-spot",           "term-specular-low",
                                        "perspective-receding", "silhouette-sphere-12", "fog-exp",
                                        "two-side-on",          "viewer-local",         "scaled-no-normalize",
                                        "orientation-quad-45",  "tvertex-patch-lit",    "strip-normals",
                                        "color-material",       "unlit-vertex-colours"};
  for (const std::string& name : scenes)
    for (render::Method m : {render::Method::Flat, render::Method::Gouraud, render::Method::Phong}) {
      const Scene scene = load(name);
      const Image image = renderWith(scene, m);  // incremental float evaluation, 8 subpixel bits
      const VerifyResult r = verifyImage(scene, reloaderFor(name), optionsFor(m), image);
      EXPECT_EQ(r.verdict.violating, 0) << name << " " << render::methodName(m) << "\n"
                                        << describe(r, optionsFor(m));
      EXPECT_EQ(r.verdict.outcome, Outcome::Conformant);
      EXPECT_FALSE(r.diagnosis.has_value());
    }
}

TEST(VerifyOwnImages, OtherThreadCountsSamplesAndTheOtherFillRuleAreConformant) {
  const Scene scene = load("silhouette-sphere-6");
  const Image one = renderWith(scene, render::Method::Gouraud, [](render::Request& r) { r.threads = 1; });
  EXPECT_EQ(verifyImage(scene, {}, optionsFor(render::Method::Gouraud), one).verdict.violating, 0);
  // GL 2.1 §3.5.1 leaves the owner of a shared edge to the implementation.
  const Image mirrored = renderWith(scene, render::Method::Flat, [](render::Request& r) {
    r.raster.ownership = render::EdgeOwnership::RightTop;
  });
  EXPECT_EQ(verifyImage(scene, {}, optionsFor(render::Method::Flat), mirrored).verdict.violating, 0);
  VerifyOptions four = optionsFor(render::Method::Gouraud);
  four.envelope.spp = 4;
  const Image multi = renderWith(scene, render::Method::Gouraud, [](render::Request& r) { r.spp = 4; });
  EXPECT_EQ(verifyImage(scene, {}, four, multi).verdict.violating, 0);
}

TEST(VerifyOwnImages, TheVerdictIsTheSameOnAnyThreadCount) {
  const Scene scene = load("silhouette-sphere-12");
  const Image wrong = renderWith(scene, render::Method::Gouraud, [](render::Request& r) {
    r.raster.interpolation = render::Interpolation::Screen;
  });
  VerifyOptions one = optionsFor(render::Method::Gouraud), two = one;
  one.envelope.threads = 1;
  two.envelope.threads = 2;
  const VerifyResult a = verifyImage(scene, {}, one, wrong), b = verifyImage(scene, {}, two, wrong);
  EXPECT_GT(a.verdict.violating, 0);
  // The traversal envelope's admitted ranges, pixel by pixel.
  ASSERT_TRUE(a.envelope.hasRanges() && b.envelope.hasRanges());
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      ASSERT_EQ(a.envelope.ranges.count(x, y), b.envelope.ranges.count(x, y));
      for (std::size_t i = 0; i < a.envelope.ranges.count(x, y); ++i)
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(a.envelope.ranges.begin(x, y)[i].lo[c], b.envelope.ranges.begin(x, y)[i].lo[c]);
          EXPECT_EQ(a.envelope.ranges.begin(x, y)[i].hi[c], b.envelope.ranges.begin(x, y)[i].hi[c]);
        }
    }
  EXPECT_EQ(a.verdict.excess, b.verdict.excess);
  // The renders envelope's codes (the traversal has none: comparing them would compare nothing).
  VerifyOptions rendersOne = one, rendersTwo = two;
  rendersOne.envelope.kind = rendersTwo.envelope.kind = EnvelopeKind::Renders;
  rendersOne.diagnose = rendersTwo.diagnose = false;
  const VerifyResult ra = verifyImage(scene, {}, rendersOne, wrong),
                     rb = verifyImage(scene, {}, rendersTwo, wrong);
  ASSERT_EQ(ra.envelope.lowCodes.size(), std::size_t(kSize) * kSize * 3);
  EXPECT_EQ(ra.envelope.lowCodes, rb.envelope.lowCodes);
  EXPECT_EQ(ra.envelope.highCodes, rb.envelope.highCodes);
  EXPECT_EQ(ra.verdict.excess, rb.verdict.excess);
  ASSERT_TRUE(a.diagnosis && b.diagnosis);
  for (std::size_t i = 0; i < a.diagnosis->ranked.size(); ++i)
    EXPECT_EQ(a.diagnosis->ranked[i].explained, b.diagnosis->ranked[i].explained);
}

// GL 2.1 §3.5.1 requires of a polygon of more than three edges only that each fragment's value
// be a convex combination of the vertex values: the fan from another vertex is conformant.
TEST(VerifyEnvelopeRules, APolygonDrawnAsAnotherFanIsConformant) {
  Scene s = load("orientation-quad-0");
  for (Mesh& m : s.meshes)
    for (const Polygon& p : m.polygons) {
      ASSERT_EQ(p.count, 4u);
      const std::uint32_t* v = &m.polygonVertices[p.first];
      m.triangles[p.firstTriangle] = Triangle{{v[1], v[2], v[3]}, 2};
      m.triangles[p.firstTriangle + 1] = Triangle{{v[1], v[3], v[0]}, 2};
    }
  const Image image = renderWith(s, render::Method::Gouraud, [](render::Request& r) {
    r.raster.polygons = render::PolygonMode::Triangulate;
  });
  VerifyOptions o = optionsFor(render::Method::Gouraud);
  o.diagnose = false;
  const VerifyResult r = verifyImage(load("orientation-quad-0"), {}, o, image);
  EXPECT_EQ(r.verdict.violating, 0) << describe(r, o);
}

TEST(VerifyVerdict, ToleranceAndExitCodes) {
  const Scene scene = load("term-diffuse");
  Image image = renderWith(scene, render::Method::Gouraud);
  image.at(10, 10, 0) = image.at(10, 10, 0) > 0.5f ? 0.0f : 1.0f;  // one wrong pixel
  VerifyOptions o = optionsFor(render::Method::Gouraud);
  o.diagnose = false;
  o.tolerancePercent = 0.01;
  VerifyResult r = verifyImage(scene, {}, o, image);
  EXPECT_EQ(r.verdict.violating, 1);
  EXPECT_EQ(r.verdict.worst.front().x, 10);
  EXPECT_EQ(r.verdict.worst.front().y, 10);
  EXPECT_EQ(r.verdict.outcome, Outcome::WithinTolerance);
  EXPECT_EQ(exitCode(r.verdict.outcome), 1);
  o.tolerancePercent = 0.0;
  r = verifyImage(scene, {}, o, image);
  EXPECT_EQ(exitCode(r.verdict.outcome), 2);
  const nlohmann::json j = toJson(r, o, "s.gltf", "i.png");
  EXPECT_EQ(j["violating"], 1);
  EXPECT_EQ(j["result"], "not-conformant");
  EXPECT_EQ(j["envelope"]["kind"], "traversal");
  EXPECT_EQ(j["envelope"]["renders"], 0);
  EXPECT_FALSE(j.contains("diagnosis"));
}

// A NaN or an infinity is no colour GL writes: each such pixel violates, on both envelopes,
// whichever channel holds it, and reads as far outside (the largest excess).
TEST(VerifyVerdict, NanAndInfinitePixelsViolate) {
  const Scene scene = load("term-diffuse");
  Image image = renderWith(scene, render::Method::Gouraud);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  image.at(64, 64, 0) = nan;  // inside the sphere
  image.at(2, 3, 1) = inf;    // the background
  image.at(70, 60, 2) = -inf;
  image.at(71, 60, 0) = image.at(71, 60, 1) = image.at(71, 60, 2) = nan;
  for (EnvelopeKind kind : {EnvelopeKind::Traversal, EnvelopeKind::Renders}) {
    VerifyOptions o = optionsFor(render::Method::Gouraud);
    o.envelope.kind = kind;
    o.diagnose = false;
    const VerifyResult r = verifyImage(scene, {}, o, image);
    SCOPED_TRACE(envelopeKindName(kind));
    EXPECT_EQ(r.verdict.violating, 4);
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{{64, 64}, {2, 3}, {70, 60}, {71, 60}})
      EXPECT_GT(r.verdict.excess[std::size_t(y) * kSize + std::size_t(x)], 255.0f) << x << ", " << y;
    EXPECT_EQ(r.verdict.outcome, Outcome::NotConformant);
  }
}

TEST(VerifyEnvelope, OffsetsSurroundTheSnappingDisc) {
  const std::vector<glm::dvec2> offsets = envelopeOffsets();
  ASSERT_EQ(offsets.size(), 4u);
  EXPECT_EQ(offsets[0], glm::dvec2(0.0));
  // For every edge direction n, some moved render carries the edge at least eps across the
  // centre each way (the argument of envelope.h).
  for (int a = 0; a < 360; ++a) {
    const glm::dvec2 n(std::cos(a * 0.0174532925199433), std::sin(a * 0.0174532925199433));
    double most = -1e9, least = 1e9;
    for (std::size_t i = 1; i < offsets.size(); ++i) {
      most = std::max(most, glm::dot(offsets[i], n));
      least = std::min(least, glm::dot(offsets[i], n));
    }
    EXPECT_GE(most, snappingRadius() - 1e-12);
    EXPECT_LE(least, -snappingRadius() + 1e-12);
  }
  EXPECT_NEAR(snappingRadius(), std::sqrt(2.0) / 32.0, 1e-15);
}

}  // namespace
}  // namespace shadelab::verify
