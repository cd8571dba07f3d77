// shadelab verify against a real GL implementation: Mesa's own images (llvmpipe, and softpipe
// when GALLIUM_DRIVER=softpipe, as CTest runs this binary a second time) of the oracle scenes
// and of every gallery scene GL can draw, drawn with eye-space geometry and as an application
// draws (model-space meshes under the view and model matrices, lights under the view matrix),
// must verify with zero violating pixels: verify may never call a correct implementation
// wrong. And the catalogue's mistakes, drawn by Mesa with the GL state changed where GL can
// express them (else with the scene transformed here or in tests/verify/independent_mistakes.h,
// or Mesa's image transformed there, never with verify's own helpers), must be refused and
// confidently diagnosed as themselves; the conformant entry (edge-ownership) must be what Mesa
// draws with the fill rule turned around, and never a diagnosis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"
#include "tests/verify/independent_mistakes.h"

namespace shadelab::verify {
namespace {

constexpr int kSize = 96;

const char* driver() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  return d ? d : "llvmpipe";
}

VerifyOptions optionsFor(bool flat, Viewport vp) {
  VerifyOptions o;
  o.envelope.method = flat ? render::Method::Flat : render::Method::Gouraud;
  o.envelope.viewport = vp;
  return o;
}

// A gallery scene by name, or a file of tests/data/verify by "data:NAME" (diagnosis_test.cpp
// says how each was written).
std::filesystem::path sceneFile(const std::string& name) {
  if (name.rfind("data:", 0) == 0)
    return std::string(SHADELAB_TEST_DATA) + "/verify/" + name.substr(5) + ".gltf";
  return std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + name + ".gltf";
}

Scene loadGallery(const std::filesystem::path& file, const std::function<void(SceneState&)>& adjust = {}) {
  LoadOptions o;
  o.viewport = {kSize, kSize};
  o.adjustState = adjust;
  return loadScene(file.string(), o);
}

oracle::MesaDrawOptions drawing(bool flat,
                                oracle::MesaTransforms transforms = oracle::MesaTransforms::EyeSpace) {
  oracle::MesaDrawOptions o;
  o.flat = flat;
  o.transforms = transforms;
  return o;
}

const Explanation* entry(const Diagnosis& d, const std::string& id) {
  for (const Explanation& e : d.ranked)
    if (e.entry.id == id) return &e;
  return nullptr;
}

TEST(VerifyMesa, OracleScenesAreConformant) {
  long images = 0, falseAlarms = 0;
  for (const oracle::OracleScene& s : oracle::oracleScenes())
    for (bool flat : {false, true}) {
      const Image mesa = oracle::renderWithMesa(s.scene, s.viewport, flat);
      const VerifyOptions o = optionsFor(flat, s.viewport);
      const VerifyResult r = verifyImage(s.scene, {}, o, mesa);
      ++images;
      falseAlarms += r.verdict.violating;
      EXPECT_EQ(r.verdict.violating, 0)
          << s.name << (flat ? " flat" : " gouraud") << " (" << driver() << ")\n"
          << describe(r, o);
    }
  std::printf("[ verify ] %s: %ld oracle-scene images, %ld violating pixels\n", driver(), images,
              falseAlarms);
}

// Why GL 2.1 fixed function cannot draw a scene, from the scene alone (empty: it can): the
// Phong specular model and depth-cue fog are not GL's, GL guarantees 8 lights (Mesa has 8), and
// shininess and spot exponents end at 128, spot cutoffs at 90 degrees (or 180).
std::string notFixedFunction(const Scene& s) {
  if (s.state.fog.mode == FogMode::DepthCue) return "depth-cue fog";
  if (!s.state.lighting) return "";
  if (s.state.specular != SpecularModel::Blinn) return "Phong specular";
  std::size_t lights = s.lights.size();
  for (const AreaLight& a : s.areaLights) lights += std::size_t(a.emulationM * a.emulationN);
  if (lights > 8) return std::to_string(lights) + " lights";
  std::vector<Light> all = s.lights;
  for (const AreaLight& a : s.areaLights) all.push_back(a.pointLight);
  for (const Light& l : all) {
    if (l.spotExponent > 128.0) return "spot exponent above 128";
    if (l.spotCutoffDegrees != 180.0 && l.spotCutoffDegrees > 90.0) return "spot cutoff above 90";
  }
  for (const Material& m : s.materials)
    if (m.front.shininess > 128.0 || m.back.shininess > 128.0) return "shininess above 128";
  return "";
}

// Every gallery scene twice: eye-space geometry under the identity modelview, and as an
// application draws it. A scene GL refuses must be one it cannot draw, and every one it can
// draw is judged: the images counted are exactly those.
TEST(VerifyMesa, GalleryScenesAreConformantInEyeSpaceAndAsAnApplicationDrawsThem) {
  long images = 0, skipped = 0, falseAlarms = 0, applicationImages = 0, drawable = 0, scenes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".gltf") continue;
    const Scene scene = loadGallery(entry.path());
    const std::string why = notFixedFunction(scene);
    ++scenes;
    if (why.empty()) ++drawable;
    for (bool flat : {false, true})
      for (oracle::MesaTransforms t :
           {oracle::MesaTransforms::EyeSpace, oracle::MesaTransforms::Application}) {
        const bool application = t == oracle::MesaTransforms::Application;
        Image mesa;
        try {
          mesa = oracle::renderWithMesa(scene, {kSize, kSize}, drawing(flat, t));
        } catch (const std::invalid_argument& e) {
          EXPECT_FALSE(why.empty()) << entry.path().filename()
                                    << ": GL refused a scene it can draw: " << e.what();
          ++skipped;
          continue;
        }
        EXPECT_TRUE(why.empty()) << entry.path().filename() << " was drawn despite its " << why;
        const VerifyOptions o = optionsFor(flat, {kSize, kSize});
        const VerifyResult r = verifyImage(scene, {}, o, mesa);
        ++images;
        if (application) ++applicationImages;
        falseAlarms += r.verdict.violating;
        EXPECT_EQ(r.verdict.violating, 0)
            << entry.path().filename() << (flat ? " flat" : " gouraud")
            << (application ? " application" : " eye space") << " (" << driver() << ")\n"
            << describe(r, o);
      }
  }
  EXPECT_EQ(images, 4 * drawable);
  EXPECT_EQ(skipped, 4 * (scenes - drawable));
  EXPECT_GE(images, 120);
  EXPECT_EQ(applicationImages * 2, images);
  std::printf(
      "[ verify ] %s: %ld gallery images (half of them drawn as an application), %ld violating pixels, %ld "
      "not drawable by GL\n",
      driver(), images, falseAlarms, skipped);
}

