// Fuzz target: image files as `shadelab diff` and `verify` read them: readImage
// (src/core/image/image_io.h: the core's own PNG and OpenEXR readers, png_reader.h and
// exr_reader.h, for files that begin as PNG or OpenEXR files do; OpenImageIO's module for the
// rest), then the conversions of compare/image_inputs.h (--flip-y, --channels RGB,
// --input-srgb) and a mask made from the image (--mask FILE). The file's extension follows its
// magic bytes (PNG, OpenEXR, PPM/PGM, TIFF, HDR), else .png, so OpenImageIO picks the reader a
// user's file of that kind would get. Every input must read or throw InputError.
//
// The leak inside OpenImageIO's error strings (ImageInput::geterror) is its own, once per
// thread, and is suppressed (lsan.supp). libpng, OpenEXR and OpenImageIO are not instrumented
// (system libraries): the coverage is shadelab's, and a memory error inside them shows only
// where it reaches an intercepted call.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <OpenImageIO/imageio.h>

#include "src/analysis/compare/image_inputs.h"
#include "src/analysis/compare/masks.h"
#include "src/core/image/image_io.h"
#include "src/core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const char* extensionOf(const std::uint8_t* data, std::size_t size) {
  const auto starts = [&](const char* magic) {
    const std::size_t n = std::strlen(magic);
    return size >= n && std::memcmp(data, magic, n) == 0;
  };
  if (starts("\x89PNG")) return ".png";
  if (starts("\x76\x2f\x31\x01")) return ".exr";
  if (starts("P") && size > 1 && data[1] >= '1' && data[1] <= '6') return ".ppm";
  if (starts("II*") || starts("MM")) return ".tif";
  if (starts("#?")) return ".hdr";
  return ".png";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // One thread: a fuzz run is one process per core already, and OIIO's pool would hide the
  // stack of a crash in a worker.
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", 1);
  // Only the reader the extension names: OpenImageIO would otherwise try every format it
  // knows on a file its own reader refuses, which costs most of a run and reaches no
  // shadelab code.
  OIIO::attribute("try_all_readers", 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = shadelab::fuzz::scratchDir("image");
  const std::string path =
      shadelab::fuzz::writeInput(dir / (std::string("image") + extensionOf(data, size)), data, size);
  try {
    shadelab::Image image = shadelab::readImage(path);
    shadelab::compare::flipRows(image);
    (void)shadelab::compare::maskFromImage(image, image.width(), image.height(), path);
    shadelab::Image rgb = shadelab::compare::colourChannels(image, path);
    shadelab::compare::decodeSrgb(rgb);
  } catch (const shadelab::InputError&) {
  }
  return 0;
}
