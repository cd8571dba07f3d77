// One entry point over every metric `shadelab diff --metric` offers, so the CLI and the tests
// see the same names, summary values and per-pixel error maps.
//
//   name        summary values                              per-pixel map (higher = worse)
//   abs         mean, max (idiff's mean and max error)      max over channels of |ref - test|
//   rms         rms (idiff's RMS error)                     sqrt(mean over channels of diff^2)
//   psnr        psnr (dB, idiff's peak), rms                the same RMS map
//   deltae2000  mean, max, p95 (ΔE00 units)                 ΔE00 (ciede2000.h)
//   ssim        mean, r, g, b (1 = identical)               1 - SSIM (ssim.h)
//   flip        mean, weighted_median, weighted_q1,         LDR-FLIP (flip.h)
//               weighted_q3, max
// Every summary is over the mask's pixels; perceptual maps are computed on the whole image
// (their filters need the neighbours) and then pooled over the mask.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

struct MetricResult {
  std::string name;                                    // as given to --metric
  std::vector<std::pair<std::string, double>> values;  // in print order
  Image errorMap;                                      // one channel
  std::string mapTitle;                                // what the map shows, for the heatmap
};

const std::vector<std::string>& metricNames();
bool isMetricName(const std::string& name);

// `stats` is compareImages() on the same pair and mask (abs/rms/psnr reuse its figures).
MetricResult computeMetric(const std::string& name, const Image& ref, const Image& test,
                           const PixelMask& mask, const DiffStats& stats);

}  // namespace shadelab::compare
