#include "src/core/image/exr_reader.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfPixelType.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string_view>
#include <vector>

namespace shadelab {

namespace {

namespace fs = std::filesystem;

using U128 = unsigned __int128;

// Above this many bytes of floats, the file is decoded once in bands before the image's memory
// is taken (exr_reader.h).
constexpr std::uint64_t kProveDataAboveBytes = std::uint64_t(256) << 20;
// The band it is decoded in; a large image whose rows are wider than this is refused.
constexpr std::size_t kProveBandBytes = std::size_t(64) << 20;
// What OpenEXR may allocate for one chunk's buffers whatever the file's size: tiles larger than
// a small image are common.
constexpr std::uint64_t kChunkBufferAllowance = std::uint64_t(64) << 20;
// Only the first 4 MiB of headers are walked (headers are far smaller).
constexpr std::size_t kHeaderWindow = std::size_t(4) << 20;

// What one header says that bounds what OpenEXR allocates for it.
struct ExrPart {
  bool hasDataWindow = false;
  std::int64_t minX = 0, minY = 0, maxX = 0, maxY = 0;
  std::uint64_t bytesPerPixel = 0;  // of the channels sampled at every pixel
  int compression = -1;
  bool hasTiles = false;
  std::uint64_t tileWidth = 0, tileHeight = 0;
  std::int64_t chunkCount = -1;  // the attribute, when present
  std::string type;              // the attribute, when present
};

struct ExrHeaders {
  std::string error;
  bool complete = false;  // every header was read within the window
  bool multipart = false, deep = false, tiled = false;
  std::vector<ExrPart> parts;
  std::uint64_t headerEnd = 0;  // the offset tables begin here
};

std::uint64_t readLe(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | std::uint8_t(b[at + std::size_t(i)]);
  return v;
}

std::int64_t readLeSigned32(const std::string& b, std::size_t at) {
  return std::int64_t(std::int32_t(std::uint32_t(readLe(b, at, 4))));
}

// Decodes the attributes of one header that bound its sizes.
void noteAttribute(ExrPart& part, const std::string& name, const std::string& type, const std::string& b,
                   std::size_t at, std::size_t size) {
  if (name == "dataWindow" && type == "box2i" && size == 16) {
    part.hasDataWindow = true;
    part.minX = readLeSigned32(b, at);
    part.minY = readLeSigned32(b, at + 4);
    part.maxX = readLeSigned32(b, at + 8);
    part.maxY = readLeSigned32(b, at + 12);
  } else if (name == "compression" && type == "compression" && size == 1) {
    part.compression = std::uint8_t(b[at]);
  } else if (name == "tiles" && type == "tiledesc" && size == 9) {
    part.hasTiles = true;
    part.tileWidth = readLe(b, at, 4);
    part.tileHeight = readLe(b, at + 4, 4);
  } else if (name == "chunkCount" && type == "int" && size == 4) {
    part.chunkCount = readLeSigned32(b, at);
  } else if (name == "type" && type == "string") {
    part.type = b.substr(at, size);
  } else if (name == "channels" && type == "chlist") {
    // name\0, pixel type (int), pLinear + 3 reserved bytes, x and y sampling (ints); a \0 ends it.
    std::size_t pos = at;
    const std::size_t end = at + size;
    while (pos < end && b[pos] != '\0') {
      const std::size_t nameEnd = b.find('\0', pos);
      if (nameEnd == std::string::npos || nameEnd + 17 > end) return;
      const std::uint64_t pixelType = readLe(b, nameEnd + 1, 4);
      const std::int64_t xSampling = readLeSigned32(b, nameEnd + 9);
      const std::int64_t ySampling = readLeSigned32(b, nameEnd + 13);
      if (xSampling == 1 && ySampling == 1) part.bytesPerPixel += pixelType == 1 ? 2 : 4;  // half, else 4
      pos = nameEnd + 17;
    }
  }
}

// The longest attribute, type or channel name OpenEXR reads (Name::MAX_LENGTH).
constexpr std::size_t kMaxName = 255;

// The bytes of a value of a type OpenEXR reads at its own size, whatever the attribute's size
// field says; 0 for the others.
std::uint64_t fixedSize(const std::string& type) {
  static const std::pair<const char*, std::uint64_t> kSizes[] = {{"box2i", 16},
                                                                 {"box2f", 16},
                                                                 {"chromaticities", 32},
                                                                 {"compression", 1},
                                                                 {"deepImageState", 1},
                                                                 {"double", 8},
                                                                 {"envmap", 1},
                                                                 {"float", 4},
                                                                 {"int", 4},
                                                                 {"keycode", 28},
                                                                 {"lineOrder", 1},
                                                                 {"m33d", 72},
                                                                 {"m33f", 36},
                                                                 {"m44d", 128},
                                                                 {"m44f", 64},
                                                                 {"rational", 8},
                                                                 {"tiledesc", 9},
                                                                 {"timecode", 8},
                                                                 {"v2d", 16},
                                                                 {"v2f", 8},
                                                                 {"v2i", 8},
                                                                 {"v3d", 24},
                                                                 {"v3f", 12},
                                                                 {"v3i", 12}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  return 0;
}

// The bytes of the channel list at `at`, read as OpenEXR reads it (to the empty name that ends
// it, whatever the size field says); 0 when it runs past the window, kNameTooLong when OpenEXR
// would refuse a name.
constexpr std::uint64_t kNameTooLong = ~std::uint64_t(0);
std::uint64_t channelListLength(const std::string& b, std::size_t at) {
  std::size_t pos = at;
  while (pos < b.size() && b[pos] != '\0') {
    const std::size_t nameEnd = b.find('\0', pos);
    if (nameEnd == std::string::npos) return 0;
    if (nameEnd - pos > kMaxName) return kNameTooLong;
    pos = nameEnd + 17;
  }
  return pos < b.size() ? pos + 1 - at : 0;
}

// OpenEXR allocates what a header attribute's size field says before reading it, so a
// 400-byte file can ask for gigabytes (found by tests/fuzz, crashes/image/exr-attribute-size).
// Every attribute OpenEXR reads at its declared size must fit in the file. The walk reads the
// headers as OpenEXR reads them (a fixed-size type and a channel list take the bytes they take,
// whatever their size fields say: a walk that trusted the field would lose step with it, found
// by tests/fuzz, crashes/image/exr-float-attribute-size.exr), every header of a multi-part file,
// within the first 4 MiB; where OpenEXR would refuse a name, the walk stops.
ExrHeaders walkHeaders(const std::string& path) {
  ExrHeaders headers;
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  if (ec || fileSize < 8) return headers;
  std::ifstream in(path, std::ios::binary);
  std::string b(std::size_t(std::min<std::uintmax_t>(fileSize, kHeaderWindow)), '\0');
  in.read(b.data(), std::streamsize(b.size()));
  b.resize(std::size_t(in.gcount()));
  if (b.size() < 8 || readLe(b, 0, 4) != 20000630u) return headers;
  const std::uint64_t flags = readLe(b, 4, 4);
  headers.tiled = (flags & 0x200) != 0;
  headers.deep = (flags & 0x800) != 0;
  headers.multipart = (flags & 0x1000) != 0;
  // Where the whole file is in the window and a header runs past its end, OpenEXR fails too;
  // the walk says where.
  const auto truncated = [&]() {
    if (b.size() == fileSize)
      headers.error =
          "the file ends at byte " + std::to_string(fileSize) + ", inside its header (truncated?)";
    return headers;
  };
  std::size_t pos = 8;
  for (;;) {
    ExrPart part;
    while (pos < b.size() && b[pos] != '\0') {
      const std::size_t nameEnd = b.find('\0', pos);
      if (nameEnd == std::string::npos) return truncated();
      if (nameEnd - pos > kMaxName) return headers;
      const std::size_t typeEnd = b.find('\0', nameEnd + 1);
      if (typeEnd == std::string::npos || typeEnd + 5 > b.size()) return truncated();
      if (typeEnd - nameEnd - 1 > kMaxName) return headers;
      const std::string name = b.substr(pos, nameEnd - pos);
      const std::string type = b.substr(nameEnd + 1, typeEnd - nameEnd - 1);
      const std::uint64_t size = readLe(b, typeEnd + 1, 4);
      const std::size_t at = typeEnd + 5;
      std::uint64_t length = fixedSize(type);
      if (type == "chlist") {
        length = channelListLength(b, at);
        if (length == kNameTooLong) return headers;
        if (length == 0) return truncated();
      } else if (length == 0) {
        if (size > 0x7fffffffu) return headers;  // a negative int: OpenEXR refuses it
        if (size > fileSize - at) {
          headers.error = "the OpenEXR header attribute '" + name + "' declares " + std::to_string(size) +
                          " bytes, more than the file holds";
          return headers;
        }
        // An ID manifest reads an 8-byte size, then its declared size less 4.
        length = size + (type == "idmanifest" ? 4 : 0);
      }
      if (at + length <= b.size()) noteAttribute(part, name, type, b, at, std::size_t(length));
      pos = at + std::size_t(length);
    }
    if (pos >= b.size()) return truncated();  // or past the window
    ++pos;                                    // the \0 that ends this header
    headers.parts.push_back(part);
    if (!headers.multipart) break;
    if (pos >= b.size()) return truncated();
    if (b[pos] == '\0') {  // an empty header ends the list
      ++pos;
      break;
    }
  }
  headers.complete = true;
  headers.headerEnd = pos;
  return headers;
}

// Lines per chunk and the largest ratio of decoded to stored bytes of each compression:
// deflate's 1032 (ZIP, ZIPS, and PXR24, which also stores a float in 3 bytes); RLE's runs of
// 127 bytes in 2; PIZ's Huffman runs of 256 codes in 10 bits (410, taken as 1032); B44's 32
// bytes in 3; DWA's run-length then deflate (64 * 1032).
struct Compression {
  std::uint64_t lines;
  std::uint64_t ratio;
  const char* name;
};

bool compressionOf(int code, Compression& out) {
  static const Compression kTable[] = {
      {1, 1, "no"},        {1, 64, "RLE"},  {1, 1032, "ZIPS"}, {16, 1032, "ZIP"},   {32, 1032, "PIZ"},
      {16, 1376, "PXR24"}, {32, 11, "B44"}, {32, 11, "B44A"},  {32, 66048, "DWAA"}, {256, 66048, "DWAB"}};
  if (code < 0 || code >= int(sizeof kTable / sizeof kTable[0])) return false;
  out = kTable[code];
  return true;
}

bool isDeepType(const std::string& type) {
  return type.rfind("deep", 0) == 0;
}

std::uint64_t ceilDiv(std::uint64_t a, std::uint64_t b) {
  return a / b + (a % b != 0);
}

// The checks of exr_reader.h on walked headers; "" when the file can hold what they declare.
std::string implausibleSizes(const ExrHeaders& headers, std::uint64_t fileSize) {
  if (!headers.complete || headers.parts.empty()) return "";
  U128 chunksInFile = 0;
  for (std::size_t i = 0; i < headers.parts.size(); ++i) {
    const ExrPart& part = headers.parts[i];
    Compression compression{};
    if (!part.hasDataWindow || part.maxX < part.minX || part.maxY < part.minY ||
        !compressionOf(part.compression, compression))
      return "";  // OpenEXR says what is wrong
    const std::uint64_t width = std::uint64_t(part.maxX - part.minX + 1);
    const std::uint64_t height = std::uint64_t(part.maxY - part.minY + 1);
    const bool tiled =
        part.hasTiles && (headers.multipart ? part.type.find("tile") != std::string::npos : headers.tiled);
    if (tiled && (part.tileWidth == 0 || part.tileHeight == 0)) return "";
    // Level 0 alone, for a MIP or RIP map: a bound from below.
    const U128 chunks = tiled ? U128(ceilDiv(width, part.tileWidth)) * ceilDiv(height, part.tileHeight)
                              : U128(ceilDiv(height, compression.lines));
    chunksInFile += std::max<U128>(chunks, part.chunkCount > 0 ? U128(part.chunkCount) : U128(0));
    const std::string declares = "its header declares " + std::to_string(width) + " x " +
                                 std::to_string(height) + " pixels" +
                                 (headers.parts.size() > 1 ? " in part " + std::to_string(i) : std::string());
    if (i != 0 || isDeepType(part.type) || (headers.deep && !headers.multipart))
      continue;  // only part 0 is decoded, and never deep data
    const U128 decoded = U128(width) * height * part.bytesPerPixel;
    if (decoded > U128(compression.ratio) * fileSize)
      return declares + " of " + std::to_string(part.bytesPerPixel) + " bytes, more than a file of " +
             std::to_string(fileSize) + " bytes can hold with " + compression.name +
             " compression (it expands at most " + std::to_string(compression.ratio) +
             "-fold): the file is truncated or corrupt";
    const U128 chunkBuffer = tiled ? U128(part.tileWidth) * part.tileHeight * part.bytesPerPixel
                                   : U128(width) * compression.lines * part.bytesPerPixel;
    if (chunkBuffer > std::max<U128>(kChunkBufferAllowance, U128(compression.ratio) * fileSize))
      return declares +
             (tiled ? " in tiles of " + std::to_string(part.tileWidth) + " x " +
                          std::to_string(part.tileHeight) + " pixels"
                    : std::string(" in blocks of ") + std::to_string(compression.lines) + " rows") +
             ", whose buffer would take more bytes than a file of " + std::to_string(fileSize) +
             " bytes can fill: the file is truncated or corrupt";
  }
  // Every chunk has an 8-byte entry in the offset tables that follow the headers.
  const std::uint64_t after = fileSize > headers.headerEnd ? fileSize - headers.headerEnd : 0;
  if (chunksInFile * 8 > after)
    return "its header declares " +
           std::to_string(std::uint64_t(std::min<U128>(chunksInFile, ~std::uint64_t(0)))) +
           " chunks of pixels, whose offset table alone takes more than the " + std::to_string(after) +
           " bytes after the header: the file is truncated or corrupt";
  return "";
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// A channel as OpenImageIO ordered it (exr_reader.h).
struct OrderedChannel {
  std::string name;
  std::string layer, suffix;  // copies: a view into name would not survive the sort's moves
  int rank = 10000;           // in the list of special suffixes; 10000 for the rest
  Imf::PixelType type = Imf::FLOAT;
};

int rankOf(std::string_view suffix, bool positionLayer) {
  static const char* const kUsual[] = {"R",    "Red",  "G",  "Green", "B",     "Blue", "Y",
                                       "real", "imag", "A",  "Alpha", "AR",    "RA",   "AG",
                                       "GA",   "AB",   "BA", "Z",     "Depth", "Zback"};
  static const char* const kPosition[] = {"R",  "Red", "G",    "Green", "B",  "Blue",  "X",
                                          "Y",  "Z",   "real", "imag",  "A",  "Alpha", "AR",
                                          "RA", "AG",  "GA",   "AB",    "BA", "Depth", "Zback"};
  if (positionLayer) {
    for (std::size_t i = 0; i < sizeof kPosition / sizeof kPosition[0]; ++i)
      if (iequals(suffix, kPosition[i])) return int(i);
  } else {
    for (std::size_t i = 0; i < sizeof kUsual / sizeof kUsual[0]; ++i)
      if (iequals(suffix, kUsual[i])) return int(i);
  }
  return 10000;
}

// OpenImageIO 2.4's channel order (exr_reader.h); `channels` in the file's order.
void orderAsOpenImageIo(std::vector<OrderedChannel>& channels) {
  for (OrderedChannel& c : channels) {
    const std::size_t dot = c.name.find_last_of('.');
    c.layer = dot == std::string::npos ? std::string() : c.name.substr(0, dot + 1);
    c.suffix = dot == std::string::npos ? c.name : c.name.substr(dot + 1);
  }
  for (OrderedChannel& c : channels) {
    bool x = false, yOrZ = false;
    for (const OrderedChannel& o : channels) {
      if (o.layer != c.layer) continue;
      x = x || iequals(o.suffix, "X");
      yOrZ = yOrZ || iequals(o.suffix, "Y") || iequals(o.suffix, "Z");
    }
    c.rank = rankOf(c.suffix, x && yOrZ);
  }
  std::sort(channels.begin(), channels.end(), [](const OrderedChannel& a, const OrderedChannel& b) {
    if (a.layer != b.layer) return a.layer < b.layer;
    if (a.rank != b.rank) return a.rank < b.rank;
    return a.suffix < b.suffix;
  });
}

// The frame buffer that puts the data window's rows firstRow.. (file coordinates) at `pixels`,
// interleaved in `channels`' order, as float. The base pointer OpenEXR wants is where pixel
// (0, 0) would be, outside the buffer whenever the window does not start there: computed in
// unsigned integers, where it wraps as OpenEXR's own arithmetic unwraps it.
Imf::FrameBuffer frameFor(const std::vector<OrderedChannel>& channels, float* pixels, std::int64_t minX,
                          std::int64_t firstRow, std::size_t width) {
  const std::size_t xStride = sizeof(float) * channels.size();
  const std::size_t yStride = xStride * width;
  const std::uint64_t origin = reinterpret_cast<std::uintptr_t>(pixels) - std::uint64_t(minX) * xStride -
                               std::uint64_t(firstRow) * yStride;
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < channels.size(); ++c)
    frame.insert(channels[c].name,
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(std::uintptr_t(origin + c * sizeof(float))),
                            xStride, yStride));
  return frame;
}

}  // namespace

bool looksLikeExr(const unsigned char* bytes, std::size_t n) {
  return n >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01;
}

std::string exrHeaderError(const std::string& path) {
  const ExrHeaders headers = walkHeaders(path);
  if (!headers.error.empty()) return headers.error;
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  return ec ? std::string() : implausibleSizes(headers, fileSize);
}

std::string readExr(const std::string& path, Image& image) {
  const ExrHeaders headers = walkHeaders(path);
  if (!headers.error.empty()) return headers.error;
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  if (ec) return "cannot read it: " + ec.message();
  const std::string sizes = implausibleSizes(headers, fileSize);
  if (!sizes.empty()) return sizes;
  // Deep data (several samples per pixel): OpenImageIO's whole-image read refused it. In a
  // multi-part file the version's flag says that some part is deep; only part 0 is read.
  if (headers.complete && ((headers.deep && !headers.multipart) || isDeepType(headers.parts.front().type)))
    return "it holds deep data (a list of samples per pixel), which shadelab does not read; flatten it to "
           "one "
           "sample per pixel first";
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    if (header.hasType() && isDeepType(header.type()))
      return "it holds deep data (a list of samples per pixel), which shadelab does not read; flatten it to "
             "one sample per pixel first";
    std::vector<OrderedChannel> channels;
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
      if (c.channel().xSampling != 1 || c.channel().ySampling != 1)
        return "its channel '" + std::string(c.name()) + "' is subsampled (one sample every " +
               std::to_string(c.channel().xSampling) + " columns and " +
               std::to_string(c.channel().ySampling) +
               " rows); shadelab reads only channels with a sample at every pixel";
      OrderedChannel channel;
      channel.name = c.name();
      channel.type = c.channel().type;
      channels.push_back(std::move(channel));
    }
    if (channels.empty()) return "it has no channels";
    orderAsOpenImageIo(channels);
    const Imath::Box2i window = header.dataWindow();
    const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
    const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
    if (width < 1 || height < 1 || width > INT32_MAX || height > INT32_MAX)
      return "its data window (" + std::to_string(window.min.x) + ", " + std::to_string(window.min.y) +
             ") - (" + std::to_string(window.max.x) + ", " + std::to_string(window.max.y) +
             ") holds no pixels";
    const std::size_t rowFloats = std::size_t(width) * channels.size();
    const U128 floatBytes = U128(rowFloats) * std::uint64_t(height) * sizeof(float);

