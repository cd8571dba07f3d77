// The figures of compare::compareImages / formatIdiffReport and of `shadelab diff` against
// the installed idiff on the same EXR pairs: every report line must be identical, and the
// verdicts must agree except where idiff.h documents a deliberate difference.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <oneapi/tbb/global_control.h>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image_io.h"
#include "tests/compare/test_util.h"
#include "tests/support/cli_run.h"
#include "tests/support/temp_dir.h"

namespace shadelab::compare {
namespace {

using namespace shadelab::compare::testing;
using namespace shadelab::test;  // tests/support/cli_run.h, temp_dir.h

struct Case {
  std::string name;
  Image ref, test;
};

struct Option {
  std::string flag;  // without dashes: "fail"
  float value;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  const Image g = gradientImage(37, 23);
  c.push_back({"noise", g, withNoise(g, 0.01f)});
  c.push_back({"identical", g, g});
  Image one = g;
  one.at(5, 3, 1) += 0.5f;
  c.push_back({"one_pixel", g, one});
  Image hdr = g;
  for (float& v : hdr.data()) v *= 8.0f;
  c.push_back({"hdr", hdr, withNoise(hdr, 0.05f)});
  const Image rgba = gradientImage(19, 31, 4);
  c.push_back({"rgba", rgba, withNoise(rgba, 0.002f)});
  const Image grey = gradientImage(16, 16, 1);
  c.push_back({"grey", grey, withNoise(grey, 0.1f)});
  Image tie = g;
  tie.at(30, 2, 2) += 0.25f;
  tie.at(3, 20, 0) += 0.25f;  // same error later in file order: the first must be reported
  c.push_back({"tie", g, tie});
  return c;
}

std::vector<std::vector<Option>> optionSets() {
  return {
      {},
      {{"warn", 0.003f}, {"fail", 0.009f}},
      {{"fail", 0.005f}, {"failpercent", 40.0f}, {"warn", 0.001f}, {"warnpercent", 99.0f}},
      {{"fail", 0.001f}, {"failrelative", 0.05f}, {"warn", 0.001f}, {"warnrelative", 0.01f}},
      {{"fail", 0.02f}, {"warn", 0.004f}, {"warnpercent", 5.0f}},
      {{"fail", 0.004f}, {"allowfailures", 400.0f}, {"hardfail", 0.3f}},
      {{"fail", 1e-3f}, {"hardwarn", 0.003f}, {"failpercent", 100.0f}},
  };
}

Thresholds thresholdsOf(const std::vector<Option>& opts) {
  Thresholds t;
  for (const Option& o : opts) {
    if (o.flag == "fail")
      t.fail = o.value;
    else if (o.flag == "warn")
      t.warn = o.value;
    else if (o.flag == "failpercent")
      t.failPercent = o.value;
    else if (o.flag == "warnpercent")
      t.warnPercent = o.value;
    else if (o.flag == "hardfail")
      t.hardFail = o.value;
    else if (o.flag == "hardwarn")
      t.hardWarn = o.value;
    else if (o.flag == "failrelative")
      t.failRelative = o.value;
    else if (o.flag == "warnrelative")
      t.warnRelative = o.value;
    else if (o.flag == "allowfailures")
      t.allowFailures = std::int64_t(o.value);
  }
  return t;
}

std::string args(const std::vector<Option>& opts, const std::string& dashes) {
  std::ostringstream s;
  for (const Option& o : opts) {
    s << " " << dashes << o.flag << " ";
    if (o.flag == "allowfailures")
      s << int(o.value);
    else
      s << formatShortest(o.value);
  }
  return s.str();
}

// The report lines: everything between the "Comparing" line and the verdict that idiff
// indents by two spaces, up to its second "pixels (" line.
std::string reportLines(const std::string& out) {
  std::istringstream in(out);
  std::string line, r;
  int pixelLines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("  ", 0) != 0 || pixelLines == 2) continue;
    r += line + "\n";
    if (line.find(" pixels (") != std::string::npos) ++pixelLines;
  }
  return r;
}

