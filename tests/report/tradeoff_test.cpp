// The trade-off sweep on a tiny sphere case, and the command end to end.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/analysis/report/pareto.h"
#include "src/analysis/report/tradeoff.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"
#include "tracer/tracer.h"

namespace shadelab::report {
namespace {

using test::readFile;
using test::runShadelab;
using test::Stderr;
using test::tempDir;
using test::TempDirState;

TEST(Tradeoff, TinySphereFrontIsSortedSubsetWithDecreasingError) {
  const auto folder = tempDir("report-tradeoff-tiny", TempDirState::Emptied);
  const TradeoffGroup g = makeSphereGallery({8, 32}, folder.string());
  TradeoffOptions o;
  o.viewport = {64, 64};
  o.spps = {1, 4};
  o.referenceSpp = 4;
  const TradeoffResult r = runTradeoff(g, o);
  // 2 tessellations x 2 spp x (3 raster + 2 trace-mesh) + 2 spp x 2 trace-exact
  EXPECT_EQ(r.points.size(), 2u * 2u * 5u + 2u * 2u);
  EXPECT_TRUE(r.referenceExact);
  // Five timed runs by default: the cost is their median, inside their range.
  EXPECT_EQ(r.repeat, 5);
  for (const TradeoffPoint& p : r.points) {
    EXPECT_EQ(p.repeats, 5) << p.label();
    EXPECT_LE(p.secondsMin, p.seconds) << p.label();
    EXPECT_LE(p.seconds, p.secondsMax) << p.label();
    EXPECT_GT(p.secondsMin, 0.0) << p.label();
  }
  ASSERT_FALSE(r.front.empty());
  for (std::size_t k = 0; k < r.front.size(); ++k) {
    ASSERT_LT(r.front[k], r.points.size());
    if (k == 0) continue;
    const TradeoffPoint& a = r.points[r.front[k - 1]];
    const TradeoffPoint& b = r.points[r.front[k]];
    EXPECT_LE(a.seconds, b.seconds);
    EXPECT_GT(a.rms, b.rms);
  }
  // No point is at least as good as a front point in both and strictly better in one (errors
  // equal within the front's resolution).
  for (std::size_t f : r.front)
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      if (i == f) continue;
      const TradeoffPoint &p = r.points[i], &q = r.points[f];
      const bool same = sameError(p.rms, q.rms);
      EXPECT_FALSE(p.seconds <= q.seconds && (same || p.rms < q.rms) && (p.seconds < q.seconds || !same))
          << p.label() << " dominates " << q.label();
    }
  // The exact trace at the reference's own spp in double is the reference: error ~0.
  bool sawReference = false;
  for (const TradeoffPoint& p : r.points)
    if (p.method == "trace-exact" && p.spp == 4 && p.precision == "double") {
      sawReference = true;
      EXPECT_LT(p.rms, 1e-7);
      EXPECT_LT(p.flipMean, 1e-6);
    }
  EXPECT_TRUE(sawReference);
  // Coarse flat shading is visibly wrong; 32 segments Phong is much closer than 8 segments flat.
  double flat8 = -1, phong32 = -1;
  for (const TradeoffPoint& p : r.points) {
    if (p.method == "flat" && p.tessellation == 8 && p.spp == 1) flat8 = p.rms;
    if (p.method == "phong" && p.tessellation == 32 && p.spp == 4) phong32 = p.rms;
  }
  EXPECT_GT(flat8, 2.0 / 255.0);
  EXPECT_LT(phong32, flat8 / 2.0);
  std::filesystem::remove_all(folder);
}

TEST(Tradeoff, ErrorOfAnImageAgainstItselfIsZero) {
  const auto folder = tempDir("report-tradeoff-self", TempDirState::Emptied);
  const TradeoffGroup g = makeSphereGallery({8}, folder.string());
  tracer::TraceOptions to;
  to.viewport = {32, 32};
  to.progress = false;
  const RenderOutput out = tracer::render(loadScene(g.paths[0], {"", to.viewport, {}}), to);
  TradeoffPoint p;
  measureError(out.color, out.color, p);
  EXPECT_EQ(p.rms, 0.0);
  EXPECT_EQ(p.max, 0.0);
  EXPECT_EQ(p.flipMean, 0.0);
  std::filesystem::remove_all(folder);
}

TEST(Tradeoff, FileWithAnExactSphereIsSweptOverRetessellations) {
  TradeoffGroup g{"silhouette-sphere-6",
                  {std::string(SHADELAB_SOURCE_DIR) + "/scenes/silhouette-sphere-6.gltf"},
                  {0},
                  {6, 32}};
  TradeoffOptions o;
  o.viewport = {48, 48};
  o.spps = {1};
  o.referenceSpp = 4;
  o.methods = {"gouraud"};
  std::vector<std::string> lines;
  const TradeoffResult r = runTradeoff(g, o, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[0].tessellation, 0);  // the file's own 6 segments
  EXPECT_EQ(r.points[1].tessellation, 6);
  EXPECT_EQ(r.points[2].tessellation, 32);
  // Re-tessellating at the file's own N draws the same sphere; a finer one is closer to the truth.
  EXPECT_NEAR(r.points[1].rms, r.points[0].rms, 0.1 * r.points[0].rms);
  EXPECT_LT(r.points[2].rms, 0.5 * r.points[0].rms);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("re-tessellated") != std::string::npos;
  }));
}

