// shadelab diff, as a library: the steps between two image files and idiff's verdict, with
// the perceptual metrics, the masks, the heatmap, idiff's -o difference image and the JSON
// record. The CLI (src/cli/cmd_diff.cpp) parses the options, calls these steps in order,
// prints what they return and writes the files; idiff.h holds the statistics and where they
// deliberately differ from idiff's.
//
// What it does: validates the options as a whole (planDiff), reads REF and TEST at the same
// time and converts them (--flip-y, --channels, --input-srgb: image_inputs.h), builds the
// --mask (a mask file, or one of masks.h's kinds from the <stem>.aov.exr side files), compares
// and judges, and builds the text, the heatmap, the difference image and the JSON.
//
// What it does not do: print, write files, or choose threads; it never reads a file the
// options did not name.
//
// JSON (toJson): reference, test, width, height, channels, npixels, mask, mean_error,
// rms_error, psnr, max_error, max_x, max_y, max_channel (a name), nwarn, nfail, warn_percent,
// fail_percent (0-100), nonfinite, thresholds{...}, result ("pass" | "warning" | "failure"),
// exit_code, and metrics{<name>: {<value>: number}} with one object per --metric (values as
// metrics.h lists them). JSON has no infinity: inf and NaN are written as the strings "inf",
// "-inf", "nan" (psnr is "inf" for identical images).
//
// Bad input: InputError (exit 2) for a bad option, a mask of the wrong size, an AOV file
// without coverage/primid or a mask that selects no pixel; DiffInputFailure with idiff's code
// for an image or mask file that cannot be read (4) and images of different size or channel
// count (3).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/idiff.h"
#include "src/analysis/compare/metrics.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

// The options as given (the command line's spellings in brackets).
struct DiffOptions {
  Thresholds thresholds;
  std::vector<std::string> metrics;  // --metric, in order
  std::string mask;                  // --mask: a file, or silhouette | interior | edges; empty: none
  std::string heatmapMetric;         // --heatmap-metric; empty: the first --metric, else abs
  std::string colormap = "magma";    // --colormap
  std::string scale = "auto";        // --scale: auto or a positive number
  // Images from GPUs and browsers, applied in this order.
  bool flipY = false;            // --flip-y: TEST's rows are bottom-first
  std::string channels = "all";  // --channels: all | RGB
  bool inputSrgb = false;        // --input-srgb
  // idiff's difference image (-o, -od, -abs, -scale).
  bool differenceOnlyIfDiffers = false, differenceAbs = false;
  float differenceScale = 1.0f;
  // idiff -p: accepted so idiff command lines run; Yee's test is not implemented (a warning).
  bool perceptual = false;
};

// The options once validated, with what their texts name.
struct DiffPlan {
  DiffOptions options;
  std::string heatmapMetric;  // never empty
  Colormap colormap = Colormap::Magma;
  double scaleMax = 0;  // 0: auto
};

// Throws InputError naming the option (--metric, --heatmap-metric, --colormap, --channels,
// --scale, in this order). Reads nothing. `warn` receives each warning on an option accepted
// but not applied (-p), at the point of the checks where it was found.
DiffPlan planDiff(const DiffOptions& options, const std::function<void(const std::string&)>& warn);

// An input that cannot be compared: what() is the message, exit idiff's code (FileError or
// SizeMismatch).
class DiffInputFailure : public std::runtime_error {
 public:
  DiffInputFailure(DiffExit exit, const std::string& message) : std::runtime_error(message), exit(exit) {}
  DiffExit exit;
};

// REF and TEST as compared: read, converted as the plan says, of the same size and channel
// count.
struct ImagePair {
  std::string refPath, testPath;
  Image ref, test;
  bool channelNamesDiffer = false;  // compared by position all the same (a warning)
};

// Reads both files at the same time (on large EXRs reading dominates the run); the reference's
// error is reported first when both fail. Throws DiffInputFailure.
ImagePair readImagePair(const DiffPlan& plan, const std::string& refPath, const std::string& testPath);

// The plan's --mask for the pair (an empty mask when none was given): a mask file, or a kind
// built from the AOV side files beside REF and TEST. Throws DiffInputFailure (FileError) for a
// file that cannot be read, InputError for one that does not fit or a mask that selects
// nothing (which would compare nothing and pass: never what was meant).
PixelMask diffMask(const DiffPlan& plan, const ImagePair& pair);

struct DiffResult {
  PixelMask mask;
  DiffStats stats;
  DiffExit verdict = DiffExit::Pass;
  std::vector<MetricResult> metrics;  // one per --metric, in order
};

DiffResult compareImagePair(const DiffPlan& plan, const ImagePair& pair, PixelMask mask);

// idiff's report lines, then the mask's pixel count, the non-finite values and one line per
// metric: what `shadelab diff` prints between "Comparing ..." and the verdict word.
std::string describe(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair);

// The heatmap of the plan's heatmap metric (reusing the --metric result of that name).
struct DiffHeatmap {
  Image picture;
  std::string title;  // what the map shows
  double scaleMax = 0;
};
DiffHeatmap diffHeatmap(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair);

// idiff -o: REF - TEST per value (|REF - TEST| with -abs), times -scale; nullopt with -od when
// the images do not differ.
std::optional<Image> differenceImage(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair);

nlohmann::json toJson(const DiffResult& result, const DiffPlan& plan, const ImagePair& pair);

// idiff's exit code for the verdict: 0 pass, 1 warning, 2 failure.
int exitCode(const DiffResult& result);

}  // namespace shadelab::compare
