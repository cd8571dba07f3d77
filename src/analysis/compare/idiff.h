// Numeric image comparison with OpenImageIO idiff's statistics, thresholds and verdicts.
//
// What it does: compares two float images of the same size and channel count value by value
// (absolute difference |ref - test| computed in float, summed in double) and returns mean
// error, RMS error, PSNR, the largest error with its pixel and channel, and how many pixels
// exceed the warn and fail thresholds. judge() turns those into pass / warning / failure with
// idiff's option meanings. The figures printed by formatIdiffReport() are those of idiff 2.4
// on the same pair, character for character, for finite images of equal size.
//
// What it does not do: no perceptual metric (see ciede2000.h, ssim.h, flip.h), no file I/O
// (the CLI reads the images), no subimages, MIP levels or deep data.
//
// Definitions (as idiff 2.4's ImageBufAlgo::compare):
//   f(x, y, c)   = |float(ref) - float(test)|, the difference of one channel value
//   mean error   = sum f / (npixels * nchannels)
//   RMS error    = sqrt(sum f^2 / (npixels * nchannels))
//   PSNR         = 20 log10(peak / RMS), peak = max(1, largest |value| in either image), so HDR
//                  images are not given a meaningless 1.0 peak; RMS 0 gives +inf.
//   max error    = the largest f; ties keep the first in file order (row, then x, then channel)
//   a pixel warns (fails) once when ANY of its channels has f > warn (fail) AND
//                  f / mean(|ref|, |test|) > warnrelative (failrelative) (0 when both are 0)
//   percentages  = 100 * count / npixels, on a 0-100 scale
// With a mask, npixels is the number of included pixels and only they contribute.
//
// Where shadelab deliberately differs from idiff 2.4 (each is what a user would expect; all
// other behaviour is idiff's):
//  1. Warnings are checked when nothing fails. idiff skips the warning test whenever
//     nfail <= allowfailures, so with the default thresholds (warn = fail) a pair that only
//     exceeds --warn still "PASS"es. Here: a pair that does not fail is tested for warnings.
//  2. --hardfail is honoured together with --allowfailures. idiff's allowfailures branch
//     returns PASS before looking at hardfail. Here: a max error above --hardfail fails even
//     when the number of failing pixels is within --allowfailures.
//  3. Images of different sizes or channel counts are not compared. idiff 2.4 compares them
//     over the union of their windows (missing pixels and channels read as 0) and usually
//     reports a meaningless failure. Here: exit code 3 with a message naming both sizes.
//  4. Non-finite values. idiff treats NaN vs NaN and Inf vs Inf (of either sign) as equal;
//     for any other pair with a non-finite value its first occurrence sets max error to inf
//     without counting the pixel as failing, and later ones poison the mean with NaN. Here:
//     NaN vs NaN and +inf vs +inf (same sign) are equal; every other pair with a non-finite
//     value makes its pixel warn and fail (whatever the thresholds), sets max error to +inf at
//     the first such value in file order, and is left out of the mean / RMS sums (which then
//     describe the finite values; the count is reported as `nonfinite`).
//  5. allowfailures applies to failures only, as in idiff, and the pixel-count tests use
//     strict ">" as idiff does: --failpercent 1 allows exactly 1% of the pixels to fail.
//  6. The figures are always printed (idiff prints them only on a warning or failure, or
//     with -v); -q prints nothing but FAILURE on stderr, as idiff -q.
//  7. With --mask, every figure (including the percentages) is over the included pixels.
//  8. One subimage, no MIP levels, no deep data, no -p (Yee) perceptual test: -a and -p are
//     accepted so idiff command lines run, -p with a warning that it is not implemented
//     (--metric flip is the perceptual figure). idiff's -o/-od/-abs/-scale difference image
//     is written as idiff writes it (REF - TEST, or |REF - TEST|, times the scale).
//  9. idiff's single-dash spellings (-fail, -o, ...) are rewritten to the double-dash names
//     before parsing (cli/cmd_diff.cpp idiffSpellings), so an idiff command line works.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "src/core/image/image.h"

namespace shadelab::compare {

// idiff's exit codes; shadelab diff uses them as they are.
enum class DiffExit : int {
  Pass = 0,          // within every threshold
  Warning = 1,       // warn thresholds exceeded, fail thresholds not
  Failure = 2,       // fail thresholds exceeded (or a bad option)
  SizeMismatch = 3,  // the images differ in size or channel count
  FileError = 4,     // an image is missing or cannot be read
};
const char* verdictWord(DiffExit e);  // "PASS", "WARNING", "FAILURE", ...

// idiff's options and defaults.
struct Thresholds {
  float fail = 1e-6f;
  float warn = 1e-6f;
  float failPercent = 0.0f;  // 0-100
  float warnPercent = 0.0f;  // 0-100
  float hardFail = std::numeric_limits<float>::infinity();
  float hardWarn = std::numeric_limits<float>::infinity();
  float failRelative = 0.0f;
  float warnRelative = 0.0f;
  std::int64_t allowFailures = 0;
};

// Which pixels take part: one byte per pixel in file order, nonzero = included. An empty
// mask includes every pixel.
struct PixelMask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> include;
  bool empty() const { return include.empty(); }
  bool included(int x, int y) const {
    return include.empty() || include[std::size_t(y) * std::size_t(width) + std::size_t(x)] != 0;
  }
  std::int64_t count() const;  // included pixels (width*height when empty)
};

struct DiffStats {
  double meanError = 0, rmsError = 0, psnr = std::numeric_limits<double>::infinity();
  float maxError = 0;
  int maxX = 0, maxY = 0, maxChannel = 0;
  float peak = 1;            // the PSNR peak (max(1, largest |value|))
  std::int64_t npixels = 0;  // pixels that took part
  std::int64_t nwarn = 0, nfail = 0;
  std::int64_t nonfinite = 0;  // values with a non-finite mismatch (see point 4 above)
  double warnPercent() const { return npixels ? 100.0 * double(nwarn) / double(npixels) : 0.0; }
  double failPercent() const { return npixels ? 100.0 * double(nfail) / double(npixels) : 0.0; }
};

// Why two images cannot be compared (sizes or channel counts differ), or nullopt.
std::optional<std::string> incompatibility(const Image& ref, const Image& test);

// Compares ref with test (same size and channel count: check incompatibility() first; a
// mismatch here is a bug). Rows run in parallel; per-row partial results are reduced in row
// order, so the result is identical for any thread count.
DiffStats compareImages(const Image& ref, const Image& test, const Thresholds& t, const PixelMask& mask = {});

// The verdict, with the deviations from idiff listed at the top of this file.
DiffExit judge(const DiffStats& s, const Thresholds& t);

// Numbers as idiff prints them. formatShortest is {fmt}'s "{}" for a float: the shortest
// digits that read back to the same float, fixed notation for decimal exponents -4..15 and
// "1e-06" style outside. formatG is printf's "%.*g".
std::string formatShortest(float v);
std::string formatG(double v, int precision = 6);

// idiff's report lines (without "Comparing ..." and the verdict line):
//   "  Mean error = ...\n  RMS error = ...\n  Peak SNR = ...\n  Max error  = ... @ (x, y, C)
//    values are a, b, c vs d, e, f\n  N pixels (P%) over W\n  N pixels (P%) over F\n"
std::string formatIdiffReport(const DiffStats& s, const Thresholds& t, const Image& ref, const Image& test);

}  // namespace shadelab::compare
