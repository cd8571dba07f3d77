// shadelab verify against a real GL implementation: Mesa's own images (llvmpipe, and softpipe
// when GALLIUM_DRIVER=softpipe, as CTest runs this binary a second time) of the oracle scenes
// and of every gallery scene GL can draw must verify with zero violating pixels: verify may
// never call a correct implementation wrong. And the mistakes GL state can express, drawn by
// Mesa, must be refused and diagnosed as themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/verify/verify.h"
#include "src/core/scene/gltf_loader.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"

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

Scene loadGallery(const std::filesystem::path& file, const std::function<void(SceneState&)>& adjust = {}) {
  LoadOptions o;
  o.viewport = {kSize, kSize};
  o.adjustState = adjust;
  return loadScene(file.string(), o);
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

TEST(VerifyMesa, GalleryScenesAreConformant) {
  long images = 0, skipped = 0, falseAlarms = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".gltf") continue;
    const Scene scene = loadGallery(entry.path());
    for (bool flat : {false, true}) {
      Image mesa;
      try {
        mesa = oracle::renderWithMesa(scene, {kSize, kSize}, flat);
      } catch (const std::invalid_argument&) {
        ++skipped;  // Phong specular, depth cue, area lights: not fixed-function GL
        continue;
      }
      const VerifyOptions o = optionsFor(flat, {kSize, kSize});
      const VerifyResult r = verifyImage(scene, {}, o, mesa);
      ++images;
      falseAlarms += r.verdict.violating;
      EXPECT_EQ(r.verdict.violating, 0)
          << entry.path().filename() << (flat ? " flat" : " gouraud") << " (" << driver() << ")\n"
          << describe(r, o);
    }
  }
  EXPECT_GE(images, 60);
  std::printf("[ verify ] %s: %ld gallery images, %ld violating pixels, %ld not drawable by GL\n", driver(),
              images, falseAlarms, skipped);
}

struct MesaMistake {
  std::string expected, scene;
  bool flatClaimed;  // the method verify is told
  std::function<Image(const Scene&)> draw;
  std::function<void(SceneState&)> reloadWith;  // the file reloaded with this state for Mesa
};

TEST(VerifyMesa, MistakesDrawnByMesaAreDiagnosed) {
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
  const std::vector<MesaMistake> mistakes{
      {"flat-vs-smooth", "term-diffuse", false, mesa(true), {}},
      {"viewer", "viewer-local", false, withState(false, [](SceneState& s) { s.localViewer = false; }), {}},
      {"two-sided", "two-side-on", false, withState(false, [](SceneState& s) { s.twoSide = false; }), {}},
      {"fog-distance",
       "../tests/data/verify/fog-coarse",
       false,
       withState(false, [](SceneState& s) { s.fog.distance = FogDistance::Radial; }),
       {}},
      {"flipped-rows",
       "light-point",
       false,
       [](const Scene& s) {
         Image i = oracle::renderWithMesa(s, {kSize, kSize}, false);
         compare::flipRows(i);
         return i;
       },
       {}},
      {"srgb-encoded",
       "term-diffuse",
       false,
       [](const Scene& s) {
         Image i = oracle::renderWithMesa(s, {kSize, kSize}, false);
         compare::encodeSrgb(i);
         return i;
       },
       {}},
      {"provoking-vertex", "light-point", true, mesa(true),
       [](SceneState& s) { s.provokingVertex = ProvokingVertex::First; }},
      {"normalize", "scaled-normalize", false, mesa(false), [](SceneState& s) { s.normalize = false; }},
  };
  for (const MesaMistake& m : mistakes) {
    const std::filesystem::path file = std::string(SHADELAB_SOURCE_DIR) + "/scenes/" + m.scene + ".gltf";
    const Scene scene = loadGallery(file);
    const Scene drawn = m.reloadWith ? loadGallery(file, m.reloadWith) : scene;
    Image image;
    try {
      image = m.draw(drawn);
    } catch (const std::invalid_argument& e) {
      std::printf("[ verify ] %s: %s not drawable here (%s)\n", driver(), m.expected.c_str(), e.what());
      continue;  // radial fog needs GL_NV_fog_distance
    }
    const VerifyOptions o = optionsFor(m.flatClaimed, {kSize, kSize});
    const SceneReloader reload = [file](const std::function<void(SceneState&)>& adjust) {
      return loadGallery(file, adjust);
    };
    const VerifyResult r = verifyImage(scene, reload, o, image);
    SCOPED_TRACE(m.expected + " drawn by Mesa (" + driver() + ") on " + m.scene + "\n" + describe(r, o));
    EXPECT_EQ(r.verdict.outcome, Outcome::NotConformant);
    ASSERT_TRUE(r.diagnosis.has_value());
    ASSERT_FALSE(r.diagnosis->ranked.empty());
    const Explanation& top = r.diagnosis->ranked.front();
    const auto it = std::find_if(r.diagnosis->ranked.begin(), r.diagnosis->ranked.end(),
                                 [&](const Explanation& e) { return e.entry.id == m.expected; });
    ASSERT_NE(it, r.diagnosis->ranked.end());
    EXPECT_EQ(it->fraction, top.fraction) << "top: " << top.entry.id;
    EXPECT_GE(it->fraction, 0.8);
  }
}

}  // namespace
}  // namespace shadelab::verify
