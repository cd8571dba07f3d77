// shadelab diff REF TEST: idiff-compatible numeric comparison plus perceptual metrics, masks,
// a heatmap and a JSON record. Everything is computed by src/analysis/compare/; this file parses
// (idiff's single-dash spellings included, see idiffSpellings), converts the inputs (--flip-y,
// --channels, --input-srgb), prints and sets the exit code (idiff's: 0 pass, 1 warning,
// 2 failure, 3 size or channel mismatch, 4 file error; see compare/idiff.h for where and why
// it differs from idiff).
//
// --json writes: reference, test, width, height, channels, npixels, mask, mean_error,
// rms_error, psnr, max_error, max_x, max_y, max_channel (a name), nwarn, nfail, warn_percent,
// fail_percent (0-100), nonfinite, thresholds{...}, result ("pass" | "warning" | "failure"),
// exit_code, and metrics{<name>: {<value>: number}} with one object per --metric (values as
// compare/metrics.h lists them). JSON has no infinity: inf and NaN are written as the strings
// "inf", "-inf", "nan" (psnr is "inf" for identical images).
//
// Bad input: a missing or unreadable REF, TEST, mask file or AOV side file exits 4; images
// of different size or channel count exit 3; a bad option, a mask of the wrong size or an
// AOV file without coverage/primid, or a mask that selects no pixel, exits 2 with a message
// saying how to fix it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <future>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "src/cli/commands.h"
#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/idiff.h"
#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/compare/masks.h"
#include "src/analysis/compare/metrics.h"
#include "src/core/image/image_io.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct DiffArgs {
  std::string ref, test;
  compare::Thresholds t;
  std::vector<std::string> metrics;
  std::string mask, heatmap, heatmapMetric, colormap = "magma", scale = "auto", json;
  int threads = 0;
  bool quiet = false;
  // Images from GPUs and browsers.
  bool flipY = false, inputSrgb = false;
  std::string channels = "all";
  // idiff's difference image and its accepted-only options.
  std::string diffImage;
  bool diffOnlyIfDiffers = false, diffAbs = false, perceptual = false, allSubimages = false, verbose = false;
  float diffScale = 1.0f;
};

// JSON has no infinity or NaN: such values are written as the strings "inf", "-inf", "nan".
nlohmann::json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

int fileError(const std::exception& e) {
  std::fprintf(stderr, "shadelab diff: error: %s\n", e.what());
  return int(compare::DiffExit::FileError);
}

