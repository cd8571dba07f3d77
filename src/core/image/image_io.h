// Image files through OpenImageIO.
//
//  * PNG (and other 8-bit formats): round(clamp(c, 0, 1) * 255) per channel, no gamma, no sRGB
//    transfer: pixel values are the lighting model's output as GL writes them.
//  * EXR: float32, channels as named in the Image.
// Writes are atomic (util/atomic_file.h) and deterministic: identical pixels give identical
// bytes (no DateTime / EXR capDate or other time of writing; OIIO adds no Software attribute).
// Reads: every format as float through OIIO; a 16-bit PNG reads as value / 65535 (OIIO's
// conversion, checked by tests/unit/image_io_test.cpp); no transfer function is applied.
// Read errors throw InputError naming the file.
#pragma once

#include <string>

#include "src/core/image/image.h"

namespace shadelab {

// The 8-bit code of a value: round(clamp(c, 0, 1) * 255). NaN maps to 0.
unsigned char quantize8(float c);

// Writes by extension: .png, .exr (and whatever else OIIO knows, as 8-bit unless .exr/.hdr/.tif
// with float). Throws InputError on an unknown extension or a write failure.
void writeImage(const std::string& path, const Image& image);
Image readImage(const std::string& path);

// Whether the extension names a float format (exr, hdr, pfm, tif/tiff written as float).
bool isFloatFormat(const std::string& path);

// Writes a RenderOutput: the colour image to `path`, and the AOVs (if any) to a side file
// `<stem>.aov.exr` beside it. Returns the side file's path ("" when none).
std::string writeRenderOutput(const std::string& path, const RenderOutput& output);

}  // namespace shadelab
