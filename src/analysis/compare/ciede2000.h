// CIEDE2000 colour difference (CIE 142-2001), written from Sharma, Wu and Dalal, "The CIEDE2000
// Color-Difference Formula: Implementation Notes, Supplementary Test Data, and Mathematical
// Observations", Color Res. Appl. 30(1), 2005, with kL = kC = kH = 1.
//
// Colour space decision: shadelab's pixel values are what fixed-function GL writes to the
// framebuffer, and that goes to the display unchanged, so a value is an sRGB-ENCODED display
// value (not linear light). labFromDisplayRgb() therefore clamps each value to [0, 1] (what
// the display shows), decodes the sRGB transfer curve (IEC 61966-2-1), converts linear sRGB
// to XYZ (D65) and XYZ to CIELAB with the D65 white (0.95047, 1, 1.08883).
//
// What it does not do: no other ΔE formula, no chromatic adaptation, no HDR values (anything
// above 1 is shown as 1 by a display, and so here).
#pragma once

#include "src/core/image/image.h"

namespace shadelab::compare {

struct Lab {
  double L = 0, a = 0, b = 0;
};

// ΔE00 between two CIELAB colours; symmetric, 0 for identical colours.
double deltaE2000(const Lab& c1, const Lab& c2);

// CIELAB (D65) of a display colour given as sRGB-encoded values (clamped to [0, 1]).
Lab labFromDisplayRgb(double r, double g, double b);

// The R, G, B channel indices of an image: channels named R, G, B when present, else the
// first three, else channel 0 three times (grey images).
struct RgbChannels {
  int r = 0, g = 0, b = 0;
};
RgbChannels rgbChannels(const Image& image);

// Per-pixel ΔE00 of two images of the same size: a one-channel image "deltaE".
Image deltaE2000Map(const Image& ref, const Image& test);

}  // namespace shadelab::compare