std::string lastLine(const std::string& out) {
  std::istringstream in(out);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

TEST(IdiffCompat, IdiffIsInstalled) {
  ASSERT_TRUE(std::filesystem::exists(SHADELAB_IDIFF))
      << "idiff not found (" << SHADELAB_IDIFF
      << "); install openimageio-tools: these tests compare against it";
}

TEST(IdiffCompat, ReportLinesAndVerdictsMatchIdiff) {
  ASSERT_TRUE(std::filesystem::exists(SHADELAB_IDIFF)) << "idiff missing";
  const auto dir = tempDir("compare-compat");
  int compared = 0, documentedDifferences = 0;
  for (const Case& c : cases()) {
    const std::string refPath = (dir / (c.name + "_ref.exr")).string();
    const std::string testPath = (dir / (c.name + "_test.exr")).string();
    writeImage(refPath, c.ref);
    writeImage(testPath, c.test);
    // what idiff reads back is what we compare (EXR float is exact, but read both anyway)
    const Image ref = readImage(refPath), test = readImage(testPath);
    for (const auto& opts : optionSets()) {
      SCOPED_TRACE(c.name + args(opts, "-"));
      const Thresholds t = thresholdsOf(opts);
      const CommandResult idiff = runCommand(std::string(SHADELAB_IDIFF) + " -v" + args(opts, "-") + " " +
                                             shellQuote(refPath) + " " + shellQuote(testPath));
      ASSERT_GE(idiff.exitCode, 0);
      ASSERT_LE(idiff.exitCode, 2) << idiff.out;

      const DiffStats stats = compareImages(ref, test, t);
      const std::string lib = formatIdiffReport(stats, t, ref, test);
      EXPECT_EQ(lib, reportLines(idiff.out)) << "idiff said:\n" << idiff.out;

      const std::string jsonPath = (dir / "out.json").string();
      const CommandResult ours = runShadelab("diff" + args(opts, "--") + " " + shellQuote(refPath) + " " +
                                             shellQuote(testPath) + " --json " + shellQuote(jsonPath));
      EXPECT_EQ(reportLines(ours.out), reportLines(idiff.out));

      // Verdicts: equal, except for idiff.h's points 1 and 2 (idiff passes whenever the
      // failures are within --allowfailures, without testing warnings or --hardfail).
      const DiffExit mine = judge(stats, t);
      EXPECT_EQ(ours.exitCode, int(mine));
      EXPECT_EQ(lastLine(ours.out), verdictWord(mine));
      if (stats.nfail <= t.allowFailures && mine != DiffExit::Pass) {
        EXPECT_EQ(idiff.exitCode, 0) << "a documented difference that idiff does not show";
        ++documentedDifferences;
      } else {
        EXPECT_EQ(int(mine), idiff.exitCode) << idiff.out;
      }

      std::ifstream jf(jsonPath);
      const nlohmann::json j = nlohmann::json::parse(jf);
      EXPECT_EQ(formatG(j["mean_error"].get<double>()), formatG(stats.meanError));
      EXPECT_EQ(j["nfail"].get<std::int64_t>(), stats.nfail);
      EXPECT_EQ(j["nwarn"].get<std::int64_t>(), stats.nwarn);
      EXPECT_EQ(j["max_x"].get<int>(), stats.maxX);
      EXPECT_EQ(j["max_y"].get<int>(), stats.maxY);
      EXPECT_EQ(j["exit_code"].get<int>(), ours.exitCode);
      ++compared;
    }
  }
  EXPECT_EQ(compared, int(cases().size() * optionSets().size()));
  EXPECT_GT(documentedDifferences, 0) << "the option sets should exercise the documented differences";
}

TEST(IdiffCompat, WarningsAreCheckedWhenNothingFails) {
  // idiff 2.4 prints PASS here (it skips warnings when nfail <= allowfailures): idiff.h point 1
  const Image g = gradientImage(20, 20);
  const Image t = withNoise(g, 0.01f);
  Thresholds th;
  th.fail = 0.5f;
  th.warn = 0.001f;
  const DiffStats s = compareImages(g, t, th);
  EXPECT_EQ(s.nfail, 0);
  EXPECT_GT(s.nwarn, 0);
  EXPECT_EQ(judge(s, th), DiffExit::Warning);
}

TEST(IdiffCompat, HardfailHonouredWithAllowfailures) {
  // idiff.h point 2
  const Image g = gradientImage(20, 20);
  Image t = g;
  t.at(4, 4, 0) += 0.9f;
  Thresholds th;
  th.fail = 0.1f;
  th.warn = 1.0f;  // no warnings: this is about failures
  th.allowFailures = 5;
  th.hardFail = 0.5f;
  const DiffStats s = compareImages(g, t, th);
  EXPECT_EQ(s.nfail, 1);
  EXPECT_EQ(judge(s, th), DiffExit::Failure);
  th.hardFail = 1.0f;
  EXPECT_EQ(judge(compareImages(g, t, th), th), DiffExit::Pass);
}

TEST(IdiffCompat, PercentThresholdIsStrict) {
  const Image g = gradientImage(10, 10);
  Image t = g;
  t.at(0, 0, 0) += 1.0f;  // exactly 1% of the pixels fail
  Thresholds th;
  th.failPercent = 1.0f;
  th.warnPercent = 1.0f;
  EXPECT_EQ(judge(compareImages(g, t, th), th), DiffExit::Pass);
  th.failPercent = 0.99f;
  EXPECT_EQ(judge(compareImages(g, t, th), th), DiffExit::Failure);
}

TEST(IdiffCompat, SameResultForAnyThreadCount) {
  const Image g = gradientImage(301, 257);
  const Image t = withNoise(g, 0.03f);
  DiffStats one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = compareImages(g, t, {});
  }
  many = compareImages(g, t, {});
  EXPECT_EQ(one.meanError, many.meanError);  // bitwise: rows are reduced in order
  EXPECT_EQ(one.rmsError, many.rmsError);
  EXPECT_EQ(one.maxX, many.maxX);
  EXPECT_EQ(one.maxY, many.maxY);
  EXPECT_EQ(one.nfail, many.nfail);
}

TEST(IdiffCompat, NumbersPrintAsIdiffPrintsThem) {
  EXPECT_EQ(formatShortest(1e-6f), "1e-06");
  EXPECT_EQ(formatShortest(0.5f), "0.5");
  EXPECT_EQ(formatShortest(0.0f), "0");
  EXPECT_EQ(formatShortest(1.0f), "1");
  EXPECT_EQ(formatShortest(100000.0f), "100000");
  EXPECT_EQ(formatShortest(0.001f), "0.001");
  EXPECT_EQ(formatShortest(1e-5f), "1e-05");
  EXPECT_EQ(formatShortest(1e16f), "1e+16");
  EXPECT_EQ(formatShortest(-2.5f), "-2.5");
  EXPECT_EQ(formatG(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatG(97.0 / 3.0, 3), "32.3");
}

}  // namespace
}  // namespace shadelab::compare
