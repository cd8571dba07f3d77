// verify at the extremes of float32 arithmetic: a small sphere (radius 0.05) seen from 0.3 units
// away, the whole scene translated by 10^k (k = 0 .. 4) along an oblique line, drawn by Mesa as
// an application draws it (model-space vertices, GL_MODELVIEW = view * model in float, lights
// under the view matrix: MesaTransforms::Application). Mesa's vertices move with k by the
// float32 error of its modelview product (a part in 10^7 of 10^k, against a view 0.3 units
// across); shadelab's (double precision) do not. The envelope's float32 bound must admit
// Mesa's image at every k, shadelab's image must be the same at every k, the lint and the
// verdict must say when the envelope had to be wide, and without the bound (or with the
// earlier four-render envelope) Mesa's far images must be refused: the bound is what admits them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "src/analysis/verify/verify.h"
#include "src/core/scene/float_precision.h"
#include "src/core/scene/scene_lint.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/support/scene_builders.h"

namespace shadelab::verify {
namespace {

constexpr int kSide = 256;

// The scene at `distance` from the world origin: the camera 0.3 units from the sphere's centre
// along an oblique direction, a point light near the eye, so that every component of the view
// matrix is about `distance` and the modelview product cancels it.
Scene farSphere(double distance) {
  Scene s;
  s.sourceFile = "(far sphere)";
  s.camera.name = "camera";
  s.camera.znear = 0.01;
  s.camera.zfar = 10.0;
  const glm::dvec3 centerWorld = distance * glm::normalize(glm::dvec3(1.0, 0.7, 0.4));
  const glm::dmat4 turn =
      glm::rotate(glm::rotate(glm::dmat4(1.0), 0.6, glm::dvec3(0, 1, 0)), -0.35, glm::dvec3(1, 0, 0));
  // The eye 0.3 units from the centre along the turned +Z, looking at it.
  const glm::dvec3 eyeWorld = centerWorld + glm::dvec3(turn * glm::dvec4(0, 0, 0.3, 0));
  s.camera.worldFromEye = glm::translate(glm::dmat4(1.0), eyeWorld) * turn;
  Light l;
  l.name = "near";
  l.positionEye = {0.15, 0.2, 0.05, 1};
  l.attenuation = {1.0, 0.5, 0.0};
  s.lights.push_back(l);
  Material m;
  m.front.diffuse = {0.7, 0.6, 0.5, 1};
  m.front.specular = {0.4, 0.4, 0.4, 1};
  m.front.shininess = 24;
  s.materials.push_back(m);
  s.state.localViewer = true;
  const glm::dmat4 worldFromModel = glm::translate(glm::dmat4(1.0), centerWorld);
  s.meshes.push_back(test::sphereMesh({.center = {0, 0, 0},
                                       .radius = 0.05,
                                       .stacks = 16,
                                       .slices = 32,
                                       .eyeFromModel = glm::inverse(s.camera.worldFromEye) * worldFromModel},
                                      0));
  return s;
}

VerifyOptions options(render::Method method) {
  VerifyOptions o;
  o.envelope.method = method;
  o.envelope.viewport = {kSide, kSide};
  o.diagnose = false;
  return o;
}

TEST(VerifyExtremes, MesaFarFromTheOriginIsConformantAndShadelabIsTheSameEverywhere) {
  const Viewport vp{kSide, kSide};
  Image shadelabFirst, mesaFirst;
  long mesaMoved = 0, refusedWithoutBound = 0, refusedByRenders = 0;
  for (int k = 0; k <= 4; ++k) {
    const Scene s = farSphere(std::pow(10.0, k));
    for (bool flat : {false, true}) {
      const render::Method method = flat ? render::Method::Flat : render::Method::Gouraud;
      SCOPED_TRACE("10^" + std::to_string(k) + (flat ? " flat" : " gouraud"));
      oracle::MesaDrawOptions draw;
      draw.flat = flat;
      draw.transforms = oracle::MesaTransforms::Application;
      const Image mesa = oracle::renderWithMesa(s, vp, draw);
      VerifyOptions o = options(method);
      const VerifyResult r = verifyImage(s, {}, o, mesa);
      EXPECT_EQ(r.verdict.violating, 0) << describe(r, o);
      const ScenePrecision p = floatPrecisionOf(s, vp);
      EXPECT_EQ(r.envelope.wide(), p.maxWindowPx > kFloatErrorWarningPx);
      EXPECT_EQ(describe(r, o).find("the envelope is wide") != std::string::npos, r.envelope.wide());
      // Without the float32 bound, and with the earlier envelope, far images are refused.
      VerifyOptions noBound = o;
      noBound.envelope.floatPipeline = false;
      const long without = verifyImage(s, {}, noBound, mesa).verdict.violating;
      VerifyOptions renders = o;
      renders.envelope.kind = EnvelopeKind::Renders;
      const long byRenders = verifyImage(s, {}, renders, mesa).verdict.violating;
      if (k >= 3) {
        refusedWithoutBound += without;
        refusedByRenders += byRenders;
      }
      std::printf(
          "[ extremes ] 10^%d %s: float32 bound %.3g px (wide %d); Mesa: %ld violating; without the "
          "bound %ld; renders envelope %ld\n",
          k, flat ? "flat" : "gouraud", p.maxWindowPx, int(r.envelope.wide()), r.verdict.violating, without,
          byRenders);

      render::Request request;
      request.method = method;
      request.viewport = vp;
      request.progress = false;
      const Image own = render::render(s, request).color;
      if (flat) continue;
      if (k == 0) {
        shadelabFirst = own;
        mesaFirst = mesa;
      } else {
        EXPECT_EQ(own.data(), shadelabFirst.data()) << "double precision draws the same image anywhere";
        if (k == 4)
          for (std::size_t i = 0; i < mesa.data().size(); ++i)
            mesaMoved += std::abs(mesa.data()[i] - mesaFirst.data()[i]) > 1.5f / 255.0f;
      }
    }
    const std::vector<std::string> lint = lintScene(s, "far.gltf", vp);
    const bool warned = std::any_of(lint.begin(), lint.end(), [](const std::string& w) {
      return w.find("float32") != std::string::npos;
    });
    EXPECT_EQ(warned, floatPrecisionOf(s, vp).maxWindowPx > kFloatErrorWarningPx) << "10^" << k;
    if (k == 0) {
      EXPECT_FALSE(warned);
    }
    if (k == 4) {
      EXPECT_TRUE(warned);
    }
  }
  // Mesa's image does move far out (the test is not trivially passed), and only the bound
  // admits it.
  EXPECT_GT(mesaMoved, 100);
  EXPECT_GT(refusedWithoutBound, 0);
  EXPECT_GT(refusedByRenders, 0);
}

}  // namespace
}  // namespace shadelab::verify
