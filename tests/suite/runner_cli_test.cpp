// shadelab suite run and merge against real children: every status reached by a renderer that
// misbehaves on purpose (fake_renderer.sh), the baseline's rules and the exit codes, a run
// killed and resumed, shards merged into one run's files, shadelab's own rasterizer (correct,
// and with a catalogue mistake), Mesa, and shadelab-gl's batches.
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = SHADELAB_SCENES;

// A caselist of "NAME SCENE(in scenes/) SIZE METHOD" lines.
std::string writeList(const fs::path& dir, const std::string& file, const std::vector<std::string>& lines) {
  std::string text = "# shadelab-corpus-version: 1\n";
  for (const std::string& l : lines) {
    std::istringstream in(l);
    std::string name, scene, size, method;
    in >> name >> scene >> size >> method;
    text += name + " " + kScenes + "/" + scene + " " + size + " " + method + "\n";
  }
  return writeFile(dir / file, text);
}

struct Fake {
  fs::path state;
  explicit Fake(const fs::path& dir) : state(dir) {
    fs::remove_all(state);
    fs::create_directories(state);
  }
  std::string env() const {
    return "FAKE_SHADELAB=" + shellQuote(SHADELAB_BINARY) + " FAKE_STATE=" + shellQuote(state.string()) + " ";
  }
  std::string calls() const { return readFile(state / "calls.log"); }
};

const std::string kFakeTemplate =
    std::string("--renderer ") +
    shellQuote(std::string(SHADELAB_FAKE_RENDERER) + " {scene} {out} {width} {height} {method}");

CommandResult suiteRun(const std::string& env, const std::string& list, const fs::path& results,
                       const std::string& args) {
  return runCommand(env + shellQuote(SHADELAB_BINARY) + " suite run " + shellQuote(list) + " -o " +
                    shellQuote(results.string()) + " " + args);
}

