// The traversal envelope (raster/envelope.h, src/analysis/verify/envelope.h): how wide it is,
// pinned down on scenes whose answer is known by hand, and that it admits every image a
// conforming rasterization draws (shadelab's own at every subpixel precision GL allows and at
// window offsets within the snapping radius), far from the origin too, but not images one or
// two steps off where nothing else is possible; and the earlier renders envelope's rules (the +-1
// step, the 3 x 3 neighbourhood of ambiguous pixels, the samples near a vertex), each pinned on
// a scene whose answer is counted by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "src/analysis/verify/verify.h"
#include "src/core/scene/float_precision.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/scene/scene_lint.h"
#include "src/core/util/error.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::verify {
namespace {

using render::Method;

// An unlit, constant-colour scene seen through an orthographic camera that maps eye (X, Y) to
// window (X + W/2, Y + H/2) exactly: window positions are what the triangles say.
Scene windowScene(int w, int h, const std::vector<std::vector<glm::dvec2>>& windowTriangles,
                  const glm::dvec4& color = {0.6, 0.4, 0.2, 1.0}) {
  Scene s = raster::testing::emptyScene();
  raster::testing::useOrthographic(s, w / 2.0, h / 2.0);
  s.state.lighting = false;
  s.state.background = {0.0, 0.0, 0.0};
  for (const auto& t : windowTriangles) {
    std::vector<glm::dvec3> p;
    for (const glm::dvec2& v : t) p.push_back({v.x - w / 2.0, v.y - h / 2.0, -1.0});
    Mesh m = test::makeMesh(p, {0, 1, 2}, {}, std::vector<glm::dvec4>(3, color));
    s.meshes.push_back(m);
  }
  return s;
}

EnvelopeOptions envelopeFor(Method method, int w, int h) {
  EnvelopeOptions o;
  o.method = method;
  o.viewport = {w, h};
  o.threads = 2;
  return o;
}

// The admitted ranges of pixel (x, file row y), as 8-bit codes.
std::vector<std::array<int, 6>> admitted(const Envelope& e, int x, int y) {
  std::vector<std::array<int, 6>> out;
  for (const raster::ColorRange* r = e.ranges.begin(x, y); r != e.ranges.end(x, y); ++r) {
    int lo[3], hi[3];
    rangeCodes(*r, lo, hi);
    out.push_back({lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
  }
  return out;
}

int code(double v) {
  return int(std::lround(v * 255.0));
}

TEST(TraversalEnvelope, AConstantTriangleAdmitsItsColourAndTheBackgroundOnlyWithinEpsOfItsEdges) {
  // Window triangle (1, 1), (7, 1), (1, 7) in an 8 x 8 image: its hypotenuse x + y = 8 runs
  // through the centres of pixels i + j = 7 (GL rows), the other edges half a pixel from any
  // centre, so exactly the six pixels (1, 6) .. (6, 1) may show either the triangle or the
  // background; every other pixel one of them alone, with codes c - 1 .. c + 1.
  const glm::dvec4 color{0.6, 0.4, 0.2, 1.0};
  const Scene s = windowScene(8, 8, {{{1, 1}, {7, 1}, {1, 7}}}, color);
  const Envelope e = buildEnvelope(s, envelopeFor(Method::Gouraud, 8, 8));
  EXPECT_EQ(e.ambiguousPixels, 6);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const int y = 7 - j;  // file row
      const auto ranges = admitted(e, i, y);
      const bool inside = i >= 1 && j >= 1 && i + j < 7, onEdge = i >= 1 && j >= 1 && i + j == 7;
      SCOPED_TRACE("pixel " + std::to_string(i) + ", GL row " + std::to_string(j));
      std::set<std::array<int, 6>> expected;
      const std::array<int, 6> triangle{code(color.x) - 1, code(color.y) - 1, code(color.z) - 1,
                                        code(color.x) + 1, code(color.y) + 1, code(color.z) + 1};
      const std::array<int, 6> background{-1, -1, -1, 1, 1, 1};
      if (inside || onEdge) expected.insert(triangle);
      if (!inside) expected.insert(background);
      const std::set<std::array<int, 6>> got(ranges.begin(), ranges.end());
      EXPECT_EQ(got, expected);
    }
}

TEST(TraversalEnvelope, AnEdgeIsAmbiguousExactlyWhereItPassesWithinEpsOfACentre) {
  // Vertical edges at x = 2.5 + 0.043 (within eps = 0.0442 of column 2's centres) and at
  // x = 5.5 + 0.046 (beyond it): a rectangle from x = 2.543 to 5.546 over the whole height.
  const double eps = snappingRadius();
  ASSERT_GT(0.043 + std::sqrt(2.0) * std::ldexp(1.0, -17), 0.0);
  ASSERT_LT(0.043 + std::sqrt(2.0) * std::ldexp(1.0, -17), eps);
  ASSERT_GT(0.046, eps + 1e-3);
  const double x0 = 2.5 + 0.043, x1 = 5.5 + 0.046;
  const Scene s = windowScene(8, 4, {{{x0, -1}, {x1, -1}, {x1, 5}}, {{x0, -1}, {x1, 5}, {x0, 5}}});
  EnvelopeOptions o = envelopeFor(Method::Flat, 8, 4);
  const Envelope e = buildEnvelope(s, o);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      const std::size_t n = admitted(e, x, y).size();
      // The diagonal shared by the two triangles runs through the rectangle: it must not let
      // the background in (exactly one of two primitives sharing an edge draws its samples).
      EXPECT_EQ(n, x == 2 ? 2u : 1u) << "pixel " << x << ", " << y;
    }
  EXPECT_EQ(e.ambiguousPixels, 4);
}

TEST(TraversalEnvelope, ASharedEdgeThroughCentresAdmitsBothOwnersButNeverTheBackground) {
  // Two triangles of different colours sharing the diagonal of a square through pixel centres.
  Scene s = windowScene(8, 8, {{{0.5, 0.5}, {7.5, 0.5}, {7.5, 7.5}}});
  const Scene other = windowScene(8, 8, {{{0.5, 0.5}, {7.5, 7.5}, {0.5, 7.5}}}, {0.2, 0.9, 0.3, 1.0});
  s.meshes.push_back(other.meshes[0]);
  const Envelope e = buildEnvelope(s, envelopeFor(Method::Gouraud, 8, 8));
  for (int i = 1; i < 7; ++i) {
    const auto ranges = admitted(e, i, 7 - i);  // GL row i: on the diagonal
    EXPECT_EQ(ranges.size(), 2u) << i;
    for (const auto& r : ranges) EXPECT_GT(r[3], 1) << "the background is admitted at " << i;
  }
}

// A lit UV sphere filling most of the view, Gouraud.
Scene litSphere() {
  Scene s = raster::testing::emptyScene();
  Light l;
  l.positionEye = {2, 2, 0, 1};
  s.lights.push_back(l);
  Material m;
  m.front.specular = {0.5, 0.5, 0.5, 1};
  m.front.shininess = 20;
  s.materials.push_back(m);
  s.meshes.push_back(test::sphereMesh({.center = {0, 0, -3}, .radius = 1.0, .stacks = 24, .slices = 48}, 0));
  return s;
}

Image renderOf(const Scene& s, Method method, int w, int h,
               const std::function<void(render::Request&)>& change = {}) {
  render::Request r;
  r.method = method;
  r.viewport = {w, h};
  r.progress = false;
  if (change) change(r);
  return render::render(s, r).color;
}

TEST(TraversalEnvelope, OneStepInsideIsAdmittedTwoStepsRefused) {
  const Scene s = litSphere();
  const int w = 96, h = 96;
  const Image correct = renderOf(
      s, Method::Gouraud, w, h, [](render::Request& r) { r.raster.evaluation = render::Evaluation::Direct; });
  const Envelope e = buildEnvelope(s, envelopeFor(Method::Gouraud, w, h));
  ASSERT_EQ(judge(e, correct).violating, 0);
  // The pixels whose single range spans a single code on every channel: there, the image's
  // code c admits exactly c - 1 .. c + 1.
  int tight = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto ranges = admitted(e, x, y);
      if (ranges.size() != 1) continue;
      const auto& r = ranges[0];
      if (r[3] - r[0] != 2 || r[4] - r[1] != 2 || r[5] - r[2] != 2 || r[0] < 2 || r[3] > 253) continue;
      ++tight;
      for (int delta : {-2, -1, 1, 2}) {
        Image moved = correct;
        for (int c = 0; c < 3; ++c) moved.at(x, y, c) = float((r[c] + 1 + delta) / 255.0);
        const Verdict v = judge(e, moved);
        EXPECT_EQ(v.violating, std::abs(delta) == 2 ? 1 : 0)
            << "pixel " << x << ", " << y << " moved " << delta;
      }
      if (tight >= 40) break;  // enough of them; the judge is per pixel
    }
  EXPECT_GE(tight, 40);
}

