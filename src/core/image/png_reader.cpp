#include "src/core/image/png_reader.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <vector>

namespace shadelab {

namespace {

namespace fs = std::filesystem;

// Deflate's largest expansion: a 258-byte match coded in 2 bits. No PNG's image data can
// decompress to more than this many times its compressed size.
constexpr std::uint64_t kDeflateMaxRatio = 1032;
// Above this many bytes of floats, the file is decoded once into a scratch row before the image's
// memory is taken (png_reader.h).
constexpr std::uint64_t kProveDataAboveBytes = std::uint64_t(256) << 20;

// What the libpng callbacks share. Plain C data: libpng reports errors by longjmp, which must
// not cross a frame owning C++ objects, so the functions that call libpng hold none.
struct PngSource {
  std::FILE* file;
  std::uint64_t size;  // of the file
  std::uint64_t read;  // bytes handed to libpng so far
  char error[512];
  bool outOfMemory;
};

extern "C" void pngReadBytes(png_structp png, png_bytep bytes, png_size_t length) {
  PngSource* source = static_cast<PngSource*>(png_get_io_ptr(png));
  const std::size_t got = std::fread(bytes, 1, length, source->file);
  source->read += got;
  if (got == length) return;
  const png_uint_32 chunk = png_get_io_chunk_type(png);
  char name[5] = {char(chunk >> 24), char(chunk >> 16), char(chunk >> 8), char(chunk), 0};
  for (int i = 0; i < 4; ++i)
    if (name[i] < 0x20 || name[i] > 0x7e) name[i] = '?';
  const png_uint_32 where = png_get_io_state(png) & PNG_IO_MASK_LOC;
  const unsigned long long at = static_cast<unsigned long long>(source->read);
  if (where == PNG_IO_SIGNATURE || chunk == 0)
    std::snprintf(source->error, sizeof source->error, "the file ends at byte %llu, inside the PNG signature",
                  at);
  else if (where == PNG_IO_CHUNK_HDR)
    std::snprintf(source->error, sizeof source->error,
                  "the file ends at byte %llu, where a chunk should follow its '%s' chunk (truncated?)", at,
                  name);
  else
    std::snprintf(source->error, sizeof source->error,
                  "the file ends at byte %llu, inside its '%s' chunk (truncated?)", at, name);
  png_error(png, nullptr);
}

extern "C" void pngReadError(png_structp png, png_const_charp message) {
  PngSource* source = static_cast<PngSource*>(png_get_error_ptr(png));
  if (source->error[0] == '\0') {  // the read callback's own words win
    std::snprintf(source->error, sizeof source->error, "the PNG data is corrupt (libpng: %s)",
                  message ? message : "error");
    // libpng's words for a failed allocation ("Out of memory", "Insufficient memory", ...).
    if (message && (std::strstr(message, "emory") || std::strstr(message, "EMORY")))
      source->outOfMemory = true;
  }
  png_longjmp(png, 1);
}

extern "C" void pngReadWarning(png_structp, png_const_charp) {}

// What the header says once libpng's transformations are set.
struct PngLayout {
  png_uint_32 width, height;
  int bitDepth;  // 8 or 16
  int channels;  // 1 to 4
  int interlaced;
  float gamma;  // the exponent alpha is associated with (1: in integers)
};

// Creates the read struct, reads the header and sets the transformations OpenImageIO 2.4's
// reader set (png_set_expand, and png_set_swap for 16-bit samples in host order), then reads
// the layout as it did. Returns 0 on success; on failure the structs are destroyed and the
// source holds the reason. No C++ object lives in this frame.
int pngOpen(PngSource* source, png_structp* pngOut, png_infop* infoOut, PngLayout* layout) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, source, pngReadError, pngReadWarning);
  if (!png) {
    source->outOfMemory = true;
    std::snprintf(source->error, sizeof source->error, "libpng could not create its read structure");
    return 1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    source->outOfMemory = true;
    std::snprintf(source->error, sizeof source->error, "libpng could not create its info structure");
    png_destroy_read_struct(&png, nullptr, nullptr);
    return 1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  png_set_read_fn(png, source, pngReadBytes);
  png_read_info(png, info);
  png_set_expand(png);
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  png_set_swap(png);
#endif
  png_read_update_info(png, info);
  int bitDepth = 0, colorType = 0;
  png_get_IHDR(png, info, &layout->width, &layout->height, &bitDepth, &colorType, nullptr, nullptr, nullptr);
  layout->bitDepth = bitDepth;
  layout->channels = png_get_channels(png, info);
  layout->interlaced = png_get_interlace_type(png, info) != PNG_INTERLACE_NONE;
  // OpenImageIO records the file's gamma as the rounded exponent 1 / gAMA ("oiio:Gamma"), only
  // when there is no sRGB chunk, and associates alpha with it: the same arithmetic here.
  layout->gamma = 1.0f;
  int intent = 0;
  double fileGamma = 0.0;
  if (!png_get_sRGB(png, info, &intent) && png_get_gAMA(png, info, &fileGamma) && fileGamma > 0.0) {
    const float g = float(1.0 / fileGamma);
    layout->gamma = std::roundf(float(100.0 * double(g))) / 100.0f;
  }
  *pngOut = png;
  *infoOut = info;
  return 0;
}

// Reads every row: rows[y] receives row y's samples as libpng hands them (8-bit, or 16-bit in
// host order). As OpenImageIO did: an interlaced file through png_read_image and png_read_end,
// any other row by row without png_read_end (what follows the image data is not read). Every
// rows[y] may be the same scratch row. Returns 0 on success; destroys the structs either way.
// No C++ object lives in this frame.
int pngReadRows(png_structp png, png_infop info, const PngLayout* layout, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 1;
  }
  if (layout->interlaced) {
    png_read_image(png, rows);
    png_read_end(png, nullptr);
  } else {
    for (png_uint_32 y = 0; y < layout->height; ++y) png_read_row(png, rows[y], nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}

// OpenImageIO's association of PNG's unassociated alpha (png_reader.h), on one pixel's
// samples; T is the sample type, max its largest code.
template <class T>
void associateAlpha(unsigned* samples, int channels, int alpha, unsigned max, float gamma) {
  if (gamma == 1.0f) {
    for (int c = 0; c < channels; ++c)
      if (c != alpha) samples[c] = (samples[c] * samples[alpha]) / max;
    return;
  }
  const float invMax = float(1.0 / double(max));
  const float factor = std::pow(float(samples[alpha]) * invMax, gamma);
  for (int c = 0; c < channels; ++c)
    if (c != alpha) samples[c] = static_cast<T>(float(samples[c]) * factor);
}

// Turns one row of samples, stored at the start of the row's own floats, into those floats in
// place: pixel by pixel from the last, so no sample is overwritten before it is read (pixel p's
// floats begin at byte 4 * p * channels, past every sample of pixels before p).
void rowToFloats(float* row, const PngLayout& layout) {
  const int channels = layout.channels;
  const int alpha = channels == 2 ? 1 : channels == 4 ? 3 : -1;
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(row);
  const bool sixteen = layout.bitDepth == 16;
  const unsigned max = sixteen ? 65535u : 255u;
  // OpenImageIO's conversion: the code times the reciprocal of the largest code, in float.
  const float scale = sixteen ? 1.0f / 65535.0f : 1.0f / 255.0f;
  for (std::size_t p = layout.width; p-- > 0;) {
    unsigned samples[4] = {0, 0, 0, 0};
    for (int c = 0; c < channels; ++c) {
      const std::size_t i = p * std::size_t(channels) + std::size_t(c);
      if (sixteen) {
        std::uint16_t v = 0;
        std::memcpy(&v, bytes + 2 * i, 2);
        samples[c] = v;
      } else {
        samples[c] = bytes[i];
      }
    }
    if (alpha >= 0) {
      if (sixteen)
        associateAlpha<std::uint16_t>(samples, channels, alpha, max, layout.gamma);
      else
        associateAlpha<std::uint8_t>(samples, channels, alpha, max, layout.gamma);
    }
    for (int c = channels; c-- > 0;)
      row[p * std::size_t(channels) + std::size_t(c)] = float(samples[c]) * scale;
  }
}

struct FileCloser {
  std::FILE* file;
  ~FileCloser() {
    if (file) std::fclose(file);
  }
};

// What the chunk walk learns besides the layout's soundness.
struct PngChunks {
  std::string error;       // a chunk past the file's end
  bool hasHeader = false;  // the first chunk is a 13-byte IHDR
  std::uint64_t width = 0, height = 0;
  int bitDepth = 0, colorType = 0;
  std::uint64_t imageDataBytes = 0;  // the IDAT chunks' lengths, added
};

std::uint32_t bigEndian32(const unsigned char* b) {
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
}

// libpng allocates what a chunk's length field says before reading it, so a 316-byte PNG can
// ask for 1.9 GB (found by tests/fuzz, crashes/image/oom-e4c8116768f71ac452759782a91f1c2aefbc2be9).
// Every chunk must fit in the file (length, type, data, CRC); the walk ends at IEND or at the
// file's end.
PngChunks walkChunks(const std::string& path) {
  PngChunks chunks;
  std::ifstream in(path, std::ios::binary);
  unsigned char signature[8] = {};
  in.read(reinterpret_cast<char*>(signature), 8);
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  if (ec || !in || std::memcmp(signature, kPng, 8) != 0) return chunks;
  std::uintmax_t pos = 8;
  while (pos + 8 <= fileSize) {
    unsigned char head[8 + 13] = {};
    in.seekg(std::streamoff(pos));
    in.read(reinterpret_cast<char*>(head), 8);
    if (!in) return chunks;
    const std::uint64_t length = bigEndian32(head);
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (length > fileSize - pos - 8 || fileSize - pos - 8 - length < 4) {
      chunks.error = "the PNG chunk '" + type + "' at byte " + std::to_string(pos) + " declares " +
                     std::to_string(length) + " bytes, more than the file holds (truncated or corrupt)";
      return chunks;
    }
    if (pos == 8 && type == "IHDR" && length == 13) {
      in.read(reinterpret_cast<char*>(head + 8), 13);
      if (!in) return chunks;
      chunks.hasHeader = true;
      chunks.width = bigEndian32(head + 8);
      chunks.height = bigEndian32(head + 12);
      chunks.bitDepth = head[16];
      chunks.colorType = head[17];
    }
    if (type == "IDAT") chunks.imageDataBytes += length;
    if (type == "IEND") return chunks;
    pos += 12 + length;
  }
  return chunks;
}

// Why the header's size cannot be what the image data holds ("" when it can): more bytes of
// samples than deflate could give from the IDAT chunks.
std::string implausibleSize(const PngChunks& chunks) {
  if (!chunks.hasHeader) return "";  // libpng says what is wrong with the header
  int samplesPerPixel = 0;
  switch (chunks.colorType) {
    case PNG_COLOR_TYPE_GRAY: samplesPerPixel = 1; break;
    case PNG_COLOR_TYPE_PALETTE: samplesPerPixel = 1; break;
    case PNG_COLOR_TYPE_GRAY_ALPHA: samplesPerPixel = 2; break;
    case PNG_COLOR_TYPE_RGB: samplesPerPixel = 3; break;
    case PNG_COLOR_TYPE_RGB_ALPHA: samplesPerPixel = 4; break;
    default: return "";  // libpng refuses it
  }
  // The image data holds at least width * height * bits per pixel bits, interlaced or not.
  const unsigned __int128 bits = static_cast<unsigned __int128>(chunks.width) * chunks.height *
                                 std::uint64_t(samplesPerPixel) * std::uint64_t(chunks.bitDepth);
  const unsigned __int128 leastBytes = (bits + 7) / 8;
  const unsigned __int128 mostBytes =
      static_cast<unsigned __int128>(chunks.imageDataBytes) * kDeflateMaxRatio + kDeflateMaxRatio;
  if (leastBytes <= mostBytes) return "";
  return "its header declares " + std::to_string(chunks.width) + " x " + std::to_string(chunks.height) +
         " pixels, more than its " + std::to_string(chunks.imageDataBytes) +
         " bytes of compressed image data can hold (deflate expands at most " +
         std::to_string(kDeflateMaxRatio) + "-fold): the file is truncated or corrupt";
}

// Opens `path` for libpng and reads its header. Returns "" on success.
std::string openPng(const std::string& path, FileCloser& closer, PngSource& source, png_structp& png,
                    png_infop& info, PngLayout& layout) {
  closer.file = std::fopen(path.c_str(), "rb");
  if (!closer.file) return std::string("cannot open it: ") + std::strerror(errno);
  std::error_code ec;
  source = PngSource{closer.file, std::uint64_t(fs::file_size(path, ec)), 0, {0}, false};
  if (pngOpen(&source, &png, &info, &layout) != 0) {
    if (source.outOfMemory) throw std::bad_alloc();
    return source.error;
  }
  return "";
}

}  // namespace

bool looksLikePng(const unsigned char* bytes, std::size_t n) {
  return n >= 4 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G';
}

std::string pngChunkLayoutError(const std::string& path) {
  return walkChunks(path).error;
}

std::string readPng(const std::string& path, Image& image) {
  const PngChunks chunks = walkChunks(path);
  if (!chunks.error.empty()) return chunks.error;
  const std::string size = implausibleSize(chunks);
  if (!size.empty()) return size;

  FileCloser closer{nullptr};
  PngSource source{};
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngLayout layout{};
  std::string error = openPng(path, closer, source, png, info, layout);
  if (!error.empty()) return error;
  const std::size_t rowSamples = std::size_t(layout.width) * std::size_t(layout.channels);
  const std::uint64_t floatBytes = std::uint64_t(rowSamples) * layout.height * sizeof(float);

  if (floatBytes > kProveDataAboveBytes) {
    // A large image: decode it once into one scratch row, and take its memory only if every row
    // is there.
    std::vector<unsigned char> scratch;
    std::vector<png_bytep> rows;
    try {
      scratch.resize(png_get_rowbytes(png, info));
      rows.assign(layout.height, scratch.data());
    } catch (...) {
      png_destroy_read_struct(&png, &info, nullptr);
      throw;
    }
    if (pngReadRows(png, info, &layout, rows.data()) != 0) {
      if (source.outOfMemory) throw std::bad_alloc();
      return source.error;
    }
    std::fclose(closer.file);
    closer.file = nullptr;
    error = openPng(path, closer, source, png, info, layout);
    if (!error.empty()) return error;
  }

  static const std::vector<std::string> kNames[5] = {
      {}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  Image decoded;
  std::vector<png_bytep> rows;
  try {
    decoded = Image(int(layout.width), int(layout.height), kNames[layout.channels]);
    rows.resize(layout.height);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  // Each row's samples go to the start of the row's own floats (they take at most half of it).
  for (png_uint_32 y = 0; y < layout.height; ++y)
    rows[y] = reinterpret_cast<png_bytep>(decoded.data().data() + std::size_t(y) * rowSamples);
  if (pngReadRows(png, info, &layout, rows.data()) != 0) {
    if (source.outOfMemory) throw std::bad_alloc();
    return source.error;
  }
  for (png_uint_32 y = 0; y < layout.height; ++y)
    rowToFloats(decoded.data().data() + std::size_t(y) * rowSamples, layout);
  image = std::move(decoded);
  return "";
}

}  // namespace shadelab