int runDiff(const DiffArgs& a) {
  using namespace compare;
  for (const std::string& m : a.metrics)
    if (!isMetricName(m))
      throw InputError("", "--metric",
                       "unknown metric '" + m + "'; use abs, rms, psnr, deltae2000, ssim or flip");
  const std::string heatmapMetric =
      !a.heatmapMetric.empty() ? a.heatmapMetric : (a.metrics.empty() ? "abs" : a.metrics.front());
  if (!isMetricName(heatmapMetric))
    throw InputError("", "--heatmap-metric", "unknown metric '" + heatmapMetric + "'");
  const std::optional<Colormap> colormap = parseColormap(a.colormap);
  if (!colormap)
    throw InputError("", "--colormap", "'" + a.colormap + "': use magma, viridis, inferno or gray");
  if (a.channels != "all" && a.channels != "RGB")
    throw InputError("", "--channels", "'" + a.channels + "': use all (every channel, as idiff) or RGB");
  if (a.perceptual)
    std::fprintf(stderr,
                 "shadelab diff: warning: -p (idiff's Yee perceptual test) is not implemented; the verdict "
                 "uses the numeric thresholds only (add --metric flip for a perceptual figure)\n");
  double scaleMax = 0;
  if (a.scale != "auto") {
    char* end = nullptr;
    scaleMax = std::strtod(a.scale.c_str(), &end);
    if (end == a.scale.c_str() || *end != '\0' || !(scaleMax > 0) || !std::isfinite(scaleMax))
      throw InputError("", "--scale", "'" + a.scale + "': use auto or a positive number");
  }

  stopAfterValidation();
  if (!a.quiet) std::printf("Comparing \"%s\" and \"%s\"\n", a.ref.c_str(), a.test.c_str());
  std::fflush(stdout);
  // The two files are decoded at the same time: on large EXRs reading dominates the run.
  // The reference's error is reported first when both fail.
  Image ref, test;
  {
    std::future<Image> testFuture = std::async(std::launch::async, [&] { return readImage(a.test); });
    std::optional<InputError> refError, testError;
    try {
      ref = readImage(a.ref);
    } catch (const InputError& e) {
      refError = e;
    }
    try {
      test = testFuture.get();
    } catch (const InputError& e) {
      testError = e;
    }
    if (refError) return fileError(*refError);
    if (testError) return fileError(*testError);
  }
  if (a.flipY) compare::flipRows(test);
  if (a.channels == "RGB") {
    ref = compare::colourChannels(ref, a.ref);
    test = compare::colourChannels(test, a.test);
  }
  if (a.inputSrgb) {
    compare::decodeSrgb(ref);
    compare::decodeSrgb(test);
  }
  if (auto why = incompatibility(ref, test)) {
    std::fprintf(stderr, "shadelab diff: error: %s and %s: %s; compare images rendered at the same --size\n",
                 a.ref.c_str(), a.test.c_str(), why->c_str());
    return int(DiffExit::SizeMismatch);
  }
  if (ref.channelNames() != test.channelNames())
    std::fprintf(stderr, "shadelab diff: warning: channel names differ; channels are compared by position\n");

  PixelMask mask;
  if (!a.mask.empty()) {
    if (auto kind = parseMaskKind(a.mask)) {
      const std::string refAov = aovSidePath(a.ref), testAov = aovSidePath(a.test);
      Image ra, ta;
      try {
        ra = readImage(refAov);
        ta = readImage(testAov);
      } catch (const InputError& e) {
        std::fprintf(stderr,
                     "shadelab diff: error: %s (--mask %s needs the AOV side files; render with --aov "
                     "coverage,primid)\n",
                     e.what(), a.mask.c_str());
        return int(DiffExit::FileError);
      }
      if (ra.width() != ref.width() || ra.height() != ref.height())
        throw InputError(refAov, "--mask", "the AOV file's size differs from " + a.ref + "'s");
      mask = maskFromAovs(*kind, ra, refAov, ta, testAov);
    } else {
      Image m;
      try {
        m = readImage(a.mask);
      } catch (const InputError& e) {
        return fileError(e);
      }
      mask = maskFromImage(m, ref.width(), ref.height(), a.mask);
    }
    // A mask that selects nothing would compare nothing and pass: that is never what was meant.
    if (mask.count() == 0) {
      if (parseMaskKind(a.mask))
        throw InputError(
            "", "--mask",
            "the " + a.mask + " mask is empty: it selects no pixel of " + a.ref + " and " + a.test +
                (a.mask == "interior"
                     ? " (every covered pixel is within one pixel of a triangle edge, as on a "
                       "dense mesh); render at a larger --size, or use --mask edges or silhouette"
                     : "; check that the AOV side files belong to these renders, or use another --mask"));
      throw InputError(a.mask, "--mask",
                       "the mask is empty: its first channel is > 0.5 at no pixel; mark the pixels to "
                       "compare with 1 (white) in the first channel");
    }
  }

  const DiffStats stats = compareImages(ref, test, a.t, mask);
  const DiffExit verdict = judge(stats, a.t);

  std::vector<MetricResult> results;
  for (const std::string& m : a.metrics) results.push_back(computeMetric(m, ref, test, mask, stats));

  if (!a.quiet) {
    std::fputs(formatIdiffReport(stats, a.t, ref, test).c_str(), stdout);
    if (!mask.empty())
      std::printf("  Mask %s: %lld of %lld pixels\n", a.mask.c_str(), (long long)stats.npixels,
                  (long long)ref.width() * ref.height());
    if (stats.nonfinite)
      std::printf("  %lld values are NaN or infinite in one image only (counted as failing)\n",
                  (long long)stats.nonfinite);
    for (const MetricResult& r : results) {
      std::printf("  %s:", r.name.c_str());
      for (std::size_t i = 0; i < r.values.size(); ++i)
        std::printf("%s %s = %s", i ? "," : "", r.values[i].first.c_str(),
                    formatG(r.values[i].second).c_str());
      std::printf("\n");
    }
  }

  if (!a.heatmap.empty()) {
    const MetricResult* source = nullptr;
    for (const MetricResult& r : results)
      if (r.name == heatmapMetric) source = &r;
    MetricResult own;
    if (!source) {
      own = computeMetric(heatmapMetric, ref, test, mask, stats);
      source = &own;
    }
    HeatmapLayout layout;
    const Image picture =
        renderHeatmap(source->errorMap, {*colormap, scaleMax, source->mapTitle}, mask, &layout);
    writeImage(a.heatmap, picture);
    if (!a.quiet)
      std::printf("  Heatmap %s: %s, scale 0..%s\n", a.heatmap.c_str(), source->mapTitle.c_str(),
                  tickLabel(layout.scaleMax).c_str());
  }

  if (!a.diffImage.empty() && (!a.diffOnlyIfDiffers || stats.maxError > 0)) {
    // idiff -o: REF - TEST per value (|REF - TEST| with -abs), times -scale.
    Image d = ref;
    for (std::size_t i = 0; i < d.data().size(); ++i) {
      const float v = ref.data()[i] - test.data()[i];
      d.data()[i] = (a.diffAbs ? std::fabs(v) : v) * a.diffScale;
    }
    writeImage(a.diffImage, d);
  }

  if (!a.json.empty()) {
    nlohmann::json j;
    j["reference"] = a.ref;
    j["test"] = a.test;
    j["width"] = ref.width();
    j["height"] = ref.height();
    j["channels"] = ref.channelNames();
    j["npixels"] = stats.npixels;
    j["mask"] = a.mask.empty() ? nlohmann::json() : nlohmann::json(a.mask);
    j["mean_error"] = number(stats.meanError);
    j["rms_error"] = number(stats.rmsError);
    j["psnr"] = number(stats.psnr);
    j["max_error"] = number(stats.maxError);
    j["max_x"] = stats.maxX;
    j["max_y"] = stats.maxY;
    j["max_channel"] = ref.channelNames()[std::size_t(stats.maxChannel)];
    j["nwarn"] = stats.nwarn;
    j["nfail"] = stats.nfail;
    j["warn_percent"] = stats.warnPercent();
    j["fail_percent"] = stats.failPercent();
    j["nonfinite"] = stats.nonfinite;
    j["thresholds"] = {{"fail", number(a.t.fail)},          {"failpercent", number(a.t.failPercent)},
                       {"hardfail", number(a.t.hardFail)},  {"failrelative", number(a.t.failRelative)},
                       {"warn", number(a.t.warn)},          {"warnpercent", number(a.t.warnPercent)},
                       {"hardwarn", number(a.t.hardWarn)},  {"warnrelative", number(a.t.warnRelative)},
                       {"allowfailures", a.t.allowFailures}};
    j["result"] = verdict == DiffExit::Pass ? "pass" : verdict == DiffExit::Warning ? "warning" : "failure";
    j["exit_code"] = int(verdict);
    nlohmann::json metrics = nlohmann::json::object();
    for (const MetricResult& r : results) {
      nlohmann::json m = nlohmann::json::object();
      for (const auto& [k, v] : r.values) m[k] = number(v);
      metrics[r.name] = m;
    }
    j["metrics"] = metrics;
    writeTextFileAtomically(a.json, j.dump(2) + "\n");
  }

  if (!a.quiet || verdict == DiffExit::Failure)
    std::fprintf(a.quiet ? stderr : stdout, "%s\n", verdictWord(verdict));
  return int(verdict);
}

}  // namespace

