// Every case of the corpus drawn by shadelab's own rasterizer, with the case's size and shade
// model, quantised to 8 bits as a PNG holds it, is judged conformant by verify: the image the
// corpus's own reference renderer makes is a legitimate GL 2.1 rendering. A case that fails is
// either outside GL's rules (a corpus bug) or shows a gap in verify's envelope (a verify bug);
// the message gives the case, the violating pixels and the worst pixel so it can be replayed
// with `shadelab render` and `shadelab verify`.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "src/analysis/suite/corpus.h"
#include "src/analysis/verify/verify.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/caselist.h"
#include "src/core/scene/gltf_loader.h"
#include "src/render/render.h"
#include "tests/support/temp_dir.h"

namespace shadelab::suite {
namespace {

// The corpus, written once per test process.
const Caselist& writtenCorpus() {
  static const Caselist list = [] {
    const std::filesystem::path dir = test::tempDir("corpus-conformance", test::TempDirState::Absent);
    writeCorpus(dir.string(), {});
    return readCaselist((dir / "caselist.txt").string());
  }();
  return list;
}

LoadOptions loadOptionsFor(const SuiteCase& s) {
  LoadOptions load;
  load.viewport = {s.width, s.height};
  return load;
}

// The rasterizer's image as the 8-bit PNG `shadelab render` writes holds it, read back.
Image renderAsPng(const Scene& scene, const SuiteCase& s, render::Method method) {
  render::Request r;
  r.method = method;
  r.viewport = loadOptionsFor(s).viewport;
  r.progress = false;
  Image image = render::render(scene, r).color;
  for (float& v : image.data()) v = float(quantize8(v)) / 255.0f;
  return image;
}

// `shadelab verify SCENE IMAGE --method M --no-diagnosis`, in process.
verify::VerifyResult judge(const SuiteCase& s, const Scene& scene, render::Method method,
                           const Image& image) {
  const LoadOptions load = loadOptionsFor(s);
  verify::VerifyOptions o;
  o.envelope.method = method;
  o.envelope.viewport = load.viewport;
  o.diagnose = false;
  const verify::SceneReloader reload = [&](const std::function<void(SceneState&)>& adjust) {
    LoadOptions again = load;
    again.adjustState = adjust;
    return loadScene(s.scenePath, again);
  };
  return verify::verifyImage(scene, reload, o, image);
}

std::string describeFailure(const SuiteCase& s, render::Method method, const verify::Verdict& v) {
  std::ostringstream m;
  m << s.name << " (" << s.width << "x" << s.height << ", " << render::methodName(method)
    << "): " << v.violating << " of " << v.pixels << " pixels outside the envelope, max " << v.maxExcess
    << " steps";
  if (!v.worst.empty()) m << "; worst at (" << v.worst[0].x << ", " << v.worst[0].y << ")";
  return m.str();
}

// The fraction of pixels not of the background colour.
double drawnFraction(const Image& image, const glm::dvec3& background) {
  long drawn = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs |= quantize8(image.at(x, y, c)) != quantize8(float(background[c]));
      drawn += differs;
    }
  return double(drawn) / (double(image.width()) * image.height());
}

TEST(CorpusConformance, ShadelabsRasterizerIsConformantOnEveryCase) {
  const Caselist& list = writtenCorpus();
  ASSERT_GT(list.cases.size(), 0u);
  int flat = 0, gouraud = 0;
  for (const SuiteCase& s : list.cases) {
    const Scene scene = loadScene(s.scenePath, loadOptionsFor(s));
    const render::Method method = render::parseMethod(s.method);
    (method == render::Method::Flat ? flat : gouraud)++;
    const Image image = renderAsPng(scene, s, method);
    // Every case shows something: a culled back view may be empty, anything else draws, and
    // the cases other than the extremes fill a good part of the image.
    const double drawn = drawnFraction(image, scene.state.background);
    if (s.name.find(".back-culled.") == std::string::npos) {
      EXPECT_GT(drawn, 0.0) << s.name << " draws nothing";
      if (s.name.rfind("extreme.", 0) != 0) {
        EXPECT_GE(drawn, 0.1) << s.name;
      }
    }
    const verify::Verdict v = judge(s, scene, method, image).verdict;
    if (v.outcome != verify::Outcome::Conformant) ADD_FAILURE() << describeFailure(s, method, v);
  }
  EXPECT_GT(flat, 0);
  EXPECT_GT(gouraud, 0);
}

// A runner may draw a case in the other shade model too; the scenes hold nothing that only
// one of them may draw.
TEST(CorpusConformance, EveryCaseIsConformantInTheOtherShadeModelToo) {
  for (const SuiteCase& s : writtenCorpus().cases) {
    const Scene scene = loadScene(s.scenePath, loadOptionsFor(s));
    const render::Method method = s.method == "flat" ? render::Method::Gouraud : render::Method::Flat;
    const verify::Verdict v = judge(s, scene, method, renderAsPng(scene, s, method)).verdict;
    if (v.outcome != verify::Outcome::Conformant) ADD_FAILURE() << describeFailure(s, method, v);
  }
}

// The check can fail: every 25th case's image three 8-bit steps too bright is not conformant.
TEST(CorpusConformance, ABrightenedImageIsNot) {
  const Caselist& list = writtenCorpus();
  for (std::size_t i = 0; i < list.cases.size(); i += 25) {
    const SuiteCase& s = list.cases[i];
    const Scene scene = loadScene(s.scenePath, loadOptionsFor(s));
    const render::Method method = render::parseMethod(s.method);
    Image image = renderAsPng(scene, s, method);
    for (float& v : image.data()) v = std::min(1.0f, v + 3.0f / 255.0f);
    EXPECT_EQ(judge(s, scene, method, image).verdict.outcome, verify::Outcome::NotConformant) << s.name;
  }
}

// The cases catch what their names say: drawn with one GL state wrong (the scene reloaded with
// it changed), the cases whose names have every part of `in` and none of `out` are judged not
// conformant. Every group case is; of the core's, a few are allowed to miss, because a
// covering design puts each pair in some case but cannot keep a third value from hiding it
// (a narrow spot falling between a strip's vertices, a highlight away from every vertex),
// where the mistake moves no pixel more than the one 8-bit step verify always admits. Those
// are printed.
TEST(CorpusConformance, CasesCatchTheMistakeTheirNameSays) {
  struct Mistake {
    const char* what;
    std::vector<std::string> in, out;
    std::function<void(SceneState&)> adjust;
  };
  const std::vector<Mistake> mistakes = {
      {"the provoking vertex ignored",
       {"prim.", ".pv-first.", ".flat"},
       {".polygons.", ".hexagon."},
       [](SceneState& s) { s.provokingVertex = ProvokingVertex::Last; }},
      {"the provoking vertex ignored",
       {"core.", ".pv-first.", ".flat."},
       {".polygons."},
       [](SceneState& s) { s.provokingVertex = ProvokingVertex::Last; }},
      {"GL_NORMALIZE always on", {"normals.", ".raw."}, {}, [](SceneState& s) { s.normalize = true; }},
      {"GL_NORMALIZE always on", {"core.", ".scaled-raw."}, {}, [](SceneState& s) { s.normalize = true; }},
      {"two-sided lighting ignored", {".back-twoside."}, {}, [](SceneState& s) { s.twoSide = false; }},
      {"two-sided lighting always on", {".back-oneside."}, {}, [](SceneState& s) { s.twoSide = true; }},
      {"colour material ignored",
       {"colormaterial.", ".face-front-and-back."},
       {},
       [](SceneState& s) { s.colorMaterial.enabled = false; }},
      {"colour material ignored",
       {"core."},
       {".cm-off."},
       [](SceneState& s) { s.colorMaterial.enabled = false; }},
      {"fog ignored", {"fog."}, {}, [](SceneState& s) { s.fog.mode = FogMode::None; }},
      {"fog ignored", {"core."}, {".fog-none."}, [](SceneState& s) { s.fog.mode = FogMode::None; }},
      {"the local viewer ignored", {".viewer-local."}, {}, [](SceneState& s) { s.localViewer = false; }},
      {"lighting off", {"atten."}, {}, [](SceneState& s) { s.lighting = false; }},
  };
  const auto matches = [](const std::string& name, const Mistake& m) {
    for (const std::string& p : m.in)
      if (name.find(p) == std::string::npos) return false;
    for (const std::string& p : m.out)
      if (name.find(p) != std::string::npos) return false;
    return true;
  };
  for (const Mistake& m : mistakes) {
    int applied = 0, missed = 0;
    for (const SuiteCase& s : writtenCorpus().cases) {
      if (!matches(s.name, m)) continue;
      ++applied;
      LoadOptions wrong = loadOptionsFor(s);
      wrong.adjustState = m.adjust;
      const render::Method method = render::parseMethod(s.method);
      const Image image = renderAsPng(loadScene(s.scenePath, wrong), s, method);
      const Scene scene = loadScene(s.scenePath, loadOptionsFor(s));
      if (judge(s, scene, method, image).verdict.outcome == verify::Outcome::NotConformant) continue;
      ++missed;
      if (s.name.rfind("core.", 0) == 0)
        std::printf("not caught: %s drawn with %s\n", s.name.c_str(), m.what);
      else
        ADD_FAILURE() << s.name << " drawn with " << m.what << " is judged conformant";
    }
    EXPECT_GT(applied, 0) << m.what << ": no case";
    EXPECT_LE(5 * missed, applied) << m.what << ": " << missed << " of " << applied << " cases miss it";
  }
}

}  // namespace
}  // namespace shadelab::suite
