#include "tests/support/image_corpus.h"

#include <ImfChannelList.h>
#include <ImfDeepFrameBuffer.h>
#include <ImfDeepScanLineOutputFile.h>
#include <ImfDeepScanLineOutputPart.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <ImfTileDescriptionAttribute.h>
#include <ImfTiledOutputFile.h>
#include <half.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace shadelab::test {

namespace {

namespace fs = std::filesystem;

// A deterministic stream of numbers (a linear congruential generator).
struct Numbers {
  std::uint32_t state;
  std::uint32_t next() {
    state = state * 1664525u + 1013904223u;
    return state;
  }
};

// ---- PNG ----

struct PngSpec {
  int width = 16, height = 16, bitDepth = 8, colorType = PNG_COLOR_TYPE_RGB;
  bool interlaced = false;
  int paletteSize = 0;    // entries, for PNG_COLOR_TYPE_PALETTE
  int paletteAlpha = -1;  // tRNS entries on a palette (-1: no tRNS)
  bool colorKey = false;  // tRNS on grey or RGB: one colour made transparent
  double gamma = 0;       // gAMA (0: none)
  int srgb = -1;          // sRGB rendering intent (-1: none)
  bool extras = false;    // oFFs, pHYs, sBIT, tEXt, bKGD: chunks OpenImageIO reads as metadata
};

int samplesPerPixel(int colorType) {
  switch (colorType) {
    case PNG_COLOR_TYPE_GRAY: return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // palette index
  }
}

// Sample values: every code in turn, with noise, alpha over its whole range, and for 8-bit
// alpha every (colour, alpha) pair when the image is 256 x 256.
std::vector<unsigned> pngSamples(const PngSpec& spec, std::uint32_t seed) {
  const int n = samplesPerPixel(spec.colorType);
  const unsigned max =
      spec.colorType == PNG_COLOR_TYPE_PALETTE ? unsigned(spec.paletteSize - 1) : (1u << spec.bitDepth) - 1u;
  Numbers rng{seed};
  std::vector<unsigned> samples(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(n));
  for (std::size_t p = 0; p < samples.size() / std::size_t(n); ++p)
    for (int c = 0; c < n; ++c) {
      unsigned v = (p % 3 == 0) ? unsigned((p + std::size_t(c) * 7) % (max + 1)) : rng.next() % (max + 1);
      if (spec.bitDepth == 8 && spec.width == 256 && spec.height == 256 && n >= 2)
        v = c == n - 1 ? unsigned(p / 256) : unsigned(p % 256);  // alpha by row, colour by column
      samples[p * std::size_t(n) + std::size_t(c)] = v;
    }
  if (spec.colorKey && !samples.empty())  // some pixels of the transparent colour
    for (std::size_t p = 0; p < samples.size() / std::size_t(n); p += 5)
      for (int c = 0; c < n; ++c)
        samples[p * std::size_t(n) + std::size_t(c)] = std::min(max, 3u + unsigned(c));
  return samples;
}

struct PngFileCloser {
  std::FILE* f;
  ~PngFileCloser() {
    if (f) std::fclose(f);
  }
};

void writePng(const fs::path& path, const PngSpec& spec, std::uint32_t seed) {
  const std::vector<unsigned> samples = pngSamples(spec, seed);
  const int n = samplesPerPixel(spec.colorType);
  const std::size_t rowBytes =
      (std::size_t(spec.width) * std::size_t(n) * std::size_t(spec.bitDepth) + 7) / 8;
  std::vector<png_byte> bytes(rowBytes * std::size_t(spec.height), 0);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width * n; ++x) {
      const unsigned v = samples[std::size_t(y) * std::size_t(spec.width * n) + std::size_t(x)];
      png_byte* row = bytes.data() + std::size_t(y) * rowBytes;
      if (spec.bitDepth == 16) {
        row[2 * x] = png_byte(v >> 8);
        row[2 * x + 1] = png_byte(v & 255);
      } else if (spec.bitDepth == 8) {
        row[x] = png_byte(v);
      } else {  // packed, the leftmost pixel in the high bits
        const int perByte = 8 / spec.bitDepth;
        const int shift = 8 - spec.bitDepth * (x % perByte + 1);
        row[x / perByte] = png_byte(row[x / perByte] | (v << shift));
      }
    }
  PngFileCloser file{std::fopen(path.c_str(), "wb")};
  if (!file.f) throw std::runtime_error("cannot write " + path.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed writing " + path.string());
  }
  png_init_io(png, file.f);
  png_set_IHDR(png, info, png_uint_32(spec.width), png_uint_32(spec.height), spec.bitDepth, spec.colorType,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(std::size_t(std::max(spec.paletteSize, 0)));
  std::vector<png_byte> paletteAlpha(std::size_t(std::max(spec.paletteAlpha, 0)));
  if (spec.colorType == PNG_COLOR_TYPE_PALETTE) {
    Numbers rng{seed * 3u + 1u};
    for (png_color& c : palette)
      c = {png_byte(rng.next() >> 24), png_byte(rng.next() >> 24), png_byte(rng.next() >> 24)};
    png_set_PLTE(png, info, palette.data(), int(palette.size()));
    for (std::size_t i = 0; i < paletteAlpha.size(); ++i)
      paletteAlpha[i] = png_byte(i == 0 ? 0 : (i * 97) % 256);
    if (spec.paletteAlpha >= 0) png_set_tRNS(png, info, paletteAlpha.data(), spec.paletteAlpha, nullptr);
  }
  if (spec.colorKey) {  // the colour pngSamples gives every fifth pixel
    const unsigned max = (1u << spec.bitDepth) - 1u;
    png_color_16 key{};
    key.gray = png_uint_16(std::min(max, 3u));
    key.red = png_uint_16(std::min(max, 3u));
    key.green = png_uint_16(std::min(max, 4u));
    key.blue = png_uint_16(std::min(max, 5u));
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  if (spec.gamma > 0) png_set_gAMA(png, info, spec.gamma);
  if (spec.srgb >= 0) png_set_sRGB(png, info, spec.srgb);
  if (spec.extras) {
    png_set_oFFs(png, info, 7, -3, PNG_OFFSET_PIXEL);
    png_set_pHYs(png, info, 2835, 2835, PNG_RESOLUTION_METER);
    png_color_8 sbit{};
    sbit.gray = sbit.red = sbit.green = sbit.blue = sbit.alpha = png_byte(std::max(1, spec.bitDepth - 2));
    if (spec.colorType != PNG_COLOR_TYPE_PALETTE) png_set_sBIT(png, info, &sbit);
    png_text text{};
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = const_cast<char*>("Description");
    text.text = const_cast<char*>("a corpus file");
    png_set_text(png, info, &text, 1);
  }
  png_write_info(png, info);
  std::vector<png_bytep> rows(std::size_t(spec.height));
  for (int y = 0; y < spec.height; ++y) rows[std::size_t(y)] = bytes.data() + std::size_t(y) * rowBytes;
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
}

// ---- OpenEXR ----

struct ExrChannel {
  std::string name;
  Imf::PixelType type = Imf::HALF;
};

struct ExrSpec {
  int width = 37, height = 23;
  int minX = 0, minY = 0;  // the data window's origin
  std::vector<ExrChannel> channels = {{"R"}, {"G"}, {"B"}, {"A"}};
  Imf::Compression compression = Imf::ZIP_COMPRESSION;
  Imf::LineOrder lineOrder = Imf::INCREASING_Y;
  bool tiled = false;
  int tileWidth = 16, tileHeight = 16;
  Imf::LevelMode levelMode = Imf::ONE_LEVEL;
  Imf::LevelRoundingMode rounding = Imf::ROUND_DOWN;
  bool everyHalf = false;  // a half channel holds every bit pattern in turn
  bool smooth = false;     // smooth ramps (lossy compressions keep them recognisable)
};

// One sample's 32 bits (a half's in the low 16): ramps, noise, and the special values.
std::uint32_t exrSampleBits(const ExrSpec& spec, Imf::PixelType type, std::size_t i, Numbers& rng) {
  const std::uint32_t noise = rng.next();
  if (type == Imf::UINT) {
    static const std::uint32_t kEdges[] = {0u,          1u,          2u,         5u,        255u,
                                           65535u,      65536u,      16777216u,  16777217u, 2147483647u,
                                           2147483648u, 4294967040u, 4294967295u};
    return i < sizeof kEdges / sizeof kEdges[0] ? kEdges[i] : (i % 2 ? noise : noise >> (noise % 32));
  }
  if (type == Imf::HALF) {
    if (spec.everyHalf) return std::uint32_t(i & 0xffffu);
    const float v = spec.smooth ? float(i % 97) / 32.0f : float(int(noise % 4001) - 2000) / 256.0f;
    return half(v).bits();
  }
  float v = spec.smooth ? float(i % 89) / 17.0f : float(int(noise % 200001) - 100000) / 1024.0f;
  switch (i) {
    case 0: v = std::numeric_limits<float>::infinity(); break;
    case 1: v = -0.0f; break;
    case 2: v = std::numeric_limits<float>::quiet_NaN(); break;
    case 3: v = std::numeric_limits<float>::denorm_min(); break;
    case 4: v = -std::numeric_limits<float>::max(); break;
    default: break;
  }
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  if (i == 5) bits = 0x7f800001u;  // a signalling NaN with a payload
  return bits;
}

// Every channel's samples as 32-bit words (halves widened to a word each), row-major.
std::vector<std::vector<std::uint32_t>> exrSamples(const ExrSpec& spec, std::uint32_t seed) {
  std::vector<std::vector<std::uint32_t>> data;
  for (std::size_t c = 0; c < spec.channels.size(); ++c) {
    Numbers rng{seed + std::uint32_t(c) * 7919u};
    std::vector<std::uint32_t> samples(std::size_t(spec.width) * std::size_t(spec.height));
    for (std::size_t i = 0; i < samples.size(); ++i)
      samples[i] = exrSampleBits(spec, spec.channels[c].type, i, rng);
    data.push_back(std::move(samples));
  }
  return data;
}

Imf::Header exrHeader(const ExrSpec& spec) {
  const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(63, 63));
  const Imath::Box2i window(Imath::V2i(spec.minX, spec.minY),
                            Imath::V2i(spec.minX + spec.width - 1, spec.minY + spec.height - 1));
  Imf::Header header(display, window);
  header.compression() = spec.compression;
  header.lineOrder() = spec.lineOrder;
  for (const ExrChannel& c : spec.channels) header.channels().insert(c.name, Imf::Channel(c.type));
  if (spec.tiled)
    header.setTileDescription(Imf::TileDescription(unsigned(spec.tileWidth), unsigned(spec.tileHeight),
                                                   spec.levelMode, spec.rounding));
  return header;
}

// Holds the samples in each channel's own type and describes them to OpenEXR; levels other
// than 0 (MIP and RIP maps) get the same numbers over their smaller windows.
struct ExrBuffers {
  std::vector<std::vector<half>> halves;
  std::vector<std::vector<std::uint32_t>> words;  // uint and float bits
  Imf::FrameBuffer frame;

