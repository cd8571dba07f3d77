#include "src/analysis/suite/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <new>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/verify/verify.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"
#include "src/render/render.h"

namespace shadelab::suite {

namespace fs = std::filesystem;

Shard parseShard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || k < 1 ||
      k > n)
    throw InputError("", "--shard",
                     "'" + text + "' is not K/N with 1 <= K <= N (K is 1-based: --shard 1/4 .. --shard 4/4)");
  return {k, n};
}

Shard shardFromEnvironment() {
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!count || !*count) return {};
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  char* end = nullptr;
  const long n = std::strtol(count, &end, 10);
  const bool nOk = *end == 0 && n >= 1;
  const long i = id ? std::strtol(id, &end, 10) : -1;
  const bool iOk = id && *end == 0;
  const long m = min && *min ? std::strtol(min, &end, 10) : 0;
  const bool mOk = !(min && *min) || *end == 0;
  // A step or gaps (--array=0-6:2, --array=1,3) would make K - 1 = ID - MIN skip shards and
  // repeat others: only COUNT consecutive IDs are accepted.
  const char* step = std::getenv("SLURM_ARRAY_TASK_STEP");
  const char* max = std::getenv("SLURM_ARRAY_TASK_MAX");
  const bool stepOk = !(step && *step) || std::string(step) == "1";
  const bool maxOk = !(max && *max) || std::strtol(max, nullptr, 10) - m + 1 == n;
  if (!nOk || !iOk || !mOk || !stepOk || !maxOk || i - m < 0 || i - m >= n)
    throw InputError("", "SLURM_ARRAY_TASK_ID",
                     std::string("SLURM_ARRAY_TASK_ID=") + (id ? id : "(unset)") + ", SLURM_ARRAY_TASK_MIN=" +
                         (min ? min : "(unset)") + ", SLURM_ARRAY_TASK_MAX=" + (max ? max : "(unset)") +
                         ", SLURM_ARRAY_TASK_STEP=" + (step ? step : "(unset)") +
                         ", SLURM_ARRAY_TASK_COUNT=" + count +
                         " do not name one of COUNT consecutive tasks (use --array=0-N1 or --array=1-N with "
                         "no step), or give --shard K/N");
  return {int(i - m) + 1, int(n)};
}