// The lit sphere with every colour scaled by 0.99, judged where the envelope admits one code c
// per channel (codes c - 1 .. c + 1; `tight` gives them, or nothing). The exact value x there
// has 255 x within half a step of c, so the dimmed 0.99 * 255 x is below c - 1 whenever some
// channel has c >= 150 (0.99 (c + 0.5) < c - 1): those pixels must all be refused. Where every
// channel has c <= 50 it stays above c - 1 (0.99 (c - 0.5) >= c - 1): those must all be
// admitted. A widening to +-2 steps admits most of the first.
void expectOnePercentDimmerRefusedWhereItMustBe(
    const Envelope& e, const std::function<std::optional<std::array<int, 6>>(int, int)>& tight) {
  const Scene s = litSphere();
  Image dim = renderOf(s, Method::Gouraud, e.width, e.height,
                       [](render::Request& r) { r.raster.evaluation = render::Evaluation::Direct; });
  for (float& v : dim.data()) v *= 0.99f;
  const Verdict v = judge(e, dim);
  long bright = 0, dark = 0;
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      const std::optional<std::array<int, 6>> r = tight(x, y);
      if (!r) continue;
      const int top = std::max({(*r)[0], (*r)[1], (*r)[2]}) + 1;
      const bool refused = v.excess[std::size_t(y) * std::size_t(e.width) + std::size_t(x)] > 0.0f;
      if (top >= 150) {
        ++bright;
        EXPECT_TRUE(refused) << "pixel " << x << ", " << y << " code " << top;
      } else if (top <= 50) {
        ++dark;
        EXPECT_FALSE(refused) << "pixel " << x << ", " << y << " code " << top;
      }
    }
  EXPECT_GT(bright, 500);
  EXPECT_GT(dark, 500);
}