    if (floatBytes > kProveDataAboveBytes) {
      // A large image: decode it band by band into one scratch band, and take its memory only if
      // every row is there.
      if (rowFloats * sizeof(float) > kProveBandBytes)
        return "its header declares rows of " + std::to_string(width) + " pixels of " +
               std::to_string(channels.size()) + " channels, wider than shadelab reads in a large image (" +
               std::to_string(kProveBandBytes / sizeof(float)) + " samples a row)";
      const std::int64_t bandRows = std::int64_t(kProveBandBytes / (rowFloats * sizeof(float)));
      std::vector<float> band(rowFloats * std::size_t(std::min(bandRows, height)));
      for (std::int64_t y = window.min.y; y <= window.max.y; y += bandRows) {
        const std::int64_t last = std::min<std::int64_t>(window.max.y, y + bandRows - 1);
        file.setFrameBuffer(frameFor(channels, band.data(), window.min.x, y, std::size_t(width)));
        file.readPixels(int(y), int(last));
      }
    }

    std::vector<std::string> names;
    for (const OrderedChannel& c : channels) names.push_back(c.name);
    Image decoded(int(width), int(height), names);
    file.setFrameBuffer(
        frameFor(channels, decoded.data().data(), window.min.x, window.min.y, std::size_t(width)));
    file.readPixels(window.min.y, window.max.y);
    // OpenImageIO's uint conversion: the integer range onto [0, 1] (exr_reader.h). OpenEXR gave
    // float(u); 2^-32 scales it exactly.
    for (std::size_t c = 0; c < channels.size(); ++c) {
      if (channels[c].type != Imf::UINT) continue;
      for (std::size_t i = c; i < decoded.data().size(); i += channels.size()) decoded.data()[i] *= 0x1p-32f;
    }
    image = std::move(decoded);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    return std::string("OpenEXR cannot read it: ") + e.what();
  }
  return "";
}

}  // namespace shadelab