std::vector<std::string> idiffSpellings(std::vector<std::string> args) {
  // idiff's single-dash names -> shadelab diff's. Only after "diff", only these exact tokens,
  // and nothing after "--". -scale is the difference image's factor (not --scale, the heatmap's).
  static const std::pair<const char*, const char*> names[] = {{"-fail", "--fail"},
                                                              {"-failpercent", "--failpercent"},
                                                              {"-hardfail", "--hardfail"},
                                                              {"-failrelative", "--failrelative"},
                                                              {"-allowfailures", "--allowfailures"},
                                                              {"-warn", "--warn"},
                                                              {"-warnpercent", "--warnpercent"},
                                                              {"-hardwarn", "--hardwarn"},
                                                              {"-warnrelative", "--warnrelative"},
                                                              {"-o", "--diff-image"},
                                                              {"-od", "--diff-image-if-differs"},
                                                              {"-abs", "--diff-abs"},
                                                              {"-scale", "--diff-scale"},
                                                              {"-p", "--perceptual"},
                                                              {"-a", "--all-subimages"},
                                                              {"-v", "--verbose"},
                                                              {"-q", "--quiet"}};
  if (args.size() < 2 || args[1] != "diff") return args;
  for (std::size_t i = 2; i < args.size(); ++i) {
    if (args[i] == "--") break;
    for (const auto& [from, to] : names)
      if (args[i] == from) {
        args[i] = to;
        break;
      }
  }
  return args;
}

