// Every case of the corpus drawn by shadelab's own rasterizer, with the case's size and shade
// model, quantised to 8 bits as a PNG holds it, is judged conformant by verify: the image the
// corpus's own reference renderer makes is a legitimate GL 2.1 rendering. A case that fails is
// either outside GL's rules (a corpus bug) or shows a gap in verify's envelope (a verify bug);
// the message gives the case, the violating pixels and the worst pixel so it can be replayed
// with `shadelab render` and `shadelab verify`.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <sstream>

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

}  // namespace
}  // namespace shadelab::suite
