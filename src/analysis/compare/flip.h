// LDR-FLIP, written from Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström and Fairchild,
// "FLIP: A Difference Evaluator for Alternating Images", Proc. ACM CGIT 3(2), 2020 (and
// learned from the authors' reference code, github.com/NVlabs/flip; nothing copied).
//
// Pipeline per pixel pair:
//  1. linear RGB -> XYZ (D65) -> YCxCz opponent space;
//  2. contrast sensitivity: separable Gaussian filters in visual degrees (pixels per degree
//     `ppd`, default 67: a 0.7 m wide 3840-pixel monitor seen from 0.7 m) for the achromatic,
//     red-green and blue-yellow channels (the last a sum of two Gaussians), edges clamped;
//  3. filtered colour -> linear RGB clamped to [0, 1] -> CIELAB -> Hunt adjustment
//     (a, b scaled by 0.01 L) -> HyAB distance |dL| + |(da, db)|, raised to qc = 0.7, then
//     compressed to [0, 1]: [0, pc * cmax] maps linearly to [0, pt] and the rest to (pt, 1]
//     (pc = 0.4, pt = 0.95, cmax the distance between Hunt-adjusted green and blue);
//  4. features: first and second derivatives of a Gaussian (sigma = 0.5 * 0.082 * ppd
//     pixels) on the normalised achromatic channel give edge and point strengths;
//     feature difference = (max(|dEdge|, |dPoint|) / sqrt 2) ^ qf, qf = 0.5;
//  5. FLIP = colour difference ^ (1 - feature difference), in [0, 1].
//
// Input decision: shadelab's values are sRGB-encoded display values (see ciede2000.h); FLIP
// wants linear RGB, so each value is clamped to [0, 1] and sRGB-decoded first, as the FLIP
// tool does for PNG input.
//
// Pooling: mean over the mask, weighted median and quartiles as the paper reports them: the
// value below which lies the given share of the total error (each pixel weighted by its own
// FLIP value; exact, from sorted values, not a histogram), and max.
// What it does not do: HDR-FLIP (exposure brackets and tone mapping).
#pragma once

#include <vector>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

struct FlipResult {
  Image map;  // one channel "flip" in [0, 1]
  double mean = 0, weightedMedian = 0, weightedQuartile1 = 0, weightedQuartile3 = 0, max = 0;
};

constexpr double kDefaultPixelsPerDegree = 67.0;

FlipResult computeFlip(const Image& ref, const Image& test, const PixelMask& mask = {},
                       double pixelsPerDegree = kDefaultPixelsPerDegree);

// The value v such that the pixels with values <= v hold `share` of the sum of all values
// (0 when the sum is 0). Exposed for tests.
double weightedPercentile(std::vector<float> values, double share);

}  // namespace shadelab::compare
