// `shadelab suite run`: every case of a caselist drawn by a renderer (renderer_command.h),
// each image judged in-process by verify (verifyImage with the case's method, or the method
// of shadelab:METHOD), the status decided against the baseline (baseline.h), and the results
// written into RESULTS (results.h):
//
//   RESULTS/run.json               the run's identity (caselist and its hash, renderer, shard)
//   RESULTS/cases/NAME.json        one record per finished case, written atomically
//   RESULTS/images/NAME.png        the renderer's image (kept unless the case passed), with
//          NAME.heatmap.png        verify's violations and NAME.truth.png (shadelab's own
//                                  rasterization) for a failed verdict
//   RESULTS/logs/NAME.stdout|.stderr   the renderer's output
//   RESULTS/results.csv, failures.csv, junit.xml, index.html   rebuilt from the records
//
// Cases run in parallel (jobs worker threads, each waiting on its own child); a case's status
// depends only on its own images, so the results are the same for any jobs count. A shard is
// every N-th case of the list from the K-th (1-based), as deqp-runner's --fraction.
//
// A runner stopped by SIGINT, SIGTERM or SIGHUP kills its renderers' process groups first.
//
// What this does not do: generate cases, compare runs with each other (beyond the baseline),
// or stop the renderers of a runner killed by SIGKILL (they end on their own).
#pragma once

#include <string>
#include <vector>

#include "src/analysis/suite/renderer_command.h"
#include "src/analysis/suite/results.h"

namespace shadelab::suite {

struct Shard {
  int index = 1, count = 1;  // 1-based K of N
};

// "K/N" with 1 <= K <= N; throws InputError naming --shard.
Shard parseShard(const std::string& text);
// The shard of a SLURM job array: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 (MIN 0 when
// unset), N = SLURM_ARRAY_TASK_COUNT, so --array=0-3 and --array=1-4 both give shards 1..4 of 4.
// Returns 1/1 when SLURM_ARRAY_TASK_COUNT is unset; throws InputError when the variables are
// inconsistent or the array is not COUNT consecutive IDs (a step other than 1, MAX - MIN + 1
// not COUNT).
Shard shardFromEnvironment();
// The positions of the caselist's cases in shard `s` of `total`.
std::vector<int> shardCases(int total, const Shard& s);

struct RunOptions {
  std::string caselist, resultsDir;
  std::string renderer;  // as parseRenderer reads it
  RendererPaths paths;
  int jobs = 0;  // 0: the core count
  std::string baseline, skips, flakes;
  Shard shard;
  double timeoutSeconds = 60;  // per case (a gl batch: per case in the batch)
  int retries = 0;
  bool resume = false;
  double tolerancePercent = 0;
  bool progress = true;
};

struct RunSummary {
  std::vector<CaseRecord> records;  // the shard's cases, in caselist order
  int ran = 0, reused = 0;          // cases run now; records kept from an earlier run (--resume)
  double seconds = 0;
  int exitCode = 0;  // results.h exitCodeOf
};

// Validates everything (caselist, baseline, skip and flake lists, renderer, options, RESULTS)
// before any case runs; throws InputError. Renderer failures are results, never exceptions.
RunSummary runSuite(const RunOptions& options);

// The one-line tally printed at the end: "12 cases: 10 Pass, 1 Fail, 1 Flake (3.2 s)".
std::string describeSummary(const RunSummary& summary);

}  // namespace shadelab::suite
