// The report writes its index, one page per scene with every image present and referenced,
// and README.md; the command exits 0 on the default gallery and 2 on bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/analysis/report/report.h"
#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::report {
namespace {

namespace fs = std::filesystem;

using test::readFile;
using test::runCommand;
using test::runShadelab;
using test::shellQuote;
using test::Stderr;
using test::tempDir;
using test::TempDirState;

TEST(Report, GalleryPagesReferenceEveryImage) {
  const fs::path dir = tempDir("report-page-gallery", TempDirState::Absent);
  ReportOptions o;
  o.viewport = {48, 48};
  o.referenceSpp = 4;
  o.galleryTessellations = {8, 16};
  o.sweep.spps = {1};
  const ReportSummary s = writeReport({}, dir.string(), o);
  ASSERT_EQ(s.pages.size(), 2u);
  const std::string index = readFile(dir / "index.html");
  const std::string readme = readFile(dir / "README.md");
  ASSERT_FALSE(index.empty());
  ASSERT_FALSE(readme.empty());
  EXPECT_TRUE(fs::exists(dir / "tradeoff.svg"));
  EXPECT_TRUE(fs::exists(dir / "tessellation.svg"));
  EXPECT_TRUE(fs::exists(dir / "artefacts.html"));
  for (const ReportPage& p : s.pages) {
    EXPECT_NE(index.find("href=\"" + p.html + "\""), std::string::npos) << p.html;
    EXPECT_NE(readme.find("## " + p.name), std::string::npos);
    const std::string html = readFile(dir / p.html);
    ASSERT_FALSE(html.empty()) << p.html;
    // truth + flat + Gouraud and Phong with both interpolations
    ASSERT_EQ(p.images().size(), 6u);
    for (const ReportImage& im : p.images()) {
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

TEST(Report, SphereGalleryAndFilesTogether) {
  const fs::path dir = tempDir("report-page-mixed", TempDirState::Absent);
  ReportOptions o;
  o.viewport = {40, 40};
  o.referenceSpp = 1;
  o.galleryTessellations = {6, 12};
  o.sweep.spps = {1};
  o.sweep.methods = {"gouraud"};
  o.artefacts = false;
  const std::string sphereFile = std::string(SHADELAB_SOURCE_DIR) + "/scenes/silhouette-sphere-6.gltf";
  const ReportSummary s = writeReport({sphereFile, kSphereGallery, sphereFile}, dir.string(), o);
  ASSERT_EQ(s.pages.size(), 4u);
  EXPECT_EQ(s.pages[0].name, "silhouette-sphere-6");
  EXPECT_EQ(s.pages[1].name, "sphere-6");
  EXPECT_EQ(s.pages[2].name, "sphere-12");
  EXPECT_EQ(s.pages[3].name, "silhouette-sphere-6-2");  // the same file twice: two pages
  // The gallery's plots on the index; the spheres' pages show the gallery's sweep, each file
  // its own sweep, over its own mesh and its exact sphere re-tessellated at 6 and 12.
  EXPECT_TRUE(fs::exists(dir / "tessellation.svg"));
  EXPECT_EQ(s.pages[1].tradeoffSvg, "tradeoff.svg");
  ASSERT_EQ(s.pages[0].tradeoffSvg, "silhouette-sphere-6/tradeoff.svg");
  EXPECT_NE(readFile(dir / s.pages[0].tradeoffSvg).find("<svg"), std::string::npos);
  const nlohmann::json sweep = nlohmann::json::parse(readFile(dir / "silhouette-sphere-6" / "tradeoff.json"));
  std::vector<int> tessellations;
  for (const auto& p : sweep["tradeoff"][0]["points"]) tessellations.push_back(p["tessellation"]);
  EXPECT_EQ(tessellations, (std::vector<int>{0, 6, 12}));
  fs::remove_all(dir);
}

// Every render request is validated before anything renders or is written: a sample count the
// renderers refuse (3 is not a square) stops the report with a message naming the option as
// the user spelled it, and no output folder appears.
TEST(ReportCommand, RefusesEveryBadRequestBeforeWritingAnything) {
  const fs::path dir = tempDir("report-page-cli-refuse", TempDirState::Absent);
  fs::create_directories(dir);
  const fs::path out = dir / "r";
  const std::string file = std::string(SHADELAB_SOURCE_DIR) + "/scenes/silhouette-sphere-6.gltf";
  struct Case {
    std::string args, option;
  };
  for (const Case& c : {Case{"--spp 3", "--spp"}, Case{"--spp 3 --no-tradeoff --no-artefacts", "--spp"},
                        Case{file + " --spp 3", "--spp"}, Case{"--reference-spp 3", "--reference-spp"},
                        Case{"--sweep-spp 1,3", "--sweep-spp"}, Case{"--threads 5000", "--threads"},
                        Case{file + " /nonexistent/second.gltf", "/nonexistent/second.gltf"},
                        Case{file + " " + std::string(SHADELAB_TEST_DATA) + "/broken/accessor_bad_type.gltf",
                             "accessor_bad_type.gltf"}}) {
    const test::CommandResult r = runShadelab(
        "report " + c.args + " -o " + out.string() + " --size 16x16 --tessellations 8", Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    const std::string& text = r.out;
    EXPECT_NE(text.find(c.option), std::string::npos) << c.args << "\n" << text;
    EXPECT_EQ(text.find(": rendering"), std::string::npos) << c.args << "\n" << text;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  fs::remove_all(dir);
}

TEST(ReportCommand, EndToEndAndBadInput) {
  const fs::path dir = tempDir("report-page-cli", TempDirState::Absent);
  EXPECT_EQ(runShadelab("report -o " + dir.string() +
                        " --size 32x32 --tessellations 8 --reference-spp 1 --no-tradeoff -q")
                .exitCode,
            0);
  EXPECT_TRUE(fs::exists(dir / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "sphere-8.html"));
  EXPECT_TRUE(fs::exists(dir / "README.md"));
  EXPECT_EQ(runShadelab("report /nonexistent.gltf -o " + dir.string()).exitCode, 2);
  EXPECT_EQ(runShadelab("report -o " + dir.string() + " --tessellations 2").exitCode, 2);
  EXPECT_EQ(runShadelab("report").exitCode, 2);  // -o is required
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab::report

// The committed gallery (scenes/generate.sh) loads: every .gltf there is a valid scene.
#include "src/core/scene/gltf_loader.h"
namespace shadelab::report {
namespace {
TEST(GalleryScenes, EveryCommittedSceneLoads) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".gltf") continue;
    ++count;
    EXPECT_NO_THROW(loadScene(e.path().string(), {"", {64, 64}, {}})) << e.path();
  }
  EXPECT_GE(count, 30);
}
}  // namespace
}  // namespace shadelab::report

// The page's script (wipe, zoom, readout) run in node with a DOM stand-in: the readout under
// the cursor shows every image's 8-bit values at that pixel, as the PNG files hold them.
#include "src/core/image/image_io.h"
namespace shadelab::report {
namespace {
TEST(ReportPageScript, ReadoutShowsThePixelValuesOfEveryImage) {
  ASSERT_EQ(runCommand("node --version").exitCode, 0) << "node is missing: run .ci/install-deps";
  const fs::path dir = tempDir("report-page-script", TempDirState::Absent);
  ReportOptions o;
  o.viewport = {40, 30};
  o.referenceSpp = 1;
  o.galleryTessellations = {8};
  o.tradeoff = false;
  o.artefacts = false;
  const ReportSummary s = writeReport({}, dir.string(), o);
  const int x = 23, y = 11, zoom = 3;
  const std::string out = (dir / "readout.txt").string();
  ASSERT_EQ(runCommand("node " + std::string(SHADELAB_SOURCE_DIR) + "/tests/report/page_script.mjs " +
                       (dir / s.pages[0].html).string() + " " + std::to_string(x) + " " + std::to_string(y) +
                       " " + std::to_string(zoom) + " > " + out)
                .exitCode,
            0);
  const std::string text = readFile(out);
  EXPECT_NE(text.find("ia.width " + std::to_string(40 * zoom) + "px"), std::string::npos) << text;
  EXPECT_NE(text.find("clip inset(0 0 0 50%)"), std::string::npos) << text;
  EXPECT_NE(text.find("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"), std::string::npos)
      << text;
  int checked = 0;
  for (const ReportImage& im : s.pages[0].images()) {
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

// ---- the artefacts section and the per-scene artefact figures ----
#include <cmath>
#include <map>

#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/analysis/report/artefact_plots.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"
namespace shadelab::report {
namespace {

// The series of an SVG written by renderSvg: name -> (markers, dashed path present).
struct SvgSeries {
  int markers = 0;
  bool dashed = false;
};
// (Plain string scanning: GCC 12's <regex> trips -Wmaybe-uninitialized in the sanitizer build.)
std::map<std::string, SvgSeries> svgSeries(const std::string& svg) {
  std::map<std::string, SvgSeries> out;
  const std::string open = "<g class=\"series\" data-name=\"";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const std::size_t nameBegin = at + open.size(), nameEnd = svg.find('"', nameBegin);
    const std::size_t bodyBegin = svg.find('>', nameEnd), bodyEnd = svg.find("</g>", bodyBegin);
    if (nameEnd == std::string::npos || bodyBegin == std::string::npos || bodyEnd == std::string::npos) break;
    const std::string body = svg.substr(bodyBegin + 1, bodyEnd - bodyBegin - 1);
    SvgSeries s;
    for (std::size_t p = body.find("<circle"); p != std::string::npos; p = body.find("<circle", p + 1))
      ++s.markers;
    s.dashed = body.find("<path") != std::string::npos && body.find("stroke-dasharray") != std::string::npos;
    out[svg.substr(nameBegin, nameEnd - nameBegin)] = s;
  }
  return out;
}

// Every <img src> of a page names a file that exists (relative to the report folder).
void expectEveryImageExists(const fs::path& dir, const std::string& page) {
  const std::string html = readFile(dir / page);
  ASSERT_FALSE(html.empty()) << page;
  const std::string open = "<img src=\"";
  int count = 0;
  for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const std::size_t begin = at + open.size(), end = html.find('"', begin);
    if (end == std::string::npos) break;
    const std::string src = html.substr(begin, end - begin);
    if (src.rfind("data:", 0) == 0) continue;
    EXPECT_TRUE(fs::exists(dir / src)) << page << ": " << src;
    ++count;
  }
  EXPECT_GT(count, 0) << page;
}

ArtefactSectionOptions smallArtefactRuns() {
  ArtefactSectionOptions a;
  a.perspective.lengths = {1.0, 4.0, 16.0};
  a.orientation.angles = 4;
  a.silhouette.segments = {6, 12, 24};
  return a;
}

std::string writeScene(const fs::path& dir, const std::string& name, const nlohmann::json& gltf) {
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".gltf")).string();
  writeTextFileAtomically(path, gltf.dump(1));
  return path;
}

// A one-cell floor, value 0 at the near edge and 1 at the far edge, lighting off (the
// perspective artefact's scene), seen from above its near edge; orthographic when orthoMag > 0.
nlohmann::json floorScene(double length, double orthoMag) {
  generate::RecedingOptions ro;
  ro.cellsAcross = 1;
  ro.cellsAlong = 1;
  ro.width = 1.0;
  ro.length = length;
  ro.patternValues = {0.0, 1.0};
  generate::CommonOptions c;
  c.state.lighting = false;
  c.lights.none = true;
  c.material.doubleSided = true;
  c.camera.position = glm::dvec3(0.0, 1.0, 0.5);
  c.camera.lookAt = glm::dvec3(0.0, 0.0, -0.5 * length);
  c.camera.yfovDegrees = 90.0;
  c.camera.znear = 0.01;
  if (orthoMag > 0) c.camera.orthoMag = glm::dvec2(orthoMag, orthoMag);
  return generate::makeRecedingScene(ro, c);
}

TEST(ReportArtefacts, PageAndPlotsHoldTheRunsNumbersAndTheAnalyticCurves) {
  const fs::path dir = tempDir("report-page-artefacts", TempDirState::Absent);
  generate::SphereOptions so;
  so.segments = 8;
  so.rings = 4;
  const std::string sphere = writeScene(dir / "in", "sphere", generate::makeSphereScene(so, {}));
  ReportOptions o;
  o.viewport = {64, 64};
  o.referenceSpp = 1;
  o.tradeoff = false;
  o.artefactRuns = smallArtefactRuns();
  const ReportSummary s = writeReport({sphere}, (dir / "out").string(), o);
  const fs::path out = dir / "out";
  ASSERT_TRUE(s.artefacts.ran);
  EXPECT_GT(s.artefacts.seconds, 0.0);

  // The page, linked from the index and from README.md, with its images present.
  ASSERT_TRUE(fs::exists(out / "artefacts.html"));
  EXPECT_NE(readFile(out / "index.html").find("href=\"artefacts.html\""), std::string::npos);
  const std::string readme = readFile(out / "README.md");
  EXPECT_NE(readme.find("## Artefacts"), std::string::npos);
  for (const std::string& svg :
       {s.artefacts.perspectiveSvg, s.artefacts.orientationSvg, s.artefacts.silhouetteSvg}) {
    EXPECT_TRUE(fs::exists(out / svg)) << svg;
    EXPECT_NE(readFile(out / "artefacts.html").find("src=\"" + svg + "\""), std::string::npos) << svg;
    EXPECT_NE(readme.find("](" + svg + ")"), std::string::npos) << svg;
  }
  expectEveryImageExists(out, "artefacts.html");
  expectEveryImageExists(out, s.pages[0].html);

  // Perspective: one marker per floor, the analytic curve dashed without markers.
  const auto persp = svgSeries(readFile(out / s.artefacts.perspectiveSvg));
  ASSERT_EQ(persp.size(), 2u);
  EXPECT_EQ(persp.at("measured (Gouraud, screen-space)").markers, 3);
  EXPECT_TRUE(persp.at("(sqrt(r)-1)/(sqrt(r)+1)").dashed);
  EXPECT_EQ(persp.at("(sqrt(r)-1)/(sqrt(r)+1)").markers, 0);
  // Orientation: one series per method, one marker per angle.
  const auto orient = svgSeries(readFile(out / s.artefacts.orientationSvg));
  ASSERT_EQ(orient.size(), 3u);
  for (const auto& [name, series] : orient) {
    EXPECT_EQ(series.markers, 4) << name;
    EXPECT_NE(name.find("(spread "), std::string::npos) << name;
  }
  // Silhouette: raster, tracer mesh and the hull inset per tessellation; the bound dashed.
  const auto sil = svgSeries(readFile(out / s.artefacts.silhouetteSvg));
  ASSERT_EQ(sil.size(), 4u);
  EXPECT_EQ(sil.at("raster (Gouraud)").markers, 3);
  EXPECT_EQ(sil.at("tracer on the mesh").markers, 3);
  EXPECT_EQ(sil.at("predicted: hull inset").markers, 3);
  EXPECT_TRUE(sil.at("predicted: hull inset").dashed);
  EXPECT_TRUE(sil.at("R(1-cos(pi/N))").dashed);
  EXPECT_EQ(sil.at("R(1-cos(pi/N))").markers, 0);

  // The perspective plot holds runPerspective's numbers: the same run done here, on its own.
  const fs::path own = dir / "own";
  fs::create_directories(own);
  artefacts::RunContext c;
  c.outDir = own.string();
  c.viewport = o.viewport;
  c.writeImages = false;
  const artefacts::PerspectiveResult ref = artefacts::runPerspective(o.artefactRuns.perspective, c);
  ASSERT_EQ(ref.series.size(), 3u);
  const Plot plot = perspectivePlot(s.artefacts.perspective);
  ASSERT_EQ(plot.series.size(), 2u);
  ASSERT_EQ(plot.series[0].x.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(plot.series[0].x[i], ref.series[i].r);
    EXPECT_DOUBLE_EQ(plot.series[0].y[i], ref.series[i].measured);
    char cell[48];
    std::snprintf(cell, sizeof cell, "<td>%.5f</td>", ref.series[i].measured);
    EXPECT_NE(readFile(out / "artefacts.html").find(cell), std::string::npos) << cell;
  }
  const Series& bound = plot.series[1];
  ASSERT_EQ(bound.x.size(), std::size_t(kAnalyticSamples));
  EXPECT_DOUBLE_EQ(bound.x.front(), ref.series.front().r);
  EXPECT_NEAR(bound.x.back(), ref.series.back().r, 1e-9 * ref.series.back().r);
  for (std::size_t i = 0; i < bound.x.size(); ++i)
    EXPECT_DOUBLE_EQ(bound.y[i], (std::sqrt(bound.x[i]) - 1) / (std::sqrt(bound.x[i]) + 1));
  EXPECT_EQ(readFile(out / s.artefacts.perspectiveSvg), perspectiveSvg(ref));

  // The silhouette bound is R (1 - cos(pi / N)) with the run's projected radius.
  const Plot sp = silhouettePlot(s.artefacts.silhouette);
  const double R = s.artefacts.silhouette.series.front().radiusPixels;
  for (std::size_t i = 0; i < sp.series[2].x.size(); ++i)
    EXPECT_NEAR(sp.series[2].y[i], R * (1 - std::cos(3.14159265358979323846 / sp.series[2].x[i])), 1e-12);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(sp.series[3].y[i], s.artefacts.silhouette.series[i].hullInset);
  fs::remove_all(dir);
}

TEST(ReportFigures, EachSceneGetsTheFiguresThatApplyToIt) {
  const fs::path dir = tempDir("report-page-figures", TempDirState::Absent);
  generate::SphereOptions so;
  so.segments = 6;
  so.rings = 3;
  const std::string sphere = writeScene(dir / "in", "sphere", generate::makeSphereScene(so, {}));
  const std::string persp = writeScene(dir / "in", "floor-perspective", floorScene(8.0, 0.0));
  const std::string ortho = writeScene(dir / "in", "floor-ortho", floorScene(2.0, 1.5));
  ReportOptions o;
  o.viewport = {64, 64};
  o.referenceSpp = 4;
  o.tradeoff = false;
  o.artefacts = false;
  const fs::path out = dir / "out";
  const ReportSummary s = writeReport({sphere, persp, ortho}, out.string(), o);
  ASSERT_EQ(s.pages.size(), 3u);
  EXPECT_FALSE(s.artefacts.ran);
  EXPECT_FALSE(fs::exists(out / "artefacts.html"));
  EXPECT_FALSE(fs::exists(out / "artefacts"));
  EXPECT_EQ(readFile(out / "index.html").find("artefacts.html\""), std::string::npos);
  const std::string readme = readFile(out / "README.md");
  for (const ReportPage& p : s.pages) {
    ASSERT_EQ(p.figures.size(), 3u) << p.name;
    expectEveryImageExists(out, p.html);
    EXPECT_NE(readFile(out / p.html).find("<h2>Artefact figures</h2>"), std::string::npos);
    EXPECT_EQ(readFile(out / p.html).find("href=\"artefacts.html\""), std::string::npos)
        << "a link to a page not written";
  }

  // The exact sphere: its outline differs from the 6-segment mesh's by pixels.
  const ReportPage& ps = s.pages[0];
  const SceneFigure& silhouette = ps.figure("silhouette");
  ASSERT_TRUE(silhouette.applies);
  const double h = silhouette.value("Hausdorff distance (px)");
  EXPECT_TRUE(std::isfinite(h));
  EXPECT_GE(h, 1.0);
  // The generated sphere has a white specular material and a light: the highlight applies, and
  // Phong keeps more of the peak than Gouraud on 6 segments.
  const SceneFigure& hl = ps.figure("highlight");
  ASSERT_TRUE(hl.applies);
  EXPECT_GT(hl.value("ground truth peak"), 0.0);
  EXPECT_GT(hl.value("Phong peak / truth peak"), hl.value("Gouraud peak / truth peak"));

  // The floors: no exact surface, lighting off.
  for (std::size_t i : {1u, 2u}) {
    const ReportPage& p = s.pages[i];
    EXPECT_FALSE(p.figure("silhouette").applies);
    EXPECT_TRUE(p.figure("silhouette").values.empty());
    EXPECT_NE(p.figure("silhouette").note.find("no exact surface declared"), std::string::npos);
    EXPECT_NE(readFile(out / p.html).find("no exact surface declared"), std::string::npos);
    EXPECT_FALSE(p.figure("highlight").applies);
    EXPECT_NE(p.figure("highlight").note.find("lighting is off"), std::string::npos);
  }
  EXPECT_NE(readme.find("- **silhouette**: does not apply: no exact surface declared"), std::string::npos);

  // Screen-space against perspective-correct Gouraud: large on the receding floor, nothing
  // under an orthographic camera (where every w is 1).
  const SceneFigure& fp = s.pages[1].figure("perspective");
  ASSERT_TRUE(fp.applies);
  EXPECT_GT(fp.value("max"), 0.05);
  EXPECT_GT(fp.value("RMS"), 0.0);
  EXPECT_LE(fp.value("RMS"), fp.value("max"));
  EXPECT_GT(fp.value("pixels"), 100.0);
  ASSERT_FALSE(fp.image.empty());
  EXPECT_TRUE(fs::exists(out / fp.image));
  EXPECT_NE(readFile(out / s.pages[1].html).find("src=\"" + fp.image + "\""), std::string::npos);
  EXPECT_NE(readme.find("](" + fp.image + ")"), std::string::npos);
  const SceneFigure& fo = s.pages[2].figure("perspective");
  EXPECT_FALSE(fo.applies);
  EXPECT_GT(fo.value("pixels"), 100.0);  // the floor is in view
  EXPECT_LT(fo.value("max"), 1e-5);
  EXPECT_TRUE(fo.image.empty());
  EXPECT_NE(readFile(out / s.pages[2].html).find("does not apply: the camera is orthographic"),
            std::string::npos);
  fs::remove_all(dir);
}

// ---- the report folder appears whole or not at all ----

// Every file under `dir` with its contents, by path relative to `dir`.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).generic_string()] = readFile(e.path());
  return files;
}

// The names in `dir` (not recursive).
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

ReportOptions tinyReport() {
  ReportOptions o;
  o.viewport = {16, 16};
  o.referenceSpp = 1;
  o.galleryTessellations = {6};
  o.tradeoff = false;
  o.artefacts = false;
  return o;
}

TEST(ReportFolder, AFailedRunLeavesNothingAndKeepsThePreviousReport) {
  const fs::path dir = tempDir("report-page-atomic", TempDirState::Absent);
  generate::SphereOptions so;
  so.segments = 6;
  so.rings = 3;
  const std::string sphere = writeScene(dir / "in", "sphere", generate::makeSphereScene(so, {}));
  const fs::path out = dir / "out";
  writeReport({sphere}, out.string(), tinyReport());
  const auto before = snapshot(out);
  ASSERT_TRUE(before.count("index.html"));
  ASSERT_TRUE(before.count("sphere.html"));

  // Refused up front: a second scene that does not exist, or does not load.
  const std::string broken = std::string(SHADELAB_TEST_DATA) + "/broken/accessor_bad_type.gltf";
  EXPECT_THROW(writeReport({sphere, (dir / "in" / "missing.gltf").string()}, out.string(), tinyReport()),
               InputError);
  EXPECT_THROW(writeReport({kSphereGallery, broken}, out.string(), tinyReport()), InputError);
  // Failing late: the artefacts section refuses its options only after every scene rendered.
  ReportOptions late = tinyReport();
  late.artefacts = true;
  late.artefactRuns.perspective.lengths = {};
  EXPECT_THROW(writeReport({sphere, kSphereGallery}, out.string(), late), InputError);
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"in", "out"})) << "a temporary folder was left";

  // Into a folder that does not exist yet (nor its parent): nothing is left either.
  EXPECT_THROW(writeReport({sphere}, (dir / "new" / "report").string(), late), InputError);
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"in", "out"}));
  fs::remove_all(dir);
}

