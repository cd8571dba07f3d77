// The report writes its index, one page per scene with every image present and referenced,
// and README.md; the command exits 0 on the default gallery and 2 on bad input.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "report/report_page.h"

namespace shadelab::report {
namespace {

namespace fs = std::filesystem;

fs::path tempFolder(const std::string& name) {
  auto p = fs::temp_directory_path() / ("shadelab-report-page-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args) {
  const int status = std::system((std::string(SHADELAB_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Report, GalleryPagesReferenceEveryImage) {
  const fs::path dir = tempFolder("gallery");
  ReportOptions o;
  o.viewport = {48, 48};
  o.referenceSpp = 4;
  o.galleryTessellations = {8, 16};
  o.sweep.spps = {1};
  const ReportSummary s = writeReport({}, dir.string(), o);
  ASSERT_EQ(s.pages.size(), 2u);
  const std::string index = slurp(dir / "index.html");
  const std::string readme = slurp(dir / "README.md");
  ASSERT_FALSE(index.empty());
  ASSERT_FALSE(readme.empty());
  EXPECT_TRUE(fs::exists(dir / "tradeoff.svg"));
  EXPECT_TRUE(fs::exists(dir / "tessellation.svg"));
  for (const ReportPage& p : s.pages) {
    EXPECT_NE(index.find("href=\"" + p.html + "\""), std::string::npos) << p.html;
    EXPECT_NE(readme.find("## " + p.name), std::string::npos);
    const std::string html = slurp(dir / p.html);
    ASSERT_FALSE(html.empty()) << p.html;
    // truth + flat + Gouraud and Phong with both interpolations
    ASSERT_EQ(p.images.size(), 6u);
    for (const ReportImage& im : p.images) {
      EXPECT_TRUE(fs::exists(dir / im.file)) << im.file;
      EXPECT_NE(html.find("src=\"" + im.file + "\""), std::string::npos) << im.file;
      EXPECT_NE(readme.find("](" + im.file + ")"), std::string::npos) << im.file;
      if (im.id == "truth") continue;
      EXPECT_TRUE(fs::exists(dir / im.heatmap)) << im.heatmap;
      EXPECT_NE(html.find("src=\"" + im.heatmap + "\""), std::string::npos);
      EXPECT_GT(im.rms, 0.0) << im.id;  // a rasterized sphere is never the exact trace
      EXPECT_GE(im.max, im.rms);
    }
    // The interactive part: two selects, a range input, a zoom, embedded data URIs.
    EXPECT_NE(html.find("<select id=\"a\">"), std::string::npos);
    EXPECT_NE(html.find("<select id=\"b\">"), std::string::npos);
    EXPECT_NE(html.find("type=\"range\""), std::string::npos);
    EXPECT_NE(html.find("image-rendering:pixelated"), std::string::npos);
    EXPECT_NE(html.find("data:image/png;base64,iVBOR"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(ReportCommand, EndToEndAndBadInput) {
  const fs::path dir = tempFolder("cli");
  EXPECT_EQ(run("report -o " + dir.string() + " --size 32x32 --tessellations 8 --reference-spp 1 --no-tradeoff -q"), 0);
  EXPECT_TRUE(fs::exists(dir / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "sphere-8.html"));
  EXPECT_TRUE(fs::exists(dir / "README.md"));
  EXPECT_EQ(run("report /nonexistent.gltf -o " + dir.string()), 2);
  EXPECT_EQ(run("report -o " + dir.string() + " --tessellations 2"), 2);
  EXPECT_EQ(run("report"), 2);  // -o is required
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab::report

// The committed gallery (scenes/generate.sh) loads: every .gltf there is a valid scene.
#include "scene/gltf_loader.h"
namespace shadelab::report {
namespace {
TEST(GalleryScenes, EveryCommittedSceneLoads) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".gltf") continue;
    ++count;
    EXPECT_NO_THROW(loadScene(e.path().string(), {"", {64, 64}})) << e.path();
  }
  EXPECT_GE(count, 30);
}
}  // namespace
}  // namespace shadelab::report

// The page's script (wipe, zoom, readout) run in node with a DOM stand-in: the readout under
// the cursor shows every image's 8-bit values at that pixel, as the PNG files hold them.
#include "image/image_io.h"
namespace shadelab::report {
namespace {
TEST(ReportPageScript, ReadoutShowsThePixelValuesOfEveryImage) {
  if (std::system("node --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
  const fs::path dir = tempFolder("script");
  ReportOptions o;
  o.viewport = {40, 30};
  o.referenceSpp = 1;
  o.galleryTessellations = {8};
  o.tradeoff = false;
  const ReportSummary s = writeReport({}, dir.string(), o);
  const int x = 23, y = 11, zoom = 3;
  const std::string out = (dir / "readout.txt").string();
  ASSERT_EQ(std::system(("node " + std::string(SHADELAB_SOURCE_DIR) + "/tests/report/page_script.mjs " +
                         (dir / s.pages[0].html).string() + " " + std::to_string(x) + " " + std::to_string(y) +
                         " " + std::to_string(zoom) + " > " + out).c_str()),
            0);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("ia.width " + std::to_string(40 * zoom) + "px"), std::string::npos) << text;
  EXPECT_NE(text.find("clip inset(0 0 0 50%)"), std::string::npos) << text;
  EXPECT_NE(text.find("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"), std::string::npos) << text;
  int checked = 0;
  for (const ReportImage& im : s.pages[0].images) {
    const Image png = readImage((dir / im.file).string());
    std::string expected = im.id;
    expected.resize(27, ' ');
    expected += " ";
    for (int c = 0; c < 3; ++c) {
      char v[16];
      std::snprintf(v, sizeof v, "%.3f", double(quantize8(png.at(x, y, c))) / 255.0);
      expected += (c ? "  " : "") + std::string(v);
    }
    EXPECT_NE(text.find(expected + "\n"), std::string::npos) << expected << "\n" << text;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
  fs::remove_all(dir);
}
}  // namespace
}  // namespace shadelab::report