struct MesaMistake {
  std::string expected, scene;
  bool flatClaimed;  // the method verify is told
  std::function<Image(const Scene&)> draw;
  std::function<void(SceneState&)> reloadWith;  // the file reloaded with this state for Mesa
};

// Mesa draws the scene with `change` applied to its drawing options.
std::function<Image(const Scene&)> mesaWith(bool flat, std::function<void(oracle::MesaDrawOptions&)> change,
                                            oracle::MesaTransforms t = oracle::MesaTransforms::Application) {
  return [=](const Scene& s) {
    oracle::MesaDrawOptions o = drawing(flat, t);
    if (change) change(o);
    return oracle::renderWithMesa(s, {kSize, kSize}, o);
  };
}

// Mesa draws a copy of the scene changed by `f` (mistakes GL state cannot express).
std::function<Image(const Scene&)> mesaOfChanged(bool flat, std::function<void(Scene&)> f) {
  return [=](const Scene& s) {
    Scene copy = s;
    f(copy);
    return oracle::renderWithMesa(copy, {kSize, kSize}, flat);
  };
}

// The normals an application would get wrong: a unit sphere's model-space normal (its
// model-space position) multiplied by the modelview's upper 3x3 on the CPU, and drawn under the
// identity modelview, so GL's normal matrix is the identity (GL_NORMALIZE as the scene says).
void sphereNormalsByModelview(Scene& s) {
  for (Mesh& m : s.meshes) {
    const glm::dmat4 modelFromEye = glm::inverse(m.eyeFromModel);
    for (std::size_t v = 0; v < m.normalsEye.size(); ++v) {
      const glm::dvec3 pModel = glm::dvec3(modelFromEye * glm::dvec4(m.positionsEye[v], 1.0));
      m.normalsEye[v] = glm::dmat3(m.eyeFromModel) * glm::normalize(pModel);
    }
  }
}

