// A corpus of PNG and OpenEXR files of every layout the core's readers must read as OpenImageIO
// did (src/core/image/png_reader.h, exr_reader.h), written with libpng and OpenEXR themselves:
// every PNG colour type and bit depth, palettes with and without tRNS, tRNS on grey and RGB,
// gAMA and sRGB chunks with alpha, interlacing; OpenEXR scanline and tiled (one level, MIP and
// RIP maps), every compression, half, float and uint samples (every half bit pattern, float
// infinities, NaNs and denormals, uint extremes), mixed types, the channel names OpenImageIO
// reorders, data windows away from the origin, decreasing line order, and multi-part files (one
// with a deep part after the flat one); and
// the variants OpenImageIO refused (deep data, subsampled channels).
//
// What this does not do: read anything, or decide what a reader should return (the tests
// compare against OpenImageIO's module).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::test {

struct CorpusFile {
  std::string path;
  bool readable = true;  // false: OpenImageIO refused it, so must the core (deep, subsampled)
};

// Writes the corpus into `dir` (created if missing) and returns its files.
std::vector<CorpusFile> writeImageCorpus(const std::filesystem::path& dir);

}  // namespace shadelab::test
