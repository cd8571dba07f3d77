// Image files. PNG and OpenEXR are written and read by the core itself (libpng: png_writer.h,
// png_reader.h; OpenEXR: exr_writer.h, exr_reader.h); a read of any other format, and a write of
// any other format, goes through OpenImageIO, which the core does not link: it is the module
// libshadelab_oiio.so, loaded on first use (oiio_module_loader.h says where it is looked for,
// SHADELAB_OIIO_MODULE among them), because linking OpenImageIO costs every process ~0.35 s at
// start-up. So a render that writes PNG or OpenEXR, and a `verify` or `diff` of PNG or OpenEXR
// files, never loads OpenImageIO.
//
//  * PNG (and other 8-bit formats): round(clamp(c, 0, 1) * 255) per channel, no gamma, no sRGB
//    transfer: pixel values are the lighting model's output as GL writes them. The PNG bytes
//    are those OpenImageIO 2.4 wrote (alpha unassociated as it did, png_writer.h).
//  * EXR: float32, channels as named in the Image, ZIP compression.
// Writes are atomic (util/atomic_file.h) and deterministic: identical pixels give identical
// bytes (no DateTime, tIME, capDate or other time of writing; no Software attribute).
// Reads: every format as float, no transfer function applied; PNG and OpenEXR give the very
// floats, channel names and order OpenImageIO 2.4 gave (a 16-bit PNG code k as
// float(k) * (1.0f / 65535); png_reader.h and exr_reader.h say what else that means), checked
// bit for bit against the module by tests/unit/image_readers_test.cpp. The format is found from
// the file's first bytes, not its name. Read errors throw InputError naming the file and what is
// wrong with it, as does a module that cannot be loaded.
#pragma once

#include <string>

#include "src/core/image/image.h"

namespace shadelab {

// The 8-bit code of a value: round(clamp(c, 0, 1) * 255). NaN maps to 0.
unsigned char quantize8(float c);

// Writes by extension: .png, .exr (and whatever else OIIO knows, as 8-bit unless .hdr/.pfm/.tif
// with float). Throws InputError on an unknown extension or a write failure.
void writeImage(const std::string& path, const Image& image);
Image readImage(const std::string& path);
// Reads any format through the OpenImageIO module, PNG and OpenEXR included: what readImage did
// for every format before the core read PNG and OpenEXR itself, kept so that the tests can
// compare the two bit for bit.
Image readImageThroughModule(const std::string& path);

// Whether the extension names a float format (exr, hdr, pfm, tif/tiff written as float).
bool isFloatFormat(const std::string& path);

// Writes a RenderOutput: the colour image to `path`, and the AOVs (if any) to a side file
// `<stem>.aov.exr` beside it. Returns the side file's path ("" when none).
std::string writeRenderOutput(const std::string& path, const RenderOutput& output);

}  // namespace shadelab