std::vector<MesaMistake> mesaMistakes() {
  auto mesa = [](bool flat) {
    return [flat](const Scene& s) { return oracle::renderWithMesa(s, {kSize, kSize}, flat); };
  };
  auto withState = [](bool flat, std::function<void(SceneState&)> f) {
    return [=](const Scene& s) {
      Scene copy = s;
      f(copy.state);
      return oracle::renderWithMesa(copy, {kSize, kSize}, flat);
    };
  };
  using oracle::MesaDrawOptions;
  return {
      {"flat-vs-smooth", "term-diffuse", false, mesa(true), {}},
      {"viewer", "viewer-local", false, withState(false, [](SceneState& s) { s.localViewer = false; }), {}},
      {"two-sided", "two-side-on", false, withState(false, [](SceneState& s) { s.twoSide = false; }), {}},
      {"fog-distance",
       "data:fog-coarse",
       false,
       withState(false, [](SceneState& s) { s.fog.distance = FogDistance::Radial; }),
       {}},
      // Image operations written in the test (independent_mistakes.h), not verify's helpers.
      {"flipped-rows",
       "light-point",
       false,
       [](const Scene& s) {
         return independent::rowsReversedByIndex(oracle::renderWithMesa(s, {kSize, kSize}, false));
       },
       {}},
      {"srgb-encoded",
       "term-diffuse",
       false,
       [](const Scene& s) {
         return independent::srgbEncodedByClosedForm(oracle::renderWithMesa(s, {kSize, kSize}, false));
       },
       {}},
      // What GL could express only by GL_PERSPECTIVE_CORRECTION_HINT GL_FASTEST, which llvmpipe
      // and softpipe both ignore (a receding triangle draws the same under GL_NICEST and
      // GL_FASTEST on either): the scene on one plane of constant depth, which a correct driver
      // interpolates affinely.
      {"screen-space-interpolation",
       "perspective-receding",
       false,
       [](const Scene& s) {
         return oracle::renderWithMesa(independent::flattenedOntoOneDepth(s), {kSize, kSize}, false);
       },
       {}},
      // The fog factor interpolated: Mesa's unfogged image blended with the fog colour by Mesa's
      // image of the vertices' factors. (GL_FOG_HINT GL_FASTEST would let a driver fog per
      // vertex, but llvmpipe and softpipe both ignore it: a receding fogged triangle draws the
      // same under GL_NICEST and GL_FASTEST on either.)
      {"fog-factor",
       "data:fog-coarse",
       false,
       [](const Scene& s) {
         return independent::foggedByInterpolatedFactor(
             oracle::renderWithMesa(independent::withoutFog(s), {kSize, kSize}, false),
             oracle::renderWithMesa(independent::fogFactorAsColour(s), {kSize, kSize}, false),
             s.state.fog.color);
       },
       {}},
      // Per-fragment lighting, which fixed-function GL does not have: Mesa lights per vertex a
      // mesh cut finer than a pixel (term-specular-low's triangles are about 4 pixels across at
      // 96 x 96, cut 4 times).
      {"per-fragment-lighting",
       "term-specular-low",
       false,
       [](const Scene& s) {
         return oracle::renderWithMesa(independent::subdividedForPerFragmentLighting(s, 4), {kSize, kSize},
                                       false);
       },
       {}},
      {"provoking-vertex", "light-point", true, mesa(true),
       [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; }},
      {"normalize", "scaled-normalize", false, mesa(false), [](SceneState& s) { s.normalize = false; }},
      // The application's mistakes, through GL state.
      {"light-world-space",
       "light-point",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.lightsInWorldSpace = true; }),
       {}},
      {"light-world-space",
       "data:three-lights",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.lightsInWorldSpace = true; }),
       {}},
      {"light-world-space",
       "light-spot",
       true,
       mesaWith(
           true, [](MesaDrawOptions& o) { o.mistakes.lightsInWorldSpace = true; },
           oracle::MesaTransforms::EyeSpace),
       {}},
      {"dropped-term.global-ambient",
       "light-point",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.noGlobalAmbient = true; }),
       {}},
      {"dropped-term.emission",
       "data:emission",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.noEmission = true; }),
       {}},
      {"dropped-term.attenuation",
       "attenuation-quadratic",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.noAttenuation = true; }),
       {}},
      {"dropped-term.attenuation",
       "data:three-lights",
       true,
       mesaWith(true, [](MesaDrawOptions& o) { o.mistakes.noAttenuation = true; }),
       {}},
      {"dropped-term.spot-exponent",
       "light-warn-8",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.noSpotExponent = true; }),
       {}},
      {"dropped-term.specular",
       "term-specular-low",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.noSpecular = true; }),
       {}},
      {"light-count.first-1",
       "data:three-lights",
       false,
       mesaWith(false, [](MesaDrawOptions& o) { o.mistakes.firstLights = 1; }),
       {}},
      {"light-count.first-2",
       "data:three-lights",
       true,
       mesaWith(true, [](MesaDrawOptions& o) { o.mistakes.firstLights = 2; }),
       {}},
      // Mesa draws the quads of the sphere across their other diagonals.
      {"other-triangulation",
       "silhouette-sphere-12",
       false,
       [](const Scene& s) {
         Scene turned = s;
         EXPECT_GT(independent::otherDiagonalOfEachTrianglePair(turned), 40u);
         return oracle::renderWithMesa(turned, {kSize, kSize}, false);
       },
       {}},
      // What GL state cannot express: the scene's normals changed before GL sees them.
      {"normals-inverted",
       "term-diffuse",
       false,
       mesaOfChanged(false,
                     [](Scene& s) {
                       for (Mesh& m : s.meshes)
                         for (glm::dvec3& n : m.normalsEye) n = -n;
                     }),
       {}},
      {"normal-matrix-modelview",
       "data:sphere-stretched",
       false,
       mesaOfChanged(false, sphereNormalsByModelview),
       {}},
      {"normal-matrix-modelview",
       "scaled-no-normalize",
       false,
       mesaOfChanged(false, sphereNormalsByModelview),
       {}},
  };
}

