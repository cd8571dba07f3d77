// The steps of `shadelab diff` (diff.h): validation, the two reads, the mask, the comparison
// and what is printed and written from it.
#include "src/analysis/compare/diff.h"

#include <cmath>
#include <cstdlib>
#include <future>

#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/compare/masks.h"
#include "src/core/image/image_io.h"
#include "src/core/util/error.h"

namespace shadelab::compare {

namespace {

// JSON has no infinity or NaN: such values are written as the strings "inf", "-inf", "nan".
nlohmann::json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

// A readable image, or the message and exit code of one that is not.
Image readOrFail(const std::string& path) {
  try {
    return readImage(path);
  } catch (const InputError& e) {
    throw DiffInputFailure(DiffExit::FileError, e.what());
  }
}

}  // namespace

DiffPlan planDiff(const DiffOptions& options, const std::function<void(const std::string&)>& warn) {
  for (const std::string& m : options.metrics)
    if (!isMetricName(m))
      throw InputError("", "--metric",
                       "unknown metric '" + m + "'; use abs, rms, psnr, deltae2000, ssim or flip");
  DiffPlan plan;
  plan.options = options;
  plan.heatmapMetric = !options.heatmapMetric.empty()
                           ? options.heatmapMetric
                           : (options.metrics.empty() ? "abs" : options.metrics.front());
  if (!isMetricName(plan.heatmapMetric))
    throw InputError("", "--heatmap-metric", "unknown metric '" + plan.heatmapMetric + "'");
  const std::optional<Colormap> colormap = parseColormap(options.colormap);
  if (!colormap)
    throw InputError("", "--colormap", "'" + options.colormap + "': use magma, viridis, inferno or gray");
  plan.colormap = *colormap;
  if (options.channels != "all" && options.channels != "RGB")
    throw InputError("", "--channels",
                     "'" + options.channels + "': use all (every channel, as idiff) or RGB");
  if (options.perceptual)
    warn(
        "-p (idiff's Yee perceptual test) is not implemented; the verdict uses the numeric thresholds only "
        "(add --metric flip for a perceptual figure)");
  if (options.scale != "auto") {
    char* end = nullptr;
    plan.scaleMax = std::strtod(options.scale.c_str(), &end);
    if (end == options.scale.c_str() || *end != '\0' || !(plan.scaleMax > 0) || !std::isfinite(plan.scaleMax))
      throw InputError("", "--scale", "'" + options.scale + "': use auto or a positive number");
  }
  return plan;
}

ImagePair readImagePair(const DiffPlan& plan, const std::string& refPath, const std::string& testPath) {
  ImagePair pair;
  pair.refPath = refPath;
  pair.testPath = testPath;
  {
    std::future<Image> testFuture = std::async(std::launch::async, [&] { return readImage(testPath); });
    std::optional<InputError> refError, testError;
    try {
      pair.ref = readImage(refPath);
    } catch (const InputError& e) {
      refError = e;
    }
    try {
      pair.test = testFuture.get();
    } catch (const InputError& e) {
      testError = e;
    }
    if (refError) throw DiffInputFailure(DiffExit::FileError, refError->what());
    if (testError) throw DiffInputFailure(DiffExit::FileError, testError->what());
  }
  const DiffOptions& o = plan.options;
  if (o.flipY) flipRows(pair.test);
  if (o.channels == "RGB") {
    pair.ref = colourChannels(pair.ref, refPath);
    pair.test = colourChannels(pair.test, testPath);
  }
  if (o.inputSrgb) {
    decodeSrgb(pair.ref);
    decodeSrgb(pair.test);
  }
  if (auto why = incompatibility(pair.ref, pair.test))
    throw DiffInputFailure(DiffExit::SizeMismatch, refPath + " and " + testPath + ": " + *why +
                                                       "; compare images rendered at the same --size");
  pair.channelNamesDiffer = pair.ref.channelNames() != pair.test.channelNames();
  return pair;
}

PixelMask diffMask(const DiffPlan& plan, const ImagePair& pair) {
  const std::string& name = plan.options.mask;
  if (name.empty()) return {};
  PixelMask mask;
  const std::optional<MaskKind> kind = parseMaskKind(name);
  if (kind) {
    const std::string refAov = aovSidePath(pair.refPath), testAov = aovSidePath(pair.testPath);
    Image ra, ta;
    try {
      ra = readImage(refAov);
      ta = readImage(testAov);
    } catch (const InputError& e) {
      throw DiffInputFailure(DiffExit::FileError, std::string(e.what()) + " (--mask " + name +
                                                      " needs the AOV side files; render with --aov "
                                                      "coverage,primid)");
    }
    if (ra.width() != pair.ref.width() || ra.height() != pair.ref.height())
      throw InputError(refAov, "--mask", "the AOV file's size differs from " + pair.refPath + "'s");
    mask = maskFromAovs(*kind, ra, refAov, ta, testAov);
  } else {
    mask = maskFromImage(readOrFail(name), pair.ref.width(), pair.ref.height(), name);
  }
  if (mask.count() == 0) {
    if (kind)
      throw InputError(
          "", "--mask",
          "the " + name + " mask is empty: it selects no pixel of " + pair.refPath + " and " + pair.testPath +
              (name == "interior"
                   ? " (every covered pixel is within one pixel of a triangle edge, as on a "
                     "dense mesh); render at a larger --size, or use --mask edges or silhouette"
                   : "; check that the AOV side files belong to these renders, or use another --mask"));
    throw InputError(name, "--mask",
                     "the mask is empty: its first channel is > 0.5 at no pixel; mark the pixels to "
                     "compare with 1 (white) in the first channel");
  }
  return mask;
}

DiffResult compareImagePair(const DiffPlan& plan, const ImagePair& pair, PixelMask mask) {
  DiffResult r;
  r.mask = std::move(mask);
  r.stats = compareImages(pair.ref, pair.test, plan.options.thresholds, r.mask);
  r.verdict = judge(r.stats, plan.options.thresholds);
  for (const std::string& m : plan.options.metrics)
    r.metrics.push_back(computeMetric(m, pair.ref, pair.test, r.mask, r.stats));
  return r;
}

std::string describe(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair) {
  const DiffStats& stats = result.stats;
  std::string s = formatIdiffReport(stats, plan.options.thresholds, pair.ref, pair.test);
  if (!result.mask.empty())
    s += "  Mask " + plan.options.mask + ": " + std::to_string((long long)stats.npixels) + " of " +
         std::to_string((long long)pair.ref.width() * pair.ref.height()) + " pixels\n";
  if (stats.nonfinite)
    s += "  " + std::to_string((long long)stats.nonfinite) +
         " values are NaN or infinite in one image only (counted as failing)\n";
  for (const MetricResult& r : result.metrics) {
    s += "  " + r.name + ":";
    for (std::size_t i = 0; i < r.values.size(); ++i)
      s += std::string(i ? "," : "") + " " + r.values[i].first + " = " + formatG(r.values[i].second);
    s += "\n";
  }
  return s;
}

DiffHeatmap diffHeatmap(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair) {
  const MetricResult* source = nullptr;
  for (const MetricResult& r : result.metrics)
    if (r.name == plan.heatmapMetric) source = &r;
  MetricResult own;
  if (!source) {
    own = computeMetric(plan.heatmapMetric, pair.ref, pair.test, result.mask, result.stats);
    source = &own;
  }
  HeatmapLayout layout;
  DiffHeatmap h;
  h.picture =
      renderHeatmap(source->errorMap, {plan.colormap, plan.scaleMax, source->mapTitle}, result.mask, &layout);
  h.title = source->mapTitle;
  h.scaleMax = layout.scaleMax;
  return h;
}

std::optional<Image> differenceImage(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair) {
  const DiffOptions& o = plan.options;
  if (o.differenceOnlyIfDiffers && !(result.stats.maxError > 0)) return std::nullopt;
  Image d = pair.ref;
  for (std::size_t i = 0; i < d.data().size(); ++i) {
    const float v = pair.ref.data()[i] - pair.test.data()[i];
    d.data()[i] = (o.differenceAbs ? std::fabs(v) : v) * o.differenceScale;
  }
  return d;
}

nlohmann::json toJson(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair) {
  const DiffStats& stats = result.stats;
  const Thresholds& t = plan.options.thresholds;
  nlohmann::json j;
  j["reference"] = pair.refPath;
  j["test"] = pair.testPath;
  j["width"] = pair.ref.width();
  j["height"] = pair.ref.height();
  j["channels"] = pair.ref.channelNames();
  j["npixels"] = stats.npixels;
  j["mask"] = plan.options.mask.empty() ? nlohmann::json() : nlohmann::json(plan.options.mask);
  j["mean_error"] = number(stats.meanError);
  j["rms_error"] = number(stats.rmsError);
  j["psnr"] = number(stats.psnr);
  j["max_error"] = number(stats.maxError);
  j["max_x"] = stats.maxX;
  j["max_y"] = stats.maxY;
  j["max_channel"] = pair.ref.channelNames()[std::size_t(stats.maxChannel)];
  j["nwarn"] = stats.nwarn;
  j["nfail"] = stats.nfail;
  j["warn_percent"] = stats.warnPercent();
  j["fail_percent"] = stats.failPercent();
  j["nonfinite"] = stats.nonfinite;
  j["thresholds"] = {{"fail", number(t.fail)},          {"failpercent", number(t.failPercent)},
                     {"hardfail", number(t.hardFail)},  {"failrelative", number(t.failRelative)},
                     {"warn", number(t.warn)},          {"warnpercent", number(t.warnPercent)},
                     {"hardwarn", number(t.hardWarn)},  {"warnrelative", number(t.warnRelative)},
                     {"allowfailures", t.allowFailures}};
  const DiffExit verdict = result.verdict;
  j["result"] = verdict == DiffExit::Pass ? "pass" : verdict == DiffExit::Warning ? "warning" : "failure";
  j["exit_code"] = exitCode(result);
  nlohmann::json metrics = nlohmann::json::object();
  for (const MetricResult& r : result.metrics) {
    nlohmann::json m = nlohmann::json::object();
    for (const auto& [k, v] : r.values) m[k] = number(v);
    metrics[r.name] = m;
  }
  j["metrics"] = metrics;
  return j;
}

int exitCode(const DiffResult& result) {
  return int(result.verdict);
}

}  // namespace shadelab::compare
