// The suite runner's pieces in-process: the command template's words, the baseline's and the
// pattern lists' formats, deqp-runner's status rules and exit codes, shards (and SLURM's
// array variables), the CSV and JUnit writers.
#include <cstdlib>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "src/analysis/suite/baseline.h"
#include "src/analysis/suite/junit.h"
#include "src/analysis/suite/renderer_command.h"
#include "src/analysis/suite/results.h"
#include "src/analysis/suite/runner.h"
#include "src/core/util/error.h"

namespace shadelab::suite {
namespace {

using Words = std::vector<std::string>;

TEST(CommandTemplate, SplitsOnBlanksAndHonoursBothQuotes) {
  EXPECT_EQ(splitCommandTemplate("gl-run {scene}  -o {out}\t--size {width}x{height}"),
            (Words{"gl-run", "{scene}", "-o", "{out}", "--size", "{width}x{height}"}));
  EXPECT_EQ(splitCommandTemplate("'/opt/my gl/run' --name \"a b\" x'y z'w"),
            (Words{"/opt/my gl/run", "--name", "a b", "xy zw"}));
  EXPECT_EQ(splitCommandTemplate(R"(r "say \"hi\" \\" 'no \escape')"),
            (Words{"r", "say \"hi\" \\", "no \\escape"}));
  EXPECT_EQ(splitCommandTemplate("r '' x"), (Words{"r", "", "x"}));
}

TEST(CommandTemplate, RefusesAnUnclosedQuoteAndAnEmptyCommand) {
  try {
    splitCommandTemplate("run 'oops {out}");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("never closed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splitCommandTemplate("   "), InputError);
}

TEST(CommandTemplate, ExpandsThePlaceholdersInsideWords) {
  SuiteCase c;
  c.scenePath = "/s/a b.gltf";
  c.width = 64;
  c.height = 32;
  c.method = "flat";
  EXPECT_EQ(expandTemplate({"r", "{scene}", "--size={width}x{height}", "{method}", "{out}"}, c, "/o/n.png"),
            (Words{"r", "/s/a b.gltf", "--size=64x32", "flat", "/o/n.png"}));
  EXPECT_THROW(expandTemplate({"r", "{size}"}, c, "o"), InputError);
}

TEST(Renderer, NamedRenderersAndTemplates) {
  RendererPaths paths;
  paths.selfPath = "/x/shadelab";
  const Renderer s = parseRenderer("shadelab:gouraud --interp screen", paths, 2);
  ASSERT_TRUE(s.method);
  EXPECT_EQ(*s.method, "gouraud");
  EXPECT_EQ(s.single.front(), "/x/shadelab");
  EXPECT_EQ(Words(s.single.end() - 2, s.single.end()), (Words{"--interp", "screen"}));
  EXPECT_THROW(parseRenderer("shadelab:phong", paths, 1), InputError);
  EXPECT_THROW(parseRenderer("sh {scene}", paths, 1), InputError);  // no {out}
  EXPECT_THROW(parseRenderer("sh {scene} {out} {colour}", paths, 1), InputError);
  EXPECT_THROW(parseRenderer("/nonexistent/gl {scene} {out}", paths, 1), InputError);
  EXPECT_EQ(parseRenderer("sh -c 'draw {scene} > {out}'", paths, 1).single,
            (Words{"sh", "-c", "draw {scene} > {out}"}));
  paths.gl = "/nonexistent/shadelab-gl";
  EXPECT_THROW(parseRenderer("gl", paths, 1), InputError);
}

TEST(Child, ExitStatusSignalAndTimeoutKillTheGroup) {
  const std::string out = "/dev/null";
  ChildResult r = runChild({"sh", "-c", "exit 7"}, out, out, 10);
  EXPECT_EQ(r.end, ChildEnd::Exited);
  EXPECT_EQ(r.code, 7);
  r = runChild({"sh", "-c", "kill -SEGV $$"}, out, out, 10);
  EXPECT_EQ(r.end, ChildEnd::Signalled);
  EXPECT_EQ(r.code, SIGSEGV);
  // The shell's own child (sleep) is in its group and must die with it, or this would take 30 s.
  r = runChild({"sh", "-c", "sleep 30; true"}, out, out, 0.3);
  EXPECT_EQ(r.end, ChildEnd::TimedOut);
  EXPECT_LT(r.seconds, 10);
  r = runChild({"/nonexistent/renderer"}, out, out, 10);
  EXPECT_EQ(r.end, ChildEnd::NotStarted);
}

TEST(Baseline, ReadsFailuresCsvAndRefusesABadLine) {
  const Baseline b = parseBaseline("case,status\n# comment\na.b,Fail\nc,Crash\n\nd,Flake\n", "f.csv");
  EXPECT_EQ(b.expected.size(), 3u);
  EXPECT_EQ(b.expected.at("c"), Status::Crash);
  try {
    parseBaseline("a,Fail\nb Fail\n", "f.csv");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.csv");
    EXPECT_EQ(e.where(), "line 2");
  }
  EXPECT_THROW(parseBaseline("a,Pass\n", "f.csv"), InputError);
  EXPECT_THROW(parseBaseline("a,Broken\n", "f.csv"), InputError);
  // The header may follow the comments that give a shipped baseline's reasons (baselines/),
  // but not an entry.
  const Baseline shipped = parseBaseline("# why\n# more\n\ncase,status\nx,Fail\n", "f.csv");
  EXPECT_EQ(shipped.expected.size(), 1u);
  EXPECT_THROW(parseBaseline("x,Fail\ncase,status\n", "f.csv"), InputError);
}

// Every shipped baseline reads, and lists only corpus cases.
TEST(Baseline, ShippedBaselinesRead) {
  for (const char* driver : {"llvmpipe", "softpipe"}) {
    const std::string path = std::string(SHADELAB_SOURCE_DIR) + "/baselines/" + driver + ".csv";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::stringstream text;
    text << in.rdbuf();
    const Baseline b = parseBaseline(text.str(), path);
    EXPECT_EQ(b.expected.size(), 4u) << path;
    for (const auto& [name, status] : b.expected) {
      EXPECT_EQ(name.rfind("colormaterial.", 0), 0u) << name;
      EXPECT_EQ(status, Status::Fail) << name;
    }
  }
}

TEST(Patterns, MatchWholeNamesAndReportABadExpressionsLine) {
  const PatternList p = PatternList::parse("# skip the spots\nlight\\.spot\\..*\n\nfog\\.exp\n", "skips.txt");
  EXPECT_TRUE(p.matches("light.spot.a"));
  EXPECT_TRUE(p.matches("fog.exp"));
  EXPECT_FALSE(p.matches("fog.exp2"));  // the whole name, as deqp-runner
  EXPECT_FALSE(p.matches("xlight.spot.a"));
  try {
    PatternList::parse("ok\n(unclosed\n", "skips.txt");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "line 2");
  }
}

TEST(Statuses, DeqpRunnersRules) {
  Expectations e;
  e.baseline = parseBaseline("old,Fail\nwobbly,Flake\n", "b");
  e.flakes = PatternList::parse("flaky\\..*\n", "f");
  EXPECT_EQ(finalStatus(e, "new", Status::Pass, false), Status::Pass);
  EXPECT_EQ(finalStatus(e, "new", Status::Crash, false), Status::Crash);
  EXPECT_EQ(finalStatus(e, "new", Status::Fail, true), Status::Flake);
  EXPECT_EQ(finalStatus(e, "old", Status::Timeout, false), Status::ExpectedFail);
  EXPECT_EQ(finalStatus(e, "old", Status::Pass, false), Status::UnexpectedPass);
  EXPECT_EQ(finalStatus(e, "flaky.a", Status::Fail, false), Status::Flake);
  EXPECT_EQ(finalStatus(e, "wobbly", Status::Missing, false), Status::Flake);
  EXPECT_EQ(finalStatus(e, "wobbly", Status::Pass, false), Status::Pass);
  EXPECT_TRUE(shouldRetry(e, "new", Status::Fail));
  EXPECT_FALSE(shouldRetry(e, "old", Status::Fail));
  EXPECT_FALSE(shouldRetry(e, "flaky.a", Status::Fail));
  EXPECT_FALSE(shouldRetry(e, "new", Status::Pass));

  EXPECT_EQ(exitCodeOf(std::vector<Status>{Status::Pass, Status::ExpectedFail, Status::Skip}), 0);
  EXPECT_EQ(exitCodeOf(std::vector<Status>{Status::Pass, Status::Flake}), 1);
  EXPECT_EQ(exitCodeOf(std::vector<Status>{Status::Flake, Status::Timeout}), 2);
  EXPECT_EQ(exitCodeOf(std::vector<Status>{Status::UnexpectedPass}), 2);
  for (int s = 0; s <= int(Status::UnexpectedPass); ++s)
    EXPECT_EQ(parseStatus(statusName(Status(s))), Status(s));
}

TEST(Shards, EveryNthFromTheKthCoversTheListOnce) {
  EXPECT_EQ(shardCases(7, parseShard("1/3")), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(shardCases(7, parseShard("3/3")), (std::vector<int>{2, 5}));
  EXPECT_EQ(shardCases(2, parseShard("4/4")), (std::vector<int>{}));
  for (const char* bad : {"0/3", "4/3", "1", "1/0", "a/b", "1/3x"})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(Shards, SlurmArraysFromZeroOrOne) {
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  EXPECT_EQ(shardFromEnvironment().count, 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_ID", "0", 1);  // --array=0-3
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  EXPECT_EQ(shardFromEnvironment().index, 1);
  ::setenv("SLURM_ARRAY_TASK_ID", "4", 1);  // --array=1-4
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);
  EXPECT_EQ(shardFromEnvironment().index, 4);
  EXPECT_EQ(shardFromEnvironment().count, 4);
  ::setenv("SLURM_ARRAY_TASK_MAX", "4", 1);
  EXPECT_EQ(shardFromEnvironment().index, 4);
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  EXPECT_THROW(shardFromEnvironment(), InputError);
  // --array=0-6:2: four tasks, but not consecutive.
  ::setenv("SLURM_ARRAY_TASK_ID", "2", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  ::setenv("SLURM_ARRAY_TASK_MAX", "6", 1);
  ::setenv("SLURM_ARRAY_TASK_STEP", "2", 1);
  EXPECT_THROW(shardFromEnvironment(), InputError);
  ::unsetenv("SLURM_ARRAY_TASK_MAX");
  ::unsetenv("SLURM_ARRAY_TASK_STEP");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
}

TEST(Records, RoundTripAndSummaries) {
  CaseRecord r;
  r.name = "fog.linear.a";
  r.index = 3;
  r.first = Status::Fail;
  r.status = Status::ExpectedFail;
  r.message = "verify: 3 of 9 pixels <outside> & \"more\"";
  r.violating = 3;
  r.diagnosis = "fog-factor";
  r.diagnosisShare = 0.5;
  r.seconds = 1.25;
  const CaseRecord back = caseRecordFromJson(toJson(r));
  EXPECT_EQ(toJson(back), toJson(r));
  EXPECT_EQ(resultsCsv({r}),
            "case,status,violating_pixels,diagnosis,diagnosis_share,seconds\n"
            "fog.linear.a,ExpectedFail,3,fog-factor,0.500,1.25\n");
  // An expected failure is listed with the status it failed with: the file is the next baseline.
  EXPECT_EQ(failuresCsv({r}), "fog.linear.a,Fail\n");
  const std::string xml = junitXml({r});
  EXPECT_NE(xml.find("classname=\"fog.linear\" name=\"a\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("&lt;outside&gt; &amp; &quot;more&quot;"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("<failure"), std::string::npos);  // expected: not a failure of the run
  EXPECT_EQ(xmlEscape(std::string("a\x01"
                                  "b")),
            "ab");
}

}  // namespace
}  // namespace shadelab::suite
