#include "src/core/image/png_writer.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

namespace shadelab {

namespace {

// What the libpng callbacks share. Plain C data: libpng reports errors by longjmp, which must
// not cross a frame owning C++ objects, so the encoder below holds none.
struct PngSink {
  unsigned char* data;
  std::size_t size, capacity;
  char error[256];
  bool outOfMemory;  // libpng's allocations or the sink's failed
};

extern "C" void pngWrite(png_structp png, png_bytep bytes, png_size_t length) {
  PngSink* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (sink->size + length > sink->capacity) {
    std::size_t capacity = std::max<std::size_t>(sink->capacity * 2, 4096);
    while (capacity < sink->size + length) capacity *= 2;
    auto* grown = static_cast<unsigned char*>(std::realloc(sink->data, capacity));
    if (!grown) {
      sink->outOfMemory = true;
      png_error(png, "out of memory");
    }
    sink->data = grown;
    sink->capacity = capacity;
  }
  std::memcpy(sink->data + sink->size, bytes, length);
  sink->size += length;
}

extern "C" void pngFlush(png_structp) {}

extern "C" void pngError(png_structp png, png_const_charp message) {
  PngSink* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", message ? message : "libpng error");
  // libpng's words for a failed allocation ("Out of memory", "Insufficient memory", ...).
  if (message && (std::strstr(message, "emory") || std::strstr(message, "EMORY"))) sink->outOfMemory = true;
  png_longjmp(png, 1);
}

extern "C" void pngWarning(png_structp, png_const_charp) {}

// Returns 0 on success, else the sink holds the message. No C++ object lives in this frame.
int encode(int width, int height, int channels, const unsigned char* codes, PngSink* sink) {
  static const int kColorType[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                    PNG_COLOR_TYPE_RGB_ALPHA};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, pngError, pngWarning);
  if (!png) {
    sink->outOfMemory = true;  // its only failure once the version matches
    std::snprintf(sink->error, sizeof sink->error, "Could not create PNG write structure");
    return 1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    sink->outOfMemory = true;
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(sink->error, sizeof sink->error, "Could not create PNG info structure");
    return 1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return 1;
  }
  png_set_write_fn(png, sink, pngWrite, pngFlush);
  // OpenImageIO's settings: zlib level 6 and the default strategy (libpng's own default for
  // filtered rows is Z_FILTERED).
  png_set_compression_level(png, 6);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, kColorType[channels],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  png_write_info(png, info);
  const std::size_t stride = std::size_t(width) * std::size_t(channels);
  for (int y = 0; y < height; ++y) png_write_row(png, codes + stride * std::size_t(y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return 0;
}

}  // namespace

std::string pngLayoutError(int width, int height, int channels) {
  if (width < 1 || height < 1)
    return "Image resolution must be at least 1x1, you asked for " + std::to_string(width) + " x " +
           std::to_string(height);
  if (channels < 1 || channels > 4) return "PNG only supports 1-4 channels, not " + std::to_string(channels);
  return "";
}

std::string encodePng8(int width, int height, int channels, std::vector<unsigned char> codes,
                       std::vector<unsigned char>& pngBytes) {
  const std::string layout = pngLayoutError(width, height, channels);
  if (!layout.empty()) return layout;
  if (channels == 2 || channels == 4) {
    const std::size_t n = std::size_t(channels);
    for (std::size_t p = 0; p + n <= codes.size(); p += n) {
      const unsigned alpha = codes[p + n - 1];
      if (alpha == 0) continue;
      for (std::size_t c = 0; c + 1 < n; ++c)
        codes[p + c] = (unsigned char)std::min(255u, codes[p + c] * 255u / alpha);
    }
  }
  PngSink sink{nullptr, 0, 0, {0}, false};
  const int failed = encode(width, height, channels, codes.data(), &sink);
  std::string error;
  if (failed)
    error = sink.error[0] ? sink.error : "libpng error";
  else
    pngBytes.assign(sink.data, sink.data + sink.size);
  std::free(sink.data);
  if (failed && sink.outOfMemory) throw std::bad_alloc();
  return error;
}

}  // namespace shadelab