  ExrBuffers(const ExrSpec& spec, const std::vector<std::vector<std::uint32_t>>& data, int width,
             int height) {
    halves.resize(data.size());
    words.resize(data.size());
    for (std::size_t c = 0; c < data.size(); ++c) {
      const Imf::PixelType type = spec.channels[c].type;
      const std::size_t n = std::size_t(width) * std::size_t(height);
      char* base = nullptr;
      std::size_t size = 4;
      if (type == Imf::HALF) {
        halves[c].resize(n);
        for (std::size_t i = 0; i < n; ++i) halves[c][i].setBits(std::uint16_t(data[c][i % data[c].size()]));
        base = reinterpret_cast<char*>(halves[c].data());
        size = 2;
      } else {
        words[c].resize(n);
        for (std::size_t i = 0; i < n; ++i) words[c][i] = data[c][i % data[c].size()];
        base = reinterpret_cast<char*>(words[c].data());
      }
      // Pixel (x, y) of the window at base + (x - minX) * size + (y - minY) * size * width.
      const std::ptrdiff_t origin = -std::ptrdiff_t(spec.minX) * std::ptrdiff_t(size) -
                                    std::ptrdiff_t(spec.minY) * std::ptrdiff_t(size) * width;
      frame.insert(spec.channels[c].name, Imf::Slice(type, base + origin, size, size * std::size_t(width)));
    }
  }
};

void writeExr(const fs::path& path, const ExrSpec& spec, std::uint32_t seed) {
  const auto data = exrSamples(spec, seed);
  const Imf::Header header = exrHeader(spec);
  if (!spec.tiled) {
    ExrBuffers buffers(spec, data, spec.width, spec.height);
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(buffers.frame);
    out.writePixels(spec.height);
    return;
  }
  Imf::TiledOutputFile out(path.c_str(), header);
  for (int ly = 0; ly < out.numYLevels(); ++ly)
    for (int lx = 0; lx < out.numXLevels(); ++lx) {
      if (spec.levelMode == Imf::MIPMAP_LEVELS && lx != ly) continue;
      if (spec.levelMode == Imf::ONE_LEVEL && (lx || ly)) continue;
      // Each level's own window starts at the data window's origin.
      ExrBuffers buffers(spec, data, out.levelWidth(lx), out.levelHeight(ly));
      out.setFrameBuffer(buffers.frame);
      out.writeTiles(0, out.numXTiles(lx) - 1, 0, out.numYTiles(ly) - 1, lx, ly);
    }
}

// Two parts of different layouts; OpenImageIO read part 0.
void writeMultiPartExr(const fs::path& path, std::uint32_t seed) {
  ExrSpec first;
  first.channels = {{"B"}, {"G"}, {"R"}, {"Z", Imf::FLOAT}};
  ExrSpec second;
  second.width = 9;
  second.height = 4;
  second.channels = {{"Y", Imf::FLOAT}};
  Imf::Header a = exrHeader(first), b = exrHeader(second);
  a.setName("beauty");
  a.setType(Imf::SCANLINEIMAGE);
  b.setName("luminance");
  b.setType(Imf::SCANLINEIMAGE);
  const std::vector<Imf::Header> headers = {a, b};
  Imf::MultiPartOutputFile out(path.c_str(), headers.data(), int(headers.size()));
  const auto dataA = exrSamples(first, seed), dataB = exrSamples(second, seed + 1);
  ExrBuffers buffersA(first, dataA, first.width, first.height),
      buffersB(second, dataB, second.width, second.height);
  Imf::OutputPart partA(out, 0), partB(out, 1);
  partA.setFrameBuffer(buffersA.frame);
  partA.writePixels(first.height);
  partB.setFrameBuffer(buffersB.frame);
  partB.writePixels(second.height);
}

// A flat part 0 and a deep part 1: OpenImageIO read part 0, as it reads any multi-part file.
void writeFlatThenDeepExr(const fs::path& path, std::uint32_t seed) {
  ExrSpec flat;
  Imf::Header a = exrHeader(flat);
  a.setName("flat");
  a.setType(Imf::SCANLINEIMAGE);
  // Parts share their display window.
  Imf::Header b(Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(63, 63)),
                Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(3, 2)));
  b.compression() = Imf::ZIPS_COMPRESSION;
  b.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  b.setName("deep");
  b.setType(Imf::DEEPSCANLINE);
  const std::vector<Imf::Header> headers = {a, b};
  Imf::MultiPartOutputFile out(path.c_str(), headers.data(), int(headers.size()));
  const auto data = exrSamples(flat, seed);
  ExrBuffers buffers(flat, data, flat.width, flat.height);
  Imf::OutputPart partA(out, 0);
  partA.setFrameBuffer(buffers.frame);
  partA.writePixels(flat.height);
  std::vector<unsigned> counts(12, 1);
  std::vector<float> values(12, 2.5f);
  std::vector<float*> pointers(12);
  for (std::size_t i = 0; i < pointers.size(); ++i) pointers[i] = &values[i];
  Imf::DeepFrameBuffer frame;
  frame.insertSampleCountSlice(
      Imf::Slice(Imf::UINT, reinterpret_cast<char*>(counts.data()), sizeof(unsigned), sizeof(unsigned) * 4));
  frame.insert("Z", Imf::DeepSlice(Imf::FLOAT, reinterpret_cast<char*>(pointers.data()), sizeof(float*),
                                   sizeof(float*) * 4, sizeof(float)));
  Imf::DeepScanLineOutputPart partB(out, 1);
  partB.setFrameBuffer(frame);
  partB.writePixels(3);
}