std::map<std::string, std::string> statuses(const fs::path& results) {
  std::map<std::string, std::string> out;
  std::istringstream in(readFile(results / "results.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line))
    out[line.substr(0, line.find(','))] =
        line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1);
  return out;
}

// results.csv without its last column (seconds), junit.xml without its times: what two runs
// of the same cases write identically.
std::string withoutSeconds(const std::string& csv) {
  return std::regex_replace(csv, std::regex(",[^,\n]*\n"), "\n");
}
std::string withoutTimes(const std::string& xml) {
  return std::regex_replace(xml, std::regex(" time=\"[0-9.]*\""), "");
}

TEST(SuiteRun, EveryStatusFromARealChild) {
  const fs::path dir = tempDir("suite-statuses", TempDirState::Emptied);
  const Fake fake(dir / "state");
  const std::string list =
      writeList(dir, "list.txt",
                {"pass.a light-point.gltf 64x64 gouraud", "fail.b perspective-receding.gltf 96x96 gouraud",
                 "flake.c perspective-receding.gltf 96x96 gouraud", "crash.d light-point.gltf 64x64 gouraud",
                 "exit.e light-point.gltf 64x64 flat", "hang.f light-point.gltf 64x64 gouraud",
                 "small.g light-point.gltf 64x64 gouraud", "garbage.h light-point.gltf 64x64 gouraud",
                 "noimage.i light-point.gltf 64x64 gouraud"});
  const CommandResult r =
      suiteRun(fake.env(), list, dir / "results", kFakeTemplate + " --timeout 2 --retries 1 -j 2");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  const std::map<std::string, std::string> want = {
      {"pass.a", "Pass"},     {"fail.b", "Fail"},       {"flake.c", "Flake"},
      {"crash.d", "Crash"},   {"exit.e", "Crash"},      {"hang.f", "Timeout"},
      {"small.g", "Missing"}, {"garbage.h", "Missing"}, {"noimage.i", "Missing"}};
  EXPECT_EQ(statuses(dir / "results"), want) << readFile(dir / "results" / "results.csv");
  // The messages say which kind of missing, and a crash keeps the renderer's stderr.
  EXPECT_NE(r.out.find("small.g: the image is 32x32, the case asks for 64x64"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("noimage.i: the renderer exited 0 but wrote no image"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("garbage.h: the renderer's file is not a readable image"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crash.d: the renderer was killed by signal 11"), std::string::npos) << r.out;
  EXPECT_NE(readFile(dir / "results" / "logs" / "crash.d.stderr").find("crashing on crash.d"),
            std::string::npos);
  EXPECT_NE(readFile(dir / "results" / "cases" / "exit.e.json").find("giving up on exit.e"),
            std::string::npos);
  const std::string junit = readFile(dir / "results" / "junit.xml");
  EXPECT_NE(junit.find("<failure type=\"Timeout\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("tests=\"9\" failures=\"7\""), std::string::npos) << junit;
  EXPECT_EQ(readFile(dir / "results" / "failures.csv"),
            "fail.b,Fail\nflake.c,Flake\ncrash.d,Crash\nexit.e,Crash\nhang.f,Timeout\nsmall.g,Missing\n"
            "garbage.h,Missing\nnoimage.i,Missing\n");
}

TEST(SuiteRun, BaselineSkipsFlakesAndExitCodes) {
  const fs::path dir = tempDir("suite-baseline", TempDirState::Emptied);
  const std::string list = writeList(
      dir, "list.txt",
      {"pass.a light-point.gltf 48x48 gouraud", "fail.b perspective-receding.gltf 64x64 gouraud",
       "flake.c perspective-receding.gltf 64x64 gouraud", "crash.d light-point.gltf 48x48 gouraud"});
  Fake fake(dir / "state-a");
  CommandResult r = suiteRun(fake.env(), list, dir / "a", kFakeTemplate + " --retries 1");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  const std::string baseline = (dir / "a" / "failures.csv").string();
  EXPECT_EQ(readFile(baseline), "fail.b,Fail\nflake.c,Flake\ncrash.d,Crash\n");

  // With a's failures as the baseline: the old failures are expected, the known flake fails
  // first again (a fresh counter) and is a Flake without a retry: only flakes differ.
  fake = Fake(dir / "state-b");
  r = suiteRun(fake.env(), list, dir / "b", kFakeTemplate + " --baseline " + shellQuote(baseline));
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_EQ(statuses(dir / "b"), (std::map<std::string, std::string>{{"pass.a", "Pass"},
                                                                     {"fail.b", "ExpectedFail"},
                                                                     {"flake.c", "Flake"},
                                                                     {"crash.d", "ExpectedFail"}}));
  EXPECT_EQ(readFile(dir / "b" / "failures.csv"), readFile(baseline));  // the next baseline is the same

  // The flake now passes (its counter is past the first call): everything as expected.
  r = suiteRun(fake.env(), list, dir / "c", kFakeTemplate + " --baseline " + shellQuote(baseline));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(statuses(dir / "c")["flake.c"], "Pass");

  // A case the baseline expects to fail passes: exit 2, UnexpectedPass.
  const std::size_t before = fake.calls().size();
  const std::string stale = writeFile(dir / "stale.csv", "case,status\npass.a,Fail\n");
  r = suiteRun(fake.env(), list, dir / "d",
               kFakeTemplate + " --baseline " + shellQuote(stale) + " --skips " +
                   shellQuote(writeFile(dir / "skips.txt", "# not now\n(fail|crash)\\..*\n")));
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(statuses(dir / "d"),
            (std::map<std::string, std::string>{
                {"pass.a", "UnexpectedPass"}, {"fail.b", "Skip"}, {"flake.c", "Pass"}, {"crash.d", "Skip"}}));
  EXPECT_EQ(fake.calls().find("crash.d", before), std::string::npos) << "a skipped case was run";

  // --flakes: a failure matching the list is a Flake; the crash alone is a regression.
  fake = Fake(dir / "state-e");
  r = suiteRun(
      fake.env(), list, dir / "e",
      kFakeTemplate + " --flakes " + shellQuote(writeFile(dir / "flakes.txt", "(fail|flake)\\..*\n")));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(statuses(dir / "e")["fail.b"], "Flake");
  r = suiteRun(fake.env(), list, dir / "f",
               kFakeTemplate + " --flakes " + shellQuote((dir / "flakes.txt").string()) + " --skips " +
                   shellQuote((dir / "skips.txt").string()));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;  // fail.b skipped, flake.c passes by now
}

TEST(SuiteRun, ABrokenCaseFailsAloneAndTheRunGoesOn) {
  const fs::path dir = tempDir("suite-broken-case", TempDirState::Emptied);
  const std::string broken =
      writeFile(dir / "broken.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ 3 ] }");
  const std::string list = writeFile(
      dir / "list.txt", "gone " + (dir / "gone.gltf").string() + " 32x32 gouraud\n" + "broken " + broken +
                            " 32x32 gouraud\nfine " + kScenes + "/light-point.gltf 32x32 gouraud\n");
  const Fake fake(dir / "state");
  const CommandResult r = suiteRun(fake.env(), list, dir / "r", "--renderer shadelab:gouraud");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(statuses(dir / "r"),
            (std::map<std::string, std::string>{{"gone", "Fail"}, {"broken", "Crash"}, {"fine", "Pass"}}));
  EXPECT_NE(r.out.find("gone: the case's scene " + (dir / "gone.gltf").string() +
                       " does not exist (caselist line 1)"),
            std::string::npos)
      << r.out;
}

TEST(SuiteRun, VerdictsDoNotDependOnJobs) {
  const fs::path dir = tempDir("suite-jobs", TempDirState::Emptied);
  const std::string list =
      writeList(dir, "list.txt",
                {"a light-point.gltf 64x64 gouraud", "b perspective-receding.gltf 96x96 gouraud",
                 "c light-spot.gltf 64x64 flat", "d fog-linear.gltf 64x64 gouraud",
                 "e term-specular-high.gltf 80x60 gouraud"});
  const std::string renderer = "--renderer " + shellQuote("shadelab:gouraud --interp screen");
  const CommandResult one = suiteRun("", list, dir / "j1", renderer + " -j 1");
  const CommandResult two = suiteRun("", list, dir / "j2", renderer + " -j 2");
  EXPECT_EQ(one.exitCode, two.exitCode);
  EXPECT_EQ(withoutSeconds(readFile(dir / "j1" / "results.csv")),
            withoutSeconds(readFile(dir / "j2" / "results.csv")));
  for (const char* f : {"failures.csv", "index.html"})
    EXPECT_EQ(readFile(dir / "j1" / f), readFile(dir / "j2" / f)) << f;
}

TEST(SuiteRun, BadInputSaysWhatAndExits2) {
  const fs::path dir = tempDir("suite-bad", TempDirState::Emptied);
  const std::string list = writeList(dir, "list.txt", {"a light-point.gltf 32x32 gouraud"});
  struct Case {
    std::string args, message;
  } cases[] = {
      {shellQuote((dir / "none.txt").string()) + " -o " + shellQuote((dir / "r").string()) +
           " --renderer mesa",
       "none.txt"},
      {shellQuote(writeFile(dir / "bad.txt", "a x.gltf 32x32 gouraud\nb y.gltf 32 gouraud\n")) + " -o " +
           shellQuote((dir / "r").string()) + " --renderer shadelab:flat",
       "line 2"},
      {shellQuote(list) + " -o " + shellQuote((dir / "r").string()) + " --renderer shadelab:flat --shard 0/2",
       "1-based"},
      {shellQuote(list) + " -o " + shellQuote((dir / "r").string()) +
           " --renderer 'true {scene} {out} {size}'",
       "unknown placeholder"},
      {shellQuote(list) + " -o " + shellQuote((dir / "r").string()) +
           " --renderer 'no-such-gl {scene} {out}'",
       "'no-such-gl' is not a program on PATH"},
      {shellQuote(list) + " -o " + shellQuote((dir / "r").string()) +
           " --renderer shadelab:flat --baseline " +
           shellQuote(writeFile(dir / "b.csv", "a,Fail\na;Crash\n")),
       "b.csv: line 2"},
      {shellQuote(list) + " -o " + shellQuote((dir / "r").string()) + " --renderer shadelab:flat --skips " +
           shellQuote(writeFile(dir / "s.txt", "a(\n")),
       "s.txt: line 1"},
  };
  for (const Case& c : cases) {
    const CommandResult r = runShadelab("suite run " + c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "r" / "results.csv")) << c.args;
  }
  ASSERT_EQ(runShadelab("suite run " + shellQuote(list) + " -o " + shellQuote((dir / "ok").string()) +
                        " --renderer shadelab:flat")
                .exitCode,
            0);
  const CommandResult again = runShadelab("suite run " + shellQuote(list) + " -o " +
                                          shellQuote((dir / "ok").string()) + " --renderer shadelab:flat");
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
}

TEST(SuiteRun, ResumeAfterTheRunnerIsKilled) {
  const fs::path dir = tempDir("suite-resume", TempDirState::Emptied);
  std::vector<std::string> lines;
  for (int i = 0; i < 10; ++i)
    lines.push_back("slow." + std::to_string(i) + " light-point.gltf 32x32 gouraud");
  const std::string list = writeList(dir, "list.txt", lines);
  const Fake fake(dir / "state");
  const fs::path results = dir / "results";
  // Kill the runner (SIGKILL: no chance to tidy) once three cases are recorded.
  const std::string run = fake.env() + shellQuote(SHADELAB_BINARY) + " suite run " + shellQuote(list) +
                          " -o " + shellQuote(results.string()) + " " + kFakeTemplate + " -j 1 -q";
  const CommandResult killed = runCommand(
      run + " & pid=$!; while [ \"$(ls " + shellQuote((results / "cases").string()) +
      " 2>/dev/null | wc -l)\" -lt 3 ]; do sleep 0.05; done; kill -KILL $pid; wait $pid; echo status $?");
  EXPECT_NE(killed.out.find("status 137"), std::string::npos) << killed.out << killed.err;
  std::vector<std::string> finished;
  for (const fs::directory_entry& e : fs::directory_iterator(results / "cases"))
    finished.push_back(e.path().stem().string());
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 10u);
  EXPECT_FALSE(fs::exists(results / "results.csv"));

  // Another renderer may not continue it.
  const CommandResult refused = suiteRun(fake.env(), list, results, "--renderer shadelab:gouraud --resume");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("renderer"), std::string::npos) << refused.err;

  const CommandResult resumed = suiteRun(fake.env(), list, results, kFakeTemplate + " -j 2 --resume");
  EXPECT_EQ(resumed.exitCode, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(10 - finished.size()) + " run, " +
                             std::to_string(finished.size()) + " from the earlier run"),
            std::string::npos)
      << resumed.out;
  const std::string calls = fake.calls();
  for (const std::string& name : finished) {
    const std::size_t first = calls.find(name + " ");
    EXPECT_NE(first, std::string::npos) << name;
    EXPECT_EQ(calls.find(name + " ", first + 1), std::string::npos) << name << " was drawn again:\n" << calls;
  }
  EXPECT_EQ(statuses(results).size(), 10u);
}

TEST(SuiteRun, AStoppedRunnerStopsItsRenderers) {
  const fs::path dir = tempDir("suite-stop", TempDirState::Emptied);
  const std::string list = writeList(dir, "list.txt", {"hang.a light-point.gltf 32x32 gouraud"});
  const Fake fake(dir / "state");
  const fs::path pidFile = fake.state / "hang.a.pid";
  const std::string run = fake.env() + shellQuote(SHADELAB_BINARY) + " suite run " + shellQuote(list) +
                          " -o " + shellQuote((dir / "r").string()) + " " + kFakeTemplate +
                          " --timeout 600 -q";
  // SIGTERM once the renderer runs; then its shell must be gone well before the timeout.
  const CommandResult r =
      runCommand(run + " & pid=$!; while [ ! -s " + shellQuote(pidFile.string()) +
                 " ]; do sleep 0.05; done; kill -TERM $pid; wait $pid; echo status $?; "
                 "for i in $(seq 100); do kill -0 $(cat " +
                 shellQuote(pidFile.string()) + ") 2>/dev/null || { echo gone; break; }; sleep 0.05; done");
  EXPECT_NE(r.out.find("status 143"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("gone"), std::string::npos) << "the renderer outlived the runner:\n" << r.out;
}

// The bar, paced by work units (SHADELAB_PROGRESS=always: a line per case finished), so the
// test needs neither a terminal nor slow cases.
TEST(SuiteRun, TheProgressBarCountsCasesRegressionsAndTimeLeft) {
  const fs::path dir = tempDir("suite-progress", TempDirState::Emptied);
  std::vector<std::string> lines;
  for (int i = 0; i < 4; ++i)
    lines.push_back("pass." + std::to_string(i) + " light-point.gltf 32x32 gouraud");
  lines.push_back("crash.x light-point.gltf 32x32 gouraud");
  const std::string list = writeList(dir, "list.txt", lines);
  const Fake fake(dir / "state");
  const std::string run = shellQuote(SHADELAB_BINARY) + " suite run " + shellQuote(list) + " -o " +
                          shellQuote((dir / "r").string()) + " -j 1 " + kFakeTemplate;
  const CommandResult r = runCommand(fake.env() + "SHADELAB_PROGRESS=always " + run);
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("suite \\[#*\\.*\\] +[0-9]+% [0-9.]+s, ETA [0-9]+s, [1-4]/5 cases, 0 regression")))
      << r.err;
  // One line per case: five cases, five percentages, the last 100%.
  std::size_t drawn = 0;
  for (std::size_t at = r.err.find("suite ["); at != std::string::npos; at = r.err.find("suite [", at + 1))
    ++drawn;
  EXPECT_EQ(drawn, 5u) << r.err;
  EXPECT_NE(r.err.find("100% "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5/5 cases, 1 regression(s)"), std::string::npos) << r.err;
}

TEST(SuiteMerge, ThreeShardsMergedAreOneRun) {
  const fs::path dir = tempDir("suite-shards", TempDirState::Emptied);
  const std::string list =
      writeList(dir, "list.txt",
                {"pass.a light-point.gltf 48x48 gouraud", "fail.b perspective-receding.gltf 64x64 gouraud",
                 "pass.c light-spot.gltf 48x48 flat", "crash.d light-point.gltf 48x48 gouraud",
                 "pass.e term-diffuse.gltf 48x48 gouraud", "noimage.f light-point.gltf 48x48 gouraud",
                 "pass.g fog-exp.gltf 48x48 gouraud"});
  const Fake fake(dir / "state");
  const CommandResult all = suiteRun(fake.env(), list, dir / "all", kFakeTemplate);
  EXPECT_EQ(all.exitCode, 2) << all.out << all.err;
  EXPECT_EQ(suiteRun(fake.env(), list, dir / "s1", kFakeTemplate + " --shard 1/3").exitCode, 2);
  EXPECT_EQ(suiteRun(fake.env(), list, dir / "s2", kFakeTemplate + " --shard 2/3").exitCode, 2);
  // The third from a SLURM array numbered 1-3 (SLURM_ARRAY_TASK_MIN=1): shard 3/3.
  const CommandResult slurm =
      suiteRun("SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 " + fake.env(), list,
               dir / "s3", kFakeTemplate);
  EXPECT_NE(readFile(dir / "s3" / "run.json").find("\"index\": 3"), std::string::npos)
      << readFile(dir / "s3" / "run.json");
  EXPECT_EQ(statuses(dir / "s3").size(), 2u);  // cases 3 and 6 (1-based)

  const std::string shards = shellQuote((dir / "s2").string()) + " " + shellQuote((dir / "s3").string()) +
                             " " + shellQuote((dir / "s1").string());
  const CommandResult merged =
      runShadelab("suite merge " + shards + " -o " + shellQuote((dir / "merged").string()));
  EXPECT_EQ(merged.exitCode, 2) << merged.out << merged.err;
  EXPECT_EQ(withoutSeconds(readFile(dir / "merged" / "results.csv")),
            withoutSeconds(readFile(dir / "all" / "results.csv")));
  EXPECT_EQ(readFile(dir / "merged" / "failures.csv"), readFile(dir / "all" / "failures.csv"));
  EXPECT_EQ(withoutTimes(readFile(dir / "merged" / "junit.xml")),
            withoutTimes(readFile(dir / "all" / "junit.xml")));
  EXPECT_EQ(readFile(dir / "merged" / "index.html"), readFile(dir / "all" / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "merged" / "images" / "fail.b.heatmap.png"));

  // A missing shard, a shard twice, or another run's shard: refused.
  CommandResult r =
      runShadelab("suite merge " + shellQuote((dir / "s1").string()) + " " +
                  shellQuote((dir / "s2").string()) + " -o " + shellQuote((dir / "m2").string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("3/3 are missing"), std::string::npos) << r.err;
  r = runShadelab("suite merge " + shards + " " + shellQuote((dir / "s1").string()) + " -o " +
                  shellQuote((dir / "m3").string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("given twice"), std::string::npos) << r.err;
  // A shard that lost a case (killed, not resumed): refused until it is complete.
  fs::remove(dir / "s2" / "cases" / "fail.b.json");
  r = runShadelab("suite merge " + shards + " -o " + shellQuote((dir / "m5").string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("shard 2/3 has 1 of its 2 cases"), std::string::npos) << r.err;
  const std::string other = writeList(dir, "other.txt", {"pass.a light-point.gltf 48x48 gouraud"});
  ASSERT_EQ(suiteRun(fake.env(), other, dir / "o", kFakeTemplate + " --shard 1/3").exitCode, 0);
  r = runShadelab("suite merge " + shellQuote((dir / "o").string()) + " " +
                  shellQuote((dir / "s2").string()) + " " + shellQuote((dir / "s3").string()) + " -o " +
                  shellQuote((dir / "m4").string()));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("caselist"), std::string::npos) << r.err;
}

const std::vector<std::string> kGallery = {"light.point light-point.gltf 96x96 gouraud",
                                           "light.spot light-spot.gltf 96x96 gouraud",
                                           "term.specular term-specular-low.gltf 96x96 flat",
                                           "fog.linear fog-linear.gltf 96x96 gouraud",
                                           "persp.receding perspective-receding.gltf 96x96 gouraud",
                                           "two.side two-side-on.gltf 64x48 flat"};

TEST(SuiteRun, ShadelabsRasterizerPassesTheGallery) {
  const fs::path dir = tempDir("suite-shadelab", TempDirState::Emptied);
  const std::string list = writeList(dir, "list.txt", kGallery);
  const CommandResult r = suiteRun("", list, dir / "r", "--renderer shadelab:gouraud");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  for (const auto& [name, status] : statuses(dir / "r")) EXPECT_EQ(status, "Pass") << name;
  EXPECT_EQ(readFile(dir / "r" / "failures.csv"), "");
}

TEST(SuiteRun, AnInjectedMistakeIsARegressionThatNamesIt) {
  const fs::path dir = tempDir("suite-mistake", TempDirState::Emptied);
  const std::string list = writeList(dir, "list.txt",
                                     {"persp.receding perspective-receding.gltf 96x96 gouraud",
                                      "persp.small perspective-receding.gltf 64x64 gouraud"});
  const CommandResult r =
      suiteRun("", list, dir / "r", "--renderer " + shellQuote("shadelab:gouraud --interp screen"));
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("Fail persp.receding:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diagnosed: screen-space-interpolation"), std::string::npos) << r.out;
  const std::string csv = readFile(dir / "r" / "results.csv");
  EXPECT_NE(csv.find("persp.receding,Fail,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",screen-space-interpolation,1.000,"), std::string::npos) << csv;
  EXPECT_NE(readFile(dir / "r" / "junit.xml").find("screen space interpolation"), std::string::npos);
  for (const char* f : {"persp.receding.png", "persp.receding.heatmap.png", "persp.receding.truth.png"})
    EXPECT_TRUE(fs::exists(dir / "r" / "images" / f)) << f;
}

#ifdef SHADELAB_MESA
TEST(SuiteRun, MesaPassesTheGallery) {
  const fs::path dir = tempDir("suite-mesa", TempDirState::Emptied);
  const std::string list = writeList(dir, "list.txt", kGallery);
  const CommandResult r =
      suiteRun("", list, dir / "r", std::string("--renderer mesa --mesa ") + shellQuote(SHADELAB_MESA));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err << readFile(dir / "r" / "results.csv");
}
#endif

TEST(SuiteRun, AGlBatchThatCrashesIsPinnedOnOneCase) {
  const fs::path dir = tempDir("suite-gl", TempDirState::Emptied);
  const std::string list =
      writeList(dir, "list.txt",
                {"pass.a light-point.gltf 48x48 gouraud", "pass.b light-spot.gltf 48x48 flat",
                 "crash.c light-point.gltf 48x48 gouraud", "pass.d light-point.gltf 48x48 gouraud"});
  const Fake fake(dir / "state");
  const CommandResult r =
      suiteRun(fake.env(), list, dir / "r",
               std::string("--renderer gl -j 1 --gl ") + shellQuote(SHADELAB_FAKE_RENDERER));
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(statuses(dir / "r"),
            (std::map<std::string, std::string>{
                {"pass.a", "Pass"}, {"pass.b", "Pass"}, {"crash.c", "Crash"}, {"pass.d", "Pass"}}));
  // One batch drew a and b, crashed on c; c and d then ran one per process.
  EXPECT_EQ(fake.calls(), "pass.a batch\npass.b batch\ncrash.c batch\ncrash.c single\npass.d single\n");
}

// A caselist given by a relative path, with scene paths relative to it: the batch's sublist
// (in RESULTS/logs) must still find the scenes.
TEST(SuiteRun, AGlBatchFindsScenesOfARelativeCaselist) {
  const fs::path dir = tempDir("suite-gl-relative", TempDirState::Emptied);
  fs::create_directories(dir / "corpus" / "cases");
  fs::copy_file(kScenes + "/light-point.gltf", dir / "corpus" / "cases" / "a.gltf");
  writeFile(dir / "corpus" / "list.txt",
            "pass.a cases/a.gltf 32x32 gouraud\npass.b cases/a.gltf 32x32 flat\n");
  const Fake fake(dir / "state");
  const CommandResult r = runCommand(
      "cd " + shellQuote(dir.string()) + " && " + fake.env() + shellQuote(SHADELAB_BINARY) +
      " suite run corpus/list.txt -o results -j 1 --renderer gl --gl " + shellQuote(SHADELAB_FAKE_RENDERER));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(fake.calls(), "pass.a batch\npass.b batch\n");
}

}  // namespace
}  // namespace shadelab::test