TEST(TraversalEnvelope, AOnePercentDimmerSphereIsRefused) {
  const Envelope e = buildEnvelope(litSphere(), envelopeFor(Method::Gouraud, 128, 128));
  expectOnePercentDimmerRefusedWhereItMustBe(e, [&](int x, int y) -> std::optional<std::array<int, 6>> {
    const auto ranges = admitted(e, x, y);
    if (ranges.size() != 1) return std::nullopt;
    const auto& r = ranges[0];
    if (r[3] - r[0] != 2 || r[4] - r[1] != 2 || r[5] - r[2] != 2) return std::nullopt;
    return r;
  });
}

TEST(TraversalEnvelope, IdenticalForAnyThreadCount) {
  const Scene s = litSphere();
  EnvelopeOptions one = envelopeFor(Method::Phong, 80, 64), two = one;
  one.threads = 1;
  two.threads = 2;
  const Envelope a = buildEnvelope(s, one), b = buildEnvelope(s, two);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 80; ++x) {
      ASSERT_EQ(a.ranges.count(x, y), b.ranges.count(x, y));
      for (std::size_t i = 0; i < a.ranges.count(x, y); ++i)
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(a.ranges.begin(x, y)[i].lo[c], b.ranges.begin(x, y)[i].lo[c]);
          EXPECT_EQ(a.ranges.begin(x, y)[i].hi[c], b.ranges.begin(x, y)[i].hi[c]);
        }
    }
  EXPECT_EQ(a.ambiguousPixels, b.ambiguousPixels);
}

