// Mesa's per-vertex fixed-function results against the shared lighting model.
//
// A flat-shaded triangle takes the colour of its provoking vertex everywhere, so one pixel
// inside a large flat triangle is GL's lit colour of that vertex. Each probe scene draws 8 x 8
// such triangles (one per 32 x 32 cell, each with its own random material, normal, vertex
// colour, depth and facing) under one random light and state configuration, and every probe's
// pixel must equal the shared model's gl::shade at the provoking vertex, quantised to 8 bits,
// within 1/255. The triangles lie in planes of constant eye z, so the fog coordinate (the
// eye-plane distance, interpolated by Mesa per fragment) is the vertex's too.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"
#include "tests/support/scene_builders.h"
#include "tests/oracle/probe_scenes.h"
#include "src/core/shading/shading_context.h"

namespace shadelab::oracle {

using namespace test;  // tests/support/scene_builders.h

namespace {

// The shared model's colour of the probe's provoking vertex, exactly as a renderer of the
// shared model would compute it (shading_context.h), before quantisation.
glm::dvec3 expectedColor(const Scene& s, const Probe& probe) {
  const Mesh& mesh = s.meshes[probe.mesh];
  const Triangle& t = mesh.triangles[0];
  const std::uint32_t v = t.v[t.provoking];
  const glm::dvec3 pEye = mesh.positionsEye[v];
  const glm::dvec4 vc = mesh.hasVertexColors() ? mesh.colors[v] : glm::dvec4(1.0);
  glm::dvec3 c;
  if (s.state.lighting) {
    const Face face = lightingFace(s.state, probe.frontFacing);
    glm::dvec3 n = mesh.cornerNormalEye(0, int(t.provoking));
    if (face == Face::Back) n = -n;
    const gl::LightingParams<double> params = makeLightingParams<double>(s, true);
    const gl::MaterialParams<double> m = resolveMaterial<double>(s, mesh, face, vc);
    c = gl::shade<gl::kAllFeatures>(params, m, pEye, n);
  } else {
    c = unlitColor<double>(s, mesh, vc);
  }
  const gl::FogParams<double> fog = makeFogParams<double>(s.state.fog);
  if (fog.kind != gl::FogKind::None) c = gl::applyFog(fog, c, gl::fogFactor(fog, gl::fogDistance(fog, pEye)));
  return c;
}

// What Mesa 22.3 computes in place of the specular factor f_i spec_i where the shininess is
// 0 (oracle_mesa_bugs.*), so that the tests can show the diagnosis is exact, not just that they differ.
enum class SpecularRule {
  // Every material of the draw has shininess 0 and the light is attenuated (k != (1, 0, 0))
  // or a spot: ffvertex_prog's LIT then sees n.VP as both base and exponent,
  // spec = (n.VP)^(n.VP).
  NdotLPowNdotL,
  // The face has shininess 0 but the program takes the general LIT path (the other face's
  // shininess is not 0, two-sided lighting): LIT's pow(0, 0) is 0, so spec = (n.h > 0).
  LitZeroPowZero,
};

template <SpecularRule Rule>
glm::dvec3 mesaShininessZeroColor(const Scene& s, const Probe& probe) {
  const Mesh& mesh = s.meshes[probe.mesh];
  const Triangle& t = mesh.triangles[0];
  const std::uint32_t v = t.v[t.provoking];
  const glm::dvec3 pEye = mesh.positionsEye[v];
  const glm::dvec4 vc = mesh.hasVertexColors() ? mesh.colors[v] : glm::dvec4(1.0);
  const Face face = lightingFace(s.state, probe.frontFacing);
  glm::dvec3 n = mesh.cornerNormalEye(0, int(t.provoking));
  if (face == Face::Back) n = -n;
  const gl::LightingParams<double> params = makeLightingParams<double>(s, true);
  const gl::MaterialParams<double> m = resolveMaterial<double>(s, mesh, face, vc);
  const glm::dvec3 vEye = gl::viewerDirection<gl::kAllFeatures>(params, pEye);
  glm::dvec3 c = m.emission + m.ambient * params.globalAmbient;
  for (std::size_t i = 0; i < params.lights.size(); ++i) {
    const gl::LightParams<double>& light = params.lights[i];
    const gl::LightTerms<double> terms = gl::evaluateLight<gl::kAllFeatures>(light, m, params, pEye, n, vEye);
    double factor = terms.specularFactor;
    if (m.shininess == 0.0) {
      const Light& l = s.lights[i];
      if (Rule == SpecularRule::NdotLPowNdotL) {
        const bool attenuated =
            (l.isPositional() && l.attenuation != glm::dvec3(1.0, 0.0, 0.0)) || l.hasSpot();
        if (attenuated) factor = terms.nDotL > 0.0 ? std::pow(terms.nDotL, terms.nDotL) : 0.0;
      } else {
        const glm::dvec3 toLight = light.positional ? normalizeOrZero(glm::dvec3(light.positionEye) - pEye)
                                                    : light.directionToLightEye;
        const double nDotH = glm::dot(n, normalizeOrZero(toLight + vEye));
        factor = (terms.nDotL > 0.0 && nDotH > 0.0) ? 1.0 : 0.0;
      }
    }
    c += (terms.attenuation * terms.spot) *
         (terms.ambient + terms.diffuse + factor * (m.specular * light.specular));
  }
  return clamp01(c);
}

int quantize(double c) {
  return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

std::string describe(const Scene& s, const Probe& p) {
  const Mesh& mesh = s.meshes[p.mesh];
  const Triangle& t = mesh.triangles[0];
  const std::uint32_t v = t.v[t.provoking];
  const Material& m = materialOf(s, mesh);
  const glm::dvec3 pe = mesh.positionsEye[v], n = mesh.normalsEye[v];
  std::ostringstream o;
  o << mesh.name << (p.frontFacing ? " front" : " back") << " p=(" << pe.x << "," << pe.y << "," << pe.z
    << ") n=(" << n.x << "," << n.y << "," << n.z << ") shininess front " << m.front.shininess << " back "
    << m.back.shininess;
  if (s.state.colorMaterial.enabled)
    o << " colorMaterial face " << int(s.state.colorMaterial.face) << " mode "
      << int(s.state.colorMaterial.mode);
  if (mesh.hasVertexColors()) {
    const glm::dvec4 c = mesh.colors[v];
    o << " colour (" << c.x << "," << c.y << "," << c.z << "," << c.w << ")";
  }
  return o.str();
}

struct ProbeStats {
  int probes = 0, failures = 0, maxDiff = 0, exact = 0;
};

// Runs `scenes` random probe scenes of `cfg`; every probe must agree within `tolerance` (in
// 1/255 steps) on every channel. Prints the agreement figures and the worst probes.
using Expectation = glm::dvec3 (*)(const Scene&, const Probe&);

// `judged` selects the channels compared (R, G, B).
ProbeStats runProbes(const std::string& label, const ProbeConfig& cfg, int scenes, std::uint32_t seed,
                     int tolerance = 1, Expectation expected = &expectedColor,
                     std::array<bool, 3> judged = {true, true, true}) {
  Random r(seed);
  ProbeStats stats;
  std::vector<std::pair<int, std::string>> worst;
  for (int k = 0; k < scenes; ++k) {
    std::vector<Probe> probes;
    const Scene s = probeScene(r, cfg, &probes);
    const Image img =
        renderWithMesa(s, Viewport{kSize, kSize}, /*flat=*/true, nullptr, cfg.workAroundMesaBugs);
    for (const Probe& p : probes) {
      const glm::dvec3 want = expected(s, p);
      const float* got = img.pixel(p.pixelX, fileRowFromGlRow(p.glRow, kSize));
      int diff = 0;
      int w[3], g[3];
      for (int c = 0; c < 3; ++c) {
        w[c] = quantize(want[c]);
        g[c] = quantize(got[c]);
        if (judged[std::size_t(c)]) diff = std::max(diff, std::abs(w[c] - g[c]));
      }
      ++stats.probes;
      if (diff == 0) ++stats.exact;
      stats.maxDiff = std::max(stats.maxDiff, diff);
      if (diff > tolerance) {
        ++stats.failures;
        std::ostringstream o;
        o << "scene " << k << " " << describe(s, p) << ": model (" << w[0] << "," << w[1] << "," << w[2]
          << ") Mesa (" << g[0] << "," << g[1] << "," << g[2] << ")";
        worst.push_back({diff, o.str()});
      }
    }
  }
  std::sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::printf("[%s] %d probes: %d exact, %d off by 1..tol, %d beyond %d/255, max diff %d/255\n",
              label.c_str(), stats.probes, stats.exact, stats.probes - stats.failures - stats.exact,
              stats.failures, tolerance, stats.maxDiff);
  for (std::size_t i = 0; i < std::min<std::size_t>(worst.size(), 8); ++i)
    std::printf("  diff %d: %s\n", worst[i].first, worst[i].second.c_str());
  return stats;
}

// How many probes of `scenes` scenes of `cfg` (the same scenes runProbes draws for `seed`) reach
// the case `rule` names: where its colour and the shared model's are more than one step apart.
// Computed without drawing: it shows the scenes exercise the case, whatever Mesa does.
int probesReachingCase(const ProbeConfig& cfg, int scenes, std::uint32_t seed, Expectation rule) {
  Random r(seed);
  int reached = 0;
  for (int k = 0; k < scenes; ++k) {
    std::vector<Probe> probes;
    const Scene s = probeScene(r, cfg, &probes);
    for (const Probe& p : probes) {
      const glm::dvec3 a = rule(s, p), b = expectedColor(s, p);
      int diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(quantize(a[c]) - quantize(b[c])));
      reached += diff > 1;
    }
  }
  return reached;
}

TEST(oracle_mesa, DescribesContext) {
  const std::string d = mesaDescription();
  std::printf("Mesa: %s\n", d.c_str());
  EXPECT_FALSE(d.empty());
}

// The first sanity check of the oracle: a flat quad facing the viewer under one directional
// light is one colour, the shared model's at its normal.
TEST(oracle_mesa, DirectionalDiffuseQuadEqualsSharedModel) {
  Scene s;
  s.camera = oracleCamera();
  Light l;
  l.name = "sun";
  l.type = LightType::Directional;
  l.positionEye = glm::dvec4(glm::normalize(glm::dvec3(0.3, 0.5, 1.0)), 0.0);
  l.diffuse = {0.9, 0.8, 0.7, 1.0};
  l.specular = {0.0, 0.0, 0.0, 1.0};
  s.lights.push_back(l);
  Material m;
  m.name = "diffuse";
  m.hasExtension = true;
  m.front.diffuse = m.back.diffuse = {0.6, 0.4, 0.9, 1.0};
  s.materials.push_back(m);
  Mesh q;
  q.name = "quad";
  q.material = 0;
  appendGrid(q, {-1.0, -1.0, -3.0}, {2.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, 1, 1);
  computeFacetNormals(q);
  s.meshes.push_back(q);

  const gl::LightingParams<double> params = makeLightingParams<double>(s, true);
  const gl::MaterialParams<double> mp = resolveMaterial<double>(s, s.meshes[0], Face::Front, glm::dvec4(1.0));
  const glm::dvec3 want = gl::shade<gl::kAllFeatures>(params, mp, glm::dvec3(0, 0, -3), glm::dvec3(0, 0, 1));
  for (bool flat : {true, false}) {
    const Image img = renderWithMesa(s, Viewport{64, 64}, flat);
    for (int y = 16; y < 48; ++y)
      for (int x = 16; x < 48; ++x)
        for (int c = 0; c < 3; ++c)
          ASSERT_LE(std::abs(quantize(img.at(x, y, c)) - quantize(want[c])), 1)
              << "pixel " << x << "," << y << " channel " << c << (flat ? " flat" : " smooth");
  }
  // And the background is the clear colour where the quad is not.
  const Image img = renderWithMesa(s, Viewport{64, 64}, true);
  EXPECT_EQ(img.at(0, 0, 0), 0.0f);
}

// File rows are top first: a quad in the upper half of the view lands in the first rows.
TEST(oracle_mesa, TopRowFirst) {
  Scene s;
  s.camera = oracleCamera();
  s.state.lighting = false;
  Material m;
  m.name = "white";
  m.front.diffuse = {1, 1, 1, 1};
  s.materials.push_back(m);
  Mesh q;
  q.name = "upper quad";
  q.material = 0;
  appendGrid(q, {-5.0, 0.0, -3.0}, {10.0, 0.0, 0.0}, {0.0, 5.0, 0.0}, 1, 1);
  computeFacetNormals(q);
  s.meshes.push_back(q);
  const Image img = renderWithMesa(s, Viewport{16, 16}, true);
  EXPECT_EQ(img.at(8, 2, 0), 1.0f);
  EXPECT_EQ(img.at(8, 13, 0), 0.0f);
}

// GL refuses shininess above 128; the oracle must say so instead of drawing with the old value.
TEST(oracle_mesa, RefusesParametersOutsideGlRange) {
  std::vector<OracleScene> scenes = oracleScenes();
  Scene s = scenes[0].scene;
  s.materials[0].front.shininess = 200.0;
  EXPECT_THROW(renderWithMesa(s, Viewport{32, 32}, false), std::invalid_argument);
  s = scenes[0].scene;
  s.state.specular = SpecularModel::Phong;
  EXPECT_THROW(renderWithMesa(s, Viewport{32, 32}, false), std::invalid_argument);
}

TEST(oracle_mesa_vs_model, DirectionalLights) {
  ProbeConfig c;
  c.directional = 3;
  EXPECT_EQ(runProbes("directional", c, 6, 101).failures, 0);
}

TEST(oracle_mesa_vs_model, PointLightsWithAttenuation) {
  ProbeConfig c;
  c.point = 3;
  c.attenuation = true;
  EXPECT_EQ(runProbes("point+attenuation", c, 6, 202).failures, 0);
}

TEST(oracle_mesa_vs_model, SpotLights) {
  ProbeConfig c;
  c.spot = 4;
  c.attenuation = true;
  EXPECT_EQ(runProbes("spot", c, 8, 303).failures, 0);
}

TEST(oracle_mesa_vs_model, LocalViewer) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 2;
  c.localViewer = true;
  EXPECT_EQ(runProbes("local viewer", c, 6, 404).failures, 0);
}

TEST(oracle_mesa_vs_model, TwoSidedLightingBothFaces) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 2;
  c.twoSide = true;
  c.backFacing = true;
  c.emission = true;
  EXPECT_EQ(runProbes("two-side", c, 6, 505).failures, 0);
}

TEST(oracle_mesa_vs_model, BackFacesWithoutTwoSideUseFrontMaterial) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 1;
  c.backFacing = true;
  EXPECT_EQ(runProbes("back faces, one-sided lighting", c, 4, 606).failures, 0);
}

