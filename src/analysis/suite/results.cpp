#include "src/analysis/suite/results.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "src/analysis/suite/junit.h"
#include "src/analysis/suite/suite_html.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::suite {

namespace fs = std::filesystem;

namespace {

Status statusFromJson(const nlohmann::json& j) {
  const std::optional<Status> s = parseStatus(j.get<std::string>());
  if (!s) throw nlohmann::json::other_error::create(501, "unknown status " + j.get<std::string>(), &j);
  return *s;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

nlohmann::json toJson(const CaseRecord& r) {
  return {{"case", r.name},
          {"index", r.index},
          {"scene", r.scene},
          {"method", r.method},
          {"width", r.width},
          {"height", r.height},
          {"first", statusName(r.first)},
          {"retry_passed", r.retryPassed},
          {"attempts", r.attempts},
          {"status", statusName(r.status)},
          {"message", r.message},
          {"violating", r.violating},
          {"violating_percent", r.violatingPercent},
          {"diagnosis_status", r.diagnosisStatus},
          {"diagnosis", r.diagnosis},
          {"diagnosis_share", r.diagnosisShare},
          {"details", r.details},
          {"image", r.image},
          {"heatmap", r.heatmap},
          {"truth", r.truth},
          {"seconds", r.seconds}};
}

CaseRecord caseRecordFromJson(const nlohmann::json& j) {
  CaseRecord r;
  r.name = j.at("case").get<std::string>();
  r.index = j.at("index").get<int>();
  r.scene = j.at("scene").get<std::string>();
  r.method = j.at("method").get<std::string>();
  r.width = j.at("width").get<int>();
  r.height = j.at("height").get<int>();
  r.first = statusFromJson(j.at("first"));
  r.retryPassed = j.at("retry_passed").get<bool>();
  r.attempts = j.at("attempts").get<int>();
  r.status = statusFromJson(j.at("status"));
  r.message = j.at("message").get<std::string>();
  r.violating = j.at("violating").get<long>();
  r.violatingPercent = j.at("violating_percent").get<double>();
  r.diagnosisStatus = j.at("diagnosis_status").get<std::string>();
  r.diagnosis = j.at("diagnosis").get<std::string>();
  r.diagnosisShare = j.at("diagnosis_share").get<double>();
  r.details = j.at("details").get<std::string>();
  r.image = j.at("image").get<std::string>();
  r.heatmap = j.at("heatmap").get<std::string>();
  r.truth = j.at("truth").get<std::string>();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

nlohmann::json toJson(const RunInfo& i) {
  return {{"caselist", i.caselist},
          {"caselist_hash", i.caselistHash},
          {"corpus_version", i.corpusVersion},
          {"renderer", i.renderer},
          {"shard", {{"index", i.shardIndex}, {"count", i.shardCount}}},
          {"total_cases", i.totalCases},
          {"tolerate_percent", i.tolerancePercent}};
}

RunInfo runInfoFromJson(const nlohmann::json& j, const std::string& path) {
  try {
    RunInfo i;
    i.caselist = j.at("caselist").get<std::string>();
    i.caselistHash = j.at("caselist_hash").get<std::string>();
    i.corpusVersion = j.at("corpus_version").get<std::string>();
    i.renderer = j.at("renderer").get<std::string>();
    i.shardIndex = j.at("shard").at("index").get<int>();
    i.shardCount = j.at("shard").at("count").get<int>();
    i.totalCases = j.at("total_cases").get<int>();
    i.tolerancePercent = j.at("tolerate_percent").get<double>();
    return i;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", std::string("is not a suite run's run.json (") + e.what() + ")");
  }
}

std::string contentHash(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016" PRIx64, h);
  return buffer;
}

std::string caseRecordPath(const std::string& resultsDir, const std::string& name) {
  return (fs::path(resultsDir) / "cases" / (name + ".json")).string();
}

void writeCaseRecord(const std::string& resultsDir, const CaseRecord& r) {
  writeTextFileAtomically(caseRecordPath(resultsDir, r.name), toJson(r).dump(1) + "\n");
}

std::vector<CaseRecord> readCaseRecords(const std::string& resultsDir) {
  std::vector<CaseRecord> records;
  std::error_code ec;
  const fs::path dir = fs::path(resultsDir) / "cases";
  if (!fs::is_directory(dir, ec)) return records;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    try {
      records.push_back(caseRecordFromJson(nlohmann::json::parse(readText(e.path()))));
    } catch (const nlohmann::json::exception&) {
      // not a whole record: the case is run again
    }
  }
  std::sort(records.begin(), records.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.index < b.index; });
  return records;
}

RunInfo readRunInfo(const std::string& resultsDir) {
  const fs::path p = fs::path(resultsDir) / "run.json";
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw InputError(p.string(), "", "does not exist: " + resultsDir + " is not the folder of a suite run");
  try {
    return runInfoFromJson(nlohmann::json::parse(readText(p)), p.string());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(p.string(), "", std::string("is not JSON (") + e.what() + ")");
  }
}

void writeRunInfo(const std::string& resultsDir, const RunInfo& info) {
  writeTextFileAtomically((fs::path(resultsDir) / "run.json").string(), toJson(info).dump(2) + "\n");
}

std::string resultsCsv(const std::vector<CaseRecord>& records) {
  std::string s = "case,status,violating_pixels,diagnosis,diagnosis_share,seconds\n";
  for (const CaseRecord& r : records) {
    const std::string diagnosis = !r.diagnosis.empty() ? r.diagnosis : r.diagnosisStatus;
    s += csvField(r.name) + "," + statusName(r.status) + "," +
         (r.violating >= 0 ? std::to_string(r.violating) : "") + "," + csvField(diagnosis) + "," +
         (r.diagnosis.empty() ? "" : number("%.3f", r.diagnosisShare)) + "," + number("%.2f", r.seconds) +
         "\n";
  }
  return s;
}

std::string failuresCsv(const std::vector<CaseRecord>& records) {
  std::string s;
  for (const CaseRecord& r : records) {
    if (r.status == Status::ExpectedFail)
      s += r.name + "," + statusName(r.first) + "\n";
    else if (isFailure(r.status) || r.status == Status::Flake)
      s += r.name + "," + statusName(r.status) + "\n";
  }
  return s;
}

void writeSummaries(const std::string& resultsDir, const std::vector<CaseRecord>& recordsIn) {
  std::vector<CaseRecord> records = recordsIn;
  std::sort(records.begin(), records.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.index < b.index; });
  const fs::path dir(resultsDir);
  writeTextFileAtomically((dir / "results.csv").string(), resultsCsv(records));
  writeTextFileAtomically((dir / "failures.csv").string(), failuresCsv(records));
  writeTextFileAtomically((dir / "junit.xml").string(), junitXml(records));
  writeTextFileAtomically((dir / "index.html").string(), suiteHtml(records));
}