TEST(ReportFolder, ARerunLeavesOnlyItsOwnPages) {
  const fs::path dir = tempDir("report-page-rerun", TempDirState::Absent);
  generate::SphereOptions so;
  so.segments = 6;
  so.rings = 3;
  const std::string a = writeScene(dir / "in", "a", generate::makeSphereScene(so, {}));
  const std::string b = writeScene(dir / "in", "b", generate::makeSphereScene(so, {}));
  const fs::path out = dir / "out";
  writeReport({a, b, kSphereGallery}, out.string(), tinyReport());
  for (const char* f : {"a.html", "b.html", "b/truth.png", "sphere-6.html", "scenes/sphere-6.gltf"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const ReportSummary s = writeReport({a}, out.string(), tinyReport());
  ASSERT_EQ(s.pages.size(), 1u);
  EXPECT_TRUE(fs::exists(out / "a.html"));
  for (const char* f : {"b.html", "b", "sphere-6.html", "sphere-6", "scenes"})
    EXPECT_FALSE(fs::exists(out / f)) << f;
  EXPECT_EQ(readFile(out / "index.html").find("b.html"), std::string::npos);
  EXPECT_EQ(entries(out), (std::vector<std::string>{"README.md", "a", "a.html", "index.html"}));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"in", "out"}));
  fs::remove_all(dir);
}

