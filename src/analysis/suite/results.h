// A suite run's results as files: one record per case (RESULTS/cases/NAME.json, written
// atomically the moment the case finishes, so a killed run loses only the cases in flight),
// the run's identity (RESULTS/run.json), the summaries rebuilt from the records (results.csv,
// failures.csv, with junit.xml and index.html from junit.h and suite_html.h), and the merge of
// several shards' folders into one.
//
// results.csv: `case,status,violating_pixels,diagnosis,diagnosis_share,seconds`, one line per
// case in caselist order; violating_pixels is empty when no image was judged, diagnosis the
// catalogue id of the top entry when verify named one (else its status, e.g. unexplained),
// diagnosis_share that entry's fraction of the violating pixels. seconds is last and is the
// only column that differs between two runs of the same cases.
// failures.csv: `case,status` for every failing result (Fail, Crash, Timeout, Missing, Flake;
// an ExpectedFail is listed with the status it failed with), so it is the next run's baseline.
//
// What this does not do: run cases (runner.h) or decide statuses (baseline.h).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/analysis/suite/baseline.h"

namespace shadelab::suite {

struct CaseRecord {
  std::string name;
  int index = 0;  // position in the caselist (0-based)
  std::string scene, method;
  int width = 0, height = 0;
  Status first = Status::Pass;   // the first attempt's outcome
  bool retryPassed = false;      // a re-run (--retries) passed
  int attempts = 0;              // renderer runs (0 for a skipped case)
  Status status = Status::Pass;  // as reported (baseline.h finalStatus)
  std::string message;           // one line: the verdict, or what went wrong
  long violating = -1;           // -1: no image was judged
  double violatingPercent = 0;
  std::string diagnosisStatus;        // "" when verify did not diagnose
  std::string diagnosis;              // the top entry's id ("" none)
  double diagnosisShare = 0;          // its explained fraction of the violating pixels
  std::string details;                // verify's description, or the renderer's stderr's end
  std::string image, heatmap, truth;  // files relative to RESULTS ("" none)
  double seconds = 0;
};

nlohmann::json toJson(const CaseRecord& r);
CaseRecord caseRecordFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

// The identity of a run: what merge and --resume compare.
struct RunInfo {
  std::string caselist, caselistHash, corpusVersion, renderer;
  int shardIndex = 1, shardCount = 1;  // 1-based K of N
  int totalCases = 0;                  // in the whole caselist
  double tolerancePercent = 0;
};
nlohmann::json toJson(const RunInfo& info);
RunInfo runInfoFromJson(const nlohmann::json& j, const std::string& path);  // InputError when malformed

// FNV-1a 64 of the bytes, 16 hex digits.
std::string contentHash(const std::string& bytes);

// RESULTS/cases/NAME.json for a case name.
std::string caseRecordPath(const std::string& resultsDir, const std::string& name);
void writeCaseRecord(const std::string& resultsDir, const CaseRecord& r);
// Every record in RESULTS/cases, sorted by index. A record that does not parse (a file cut
// short by a crash of the disk, not of the runner: writes are atomic) is skipped.
std::vector<CaseRecord> readCaseRecords(const std::string& resultsDir);

RunInfo readRunInfo(const std::string& resultsDir);  // InputError when absent or malformed
void writeRunInfo(const std::string& resultsDir, const RunInfo& info);

std::string resultsCsv(const std::vector<CaseRecord>& records);
std::string failuresCsv(const std::vector<CaseRecord>& records);

// Writes results.csv, failures.csv, junit.xml and index.html from the records (sorted by index).
void writeSummaries(const std::string& resultsDir, const std::vector<CaseRecord>& records);

// The exit code of a set of results (baseline.h exitCodeOf).
int exitCodeOf(const std::vector<CaseRecord>& records);

// Merges the folders of the shards of one run into `outDir`: the records, their images, and
// the summaries, as one run of all the cases would have written them. Throws InputError when
// a folder has no run.json, when they differ in caselist, renderer, shard count or tolerance,
// when a shard is given twice, when one is missing (the message names it), or when a shard's
// folder lacks some of its cases (a run killed and not resumed).
std::vector<CaseRecord> mergeResults(const std::vector<std::string>& dirs, const std::string& outDir);

}  // namespace shadelab::suite