std::vector<int> shardCases(int total, const Shard& s) {
  std::vector<int> out;
  for (int i = s.index - 1; i < total; i += s.count) out.push_back(i);
  return out;
}

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last lines of a renderer's stderr, for the record (at most ~2 kB).
std::string tail(const std::string& path) {
  std::string text = readText(path);
  if (text.size() > 2000) text = "..." + text.substr(text.size() - 2000);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

void removeFile(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

// What one attempt at a case ended as.
struct Attempt {
  Status status = Status::Pass;
  std::string message, details;
  long violating = -1;
  double violatingPercent = 0;
  std::string diagnosisStatus, diagnosis;
  double diagnosisShare = 0;
  bool heatmap = false, truth = false;  // written beside the image
};

struct Context {
  const RunOptions& options;
  const Renderer& renderer;
  const Expectations& expectations;
  fs::path dir;
  int threadsPerCase = 1;
};

std::string imageRel(const std::string& name, const std::string& suffix) {
  return "images/" + name + suffix + ".png";
}

// Judges the image `out` the renderer wrote for case `c` (or says why there is none).
Attempt judgeImage(const Context& ctx, const SuiteCase& c, const fs::path& out, bool evidence) {
  Attempt a;
  std::error_code ec;
  if (!fs::exists(out, ec)) {
    a.status = Status::Missing;
    a.message = "the renderer exited 0 but wrote no image (" + fs::relative(out, ctx.dir).string() + ")";
    return a;
  }
  Image image;
  try {
    image = readImage(out.string());
  } catch (const InputError& e) {
    a.status = Status::Missing;
    a.message = "the renderer's file is not a readable image: " + std::string(e.what());
    return a;
  }
  if (image.width() != c.width || image.height() != c.height) {
    a.status = Status::Missing;
    a.message = "the image is " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                ", the case asks for " + std::to_string(c.width) + "x" + std::to_string(c.height);
    return a;
  }
  if (image.channels() < 3) {
    a.status = Status::Missing;
    a.message = "the image has " + std::to_string(image.channels()) + " channel(s); verify needs R, G, B";
    return a;
  }
  if (image.channels() > 3) image = compare::colourChannels(image, out.string());

  verify::VerifyOptions vo;
  const std::string method = ctx.renderer.method ? *ctx.renderer.method : c.method;
  vo.envelope.method = render::parseMethod(method);
  vo.envelope.viewport = Viewport{c.width, c.height};
  vo.envelope.threads = ctx.threadsPerCase;
  vo.envelope.progress = false;
  vo.tolerancePercent = ctx.options.tolerancePercent;
  LoadOptions load;
  load.viewport = vo.envelope.viewport;
  try {
    const Scene scene = loadScene(c.scenePath, load);
    const verify::SceneReloader reload =
        [load, path = c.scenePath](const std::function<void(SceneState&)>& adjust) {
          LoadOptions again = load;
          again.adjustState = adjust;
          return loadScene(path, again);
        };
    const verify::VerifyResult result = verify::verifyImage(scene, reload, vo, image);
    const std::string text = verify::describe(result, vo);
    a.violating = result.verdict.violating;
    a.violatingPercent = result.verdict.violatingPercent;
    a.message = firstLine(text);
    if (result.verdict.outcome != verify::Outcome::NotConformant) return a;
    a.status = Status::Fail;
    a.details = text;
    if (result.diagnosis) {
      a.diagnosisStatus = verify::diagnosisStatusName(result.diagnosis->status);
      if (result.diagnosis->status == verify::DiagnosisStatus::Diagnosed &&
          !result.diagnosis->ranked.empty()) {
        a.diagnosis = result.diagnosis->ranked.front().entry.id;
        a.diagnosisShare = result.diagnosis->ranked.front().fraction;
        char share[32];
        std::snprintf(share, sizeof share, "%.0f%%", 100.0 * a.diagnosisShare);
        a.message += "; diagnosed: " + a.diagnosis + " (" + share + " of the violating pixels)";
      } else {
        a.message += "; diagnosis: " + a.diagnosisStatus;
      }
    }
    if (evidence) {
      compare::HeatmapOptions h;
      h.title = "8-bit steps outside the GL envelope";
      writeImage((ctx.dir / imageRel(c.name, ".heatmap")).string(),
                 compare::renderHeatmap(verify::excessImage(result.verdict, c.width, c.height), h));
      a.heatmap = true;
      render::Request request;
      request.method = vo.envelope.method;
      request.viewport = vo.envelope.viewport;
      request.threads = ctx.threadsPerCase;
      request.progress = false;
      writeImage((ctx.dir / imageRel(c.name, ".truth")).string(), render::render(scene, request).color);
      a.truth = true;
    }
  } catch (const InputError& e) {
    // The case's scene is broken: that case fails, the run goes on.
    a.status = Status::Fail;
    a.message = "the case's scene cannot be judged: " + std::string(e.what());
  } catch (const std::bad_alloc&) {
    throw;  // the runner's own trouble, not the case's
  } catch (const std::exception& e) {
    a.status = Status::Fail;
    a.message = "verify could not judge the image: " + std::string(e.what());
  }
  return a;
}

// What the renderer's exit says, before any image is looked at; Pass when it exited 0.
Attempt classifyExit(const ChildResult& child, const std::string& stderrPath) {
  Attempt a;
  if (child.end == ChildEnd::Exited && child.code == 0) return a;
  a.status = child.end == ChildEnd::TimedOut ? Status::Timeout : Status::Crash;
  a.message = "the renderer " + child.describe();
  a.details = tail(stderrPath);
  // Its last words, when it said anything, are usually the reason.
  const std::size_t last = a.details.rfind('\n');
  const std::string said = last == std::string::npos ? a.details : a.details.substr(last + 1);
  if (!said.empty()) a.message += ": " + said.substr(0, 300);
  return a;
}

// One renderer process for one case, then its image judged.
// A retry draws into images/retryK/NAME.png: the renderer still sees the case's own file name.
Attempt runOne(const Context& ctx, const SuiteCase& c, const std::string& suffix, bool evidence) {
  const fs::path out =
      suffix.empty() ? ctx.dir / imageRel(c.name, "") : ctx.dir / "images" / suffix / (c.name + ".png");
  if (!suffix.empty()) fs::create_directories(out.parent_path());
  removeFile(out);
  // A scene that is not there is the caselist's fault, not the renderer's: no renderer runs.
  std::error_code ec;
  if (!fs::is_regular_file(c.scenePath, ec)) {
    Attempt a;
    a.status = Status::Fail;
    a.message =
        "the case's scene " + c.scenePath + " does not exist (caselist line " + std::to_string(c.line) + ")";
    return a;
  }
  const std::string logs = (ctx.dir / "logs" / (c.name + (suffix.empty() ? "" : "." + suffix))).string();
  std::vector<std::string> argv;
  argv = expandTemplate(ctx.renderer.single, c, out.string());
  const ChildResult child = runChild(argv, logs + ".stdout", logs + ".stderr", ctx.options.timeoutSeconds);
  Attempt a = classifyExit(child, logs + ".stderr");
  if (a.status != Status::Pass) return a;
  return judgeImage(ctx, c, out, evidence);
}

// The record of a finished case: its first attempt, retries when it failed unexpectedly.
CaseRecord finish(const Context& ctx, const SuiteCase& c, int index, Attempt first, int attempts,
                  double seconds) {
  CaseRecord r;
  r.name = c.name;
  r.index = index;
  r.scene = c.scene;
  r.method = ctx.renderer.method ? *ctx.renderer.method : c.method;
  r.width = c.width;
  r.height = c.height;
  r.first = first.status;
  r.attempts = attempts;
  const auto retriesStart = std::chrono::steady_clock::now();
  if (shouldRetry(ctx.expectations, c.name, first.status)) {
    for (int k = 1; k <= ctx.options.retries && !r.retryPassed; ++k) {
      const std::string suffix = "retry" + std::to_string(k);
      const Attempt again = runOne(ctx, c, suffix, false);
      ++r.attempts;
      r.retryPassed = again.status == Status::Pass;
      removeFile(ctx.dir / "images" / suffix / (c.name + ".png"));
    }
  }
  r.status = finalStatus(ctx.expectations, c.name, first.status, r.retryPassed);
  r.message = first.message;
  if (r.retryPassed) r.message += " (passed on a re-run)";
  r.details = first.details;
  r.violating = first.violating;
  r.violatingPercent = first.violatingPercent;
  r.diagnosisStatus = first.diagnosisStatus;
  r.diagnosis = first.diagnosis;
  r.diagnosisShare = first.diagnosisShare;
  const fs::path image = ctx.dir / imageRel(c.name, "");
  std::error_code ec;
  if (r.status == Status::Pass) {
    removeFile(image);
    removeFile(ctx.dir / imageRel(c.name, ".heatmap"));
    removeFile(ctx.dir / imageRel(c.name, ".truth"));
  } else {
    if (fs::exists(image, ec) && first.status != Status::Missing) r.image = imageRel(c.name, "");
    if (first.heatmap) r.heatmap = imageRel(c.name, ".heatmap");
    if (first.truth) r.truth = imageRel(c.name, ".truth");
  }
  r.seconds =
      seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - retriesStart).count();
  return r;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

namespace {

// A runner stopped by SIGINT, SIGTERM or SIGHUP stops its renderers too (they are in process
// groups of their own, so a terminal's Ctrl-C does not reach them), then dies of the signal as
// it would have. The records written so far stay: --resume continues from them.
void stopChildrenAndDie(int signal) {
  killRunningChildren();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

struct SignalGuard {
  using Handler = void (*)(int);
  Handler interrupt, terminate, hangup;
  SignalGuard()
      : interrupt(std::signal(SIGINT, stopChildrenAndDie)),
        terminate(std::signal(SIGTERM, stopChildrenAndDie)),
        hangup(std::signal(SIGHUP, stopChildrenAndDie)) {}
  ~SignalGuard() {
    std::signal(SIGINT, interrupt);
    std::signal(SIGTERM, terminate);
    std::signal(SIGHUP, hangup);
  }
};

}  // namespace

RunSummary runSuite(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Everything the run needs is read and checked before the first case.
  const Caselist list = readCaselist(options.caselist);
  Expectations expectations;
  expectations.baseline = readBaseline(options.baseline);
  expectations.skips = PatternList::read(options.skips);
  expectations.flakes = PatternList::read(options.flakes);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  if (options.jobs < 0 || options.jobs > 1024)
    throw InputError("", "--jobs", "must be 0 (the core count) to 1024");
  const int jobs = options.jobs == 0 ? cores : options.jobs;
  if (!(options.timeoutSeconds > 0)) throw InputError("", "--timeout", "must be a number of seconds above 0");
  if (options.retries < 0 || options.retries > 100) throw InputError("", "--retries", "must be 0 to 100");
  if (!(options.tolerancePercent >= 0 && options.tolerancePercent <= 100))
    throw InputError("", "--tolerate", "must be a percentage from 0 to 100");
  if (options.resultsDir.empty()) throw InputError("", "-o", "give the results folder, -o RESULTS");
  const int threadsPerCase = std::max(1, cores / jobs);
  const Renderer renderer = parseRenderer(options.renderer, options.paths, threadsPerCase);

  RunInfo info;
  info.caselist = options.caselist;
  info.caselistHash = contentHash(readText(options.caselist));
  info.corpusVersion = list.corpusVersion;
  info.renderer = options.renderer;
  info.shardIndex = options.shard.index;
  info.shardCount = options.shard.count;
  info.totalCases = int(list.cases.size());
  info.tolerancePercent = options.tolerancePercent;

  const fs::path dir(options.resultsDir);
  std::error_code ec;
  const bool earlier = fs::exists(dir / "run.json", ec);
  if (earlier && !options.resume)
    throw InputError(options.resultsDir, "-o",
                     "holds the results of an earlier run; pass --resume to continue it, or choose another "
                     "folder");
  if (earlier) {
    const RunInfo was = readRunInfo(options.resultsDir);
    const auto refuse = [&](const std::string& what, const std::string& then, const std::string& now) {
      throw InputError(options.resultsDir, "--resume",
                       "the earlier run's " + what + " was " + then + ", this one's is " + now +
                           "; resume with the same, or choose another folder");
    };
    if (was.caselistHash != info.caselistHash)
      refuse("caselist", was.caselist + " (" + was.caselistHash + ")",
             info.caselist + " (" + info.caselistHash + ")");
    if (was.renderer != info.renderer)
      refuse("renderer", "'" + was.renderer + "'", "'" + info.renderer + "'");
    if (was.shardIndex != info.shardIndex || was.shardCount != info.shardCount)
      refuse("shard", std::to_string(was.shardIndex) + "/" + std::to_string(was.shardCount),
             std::to_string(info.shardIndex) + "/" + std::to_string(info.shardCount));
    if (was.tolerancePercent != info.tolerancePercent)
      refuse("--tolerate", std::to_string(was.tolerancePercent), std::to_string(info.tolerancePercent));
  } else if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(options.resultsDir, "-o", "is a file; give a folder for the results");
  }
  for (const char* sub : {"cases", "images", "logs"}) fs::create_directories(dir / sub);
  writeRunInfo(options.resultsDir, info);

  const std::vector<int> selected = shardCases(int(list.cases.size()), options.shard);
  std::map<std::string, CaseRecord> done;
  if (options.resume)
    for (CaseRecord& r : readCaseRecords(options.resultsDir)) done.emplace(r.name, std::move(r));

  RunSummary summary;
  std::vector<CaseRecord> records;
  std::vector<int> pending;
  for (int i : selected) {
    const SuiteCase& c = list.cases[std::size_t(i)];
    const auto it = done.find(c.name);
    // A case skipped before and not now runs; every other record is kept.
    const bool wasSkipped = it != done.end() && it->second.first == Status::Skip;
    if (it != done.end() && it->second.index == i && !(wasSkipped && !expectations.skipped(c.name))) {
      CaseRecord r = it->second;
      // The statuses follow this run's baseline, skips and flakes.
      r.status = finalStatus(expectations, r.name, r.first, r.retryPassed);
      records.push_back(std::move(r));
      ++summary.reused;
    } else if (expectations.skipped(c.name)) {
      CaseRecord r;
      r.name = c.name;
      r.index = i;
      r.scene = c.scene;
      r.method = renderer.method ? *renderer.method : c.method;
      r.width = c.width;
      r.height = c.height;
      r.first = r.status = Status::Skip;
      r.message = "skipped: the name matches a pattern of --skips";
      writeCaseRecord(options.resultsDir, r);
      records.push_back(std::move(r));
    } else {
      pending.push_back(i);
    }
  }

  const Context ctx{options, renderer, expectations, dir, threadsPerCase};
  // Work items: single cases, or for gl batches of consecutive pending cases: a batch is one
  // process (one GL context), so as large as the jobs allow, but at most 32 cases, so that a
  // long list still spreads over the jobs and a crash re-runs few cases one by one.
  std::vector<std::vector<int>> items;
  if (renderer.batch.empty()) {
    for (int i : pending) items.push_back({i});
  } else {
    const std::size_t size = std::clamp<std::size_t>((pending.size() + jobs - 1) / jobs, 1, 32);
    for (std::size_t at = 0; at < pending.size(); at += size)
      items.emplace_back(pending.begin() + long(at),
                         pending.begin() + long(std::min(pending.size(), at + size)));
  }

  const SignalGuard signals;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0}, finished{0};
  std::optional<ProgressBar> bar;
  if (options.progress) bar.emplace("suite", std::int64_t(pending.size()));
  const auto record = [&](CaseRecord r) {
    writeCaseRecord(options.resultsDir, r);
    if (isRegression(r.status)) ++failed;
    const int nowFinished = ++finished;
    if (bar) {
      bar->setNote(std::to_string(nowFinished) + "/" + std::to_string(pending.size()) + " cases, " +
                   std::to_string(failed.load()) + " regression(s)");
      bar->advance();
    }
    std::lock_guard lock(mutex);
    records.push_back(std::move(r));
    ++summary.ran;
  };
  const auto workItems = [&] {
    for (std::size_t k; (k = next++) < items.size();) {
      const std::vector<int>& item = items[k];
      if (item.size() == 1 && renderer.batch.empty()) {
        const SuiteCase& c = list.cases[std::size_t(item[0])];
        const auto t = std::chrono::steady_clock::now();
        Attempt a = runOne(ctx, c, "", true);
        record(finish(ctx, c, item[0], std::move(a), 1, since(t)));
        continue;
      }
      // A gl batch: one process draws them all; when it fails, the cases it did not finish run
      // one per process, so that a crash is pinned on one case.
      std::vector<SuiteCase> cases;
      for (int i : item) {
        // The sublist lives in RESULTS/logs: its scene paths must not depend on its folder.
        SuiteCase c = list.cases[std::size_t(i)];
        c.scene = fs::absolute(c.scenePath).lexically_normal().string();
        cases.push_back(c);
        removeFile(dir / imageRel(c.name, ""));
      }
      const std::string batchName = "batch-" + std::to_string(k);
      const fs::path sublist = dir / "logs" / (batchName + ".caselist");
      writeTextFileAtomically(sublist.string(), formatCaselist(cases, list.corpusVersion));
      std::vector<std::string> argv;
      for (const std::string& w : renderer.batch)
        argv.push_back(w == "{caselist}" ? sublist.string()
                       : w == "{outdir}" ? (dir / "images").string()
                                         : w);
      const auto t = std::chrono::steady_clock::now();
      const std::string logs = (dir / "logs" / batchName).string();
      const ChildResult child =
          runChild(argv, logs + ".stdout", logs + ".stderr", options.timeoutSeconds * double(item.size()));
      const bool batchOk = child.end == ChildEnd::Exited && child.code == 0;
      const double share = since(t) / double(item.size());
      for (int i : item) {
        const SuiteCase& c = list.cases[std::size_t(i)];
        const auto tc = std::chrono::steady_clock::now();
        const bool drawn = fs::exists(dir / imageRel(c.name, ""), ec);
        Attempt a = batchOk || drawn ? judgeImage(ctx, c, dir / imageRel(c.name, ""), true)
                                     : runOne(ctx, c, "", true);
        // After a failed batch, an image that is not whole may be the one it was writing.
        if (!batchOk && drawn && a.status == Status::Missing) a = runOne(ctx, c, "", true);
        record(finish(ctx, c, i, std::move(a), 1, share + since(tc)));
      }
    }
  };
  // The first exception a worker meets (a full disk, out of memory) stops the others and is
  // rethrown once they are joined; the records written so far stay for --resume.
  std::exception_ptr error;
  const auto work = [&] {
    try {
      workItems();
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      next = items.size();
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < std::min<int>(jobs, int(items.size())); ++j) workers.emplace_back(work);
  for (std::thread& w : workers) w.join();
  if (bar) bar->done();
  if (error) std::rethrow_exception(error);

  std::sort(records.begin(), records.end(),
            [](const CaseRecord& a, const CaseRecord& b) { return a.index < b.index; });
  writeSummaries(options.resultsDir, records);
  summary.records = std::move(records);
  summary.exitCode = exitCodeOf(summary.records);
  summary.seconds = since(start);
  return summary;
}

std::string describeSummary(const RunSummary& summary) {
  std::map<int, int> counts;
  for (const CaseRecord& r : summary.records) ++counts[int(r.status)];
  std::string s = std::to_string(summary.records.size()) + " cases:";
  bool firstItem = true;
  for (const auto& [status, n] : counts) {
    s += std::string(firstItem ? " " : ", ") + std::to_string(n) + " " + statusName(Status(status));
    firstItem = false;
  }
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, " (%d run, %d from the earlier run, %.1f s)", summary.ran,
                summary.reused, summary.seconds);
  return s + buffer;
}

}  // namespace shadelab::suite
