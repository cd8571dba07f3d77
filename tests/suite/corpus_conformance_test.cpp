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

// The 8-bit PNG's values, as verify reads them back from the file.
Image asPngValues(Image image) {
  for (float& v : image.data()) v = float(quantize8(v)) / 255.0f;
  return image;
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

verify::VerifyResult judge(const SuiteCase& s, const Scene& scene, const Image& image) {
  LoadOptions load;
  load.viewport = {s.width, s.height};
  verify::VerifyOptions o;
  o.envelope.method = render::parseMethod(s.method);
  o.envelope.viewport = load.viewport;
  o.diagnose = false;
  const verify::SceneReloader reload = [&](const std::function<void(SceneState&)>& adjust) {
    LoadOptions again = load;
    again.adjustState = adjust;
    return loadScene(s.scenePath, again);
  };
  return verify::verifyImage(scene, reload, o, image);
}

TEST(CorpusConformance, ShadelabsRasterizerIsConformantOnEveryCase) {
  const std::filesystem::path dir = test::tempDir("corpus-conformance", test::TempDirState::Absent);
  writeCorpus(dir.string(), {});
  const Caselist list = readCaselist((dir / "caselist.txt").string());
  ASSERT_GT(list.cases.size(), 0u);
  int flat = 0, gouraud = 0;
  for (const SuiteCase& s : list.cases) {
    LoadOptions load;
    load.viewport = {s.width, s.height};
    const Scene scene = loadScene(s.scenePath, load);
    render::Request r;
    r.method = render::parseMethod(s.method);
    r.viewport = load.viewport;
    r.progress = false;
    const Image image = asPngValues(render::render(scene, r).color);
    // Every case shows something: a culled back view may be empty, anything else draws, and
    // the non-extreme cases fill a good part of the image.
    const double drawn = drawnFraction(image, scene.state.background);
    const bool culled = s.name.find(".back-culled.") != std::string::npos;
    if (!culled) {
      EXPECT_GT(drawn, 0.0) << s.name << " draws nothing";
      if (s.name.rfind("extreme.", 0) != 0) {
        EXPECT_GE(drawn, 0.1) << s.name;
      }
    }
    const verify::VerifyResult result = judge(s, scene, image);
    (r.method == render::Method::Flat ? flat : gouraud)++;
    if (result.verdict.outcome == verify::Outcome::Conformant) continue;
    std::ostringstream m;
    m << s.name << " (" << s.width << "x" << s.height << ", " << s.method << "): " << result.verdict.violating
      << " of " << result.verdict.pixels << " pixels outside the envelope, max " << result.verdict.maxExcess
      << " steps";
    for (const verify::Violation& v : result.verdict.worst) {
      m << "; worst at (" << v.x << ", " << v.y << ")";
      break;
    }
    ADD_FAILURE() << m.str();
  }
  EXPECT_GT(flat, 0);
  EXPECT_GT(gouraud, 0);
}

// The check can fail: the same images two 8-bit steps too bright are not conformant.
TEST(CorpusConformance, ABrightenedImageIsNot) {
  const std::filesystem::path dir = test::tempDir("corpus-brightened", test::TempDirState::Absent);
  writeCorpus(dir.string(), {});
  const Caselist list = readCaselist((dir / "caselist.txt").string());
  for (std::size_t i = 0; i < list.cases.size(); i += 25) {
    const SuiteCase& s = list.cases[i];
    LoadOptions load;
    load.viewport = {s.width, s.height};
    const Scene scene = loadScene(s.scenePath, load);
    render::Request r;
    r.method = render::parseMethod(s.method);
    r.viewport = load.viewport;
    r.progress = false;
    Image image = asPngValues(render::render(scene, r).color);
    for (float& v : image.data()) v = std::min(1.0f, v + 3.0f / 255.0f);
    EXPECT_EQ(judge(s, scene, image).verdict.outcome, verify::Outcome::NotConformant) << s.name;
  }
}

}  // namespace
}  // namespace shadelab::suite
