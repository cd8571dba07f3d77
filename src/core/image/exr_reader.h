// OpenEXR files read directly through the OpenEXR library, without OpenImageIO (image_io.h says
// why the core avoids loading it), giving the very floats, channel names and channel order
// OpenImageIO 2.4's reader gave for the same file, which tests/unit/image_readers_test.cpp checks
// bit for bit on a corpus of every layout:
//  * the first part of the file (a multi-part file's part 0), scanline or tiled (a MIP or RIP map
//    gives its full-resolution level), any compression;
//  * the data window's pixels, wherever that window lies: its origin and the display window are
//    dropped, as OpenImageIO's whole-image read dropped them;
//  * half and float samples as float, exactly; a uint sample u as float(u) * 2^-32 (OpenImageIO
//    maps the integer range onto [0, 1], so a uint "primid" of 5 reads as 1.2e-9);
//  * the channels in OpenImageIO's order, not the file's alphabetical one: by layer (the name up
//    to its last '.'), and within a layer R, Red, G, Green, B, Blue, Y, real, imag, A, Alpha, AR,
//    RA, AG, GA, AB, BA, Z, Depth, Zback (case-insensitively), then the rest by name; in a layer
//    with X and Y or Z, the order R, Red, G, Green, B, Blue, X, Y, Z, real, imag, A, ... instead.
// Refused, as OpenImageIO refused them, with the reason: deep files and subsampled channels.
// Before the library sees the file, every header is walked: an attribute longer than the file,
// a chunk offset table longer than the file, or a data window of more pixels than the file could
// hold at its compression's largest ratio, is refused before anything is allocated for it; an
// image whose floats would take more than 256 MiB is decoded once in bands of 64 MiB before its
// memory is taken (so such an image with rows of more than 16M samples is refused). Does not:
// look at the file name, or read any other format.
#pragma once

#include <cstddef>
#include <string>

#include "src/core/image/image.h"

namespace shadelab {

// Whether `bytes` (n of them) begin with OpenEXR's magic number (76 2f 31 01).
bool looksLikeExr(const unsigned char* bytes, std::size_t n);

// Reads the OpenEXR file `path` into `image`. Returns "" on success, else what is wrong with
// the file, a sentence without the file's name (the caller adds it). Throws std::bad_alloc
// when memory runs out.
std::string readExr(const std::string& path, Image& image);

// Why the headers of the OpenEXR file `path` cannot be what the file holds ("" when they can,
// or when it is no OpenEXR file): the checks above, made before OpenEXR allocates anything.
std::string exrHeaderError(const std::string& path);

}  // namespace shadelab