TEST(Tradeoff, FileWithoutSurfacesKeepsItsOwnTessellation) {
  TradeoffGroup g{"perspective-receding",
                  {std::string(SHADELAB_SOURCE_DIR) + "/scenes/perspective-receding.gltf"},
                  {0},
                  {8, 16}};
  TradeoffOptions o;
  o.viewport = {32, 32};
  o.spps = {1};
  o.referenceSpp = 1;
  o.methods = {"gouraud"};
  std::vector<std::string> lines;
  const TradeoffResult r = runTradeoff(g, o, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_EQ(r.points[0].tessellation, 0);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("only the file's own") != std::string::npos;
  }));
}

// A scene without an exact surface has nothing for trace-exact to trace: the sweep has no such
// row, its reference says it traced the triangles, and the table, JSON and plot say so too.
TEST(Tradeoff, NoExactSurfaceMeansNoExactRowsAndAnHonestReference) {
  TradeoffGroup g{"perspective-receding",
                  {std::string(SHADELAB_SOURCE_DIR) + "/scenes/perspective-receding.gltf"},
                  {0},
                  {}};
  TradeoffOptions o;
  o.viewport = {24, 24};
  o.spps = {1};
  o.referenceSpp = 1;
  o.repeat = 3;
  std::vector<std::string> lines;
  const TradeoffResult r = runTradeoff(g, o, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_FALSE(r.referenceExact);
  EXPECT_EQ(r.points.size(), 5u);  // flat, gouraud, phong, trace-mesh double and float
  for (const TradeoffPoint& p : r.points) {
    EXPECT_NE(p.method, "trace-exact") << p.label();
    EXPECT_EQ(p.repeats, 3) << p.label();
  }
  const std::string table = formatTradeoffTable(r);
  EXPECT_NE(table.find("on the triangles"), std::string::npos) << table;
  EXPECT_EQ(table.find("trace-exact"), std::string::npos) << table;
  EXPECT_NE(table.find("median of 3 runs"), std::string::npos) << table;
  const nlohmann::json doc = nlohmann::json::parse(tradeoffJson({r}));
  EXPECT_EQ(doc["tradeoff"][0]["reference"]["method"], "trace-mesh");
  EXPECT_EQ(doc["tradeoff"][0]["repeat"], 3);
  for (const auto& p : doc["tradeoff"][0]["points"]) {
    EXPECT_LE(p["seconds_min"].get<double>(), p["seconds"].get<double>());
    EXPECT_LE(p["seconds"].get<double>(), p["seconds_max"].get<double>());
  }
  const std::string svg = tradeoffSvg(r);
  EXPECT_NE(svg.find("trace of the triangles"), std::string::npos);
  EXPECT_NE(svg.find("class=\"error-bar\""), std::string::npos);
}

TEST(TradeoffCommand, EndToEndWritesJsonAndSvg) {
  const auto folder = tempDir("report-tradeoff-cli", TempDirState::Emptied);
  const std::string json = (folder / "t.json").string(), svg = (folder / "t.svg").string();
  ASSERT_EQ(
      runShadelab(
          "tradeoff sphere-gallery --size 48x48 --tessellations 8,16 --spp 1 --reference-spp 4 -q --json " +
          json + " --svg " + svg)
          .exitCode,
      0);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["tradeoff"].size(), 1u);
  EXPECT_EQ(doc["tradeoff"][0]["scene"], "sphere-gallery");
  EXPECT_FALSE(doc["tradeoff"][0]["front"].empty());
  const std::string text = readFile(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("Pareto front"), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(TradeoffCommand, BadInputExitsTwo) {
  EXPECT_EQ(runShadelab("tradeoff /nonexistent/scene.gltf").exitCode, 2);
  EXPECT_EQ(runShadelab("tradeoff sphere-gallery --tessellations 2").exitCode, 2);
  EXPECT_EQ(runShadelab("tradeoff sphere-gallery --spp 0").exitCode, 2);
  EXPECT_EQ(runShadelab("tradeoff sphere-gallery --methods gouraud,bogus").exitCode, 2);
  EXPECT_EQ(runShadelab("tradeoff " + std::string(SHADELAB_SOURCE_DIR) +
                        "/scenes/silhouette-sphere-6.gltf --tessellations 8,2")
                .exitCode,
            2);
  EXPECT_EQ(runShadelab("tradeoff").exitCode, 2);
}

// Every request is validated before the first render: a sample count the renderers refuse
// (3 is not a square) stops the command before the reference is traced, with a message naming
// the option, and no --json or --svg file is written.
TEST(TradeoffCommand, RefusesEveryBadRequestBeforeRendering) {
  const auto folder = tempDir("report-tradeoff-refuse", TempDirState::Emptied);
  const std::filesystem::path json = folder / "t.json", svg = folder / "t.svg";
  const std::string outputs = " --json " + json.string() + " --svg " + svg.string();
  const std::string file = std::string(SHADELAB_SOURCE_DIR) + "/scenes/silhouette-sphere-6.gltf";
  struct Case {
    std::string args, option;
  };
  for (const Case& c :
       {Case{"sphere-gallery --spp 3", "--spp"}, Case{file + " --spp 1,4,3", "--spp"},
        Case{file + " --reference-spp 3", "--reference-spp"}, Case{file + " --threads 5000", "--threads"},
        Case{file + " sphere-gallery /nonexistent/second.gltf", "/nonexistent/second.gltf"}}) {
    const test::CommandResult r =
        runShadelab("tradeoff " + c.args + " --size 16x16" + outputs, Stderr::Merged);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    const std::string& text = r.out;
    EXPECT_NE(text.find(c.option), std::string::npos) << c.args << "\n" << text;
    // Refused up front: no render reported, nothing written.
    EXPECT_EQ(text.find("reference:"), std::string::npos) << c.args << "\n" << text;
    EXPECT_EQ(text.find("Pareto front"), std::string::npos) << c.args << "\n" << text;
    EXPECT_FALSE(std::filesystem::exists(json)) << c.args;
    EXPECT_FALSE(std::filesystem::exists(svg)) << c.args;
  }
  std::filesystem::remove_all(folder);
}

TEST(Tradeoff, ValidateNamesTheSamplesOptionItIsGiven) {
  TradeoffOptions o;
  o.spps = {1, 3};
  try {
    validateTradeoff(o, "--sweep-spp");
    FAIL() << "spp 3 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--sweep-spp");
  }
  o.spps = {1};
  o.referenceSpp = 5;
  try {
    validateTradeoff(o, "--sweep-spp");
    FAIL() << "reference spp 5 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--reference-spp");
  }
  o.referenceSpp = 4;
  EXPECT_NO_THROW(validateTradeoff(o, "--sweep-spp"));
}

}  // namespace
}  // namespace shadelab::report