// Every gallery scene, every method, at GL's minimum precision (4 subpixel bits) and others up
// to 16, evaluated directly (and incrementally, as shadelab renders by default), and with the
// image moved by sub-pixel offsets that keep every vertex within the snapping radius
// (|offset| + the precision's own rounding <= eps): all conformant.
TEST(TraversalEnvelope, AdmitsShadelabAtEveryPrecisionAndOffset) {
  const int w = 67, h = 53;
  const double eps = snappingRadius();
  struct Variant {
    std::string name;
    std::function<void(render::Request&)> change;
  };
  std::vector<Variant> variants;
  for (int bits : {4, 5, 6, 8, 12, 16})
    variants.push_back({"bits " + std::to_string(bits), [bits](render::Request& r) {
                          r.raster.subpixelBits = bits;
                          r.raster.evaluation = render::Evaluation::Direct;
                        }});
  variants.push_back({"incremental, 8 bits", [](render::Request&) {}});
  for (int a = 0; a < 4; ++a) {
    const double angle = 0.3 + a * 1.5707963267948966;
    const double room = eps - std::sqrt(2.0) * std::ldexp(1.0, -17);  // 16 bits' own rounding
    const glm::dvec2 offset = 0.999 * room * glm::dvec2(std::cos(angle), std::sin(angle));
    variants.push_back({"offset " + std::to_string(a), [offset](render::Request& r) {
                          r.raster.subpixelBits = 16;
                          r.raster.evaluation = render::Evaluation::Direct;
                          r.raster.windowOffset = offset;
                        }});
  }
  long images = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".gltf") continue;
    LoadOptions load;
    load.viewport = {w, h};
    Scene scene;
    try {
      scene = loadScene(entry.path().string(), load);
    } catch (const InputError&) {
      continue;  // a camera whose aspect ratio the size contradicts: tested at its own size below
    }
    for (Method method : {Method::Flat, Method::Gouraud, Method::Phong}) {
      const Envelope e = buildEnvelope(scene, envelopeFor(method, w, h));
      for (const Variant& v : variants) {
        const Image image = renderOf(scene, method, w, h, v.change);
        const Verdict verdict = judge(e, image);
        ++images;
        EXPECT_EQ(verdict.violating, 0)
            << entry.path().filename() << " " << render::methodName(method) << ", " << v.name << ": worst at "
            << (verdict.worst.empty() ? -1 : verdict.worst[0].x) << ","
            << (verdict.worst.empty() ? -1 : verdict.worst[0].y) << " excess " << verdict.maxExcess;
      }
    }
  }
  EXPECT_GE(images, 30 * 3 * 11);
}

// A small sphere far from the origin, the camera 0.3 units from it (the same view at every
// distance): shadelab's own image (double precision) is identical at every distance, the lint
// warns only where float32 arithmetic moves vertices by more than GL's coarsest snapping, and
// the envelope widens by the float32 bound there.
Scene farSphere(double distance, const Viewport& vp) {
  Scene s = raster::testing::emptyScene();
  const glm::dvec3 centerWorld(distance, 0.0, 0.0);
  // Camera at centre + (0, 0, 0.3), looking down -Z: eye = world - (centre + (0, 0, 0.3)).
  s.camera.worldFromEye = glm::translate(glm::dmat4(1.0), centerWorld + glm::dvec3(0, 0, 0.3));
  s.camera.znear = 0.01;
  Light l;
  l.positionEye = {0.2, 0.2, 0.1, 1};
  s.lights.push_back(l);
  // Model space: the sphere about the origin; the node puts it at `distance`; eye space is
  // the camera's view of it (computed in double, as the loader does).
  const glm::dmat4 worldFromModel = glm::translate(glm::dmat4(1.0), centerWorld);
  s.meshes.push_back(test::sphereMesh({.center = {0, 0, 0},
                                       .radius = 0.05,
                                       .stacks = 12,
                                       .slices = 24,
                                       .eyeFromModel = glm::inverse(s.camera.worldFromEye) * worldFromModel},
                                      -1));
  (void)vp;
  return s;
}