TEST(oracle_mesa_vs_model, ColorMaterialEveryModeAndFace) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 2;
  c.vertexColors = true;
  c.colorMaterial = true;
  c.twoSide = true;
  c.backFacing = true;
  c.emission = true;
  EXPECT_EQ(runProbes("colour material", c, 16, 707).failures, 0);
}

TEST(oracle_mesa_vs_model, GltfVertexColorRule) {
  ProbeConfig c;
  c.directional = 2;
  c.vertexColors = true;
  c.gltfRule = true;
  c.twoSide = true;
  c.backFacing = true;
  EXPECT_EQ(runProbes("glTF vertex colour rule", c, 4, 808).failures, 0);
}

TEST(oracle_mesa_vs_model, UnlitVertexColorsAndMaterialDiffuse) {
  ProbeConfig c;
  c.lighting = false;
  c.vertexColors = true;
  EXPECT_EQ(runProbes("unlit, vertex colours", c, 2, 909).failures, 0);
  c.vertexColors = false;
  EXPECT_EQ(runProbes("unlit, material diffuse", c, 2, 910).failures, 0);
}

TEST(oracle_mesa_vs_model, UnnormalizedNormals) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 2;
  c.unnormalized = true;
  EXPECT_EQ(runProbes("normalize off", c, 4, 1001).failures, 0);
}