TEST(VerifyMesa, MistakesDrawnByMesaAreConfidentlyDiagnosed) {
  const std::vector<MesaMistake> mistakes = mesaMistakes();
  long checked = 0, edgeOwnershipRanked = 0, edgeOwnershipIndistinguishable = 0;
  double weakest = 1.0, strongestOther = 0.0;
  for (const MesaMistake& m : mistakes) {
    const std::filesystem::path file = sceneFile(m.scene);
    const Scene scene = loadGallery(file);
    const Scene drawn = m.reloadWith ? loadGallery(file, m.reloadWith) : scene;
    // Every scene here is one GL draws: a refusal (std::invalid_argument) fails the test.
    const Image image = m.draw(drawn);
    const VerifyOptions o = optionsFor(m.flatClaimed, {kSize, kSize});
    const SceneReloader reload = [file](const std::function<void(SceneState&)>& adjust) {
      return loadGallery(file, adjust);
    };
    const VerifyResult r = verifyImage(scene, reload, o, image);
    SCOPED_TRACE(m.expected + " drawn by Mesa (" + driver() + ") on " + m.scene + "\n" + describe(r, o));
    EXPECT_EQ(r.verdict.outcome, Outcome::NotConformant);
    ASSERT_TRUE(r.diagnosis.has_value());
    const Diagnosis& d = *r.diagnosis;
    ASSERT_FALSE(d.ranked.empty());
    EXPECT_EQ(d.status, DiagnosisStatus::Diagnosed);
    const Explanation& top = d.ranked.front();
    const Explanation* it = entry(d, m.expected);
    ASSERT_NE(it, nullptr);
    EXPECT_TRUE(it->supported);
    EXPECT_EQ(it->fraction, top.fraction) << "top: " << top.entry.id;
    EXPECT_GE(it->fraction, 0.8);
    weakest = std::min(weakest, it->consistency);
    // No other entry (one that draws only part of the image alike) is supported: without this
    // mistake's entry the diagnosis would not name another.
    const Explanation* other = nullptr;
    for (const Explanation& e : d.ranked)
      if (e.status == EntryStatus::Ranked && e.entry.id != m.expected && e.fraction < it->fraction &&
          e.explained >= kDefaultMinSupport && (!other || e.consistency > other->consistency))
        other = &e;
    if (other) {
      EXPECT_FALSE(other->supported) << other->entry.id;
      strongestOther = std::max(strongestOther, other->consistency);
    }
    std::printf(
        "[ verify ] %s: %-28s %-22s violating %4ld explained %4ld agrees at %4ld of %4ld (%.3f); next %s "
        "%.3f\n",
        driver(), m.expected.c_str(), m.scene.c_str(), d.violating, it->explained, it->agreeing,
        it->differing, it->consistency, other ? other->entry.id.c_str() : "-",
        other ? other->consistency : 0.0);

    // The conformant entry (catalogue.h: the other fill rule, conformant by §3.5.1) is rendered
    // on every scene and is never the diagnosis of a mistake: it changes a few edge pixels
    // (ranked, unsupported) or none ("indistinguishable": nothing changed, nothing explained,
    // after every ranked entry).
    const Explanation* own = entry(d, "edge-ownership");
    ASSERT_NE(own, nullptr);
    EXPECT_NE(own->status, EntryStatus::NotApplicable);
    EXPECT_FALSE(own->supported);
    EXPECT_NE(top.entry.id, "edge-ownership");
    if (own->status == EntryStatus::Indistinguishable) {
      ++edgeOwnershipIndistinguishable;
      EXPECT_EQ(own->differing, 0);
      EXPECT_EQ(own->explained, 0);
      EXPECT_EQ(own->note.rfind("changes no pixel of", 0), 0u) << own->note;
    } else {
      ++edgeOwnershipRanked;
      EXPECT_GT(own->differing, 0);
    }
    bool othersBegun = false;
    for (const Explanation& e : d.ranked) {
      if (e.status != EntryStatus::Ranked) othersBegun = true;
      if (othersBegun) {
        EXPECT_NE(e.status, EntryStatus::Ranked) << e.entry.id << " is ranked after an entry that is not";
      }
      if (e.status == EntryStatus::Indistinguishable) {
        EXPECT_EQ(e.differing, 0) << e.entry.id;
        EXPECT_FALSE(e.supported) << e.entry.id;
      }
    }
    ++checked;
  }
  // Every mistake above was drawn and judged, on either driver.
  EXPECT_EQ(checked, long(mistakes.size()));
  // Both of edge-ownership's documented behaviours occurred.
  EXPECT_GT(edgeOwnershipRanked, 0);
  EXPECT_GT(edgeOwnershipIndistinguishable, 0);
  std::printf(
      "[ verify ] %s: %ld of %zu mistakes drawn and diagnosed; the named entries agree at %.3f or more, any "
      "other "
      "entry explaining %ld pixels or more at %.3f at most; edge-ownership ranked %ld times, "
      "indistinguishable %ld "
      "times\n",
      driver(), checked, mistakes.size(), weakest, kDefaultMinSupport, strongestOther, edgeOwnershipRanked,
      edgeOwnershipIndistinguishable);
}