TEST(TraversalEnvelope, FarFromTheOriginTheEnvelopeWidensByTheFloatBound) {
  const Viewport vp{96, 96};
  Image first;
  for (int k = 0; k <= 4; ++k) {
    const double distance = std::pow(10.0, k);
    const Scene s = farSphere(distance, vp);
    SCOPED_TRACE("distance " + std::to_string(distance));
    const Image image = renderOf(s, Method::Gouraud, vp.width, vp.height);
    if (k == 0)
      first = image;
    else
      EXPECT_EQ(image.data(), first.data()) << "double precision makes the same image wherever the scene is";
    const ScenePrecision p = floatPrecisionOf(s, vp);
    const std::vector<std::string> lint = lintScene(s, "s.gltf", vp);
    const bool warned = std::any_of(lint.begin(), lint.end(), [](const std::string& w) {
      return w.find("float32") != std::string::npos;
    });
    EXPECT_EQ(warned, p.maxWindowPx > kFloatErrorWarningPx);
    const Envelope e = buildEnvelope(s, envelopeFor(Method::Gouraud, vp.width, vp.height));
    EXPECT_NEAR(e.floatWindowPx, p.maxWindowPx, 1e-12);
    EXPECT_GE(e.maxRadiusPx, snappingRadius() + p.maxWindowPx);
    EXPECT_EQ(e.wide(), p.maxWindowPx > kFloatErrorWarningPx);
    EXPECT_EQ(judge(e, image).violating, 0);
    if (k == 0) {
      EXPECT_LT(p.maxWindowPx, 1e-3);
    }
    if (k == 4) {
      EXPECT_GT(p.maxWindowPx, kFloatErrorWarningPx) << "10^4 units out, 0.3 from the eye";
    }
  }
}

// ---- the renders envelope (EnvelopeKind::Renders, envelope.cpp fromRenders) ----
//
// Its rules, each pinned on a scene whose answer is known by hand: a pixel admits the range of
// its four renders (the scene as drawn and moved by 2 eps at 90, 210 and 330 degrees: x
// offsets 0 and +-2 eps cos 30 = +-0.0765 pixel, y offsets +2 eps and -eps) widened by one
// 8-bit step each way; where the renders disagree on the owner, or a vertex lies within eps of
// the centre, it admits every value of its 3 x 3 neighbourhood.

EnvelopeOptions rendersFor(Method method, int w, int h) {
  EnvelopeOptions o = envelopeFor(method, w, h);
  o.kind = EnvelopeKind::Renders;
  return o;
}

// The admitted codes of pixel (x, file row y) of a renders envelope: low R, G, B, high R, G, B.
std::array<int, 6> codesAt(const Envelope& e, int x, int y) {
  return {e.lowCode(x, y, 0),  e.lowCode(x, y, 1),  e.lowCode(x, y, 2),
          e.highCode(x, y, 0), e.highCode(x, y, 1), e.highCode(x, y, 2)};
}

std::array<int, 6> codesFrom(const glm::dvec4& low, const glm::dvec4& high) {
  return {code(low.x) - 1,  code(low.y) - 1,  code(low.z) - 1,
          code(high.x) + 1, code(high.y) + 1, code(high.z) + 1};
}

// A colour of exact 8-bit codes (no channel near a half step, where float rounding decides).
glm::dvec4 ofCodes(int r, int g, int b) {
  return {r / 255.0, g / 255.0, b / 255.0, 1.0};
}

// One unlit triangle of window positions at eye depth z (nearer for z closer to 0).
Mesh windowTriangle(int w, int h, const std::vector<glm::dvec2>& window, const glm::dvec4& color, double z) {
  std::vector<glm::dvec3> p;
  for (const glm::dvec2& v : window) p.push_back({v.x - w / 2.0, v.y - h / 2.0, z});
  return test::makeMesh(p, {0, 1, 2}, {}, std::vector<glm::dvec4>(3, color));
}