TEST(oracle_mesa_vs_model, FogFactors) {
  for (FogMode mode : {FogMode::Linear, FogMode::Exp, FogMode::Exp2}) {
    ProbeConfig c;
    c.directional = 1;
    c.point = 1;
    c.fog = mode;
    const char* name = mode == FogMode::Linear ? "fog linear" : mode == FogMode::Exp ? "fog exp" : "fog exp2";
    EXPECT_EQ(runProbes(name, c, 4, 1100 + std::uint32_t(mode)).failures, 0) << name;
  }
}

TEST(oracle_mesa_vs_model, EverythingAtOnce) {
  ProbeConfig c;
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
  EXPECT_EQ(runProbes("everything", c, 12, 1200).failures, 0);
}

// ---- Where Mesa 22.3 (llvmpipe) and the GL 2.1 model part: each shown with its exact cause ----

// Colour material on the BACK face only: ffvertex_prog.c multiplies the light colour by the
// per-vertex back material with writemask X, so only red is right. The oracle draws around it
// (src/gl/scene_draw.cpp); the plain GL path shows the defect: red agrees with the model on
// every probe, green or blue does not on many. If a Mesa release fixes it, the first
// expectation below fails and says so: the workaround may then go.
TEST(oracle_mesa_bugs, BackFaceColorMaterialOnlyRedIsRight) {
  ProbeConfig c;
  c.directional = 1;
  c.point = 1;
  c.vertexColors = true;
  c.colorMaterial = true;
  c.colorMaterialFace = int(Face::Back);
  c.twoSide = true;
  c.backFacing = true;
  c.workAroundMesaBugs = false;
  const ProbeStats plain = runProbes("back colour material, plain GL calls (Mesa defect)", c, 4, 1300);
  EXPECT_GT(plain.failures, plain.probes / 8) << "Mesa's back-face colour material defect is absent: the "
                                                 "workaround (DrawOptions::workAroundMesaBugs) "
                                                 "may go";
  EXPECT_EQ(runProbes("back colour material, plain GL calls, red only", c, 4, 1300, 1, &expectedColor,
                      {true, false, false})
                .failures,
            0)
      << "the defect is not the known one (only red right)";
  c.workAroundMesaBugs = true;
  EXPECT_EQ(runProbes("back colour material, back-face pass", c, 4, 1300).failures, 0);
}