// The edge-ownership entry is what the other fill rule draws. Mesa's window turned by 180
// degrees swaps the owners of samples on shared edges; the turned image must be conformant, and
// where the driver's own image is one of the rasterizer's two fill rules (left and bottom edges,
// the rasterizer's default and the envelope's as-drawn image; or right and top edges, the
// entry's render), the turned image must be the other, within a step everywhere. llvmpipe owns
// by left and bottom edges; softpipe by right and top on axis-aligned edges, and breaks ties on
// diagonal edges its own way (light-point's diagonal through pixel centres). grid-on-centres has
// every grid line on pixel centres (`shadelab scene grid --cells 8x8 --ortho 1,1 --translate
// 0.010416666666666666,0.010416666666666666,0 --light point:0.3,0.2,1`, at 96 x 96).
TEST(VerifyMesa, TheOtherFillRuleIsConformantAndIsTheEdgeOwnershipEntry) {
  long exercised = 0;
  for (const std::string name :
       {"data:grid-on-centres", "light-point", "orientation-quad-0", "silhouette-sphere-12"})
    for (bool flat : {true, false}) {
      const Scene scene = loadGallery(sceneFile(name));
      oracle::MesaDrawOptions turnedOptions = drawing(flat);
      turnedOptions.rotated180 = true;
      const Image turned = oracle::renderWithMesa(scene, {kSize, kSize}, turnedOptions);
      const Image own = oracle::renderWithMesa(scene, {kSize, kSize}, drawing(flat));
      const VerifyOptions o = optionsFor(flat, {kSize, kSize});
      const VerifyResult r = verifyImage(scene, {}, o, turned);
      EXPECT_EQ(r.verdict.violating, 0) << name << " (" << driver() << ")\n" << describe(r, o);
      auto rasterizer = [&](render::EdgeOwnership rule) {
        render::Request request = envelopeRequest(o.envelope, {0.0, 0.0});
        request.raster.ownership = rule;
        return render::render(scene, request).color;
      };
      const Image leftBottom = rasterizer(render::EdgeOwnership::LeftBottom);
      const Image rightTop = rasterizer(render::EdgeOwnership::RightTop);  // the entry's render
      auto apart = [](const Image& a, const Image& b) {
        long n = 0;
        for (int y = 0; y < kSize; ++y)
          for (int x = 0; x < kSize; ++x) {
            int step = 0;
            for (int c = 0; c < 3; ++c)
              step = std::max(step, std::abs(eightBitCode(a.at(x, y, c)) - eightBitCode(b.at(x, y, c))));
            if (step > 1) ++n;
          }
        return n;
      };
      const long changed = apart(turned, own), ownFromLeftBottom = apart(own, leftBottom),
                 ownFromRightTop = apart(own, rightTop);
      SCOPED_TRACE(name + (flat ? " flat" : " gouraud") + " (" + driver() + ")");
      if (ownFromLeftBottom == 0) {
        EXPECT_EQ(apart(turned, rightTop), 0);
      }
      if (ownFromRightTop == 0) {
        EXPECT_EQ(apart(turned, leftBottom), 0);
      }
      if ((ownFromLeftBottom == 0 || ownFromRightTop == 0) && changed > 0) ++exercised;
      if (name == "data:grid-on-centres" && flat) {
        EXPECT_TRUE(ownFromLeftBottom == 0 || ownFromRightTop == 0)
            << "the driver owns edges by neither rule";
        EXPECT_GT(changed, 0) << "no sample on a shared edge";
      }
      std::printf(
          "[ verify ] %s: %-20s %-7s the turned fill rule changes %4ld pixels; own image apart from "
          "left-bottom "
          "%4ld, from right-top %4ld\n",
          driver(), name.c_str(), flat ? "flat" : "gouraud", changed, ownFromLeftBottom, ownFromRightTop);
    }
  EXPECT_GT(exercised, 0);
}

}  // namespace
}  // namespace shadelab::verify
