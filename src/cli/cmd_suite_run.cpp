// shadelab suite run CASELIST -o RESULTS --renderer R, and shadelab suite merge RESULTS... -o ALL:
// the options, then src/analysis/suite/runner.h (runSuite) or results.h (mergeResults), then
// the tally. Exit codes: 0 every result as the baseline expects, 1 only flakes differ, 2 a
// regression (a new failure, crash, timeout or missing image, or an unexpected pass) or bad
// input.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "src/analysis/suite/runner.h"
#include "src/cli/commands.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct SuiteRunArgs {
  suite::RunOptions run;
  std::string shard;
  bool quiet = false;
};

struct SuiteMergeArgs {
  std::vector<std::string> dirs;
  std::string output;
};

std::string selfPath() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "shadelab" : p.string();
}

void printTally(const std::vector<suite::CaseRecord>& records, const std::string& tally) {
  for (const suite::CaseRecord& r : records)
    if (suite::isRegression(r.status) || r.status == suite::Status::Flake)
      std::printf("%s %s: %s\n", suite::statusName(r.status), r.name.c_str(), r.message.c_str());
  std::printf("%s\n", tally.c_str());
}

int runCommand(SuiteRunArgs& a) {
  a.run.shard = a.shard.empty() ? suite::shardFromEnvironment() : suite::parseShard(a.shard);
  a.run.paths.selfPath = selfPath();
  a.run.progress = !a.quiet;
  stopAfterValidation();
  const suite::RunSummary summary = suite::runSuite(a.run);
  if (!a.quiet)
    printTally(summary.records, suite::describeSummary(summary) + "; results in " + a.run.resultsDir);
  return summary.exitCode;
}

int mergeCommand(const SuiteMergeArgs& a) {
  stopAfterValidation();
  const std::vector<suite::CaseRecord> records = suite::mergeResults(a.dirs, a.output);
  printTally(records, std::to_string(records.size()) + " cases merged from " + std::to_string(a.dirs.size()) +
                          " folder(s) into " + a.output);
  return suite::exitCodeOf(records);
}

}  // namespace

void addSuiteRunCommands(CLI::App* suiteCommand, CommandResult& result) {
  auto a = std::make_shared<SuiteRunArgs>();
  CLI::App* run = suiteCommand->add_subcommand(
      "run",
      "Draw every case of CASELIST with a renderer, judge each image with verify, and write RESULTS "
      "(results.csv, failures.csv, junit.xml, index.html; docs/SUITE.md)");
  run->add_option("caselist", a->run.caselist, "The caselist (src/core/scene/caselist.h, docs/SUITE.md)")
      ->required();
  run->add_option("-o,--output", a->run.resultsDir, "The results folder (created; see --resume)")->required();
  run->add_option(
         "--renderer", a->run.renderer,
         "gl (shadelab-gl, batches), mesa (shadelab-mesa), shadelab:flat|gouraud [render flags], or a "
         "command 'PROG {scene} {out} {width} {height} {method}' (split without a shell; quote with "
         "'...' or \"...\")")
      ->required();
  run->add_option("-j,--jobs", a->run.jobs,
                  "Cases in parallel (0: the core count); the results are the same for any")
      ->capture_default_str();
  run->add_option("--baseline", a->run.baseline,
                  "Expected failures: a failures.csv (case,status) of an earlier run");
  run->add_option("--skips", a->run.skips, "Cases not to run: one regular expression per line, # comments");
  run->add_option("--flakes", a->run.flakes,
                  "Known flaky cases: one regular expression per line; their failures are Flake");
  run->add_option(
      "--shard", a->shard,
      "Run the K-th of N shards, every N-th case from the K-th, K 1-based (1/4 .. 4/4); default from "
      "SLURM_ARRAY_TASK_ID, _MIN and _COUNT when set");
  run->add_option("--timeout", a->run.timeoutSeconds,
                  "Seconds a renderer may take per case before it is killed")
      ->capture_default_str();
  run->add_option("--retries", a->run.retries,
                  "Re-runs of an unexpected failure; one that then passes is a Flake")
      ->capture_default_str();
  run->add_flag("--resume", a->run.resume,
                "Continue the run in RESULTS: keep its finished cases, run the rest (refused for another "
                "caselist, renderer, shard or --tolerate)");
  run->add_option("--tolerate", a->run.tolerancePercent,
                  "Percentage of violating pixels still accepted as a pass (verify --tolerate)")
      ->capture_default_str();
  run->add_option("--gl", a->run.paths.gl, "The shadelab-gl program (default: beside shadelab, then PATH)");
  run->add_option("--mesa", a->run.paths.mesa,
                  "The shadelab-mesa program (default: beside shadelab, its ../tests/oracle, then PATH)");
  run->add_flag("-q,--quiet", a->quiet, "Print nothing; the exit code says it");
  run->footer(
      "Exit codes: 0 every result as expected, 1 only flakes, 2 a regression or an unexpected pass, or bad "
      "input.");
  run->callback([a, &result] { result.exitCode = runCommand(*a); });

  auto m = std::make_shared<SuiteMergeArgs>();
  CLI::App* merge = suiteCommand->add_subcommand(
      "merge",
      "Merge the RESULTS folders of a run's shards into one, as one run of all the cases would write it");
  merge->add_option("results", m->dirs, "The shards' RESULTS folders (all N of one run)")->required();
  merge->add_option("-o,--output", m->output, "The merged results folder")->required();
  merge->footer(
      "Exit codes: as suite run's, for the merged results; 2 also for shards that do not belong together.");
  merge->callback([m, &result] { result.exitCode = mergeCommand(*m); });
}

}  // namespace shadelab::cli