// Shininess 0, lights neither attenuated nor spots: Mesa's no-exponent path gives
// spec = f_i = (n.VP > 0), exactly the model's 0^0 = 1.
TEST(oracle_mesa_bugs, ShininessZeroAgreesWithUnattenuatedLights) {
  ProbeConfig c;
  c.directional = 2;
  c.point = 2;  // attenuation (1, 0, 0)
  c.shininessZero = true;
  EXPECT_EQ(runProbes("shininess 0, unattenuated", c, 4, 1400).failures, 0);
}

// Shininess 0 with attenuated or spot lights: Mesa gives (n.VP)^(n.VP) (as low as 0.69 of the
// light's specular) where GL 2.1 and the model give 1.
TEST(oracle_mesa_bugs, ShininessZeroWithAttenuationIsNdotLPowNdotLInMesa) {
  ProbeConfig c;
  c.point = 2;
  c.spot = 2;
  c.attenuation = true;
  c.shininessZero = true;
  // The probes reach the case: the rule and the model part on many of them, and Mesa departs
  // from the model there.
  const int reached = probesReachingCase(c, 6, 1500, &mesaShininessZeroColor<SpecularRule::NdotLPowNdotL>);
  std::printf("  -> %d probes where (n.VP)^(n.VP) and the model are more than 1/255 apart\n", reached);
  EXPECT_GE(reached, 50);
  EXPECT_GE(runProbes("shininess 0, attenuated: vs the model", c, 6, 1500).failures, reached / 2);
  EXPECT_EQ(runProbes("shininess 0, attenuated: vs Mesa's (n.VP)^(n.VP)", c, 6, 1500, 1,
                      &mesaShininessZeroColor<SpecularRule::NdotLPowNdotL>)
                .failures,
            0);
}