TEST(RendersEnvelope, ATriangleAdmitsExactlyTheCodesCountedByHand) {
  // The triangle (1, 1), (7, 1), (1, 7) of the traversal test above. Its hypotenuse x + y = 8
  // runs through the centres of pixels i + j = 7: the renders moved across it (offsets with a
  // component along its normal (1, 1) / sqrt 2 of +0.0625 and -0.085) disagree on the owner
  // there, so those six pixels take their 3 x 3 neighbourhood, the triangle's colour and the
  // background: [-1, c + 1] on each channel. The other edges run half a pixel from every centre
  // and every vertex is 0.71 pixel from one: every other pixel is one colour, [c - 1, c + 1].
  const glm::dvec4 color{0.6, 0.4, 0.2, 1.0}, black{0.0, 0.0, 0.0, 1.0};
  const Scene s = windowScene(8, 8, {{{1, 1}, {7, 1}, {1, 7}}}, color);
  const Envelope e = buildEnvelope(s, rendersFor(Method::Gouraud, 8, 8));
  ASSERT_EQ(e.kind, EnvelopeKind::Renders);
  EXPECT_EQ(e.renders, 4);
  EXPECT_EQ(e.ambiguousPixels, 6);
  long admittedCodes = 0;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const int y = 7 - j;
      const bool inside = i >= 1 && j >= 1 && i + j < 7, onEdge = i >= 1 && j >= 1 && i + j == 7;
      const std::array<int, 6> expected = inside   ? codesFrom(color, color)
                                          : onEdge ? codesFrom(black, color)
                                                   : codesFrom(black, black);
      EXPECT_EQ(codesAt(e, i, y), expected) << "pixel " << i << ", GL row " << j;
      for (int c = 0; c < 3; ++c) admittedCodes += e.highCode(i, y, c) - e.lowCode(i, y, c) + 1;
    }
  // 15 pixels inside and 43 outside admit 3 codes a channel; the 6 on the hypotenuse 0 - 1 ..
  // c + 1: 156 + 105 + 54 codes (c = 153, 102, 51).
  EXPECT_EQ(admittedCodes, 15 * 9 + 43 * 9 + 6 * (156 + 105 + 54));
  // The JSON says the same count.
  VerifyOptions o;
  o.envelope = rendersFor(Method::Gouraud, 8, 8);
  o.diagnose = false;
  const VerifyResult r = verifyImage(s, {}, o, renderOf(s, Method::Gouraud, 8, 8));
  EXPECT_EQ(r.verdict.violating, 0);
  EXPECT_EQ(toJson(r, o, "s.gltf", "i.png")["envelope"]["ambiguous_pixels"], 6);
}

TEST(RendersEnvelope, AnAmbiguousPixelTakesItsThreeByThreeNeighbourhoodAndNoMore) {
  // Two unlit regions over the whole height of an 8 x 4 image: colour a from x = 2.5 (through
  // column 2's centres) and, nearer, colour b from x = 4 (half a pixel from columns 3 and 4),
  // each one triangle whose other edges and vertices lie far outside the image. Column 2 alone
  // is ambiguous: its 3 x 3 neighbourhood (columns 1 to 3) holds the background and a, never b,
  // which a 5 x 5 one (columns 0 to 4) would bring in.
  const int w = 8, h = 4;
  const glm::dvec4 a = ofCodes(51, 77, 102), b = ofCodes(204, 179, 153), black{0.0, 0.0, 0.0, 1.0};
  Scene s = windowScene(w, h, {});
  s.meshes.push_back(windowTriangle(w, h, {{2.5, -20}, {60, 5}, {2.5, 30}}, a, -1.0));
  s.meshes.push_back(windowTriangle(w, h, {{4.0, -20}, {60, 5}, {4.0, 30}}, b, -0.5));
  const Envelope e = buildEnvelope(s, rendersFor(Method::Gouraud, w, h));
  EXPECT_EQ(e.ambiguousPixels, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::array<int, 6> expected = x < 2    ? codesFrom(black, black)
                                          : x == 2 ? codesFrom(black, a)
                                          : x == 3 ? codesFrom(a, a)
                                                   : codesFrom(b, b);
      EXPECT_EQ(codesAt(e, x, y), expected) << "pixel " << x << ", " << y;
    }
}

TEST(RendersEnvelope, ASampleWithinEpsOfAVertexIsAmbiguousThoughNoMovedRenderCoversIt) {
  // A wedge of half-angle 5.4 degrees pointing at the centre of pixel (3, GL row 3) from 0.03
  // pixel beside it: under snapping its tip may move onto the centre, but the moved renders
  // carry the tip behind the centre (90, 330 degrees) or beside it (210 degrees: the centre 43
  // degrees off the wedge's axis), so none covers it. Only the rule for samples within eps of
  // a vertex lets the wedge's colour in there.
  const int w = 8, h = 8;
  const glm::dvec4 color = ofCodes(230, 128, 26);
  const Scene s = windowScene(w, h, {{{3.53, 3.5}, {12.0, 2.7}, {12.0, 4.3}}}, color);
  const int y = 7 - 3;  // file row of GL row 3
  const Envelope e = buildEnvelope(s, rendersFor(Method::Gouraud, w, h));
  EXPECT_EQ(e.ambiguousPixels, 1);
  EXPECT_EQ(codesAt(e, 3, y), codesFrom({0, 0, 0, 1}, color));
  EXPECT_EQ(codesAt(e, 4, y), codesFrom(color, color));
  EXPECT_EQ(codesAt(e, 2, y), codesFrom({0, 0, 0, 1}, {0, 0, 0, 1}));
  // A conforming rasterization: the tip moved 0.04 pixel left (within eps = 0.0442, 16 subpixel
  // bits) covers the centre, and the envelope admits it.
  const Image moved = renderOf(s, Method::Gouraud, w, h, [](render::Request& r) {
    r.raster.subpixelBits = 16;
    r.raster.evaluation = render::Evaluation::Direct;
    r.raster.windowOffset = glm::dvec2(-0.04, 0.0);
  });
  ASSERT_EQ(eightBitCode(moved.at(3, y, 0)), code(color.x)) << "the moved tip covers the centre";
  EXPECT_EQ(judge(e, moved).violating, 0);
  EXPECT_EQ(judge(buildEnvelope(s, envelopeFor(Method::Gouraud, w, h)), moved).violating, 0);
}

