// OpenEXR files written directly through the OpenEXR library, without OpenImageIO (image_io.h
// says why the core avoids loading it): one part, scanlines in increasing y, ZIP compression
// (16 rows a block), every channel float32 under the Image's channel name, and only the
// attributes every OpenEXR header must have; no capDate or other time of writing, so identical
// pixels give identical bytes. Does not: write atomically (the caller hands it the temporary).
#pragma once

#include <string>

#include "src/core/image/image.h"

namespace shadelab {

// Writes `image` to `file`. Returns "" on success, else OpenEXR's reason.
std::string writeExrFloat(const std::string& file, const Image& image);

}  // namespace shadelab
