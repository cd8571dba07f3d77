#include "src/core/image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

unsigned char quantize8(float c) {
  if (!(c > 0.0f)) return 0;
  if (c >= 1.0f) return 255;
  return static_cast<unsigned char>(std::lround(double(c) * 255.0));
}

namespace {
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

std::uint64_t readLe(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | std::uint8_t(b[at + std::size_t(i)]);
  return v;
}

void writeLe64(std::string& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + std::size_t(i)] = char((v >> (8 * i)) & 0xff);
}

// OIIO 2.4's OpenEXR writer stores the time of writing as the header attribute "capDate"
// (OIIO's "DateTime") whenever the spec has none, and an empty DateTime still writes an empty
// capDate. So the attribute is cut out of the finished file: the header is a list of
// (name\0 type\0 int32 size, value) ending with a \0 byte, followed by the chunk offset table
// (absolute uint64 file offsets), which is shifted by the removed length. Only single-part
// files, the kind writeImage produces; anything unexpected is an error, not a silent skip.
void removeExrCaptureDate(const std::string& file, const std::string& shownPath) {
  std::string b;
  {
    std::ifstream in(file, std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto malformed = [&] {
    return InputError(shownPath, "", "internal error: unexpected OpenEXR header while removing its capDate");
  };
  if (b.size() < 8 || readLe(b, 0, 4) != 20000630u) throw malformed();
  if (readLe(b, 4, 4) & 0x1000u) throw malformed();  // multi-part: not written here
  std::size_t pos = 8, cutBegin = 0, cutEnd = 0;
  for (;;) {
    if (pos >= b.size()) throw malformed();
    if (b[pos] == '\0') {
      ++pos;
      break;
    }
    const std::size_t start = pos;
    const std::size_t nameEnd = b.find('\0', pos);
    if (nameEnd == std::string::npos) throw malformed();
    const std::string name = b.substr(pos, nameEnd - pos);
    const std::size_t typeEnd = b.find('\0', nameEnd + 1);
    if (typeEnd == std::string::npos || typeEnd + 5 > b.size()) throw malformed();
    const std::uint64_t size = readLe(b, typeEnd + 1, 4);
    pos = typeEnd + 5 + std::size_t(size);
    if (name == "capDate") cutBegin = start, cutEnd = pos;
  }
  if (cutEnd == 0) return;
  const std::size_t headerEnd = pos;
  if (headerEnd + 8 > b.size()) throw malformed();
  const std::uint64_t first = readLe(b, headerEnd, 8);
  if (first <= headerEnd || (first - headerEnd) % 8 != 0 || first > b.size()) throw malformed();
  const std::size_t chunks = std::size_t((first - headerEnd) / 8);
  const std::uint64_t cut = cutEnd - cutBegin;
  for (std::size_t i = 0; i < chunks; ++i) {
    const std::uint64_t off = readLe(b, headerEnd + 8 * i, 8);
    if (off < first || off >= b.size()) throw malformed();
    writeLe64(b, headerEnd + 8 * i, off - cut);
  }
  b.erase(cutBegin, cutEnd - cutBegin);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(b.data(), std::streamsize(b.size()));
  if (!out) throw InputError(shownPath, "", "writing failed while removing the OpenEXR capDate");
}
// OpenEXR allocates what a header attribute's size field says before reading it, so a
// 400-byte file can ask for gigabytes (found by tests/fuzz, crashes/image/exr-attribute-size).
// Every attribute of the first header must fit in the file; the walk stops at the header's
// end or after the first 4 MiB (headers are far smaller).
void checkExrAttributeSizes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string b(std::size_t(4) << 20, '\0');
  in.read(b.data(), std::streamsize(b.size()));
  b.resize(std::size_t(in.gcount()));
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  if (ec || b.size() < 8 || readLe(b, 0, 4) != 20000630u) return;
  std::size_t pos = 8;
  while (pos < b.size() && b[pos] != '\0') {
    const std::size_t nameEnd = b.find('\0', pos);
    const std::size_t typeEnd = nameEnd == std::string::npos ? nameEnd : b.find('\0', nameEnd + 1);
    if (typeEnd == std::string::npos || typeEnd + 5 > b.size()) return;
    const std::uint64_t size = readLe(b, typeEnd + 1, 4);
    if (size > fileSize - (typeEnd + 5))
      throw InputError(path, "",
                       "cannot read the image: the OpenEXR header attribute '" +
                           b.substr(pos, nameEnd - pos) + "' declares " + std::to_string(size) +
                           " bytes, more than the file holds");
    pos = typeEnd + 5 + std::size_t(size);
  }
}

// libpng allocates what a chunk's length field says before reading it, so a 316-byte PNG can
// ask for 1.9 GB (found by tests/fuzz, crashes/image/oom-e4c8116768f71ac452759782a91f1c2aefbc2be9).
// Every chunk must fit in the file (length, type, data, CRC); the walk ends at IEND or at the
// file's end.
void checkPngChunkSizes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char signature[8] = {};
  in.read(reinterpret_cast<char*>(signature), 8);
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(path, ec);
  if (ec || !in || std::memcmp(signature, kPng, 8) != 0) return;
  std::uintmax_t pos = 8;
  while (pos + 8 <= fileSize) {
    unsigned char head[8] = {};
    in.seekg(std::streamoff(pos));
    in.read(reinterpret_cast<char*>(head), 8);
    if (!in) return;
    const std::uint64_t length = (std::uint64_t(head[0]) << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (length > fileSize - pos - 8 || fileSize - pos - 8 - length < 4)
      throw InputError(path, "",
                       "cannot read the image: the PNG chunk '" + type + "' at byte " + std::to_string(pos) +
                           " declares " + std::to_string(length) +
                           " bytes, more than the file holds (truncated or corrupt)");
    if (type == "IEND") return;
    pos += 12 + length;
  }
}
}  // namespace