TEST(RendersEnvelope, AnEdgeIsAmbiguousExactlyWhereTheMovedRendersCarryItAcrossACentre) {
  // A vertical edge 0.07 pixel right of column 2's centres is carried across them by the render
  // moved 0.0765 left; one 0.085 right of them by none. Each edge is one triangle's, its other
  // edges far outside the 8 x 4 image.
  const int w = 8, h = 4;
  for (const double offset : {0.07, 0.085}) {
    const double x0 = 2.5 + offset;
    const Scene s = windowScene(w, h, {{{x0, -20}, {60, 5}, {x0, 30}}});
    const Envelope e = buildEnvelope(s, rendersFor(Method::Flat, w, h));
    const bool across = offset < 2.0 * snappingRadius() * std::cos(3.14159265358979323846 / 6.0);
    EXPECT_EQ(e.ambiguousPixels, across ? h : 0) << "edge " << offset << " right of the centres";
    for (int y = 0; y < h; ++y) {
      EXPECT_EQ(e.highCode(2, y, 0), across ? code(0.6) + 1 : 1) << y;
      EXPECT_EQ(e.lowCode(3, y, 0), code(0.6) - 1) << y;
    }
  }
}

TEST(RendersEnvelope, OneStepInsideIsAdmittedTwoStepsRefused) {
  const Scene s = litSphere();
  const int w = 96, h = 96;
  const Image correct = renderOf(
      s, Method::Gouraud, w, h, [](render::Request& r) { r.raster.evaluation = render::Evaluation::Direct; });
  const Envelope e = buildEnvelope(s, rendersFor(Method::Gouraud, w, h));
  ASSERT_EQ(judge(e, correct).violating, 0);
  // Pixels whose four renders agree on one code per channel: the image's code c admits c - 1 ..
  // c + 1 and nothing else.
  int tight = 0;
  for (int y = 0; y < h && tight < 40; ++y)
    for (int x = 0; x < w && tight < 40; ++x) {
      const std::array<int, 6> r = codesAt(e, x, y);
      if (r[3] - r[0] != 2 || r[4] - r[1] != 2 || r[5] - r[2] != 2 || r[0] < 2 || r[3] > 253) continue;
      ++tight;
      for (int delta : {-2, -1, 1, 2}) {
        Image moved = correct;
        for (int c = 0; c < 3; ++c) moved.at(x, y, c) = float((r[c] + 1 + delta) / 255.0);
        EXPECT_EQ(judge(e, moved).violating, std::abs(delta) == 2 ? 1 : 0)
            << "pixel " << x << ", " << y << " moved " << delta;
      }
    }
  EXPECT_EQ(tight, 40);
}

TEST(RendersEnvelope, AOnePercentDimmerSphereIsRefused) {
  const Envelope e = buildEnvelope(litSphere(), rendersFor(Method::Gouraud, 128, 128));
  expectOnePercentDimmerRefusedWhereItMustBe(e, [&](int x, int y) -> std::optional<std::array<int, 6>> {
    const std::array<int, 6> r = codesAt(e, x, y);
    if (r[3] - r[0] != 2 || r[4] - r[1] != 2 || r[5] - r[2] != 2) return std::nullopt;
    return r;
  });
}

}  // namespace
}  // namespace shadelab::verify
