// PNG files written directly through libpng, without OpenImageIO (image_io.h says why the
// core avoids loading it): 8-bit gray, gray + alpha, RGB or RGBA, the same bytes OpenImageIO
// 2.4's PNG writer produces for the same codes, which tests/unit/image_io_test.cpp checks:
//  * chunks IHDR, oFFs (0, 0 pixels), IDAT, IEND; no gAMA, sRGB, tIME or text, so nothing
//    depends on the time of writing;
//  * libpng's default (adaptive) row filters, zlib level 6 with the default strategy;
//  * with an alpha channel (2 or 4 channels), colour codes are divided by alpha as OpenImageIO
//    does (PNG's alpha is unassociated): c' = min(255, c * 255 / a) in integers, for a > 0.
// Does not: quantise (image_io.h's quantize8 gives the codes) or touch any file.
#pragma once

#include <string>
#include <vector>

namespace shadelab {

// Why PNG cannot hold a width x height image of `channels` channels, in OpenImageIO's words
// ("PNG only supports 1-4 channels, not 5"); "" when it can.
std::string pngLayoutError(int width, int height, int channels);

// Encodes width x height pixels of `channels` interleaved 8-bit codes, rows top first, as a
// PNG file's bytes; the layout must be one pngLayoutError accepts. Returns "" on success, else
// libpng's reason. Throws std::bad_alloc when memory runs out, in libpng too.
std::string encodePng8(int width, int height, int channels, std::vector<unsigned char> codes,
                       std::vector<unsigned char>& pngBytes);

}  // namespace shadelab
