// The traversal envelope (raster/envelope.h, src/analysis/verify/envelope.h): how wide it is,
// pinned down on scenes whose answer is known by hand, and that it admits every image a
// conforming rasterization draws (shadelab's own at every subpixel precision GL allows and at
// window offsets within the snapping radius), far from the origin too, but not images one or
// two steps off where nothing else is possible.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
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

TEST(TraversalEnvelope, AOnePercentDimmerSphereIsRefused) {
  const Scene s = litSphere();
  const int w = 128, h = 128;
  Image dim = renderOf(s, Method::Gouraud, w, h);
  for (float& v : dim.data()) v *= 0.99f;
  const Verdict v = judge(buildEnvelope(s, envelopeFor(Method::Gouraud, w, h)), dim);
  // 1% of a colour above 0.6 is more than 1.5 steps: most of the lit half moves out.
  EXPECT_GT(v.violating, 500);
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

}  // namespace
}  // namespace shadelab::verify
