// PNG files read directly through libpng, without OpenImageIO (image_io.h says why the core
// avoids loading it), giving the very floats OpenImageIO 2.4's reader gave for the same file,
// which tests/unit/image_readers_test.cpp checks bit for bit on a corpus of every layout:
//  * every colour type and bit depth through the same libpng transformations OpenImageIO asked
//    for (png_set_expand, nothing else): 1-, 2- and 4-bit grey widen to 8 bits, a palette becomes
//    RGB, or RGBA when it has a tRNS chunk, and a tRNS chunk on grey or RGB adds an alpha channel
//    (grey + alpha, RGBA); 16-bit stays 16-bit. No gamma or sRGB transfer, no sBIT shift.
//  * channels "Y"; "Y", "A"; "R", "G", "B"; "R", "G", "B", "A";
//  * code k reads as float(k) * (1.0f / 255) or float(k) * (1.0f / 65535): a product by the
//    rounded reciprocal, as OpenImageIO converts, which is not k / 255 for about half the codes;
//  * alpha is associated (colour multiplied by alpha) in integers before that, as OpenImageIO
//    does: c * a / max, truncated; but when the file has a gAMA chunk (and no sRGB chunk) whose
//    1 / gamma, rounded to hundredths, is not 1, as trunc(c * pow(a / max, 1 / gamma)), so a
//    gamma-2.2 file's half-transparent pixel keeps (1/2)^2.2 of its colour, not half.
// A file is refused before libpng allocates anything for it when a chunk is longer than the
// rest of the file, or when its header declares more pixels than its image data could hold at
// deflate's largest ratio (1032:1); an image whose floats would take more than 256 MiB is
// decoded once without being kept before its memory is taken, so a small file cannot take a
// large allocation it has no data for. Does not: look at the file name, or read any other format.
#pragma once

#include <cstddef>
#include <string>

#include "src/core/image/image.h"

namespace shadelab {

// Whether `bytes` (n of them) begin as a PNG file does ("\x89PNG"; libpng checks the rest).
bool looksLikePng(const unsigned char* bytes, std::size_t n);

// Reads the PNG file `path` into `image`. Returns "" on success, else what is wrong with the
// file, a sentence without the file's name (the caller adds it). Throws std::bad_alloc when
// memory runs out.
std::string readPng(const std::string& path, Image& image);

// Why the chunks of the PNG file `path` do not fit in it ("" when they do, or when it is no
// PNG file): a chunk whose length runs past the end of the file.
std::string pngChunkLayoutError(const std::string& path);

}  // namespace shadelab