// Deep scanline data, one or two samples per pixel: OpenImageIO's whole-image read refused it.
void writeDeepExr(const fs::path& path) {
  const int width = 4, height = 3;
  Imf::Header header(width, height);
  header.compression() = Imf::ZIPS_COMPRESSION;
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.setType(Imf::DEEPSCANLINE);
  std::vector<unsigned> counts(std::size_t(width * height));
  std::vector<float> values(2 * counts.size());
  std::vector<float*> pointers(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    counts[i] = 1 + unsigned(i % 2);
    values[2 * i] = float(i);
    values[2 * i + 1] = float(i) + 0.5f;
    pointers[i] = &values[2 * i];
  }
  Imf::DeepScanLineOutputFile out(path.c_str(), header);
  Imf::DeepFrameBuffer frame;
  frame.insertSampleCountSlice(Imf::Slice(Imf::UINT, reinterpret_cast<char*>(counts.data()), sizeof(unsigned),
                                          sizeof(unsigned) * width));
  frame.insert("Z", Imf::DeepSlice(Imf::FLOAT, reinterpret_cast<char*>(pointers.data()), sizeof(float*),
                                   sizeof(float*) * width, sizeof(float)));
  out.setFrameBuffer(frame);
  out.writePixels(height);
}

// Luminance and subsampled chroma (Y, RY, BY), as OpenEXR's luminance-chroma images are.
void writeSubsampledExr(const fs::path& path) {
  const int width = 8, height = 4;
  Imf::Header header(width, height);
  header.channels().insert("Y", Imf::Channel(Imf::HALF));
  header.channels().insert("RY", Imf::Channel(Imf::HALF, 2, 2));
  header.channels().insert("BY", Imf::Channel(Imf::HALF, 2, 2));
  std::vector<half> y(std::size_t(width * height), half(0.5f)),
      ry(std::size_t(width * height / 4), half(0.1f)), by(std::size_t(width * height / 4), half(-0.1f));
  Imf::FrameBuffer frame;
  frame.insert("Y",
               Imf::Slice(Imf::HALF, reinterpret_cast<char*>(y.data()), sizeof(half), sizeof(half) * width));
  frame.insert("RY", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(ry.data()), sizeof(half),
                                sizeof(half) * (width / 2), 2, 2));
  frame.insert("BY", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(by.data()), sizeof(half),
                                sizeof(half) * (width / 2), 2, 2));
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(height);
}

}  // namespace