bool isFloatFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
}

void writeImage(const std::string& path, const Image& image) {
  const std::string ext = lowerExtension(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "is a folder; give a file name inside it");
  if (ext.empty()) throw InputError(path, "", "the output file has no extension; use .png or .exr");
  writeFileAtomically(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out)
      throw InputError(path, "",
                       "no image writer for '" + ext + "'; use .png or .exr (" + OIIO::geterror() + ")");
    const bool asFloat = isFloatFormat(path);
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(),
                         asFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.channelnames = image.channelNames();
    if (ext == ".exr") spec.attribute("compression", "zip");
    if (!out->open(tmp, spec)) throw InputError(path, "", "cannot open for writing: " + out->geterror());
    bool ok;
    if (asFloat) {
      ok = out->write_image(OIIO::TypeDesc::FLOAT, image.data().data());
    } else {
      std::vector<unsigned char> bytes(image.data().size());
      std::transform(image.data().begin(), image.data().end(), bytes.begin(), quantize8);
      ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !out->close()) throw InputError(path, "", "writing failed: " + out->geterror());
    // Identical pixels must give identical bytes: no time of writing in the file.
    if (ext == ".exr") removeExrCaptureDate(tmp, path);
  });
}

Image readImage(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "", "no such file");
  checkExrAttributeSizes(path);
  checkPngChunkSizes(path);
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path, "", "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<std::string> names = spec.channelnames;
  names.resize(std::size_t(spec.nchannels));
  for (int c = 0; c < spec.nchannels; ++c)
    if (names[std::size_t(c)].empty()) names[std::size_t(c)] = "channel" + std::to_string(c);
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError(path, "", "the image has no pixels");
  Image image(spec.width, spec.height, names);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data().data()))
    throw InputError(path, "", "reading the pixels failed: " + in->geterror());
  in->close();
  return image;
}

std::string writeRenderOutput(const std::string& path, const RenderOutput& output) {
  writeImage(path, output.color);
  if (output.aovs.empty()) return "";
  const fs::path p(path);
  const std::string side = (p.parent_path() / (p.stem().string() + ".aov.exr")).string();
  writeImage(side, output.aovs);
  return side;
}

}  // namespace shadelab
