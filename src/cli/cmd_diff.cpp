// shadelab diff REF TEST: idiff-compatible numeric comparison plus perceptual metrics, masks,
// a heatmap and a JSON record. Everything is computed by src/analysis/compare/ (diff.h: the
// steps, the JSON record and the bad-input rules); this file parses (idiff's single-dash
// spellings included, see idiffSpellings), calls those steps, prints, writes the files and sets
// the exit code (idiff's: 0 pass, 1 warning, 2 failure, 3 size or channel mismatch, 4 file
// error; see compare/idiff.h for where and why it differs from idiff).
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

#include "src/analysis/compare/diff.h"
#include "src/cli/commands.h"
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

int runDiff(const DiffArgs& a) {
  compare::DiffOptions o;
  o.thresholds = a.t;
  o.metrics = a.metrics;
  o.mask = a.mask;
  o.heatmapMetric = a.heatmapMetric;
  o.colormap = a.colormap;
  o.scale = a.scale;
  o.flipY = a.flipY;
  o.channels = a.channels;
  o.inputSrgb = a.inputSrgb;
  o.differenceOnlyIfDiffers = a.diffOnlyIfDiffers;
  o.differenceAbs = a.diffAbs;
  o.differenceScale = a.diffScale;
  o.perceptual = a.perceptual;
  const compare::DiffPlan plan = compare::planDiff(
      o, [](const std::string& w) { std::fprintf(stderr, "shadelab diff: warning: %s\n", w.c_str()); });

  stopAfterValidation();
  if (!a.quiet) std::printf("Comparing \"%s\" and \"%s\"\n", a.ref.c_str(), a.test.c_str());
  std::fflush(stdout);
  compare::ImagePair pair;
  compare::PixelMask mask;
  try {
    pair = compare::readImagePair(plan, a.ref, a.test);
    if (pair.channelNamesDiffer)
      std::fprintf(stderr,
                   "shadelab diff: warning: channel names differ; channels are compared by position\n");
    mask = compare::diffMask(plan, pair);
  } catch (const compare::DiffInputFailure& e) {
    std::fprintf(stderr, "shadelab diff: error: %s\n", e.what());
    return int(e.exit);
  }

  const compare::DiffResult result = compare::compareImagePair(plan, pair, std::move(mask));
  if (!a.quiet) std::fputs(compare::describe(result, plan, pair).c_str(), stdout);
  if (!a.heatmap.empty()) {
    const compare::DiffHeatmap heatmap = compare::diffHeatmap(result, plan, pair);
    writeImage(a.heatmap, heatmap.picture);
    if (!a.quiet)
      std::printf("  Heatmap %s: %s, scale 0..%s\n", a.heatmap.c_str(), heatmap.title.c_str(),
                  compare::tickLabel(heatmap.scaleMax).c_str());
  }
  if (!a.diffImage.empty())
    if (const std::optional<Image> d = compare::differenceImage(result, plan, pair))
      writeImage(a.diffImage, *d);
  if (!a.json.empty()) writeTextFileAtomically(a.json, compare::toJson(result, plan, pair).dump(2) + "\n");

  if (!a.quiet || result.verdict == compare::DiffExit::Failure)
    std::fprintf(a.quiet ? stderr : stdout, "%s\n", compare::verdictWord(result.verdict));
  return compare::exitCode(result);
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
