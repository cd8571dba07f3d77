// Images as GPUs and browsers hand them over, made comparable with shadelab's own: rows
// bottom-first (glReadPixels), an alpha channel to drop, sRGB-encoded values. `diff` and
// `verify` apply these, in this order, to the images they read, when asked.
//
// What this does not do: colour-space conversions other than sRGB's transfer function,
// premultiplied alpha, or any resampling.
#pragma once

#include <string>

#include "src/core/image/image.h"

namespace shadelab::compare {

// glReadPixels returns the bottom row first: reverses the rows in place.
void flipRows(Image& image);

// GL's sRGB decode (GL 2.1 §3.8.15, as EXT_texture_sRGB): c <= 0.04045 ? c / 12.92
// : ((c + 0.055) / 1.055)^2.4, on every channel but one named "A", which is stored linearly.
void decodeSrgb(Image& image);
// The inverse (GL 3.0's framebuffer sRGB encode, ARB_framebuffer_sRGB): c <= 0.0031308 ?
// 12.92 c : 1.055 c^(1/2.4) - 0.055, alpha untouched.
void encodeSrgb(Image& image);

// The channels named R, G, B, or else the first three, as a new RGB image. Throws InputError
// naming `file` and `option` when the image has fewer than three channels.
Image colourChannels(const Image& image, const std::string& file, const std::string& option = "--channels");

}  // namespace shadelab::compare
