// Structural similarity (SSIM), written from Wang, Bovik, Sheikh and Simoncelli, "Image Quality
// Assessment: From Error Visibility to Structural Similarity", IEEE TIP 13(4), 2004:
// an 11x11 circular-symmetric Gaussian window with sigma 1.5 (normalised to sum 1),
// C1 = (K1 L)^2, C2 = (K2 L)^2 with K1 = 0.01, K2 = 0.03 and dynamic range L = 1 (display
// values in [0, 1]).
//
// Decisions:
//  * Per channel, not on luminance: SSIM is computed on R, G and B separately (rgbChannels())
//    and the per-pixel map is their mean, so a change in one colour channel that a luminance
//    SSIM would hide still counts. Grey images use their single channel.
//  * Values are used as they are (display values), not clamped.
//  * Borders: the map has the image's size; near a border the window is cut to the pixels
//    inside the image and renormalised (the paper's reference code instead drops a 5-pixel
//    frame). The mean SSIM is the mean of the map over the included pixels.
// What it does not do: no multi-scale SSIM, no downsampling of large images.
#pragma once

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

struct SsimResult {
  Image map;                          // one channel "ssim": the mean over R, G, B of the local SSIM
  double mean = 1;                    // mean of the map over the mask
  double channelMean[3] = {1, 1, 1};  // per R, G, B over the mask
};

SsimResult computeSsim(const Image& ref, const Image& test, const PixelMask& mask = {});

}  // namespace shadelab::compare