void addDiffCommand(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "Compare two images as OpenImageIO's idiff does (same figures, thresholds and exit codes:\n"
      "0 pass, 1 warning, 2 failure, 3 size or channel mismatch, 4 file error), with optional\n"
      "perceptual metrics, masks, a heatmap and a JSON record");
  cmd->add_option("ref", a->ref, "Reference image")->required();
  cmd->add_option("test", a->test, "Test image")->required();
  auto* th = cmd->add_option_group("thresholds", "idiff's thresholds (per-channel absolute difference)");
  th->add_option("--fail", a->t.fail, "A pixel fails when any channel differs by more")
      ->capture_default_str();
  th->add_option("--failpercent", a->t.failPercent,
                 "Pass when at most this percentage (0-100) of pixels fail")
      ->capture_default_str();
  th->add_option("--hardfail", a->t.hardFail, "Fail when any value differs by more, whatever the count")
      ->capture_default_str();
  th->add_option("--failrelative", a->t.failRelative,
                 "A pixel fails only when the difference relative to the mean magnitude also exceeds this")
      ->capture_default_str();
  th->add_option("--allowfailures", a->t.allowFailures, "Pass when at most this many pixels fail")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  th->add_option("--warn", a->t.warn, "A pixel warns when any channel differs by more")
      ->capture_default_str();
  th->add_option("--warnpercent", a->t.warnPercent, "No warning when at most this percentage of pixels warn")
      ->capture_default_str();
  th->add_option("--hardwarn", a->t.hardWarn, "Warn when any value differs by more")->capture_default_str();
  th->add_option("--warnrelative", a->t.warnRelative, "Relative threshold for warnings")
      ->capture_default_str();
  cmd->add_option("--metric", a->metrics,
                  "Extra metrics: abs, rms, psnr, deltae2000, ssim, flip (repeat or comma-separate)")
      ->delimiter(',');
  cmd->add_option("--mask", a->mask,
                  "Only these pixels: FILE (first channel > 0.5), or silhouette | interior | edges "
                  "from the <stem>.aov.exr side files (coverage, primid) of REF and TEST");
  cmd->add_option("--heatmap", a->heatmap, "Write a heatmap PNG of the first --metric (default abs)");
  cmd->add_option("--heatmap-metric", a->heatmapMetric, "Metric shown by --heatmap");
  cmd->add_option("--colormap", a->colormap, "magma | viridis | inferno | gray")->capture_default_str();
  cmd->add_option("--scale", a->scale, "Heatmap scale maximum: auto (the largest error) or a number")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "Write the figures as JSON");
  cmd->add_option("--threads", a->threads,
                  "Worker threads (0: all cores); figures are identical for any count")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", a->quiet, "Print nothing but FAILURE (to stderr) on failure");
  auto* in = cmd->add_option_group("input", "Images from GPUs and browsers (applied in this order)");
  in->add_flag(
      "--flip-y", a->flipY,
      "TEST's rows are bottom-first (glReadPixels order): flip TEST before comparing (REF is not flipped)");
  in->add_option("--channels", a->channels,
                 "all: every channel (idiff's; different counts exit 3) | RGB: only R, G, B of both images "
                 "(by name, else the first three), so an RGBA image compares with an RGB one")
      ->capture_default_str();
  in->add_flag(
      "--input-srgb", a->inputSrgb,
      "REF and TEST (not the --mask file) hold sRGB-encoded values: decode both to linear before "
      "comparing, with GL's formula c <= 0.04045 ? c/12.92 : ((c+0.055)/1.055)^2.4 (alpha A unchanged); "
      "every figure and metric then sees linear values");
  auto* id =
      cmd->add_option_group("idiff", "idiff's other options (idiff's -name spellings are accepted too)");
  id->add_option("--diff-image", a->diffImage, "idiff -o: write REF - TEST to this file");
  id->add_flag("--diff-image-if-differs", a->diffOnlyIfDiffers,
               "idiff -od: write --diff-image only if the images differ");
  id->add_flag("--diff-abs", a->diffAbs, "idiff -abs: write |REF - TEST|");
  id->add_option("--diff-scale", a->diffScale, "idiff -scale: multiply the difference image by this")
      ->capture_default_str();
  id->add_flag(
      "--perceptual", a->perceptual,
      "idiff -p: accepted, but the Yee test is not implemented (a warning says so); use --metric flip");
  id->add_flag("--all-subimages", a->allSubimages,
               "idiff -a: accepted; the first subimage is compared (shadelab writes one)");
  id->add_flag("--verbose", a->verbose, "idiff -v: accepted; the figures are always printed");
  cmd->callback([a, &result] {
    auto limit = limitThreads(a->threads);
    result.exitCode = runDiff(*a);
  });
}

}  // namespace shadelab::cli