TEST(ReportFolder, ReplacesOnlyAnEarlierReport) {
  const fs::path dir = tempDir("report-page-replace", TempDirState::Absent);
  fs::create_directories(dir / "notes");
  writeTextFileAtomically((dir / "notes" / "mine.txt").string(), "not a report");
  writeTextFileAtomically((dir / "file").string(), "a file");
  EXPECT_THROW(writeReport({}, (dir / "notes").string(), tinyReport()), InputError);
  EXPECT_EQ(readFile(dir / "notes" / "mine.txt"), "not a report");
  EXPECT_EQ(entries(dir / "notes"), (std::vector<std::string>{"mine.txt"}));
  EXPECT_THROW(writeReport({}, (dir / "file").string(), tinyReport()), InputError);
  EXPECT_EQ(readFile(dir / "file"), "a file");
  // An empty folder is filled; a trailing slash names the same folder.
  fs::create_directories(dir / "empty");
  writeReport({}, (dir / "empty").string() + "/", tinyReport());
  EXPECT_TRUE(fs::exists(dir / "empty" / "index.html"));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"empty", "file", "notes"}));
  fs::remove_all(dir);
}

// The same from the command line: a run refused for its second scene leaves the previous
// report as it was; a re-run with fewer scenes leaves no page of the scene it dropped.
TEST(ReportCommand, FailedRunKeepsThePreviousReportAndARerunDropsStalePages) {
  const fs::path dir = tempDir("report-page-cli-atomic", TempDirState::Absent);
  fs::create_directories(dir);
  const fs::path out = dir / "r", log = dir / "log.txt";
  const std::string common =
      " -o " + out.string() +
      " --size 16x16 --tessellations 6 --reference-spp 1 --no-tradeoff --no-artefacts -q";
  const std::string a = std::string(SHADELAB_SOURCE_DIR) + "/scenes/silhouette-sphere-6.gltf";
  const std::string b = std::string(SHADELAB_SOURCE_DIR) + "/scenes/perspective-receding.gltf";
  ASSERT_EQ(runShadelab("report " + a + " " + b + common).exitCode, 0);
  ASSERT_TRUE(fs::exists(out / "perspective-receding.html"));
  const auto before = snapshot(out);
  const std::string toLog = " >" + shellQuote(log.string()) + " 2>&1";
  EXPECT_EQ(runShadelab("report " + a + " " + std::string(SHADELAB_TEST_DATA) +
                        "/broken/accessor_bad_type.gltf" + common + toLog)
                .exitCode,
            2);
  EXPECT_NE(readFile(log).find("accessor_bad_type.gltf"), std::string::npos) << readFile(log);
  EXPECT_EQ(runShadelab("report " + a + " /nonexistent/second.gltf" + common + toLog).exitCode, 2);
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(runShadelab("report " + a + common).exitCode, 0);
  EXPECT_TRUE(fs::exists(out / "silhouette-sphere-6.html"));
  EXPECT_FALSE(fs::exists(out / "perspective-receding.html"));
  EXPECT_FALSE(fs::exists(out / "perspective-receding"));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"log.txt", "r"}));
  fs::remove_all(dir);
}

TEST(ReportCommand, ArtefactsFlag) {
  const fs::path dir = tempDir("report-page-cli-artefacts", TempDirState::Absent);
  const std::string common = " --size 32x32 --tessellations 8 --reference-spp 1 --no-tradeoff -q";
  EXPECT_EQ(runShadelab("report -o " + (dir / "with").string() + common).exitCode, 0);
  EXPECT_TRUE(fs::exists(dir / "with" / "artefacts.html"));
  EXPECT_TRUE(fs::exists(dir / "with" / "artefacts" / "perspective.svg"));
  EXPECT_EQ(runShadelab("report -o " + (dir / "without").string() + common + " --no-artefacts").exitCode, 0);
  EXPECT_TRUE(fs::exists(dir / "without" / "index.html"));
  EXPECT_FALSE(fs::exists(dir / "without" / "artefacts.html"));
  EXPECT_FALSE(fs::exists(dir / "without" / "artefacts"));
  // A flag takes no value.
  EXPECT_EQ(runShadelab("report -o " + (dir / "bad").string() + common + " --no-artefacts=maybe").exitCode,
            2);
  const test::CommandResult help = runShadelab("report --help");
  ASSERT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--no-artefacts"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab::report