std::vector<CorpusFile> writeImageCorpus(const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<CorpusFile> files;
  std::uint32_t seed = 1;
  const auto png = [&](const std::string& name, const PngSpec& spec) {
    const fs::path path = dir / (name + ".png");
    writePng(path, spec, seed++);
    files.push_back({path.string(), true});
  };
  const auto exr = [&](const std::string& name, const ExrSpec& spec) {
    const fs::path path = dir / (name + ".exr");
    writeExr(path, spec, seed++);
    files.push_back({path.string(), true});
  };

  // PNG: every colour type at every bit depth it allows, plain and interlaced, at sizes that
  // leave partial bytes and partial Adam7 blocks.
  struct Layout {
    const char* name;
    int colorType;
    std::vector<int> depths;
  };
  const std::vector<Layout> layouts = {{"grey", PNG_COLOR_TYPE_GRAY, {1, 2, 4, 8, 16}},
                                       {"greyalpha", PNG_COLOR_TYPE_GRAY_ALPHA, {8, 16}},
                                       {"rgb", PNG_COLOR_TYPE_RGB, {8, 16}},
                                       {"rgba", PNG_COLOR_TYPE_RGB_ALPHA, {8, 16}},
                                       {"palette", PNG_COLOR_TYPE_PALETTE, {1, 2, 4, 8}}};
  for (const Layout& layout : layouts)
    for (int depth : layout.depths)
      for (bool interlaced : {false, true}) {
        PngSpec spec;
        spec.colorType = layout.colorType;
        spec.bitDepth = depth;
        spec.interlaced = interlaced;
        spec.width = 37;
        spec.height = 23;
        spec.paletteSize = 1 << std::min(depth, 8);
        const std::string name =
            std::string(layout.name) + std::to_string(depth) + (interlaced ? "-adam7" : "");
        png(name, spec);
        if (layout.colorType == PNG_COLOR_TYPE_PALETTE) {
          spec.paletteAlpha = spec.paletteSize;  // every entry
          png(name + "-trns", spec);
          spec.paletteAlpha = std::max(1, spec.paletteSize / 2);  // the first half; the rest opaque
          png(name + "-trns-short", spec);
        }
        if (layout.colorType == PNG_COLOR_TYPE_GRAY || layout.colorType == PNG_COLOR_TYPE_RGB) {
          spec.colorKey = true;
          png(name + "-trns", spec);
        }
      }
  // A palette of fewer entries than the bit depth allows.
  {
    PngSpec spec;
    spec.colorType = PNG_COLOR_TYPE_PALETTE;
    spec.paletteSize = 5;
    png("palette8-5entries", spec);
  }
  // Every (colour, alpha) pair of 8 bits, without and with gamma chunks: OpenImageIO
  // associates alpha differently with a gAMA chunk, not at all differently with sRGB.
  for (int type : {PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB_ALPHA}) {
    const std::string base = type == PNG_COLOR_TYPE_GRAY_ALPHA ? "greyalpha8" : "rgba8";
    struct Gamma {
      const char* name;
      double gamma;
      int srgb;
    };
    for (const Gamma& g :
         {Gamma{"-pairs", 0, -1}, Gamma{"-pairs-gamma2.2", 1 / 2.2, -1},
          Gamma{"-pairs-gamma1.8", 1 / 1.8, -1}, Gamma{"-pairs-gamma1", 1.0, -1},
          Gamma{"-pairs-gamma0.45455-exact", 0.45455, -1}, Gamma{"-pairs-srgb", 0, 0},
          Gamma{"-pairs-srgb-and-gamma", 1 / 2.2, 1}, Gamma{"-pairs-gamma3.3", 1 / 3.3, -1}}) {
      PngSpec spec;
      spec.colorType = type;
      spec.width = 256;
      spec.height = 256;
      spec.gamma = g.gamma;
      spec.srgb = g.srgb;
      png(base + g.name, spec);
    }
  }
  for (int type : {PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB_ALPHA})
    for (double gamma : {0.0, 1 / 2.2}) {
      PngSpec spec;
      spec.colorType = type;
      spec.bitDepth = 16;
      spec.width = 300;
      spec.height = 220;
      spec.gamma = gamma;
      png(std::string(type == PNG_COLOR_TYPE_GRAY_ALPHA ? "greyalpha16" : "rgba16") +
              (gamma > 0 ? "-gamma2.2" : "-wide"),
          spec);
    }
  {
    PngSpec spec;  // palette with alpha and gamma: the expanded alpha is associated too
    spec.colorType = PNG_COLOR_TYPE_PALETTE;
    spec.paletteSize = 256;
    spec.paletteAlpha = 256;
    spec.gamma = 1 / 2.2;
    png("palette8-trns-gamma2.2", spec);
    spec = PngSpec();  // gAMA without alpha changes nothing
    spec.gamma = 1 / 2.2;
    png("rgb8-gamma2.2", spec);
    spec = PngSpec();  // metadata chunks: offsets, resolution, significant bits, text
    spec.colorType = PNG_COLOR_TYPE_RGB_ALPHA;
    spec.extras = true;
    png("rgba8-extras", spec);
    spec.bitDepth = 16;
    png("rgba16-extras", spec);
    spec = PngSpec();
    spec.width = spec.height = 1;
    png("rgb8-1x1", spec);
    spec.interlaced = true;
    png("rgb8-1x1-adam7", spec);
    spec = PngSpec();  // several IDAT chunks and zlib blocks
    spec.width = 512;
    spec.height = 301;
    spec.colorType = PNG_COLOR_TYPE_RGB;
    png("rgb8-large", spec);
  }

  // OpenEXR: every compression on half RGBA, smooth enough for the lossy ones.
  struct Named {
    const char* name;
    Imf::Compression compression;
  };
  for (const Named& c : {Named{"none", Imf::NO_COMPRESSION}, Named{"rle", Imf::RLE_COMPRESSION},
                         Named{"zips", Imf::ZIPS_COMPRESSION}, Named{"zip", Imf::ZIP_COMPRESSION},
                         Named{"piz", Imf::PIZ_COMPRESSION}, Named{"pxr24", Imf::PXR24_COMPRESSION},
                         Named{"b44", Imf::B44_COMPRESSION}, Named{"b44a", Imf::B44A_COMPRESSION},
                         Named{"dwaa", Imf::DWAA_COMPRESSION}, Named{"dwab", Imf::DWAB_COMPRESSION}}) {
    ExrSpec spec;
    spec.compression = c.compression;
    spec.smooth = true;
    exr(std::string("rgba-half-") + c.name, spec);
    spec.channels = {{"R", Imf::FLOAT},
                     {"G", Imf::FLOAT},
                     {"B", Imf::FLOAT},
                     {"coverage", Imf::FLOAT},
                     {"primid", Imf::UINT}};
    exr(std::string("mixed-") + c.name, spec);
  }
  {
    ExrSpec spec;  // every half bit pattern: infinities, NaN payloads, denormals
    spec.width = spec.height = 256;
    spec.channels = {{"Y"}};
    spec.everyHalf = true;
    exr("y-every-half", spec);
    spec.compression = Imf::NO_COMPRESSION;
    exr("y-every-half-none", spec);
    spec = ExrSpec();  // float extremes and a uint channel's extremes
    spec.channels = {{"R", Imf::FLOAT}, {"G", Imf::FLOAT}, {"B", Imf::FLOAT}};
    exr("rgb-float", spec);
    spec.channels = {{"id", Imf::UINT}};
    spec.width = 256;
    spec.height = 64;
    exr("uint", spec);
  }
  // Channel names OpenImageIO reorders: the AOV side file's, layers, a layer of positions,
  // case, the special names, names that only start like special ones.
  const std::vector<std::vector<ExrChannel>> names = {
      {{"Z", Imf::FLOAT}, {"N.X"}, {"N.Y"}, {"N.Z"}, {"primid", Imf::FLOAT}, {"coverage"}, {"windowdepth"}},
      {{"diffuse.R"}, {"diffuse.G"}, {"diffuse.B"}, {"spec.A"}, {"P.X"}, {"P.Y"}, {"P.Z"}, {"A"}, {"Y"}},
      {{"r"}, {"g"}, {"b"}, {"a"}},
      {{"Red"}, {"Green"}, {"Blue"}, {"Alpha"}, {"depth"}, {"zback"}, {"real"}, {"imag"}},
      {{"AR"}, {"RA"}, {"AG"}, {"GA"}, {"AB"}, {"BA"}, {"R"}, {"G"}, {"B"}},
      {{"X"}, {"Y"}, {"A"}},             // a position layer without Z
      {{"X"}, {"W"}, {"A"}},             // X alone: the usual order
      {{"u.X"}, {"u.Z"}, {"Z"}, {"Y"}},  // X and Z in one layer, Y and Z in the other
      {{"Rx"}, {"Gx"}, {"Bx"}, {"a.b.R"}, {"a.b.G"}, {"a.c.R"}, {".R"}, {"R."}},
      {{"Y"}, {"A"}},
      {{"Y"}}};
  for (std::size_t i = 0; i < names.size(); ++i) {
    ExrSpec spec;
    spec.channels = names[i];
    exr("names" + std::to_string(i), spec);
  }
  {
    ExrSpec spec;  // a data window away from the origin, inside and outside the display window
    spec.minX = 5;
    spec.minY = -3;
    exr("window-5,-3", spec);
    spec.minX = -100;
    spec.minY = 1000;
    exr("window-far", spec);
    spec.tiled = true;
    exr("window-far-tiled", spec);
    spec = ExrSpec();
    spec.lineOrder = Imf::DECREASING_Y;
    exr("decreasing-y", spec);
    spec.compression = Imf::PIZ_COMPRESSION;
    exr("decreasing-y-piz", spec);
  }
  // Tiled: one level, MIP and RIP maps (level 0 is read), tiles larger than the image.
  struct Tiling {
    const char* name;
    Imf::LevelMode mode;
    Imf::LevelRoundingMode rounding;
    int tileWidth, tileHeight;
  };
  for (const Tiling& t : {Tiling{"tiled", Imf::ONE_LEVEL, Imf::ROUND_DOWN, 16, 16},
                          Tiling{"tiled-64x8", Imf::ONE_LEVEL, Imf::ROUND_DOWN, 64, 8},
                          Tiling{"mipmap", Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN, 16, 16},
                          Tiling{"mipmap-up", Imf::MIPMAP_LEVELS, Imf::ROUND_UP, 8, 8},
                          Tiling{"ripmap", Imf::RIPMAP_LEVELS, Imf::ROUND_DOWN, 16, 16}}) {
    ExrSpec spec;
    spec.tiled = true;
    spec.levelMode = t.mode;
    spec.rounding = t.rounding;
    spec.tileWidth = t.tileWidth;
    spec.tileHeight = t.tileHeight;
    exr(t.name, spec);
    spec.channels = {{"R", Imf::FLOAT}, {"G"}, {"B"}, {"primid", Imf::UINT}};
    spec.compression = Imf::PIZ_COMPRESSION;
    exr(std::string(t.name) + "-mixed-piz", spec);
  }
  {
    const fs::path path = dir / "multipart.exr", flatThenDeep = dir / "multipart-flat-then-deep.exr";
    writeMultiPartExr(path, seed++);
    writeFlatThenDeepExr(flatThenDeep, seed++);
    files.push_back({path.string(), true});
    files.push_back({flatThenDeep.string(), true});
  }
  {
    const fs::path deep = dir / "deep.exr", subsampled = dir / "subsampled.exr";
    writeDeepExr(deep);
    writeSubsampledExr(subsampled);
    files.push_back({deep.string(), false});
    files.push_back({subsampled.string(), false});
  }
  return files;
}

}  // namespace shadelab::test