// Shininess 0 on one face while the other face's is not (two-sided lighting): llvmpipe's LIT
// takes 0^0 = 0, so where n.h <= 0 < n.VP the specular term vanishes; the model keeps 1, and so
// does softpipe, whose LIT follows GL (measured on Mesa 22.3). Each driver is held to what it
// computes: llvmpipe to LIT's 0^0 = 0 (and must differ from the model where the probes reach the
// case), any other driver to the model.
TEST(oracle_mesa_bugs, ShininessZeroOnOneFaceIsZeroPowZeroEqualsZeroInLlvmpipe) {
  ProbeConfig c;
  c.directional = 2;
  c.point = 1;
  c.twoSide = true;
  c.backFacing = true;
  c.frontShininessZero = true;
  const int reached = probesReachingCase(c, 6, 1600, &mesaShininessZeroColor<SpecularRule::LitZeroPowZero>);
  std::printf("  -> %d probes where LIT's 0^0 = 0 and the model are more than 1/255 apart\n", reached);
  EXPECT_GE(reached, 5);
  const bool llvmpipe = mesaDescription().find("llvmpipe") != std::string::npos;
  const ProbeStats model = runProbes("front shininess 0, two-side: vs the model", c, 6, 1600);
  if (llvmpipe) {
    EXPECT_GE(model.failures, reached / 2);
    EXPECT_EQ(runProbes("front shininess 0, two-side: vs llvmpipe's LIT 0^0 = 0", c, 6, 1600, 1,
                        &mesaShininessZeroColor<SpecularRule::LitZeroPowZero>)
                  .failures,
              0);
  } else {
    EXPECT_EQ(model.failures, 0) << mesaDescription();
  }
}

}  // namespace
}  // namespace shadelab::oracle