int exitCodeOf(const std::vector<CaseRecord>& records) {
  std::vector<Status> statuses;
  for (const CaseRecord& r : records) statuses.push_back(r.status);
  return exitCodeOf(statuses);
}

std::vector<CaseRecord> mergeResults(const std::vector<std::string>& dirs, const std::string& outDir) {
  if (dirs.empty()) throw InputError("", "RESULTS_DIR", "give the result folders of the shards to merge");
  std::vector<RunInfo> infos;
  for (const std::string& d : dirs) infos.push_back(readRunInfo(d));
  const RunInfo& first = infos.front();
  std::set<int> seen;
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const RunInfo& r = infos[i];
    const auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
      throw InputError(dirs[i], "run.json",
                       "its " + what + " (" + b + ") is not " + dirs[0] + "'s (" + a +
                           "): only the shards of one run can be merged");
    };
    if (r.caselistHash != first.caselistHash)
      differs("caselist", first.caselist + " " + first.caselistHash, r.caselist + " " + r.caselistHash);
    if (r.renderer != first.renderer) differs("renderer", first.renderer, r.renderer);
    if (r.shardCount != first.shardCount)
      differs("shard count", std::to_string(first.shardCount), std::to_string(r.shardCount));
    if (r.tolerancePercent != first.tolerancePercent)
      differs("--tolerate", std::to_string(first.tolerancePercent), std::to_string(r.tolerancePercent));
    if (!seen.insert(r.shardIndex).second)
      throw InputError(dirs[i], "run.json",
                       "shard " + std::to_string(r.shardIndex) + "/" + std::to_string(r.shardCount) +
                           " is given twice; give each shard's folder once");
  }
  std::string missing;
  for (int k = 1; k <= first.shardCount; ++k)
    if (!seen.count(k))
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.shardCount);
  if (!missing.empty())
    throw InputError("", "RESULTS_DIR",
                     "shard(s) " + missing + " are missing; give the folders of all " +
                         std::to_string(first.shardCount) + " shards");

  fs::create_directories(fs::path(outDir) / "cases");
  std::vector<CaseRecord> all;
  std::set<std::string> names;
  // Every shard must be complete: a shard killed half-way is resumed before it is merged.
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const RunInfo& r = infos[i];
    const int k = r.shardIndex - 1, n = r.shardCount;
    const std::size_t want = k < r.totalCases ? std::size_t((r.totalCases - k + n - 1) / n) : 0;
    const std::size_t have = readCaseRecords(dirs[i]).size();
    if (have != want)
      throw InputError(dirs[i], "cases",
                       "shard " + std::to_string(r.shardIndex) + "/" + std::to_string(n) + " has " +
                           std::to_string(have) + " of its " + std::to_string(want) +
                           " cases' results; finish it with suite run --resume first");
  }
  for (const std::string& d : dirs) {
    for (CaseRecord& r : readCaseRecords(d)) {
      if (!names.insert(r.name).second)
        throw InputError(d, "cases/" + r.name + ".json", "the case is in two shards' results");
      for (const std::string* file : {&r.image, &r.heatmap, &r.truth}) {
        if (file->empty()) continue;
        const fs::path to = fs::path(outDir) / *file;
        fs::create_directories(to.parent_path());
        fs::copy_file(fs::path(d) / *file, to, fs::copy_options::overwrite_existing);
      }
      writeCaseRecord(outDir, r);
      all.push_back(std::move(r));
    }
  }
  RunInfo merged = first;
  merged.shardIndex = 1;
  merged.shardCount = 1;
  writeRunInfo(outDir, merged);
  std::sort(all.begin(), all.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.index < b.index; });
  writeSummaries(outDir, all);
  return all;
}

}  // namespace shadelab::suite
